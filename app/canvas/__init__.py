"""The glyph canvas: view, derived curves, selection, shape-parameter handles."""
