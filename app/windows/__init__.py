"""Top-level windows: the font overview and the glyph editor."""
