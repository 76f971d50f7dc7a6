"""Explorers of chapter 00 (filled in with the chapter)."""

__all__ = []
