"""Figures of chapter: albedo (filled in with the chapter)."""

__all__ = []
