"""Insert traced glyphs into a UFO (created if missing), replacing same-named glyphs (core.io.ufo, atomic).

The model's own writer keeps conic arcs exact (in the glyph lib, with their cubic equivalent in the points).
"""

from __future__ import annotations

from pathlib import Path

from core.io.ufo import read_font, write_font
from core.model import Font, Glyph


def insert_glyphs(path: Path, glyphs: list[Glyph]) -> None:
    font = read_font(path) if path.exists() else Font()
    for g in glyphs:
        if g.name in font.glyphs:
            font.glyphs[g.name] = g
        else:
            font.add_glyph(g)
    write_font(font, path)
