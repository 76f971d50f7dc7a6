"""Figures of chapter: solar (filled in with the chapter)."""

__all__ = []
