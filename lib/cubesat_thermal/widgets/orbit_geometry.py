"""Explorers of chapter: orbit_geometry (filled in with the chapter)."""

__all__ = []
