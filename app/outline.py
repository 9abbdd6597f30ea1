"""Glyph outlines as QPainterPaths for the font grid and previews, cached per glyph.

The model draws itself into fontTools' QtPen (core.model.pens.draw_glyph); components resolve through
the font, so a composite shows its base glyphs. A glyph's path is dropped when it changes, and so are
the paths of composites, which may use it.
"""

from __future__ import annotations

from fontTools.pens.qtPen import QtPen
from PyQt6.QtGui import QPainterPath

from app.document import FontDocument
from core.model import Font
from core.model.pens import draw_glyph


class _DrawableGlyphs:
    """The font's glyphs as a fontTools glyph set (name -> object with draw(pen)), for components."""

    class _Drawable:
        def __init__(self, glyph) -> None:
            self.glyph = glyph

        def draw(self, pen) -> None:
            draw_glyph(self.glyph, pen)

    def __init__(self, font: Font) -> None:
        self.font = font

    def __getitem__(self, name: str):
        return self._Drawable(self.font.glyphs[name])

    def __contains__(self, name: str) -> bool:
        return name in self.font.glyphs


def glyph_path(font: Font, name: str) -> QPainterPath:
    """The filled outline of a glyph, components included (a missing base glyph is skipped)."""
    pen = QtPen(_DrawableGlyphs(font), QPainterPath())
    draw_glyph(font.glyphs[name], pen)
    return pen.path


class OutlineCache:
    def __init__(self, doc: FontDocument) -> None:
        self.doc = doc
        self.paths: dict[str, QPainterPath] = {}
        doc.glyphChanged.connect(self.invalidate)
        doc.glyphListChanged.connect(self.paths.clear)

    def invalidate(self, name: str) -> None:
        self.paths.pop(name, None)
        for other, glyph in self.doc.font.glyphs.items():
            if glyph.components:
                self.paths.pop(other, None)

    def path(self, name: str) -> QPainterPath:
        path = self.paths.get(name)
        if path is None:
            path = self.paths[name] = glyph_path(self.doc.font, name)
        return path
