"""Figures of a chapter (filled in with the chapter)."""

__all__ = []
