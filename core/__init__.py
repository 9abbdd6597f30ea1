"""Glyphsmith core: geometry, spline schemes, glyph model, capture and font I/O. Never imports Qt."""

__version__ = "0.1.0"
