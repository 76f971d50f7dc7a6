"""Figures of chapter: earth_ir (filled in with the chapter)."""

__all__ = []
