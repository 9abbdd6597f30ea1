"""Text preview: a line of text shaped by HarfBuzz (uharfbuzz) in the font being edited.

HarfBuzz needs a binary font to shape with. The Shaper builds a small one with fontTools' FontBuilder
from what shaping reads (glyph order, character map, advance widths, the font's kerning and its feature
code) and empty outlines; the outlines are drawn from the model (app.outline), so the preview shows the
design as it is now. The font is rebuilt shortly after an edit (debounced), and previews redraw.
"""

from __future__ import annotations

import io
import re

import uharfbuzz as hb
from fontTools.feaLib.error import FeatureLibError
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen
from PyQt6.QtCore import QObject, QRectF, Qt, QTimer, pyqtSignal
from PyQt6.QtGui import QColor, QPainter, QPainterPath
from PyQt6.QtWidgets import QDockWidget, QLineEdit, QVBoxLayout, QWidget

from core.model import Font

REBUILD_DELAY_MS = 120
DEFAULT_TEXT = "Hamburgefonstiv 0123"


def _class_name(group: str) -> str:
    return "@" + re.sub(r"[^A-Za-z0-9_.]", "_", group)


def kerning_fea(font: Font) -> str:
    """The font's kerning as a feaLib ``kern`` feature (kerning groups become glyph classes)."""
    if not font.kerning:
        return ""
    lines = []
    used = {side for pair in font.kerning for side in pair if side in font.groups}
    for group in sorted(used):
        members = [g for g in font.groups[group] if g in font.glyphs]
        if members:
            lines.append(f"{_class_name(group)} = [{' '.join(members)}];")
    lines.append("feature kern {")
    for (left, right), value in font.kerning.items():
        sides = []
        for side in (left, right):
            if side in font.groups:
                sides.append(_class_name(side))
            elif side in font.glyphs:
                sides.append(side)
        if len(sides) == 2:
            lines.append(f"  pos {sides[0]} {sides[1]} {round(value)};")
    lines.append("} kern;")
    return "\n".join(lines)


def shaping_font(font: Font) -> tuple[bytes, list[str]]:
    """A TrueType font with the metrics, cmap and features of ``font`` and empty outlines; its glyph order."""
    order = [".notdef"] + [g.name for g in font.ordered_glyphs() if g.name != ".notdef"]
    cmap = {}
    for glyph in font.ordered_glyphs():
        for code in glyph.unicodes:
            cmap.setdefault(code, glyph.name)
    builder = FontBuilder(max(16, int(font.info.units_per_em)), isTTF=True)
    builder.setupGlyphOrder(order)
    builder.setupCharacterMap(cmap)
    empty = TTGlyphPen(None).glyph()
    builder.setupGlyf({name: empty for name in order})
    widths = {
        name: (max(0, round(font.glyphs[name].width)) if name in font.glyphs else 500, 0) for name in order
    }
    builder.setupHorizontalMetrics(widths)
    builder.setupHorizontalHeader(ascent=round(font.info.ascender), descent=round(font.info.descender))
    builder.setupNameTable({"familyName": "Preview", "styleName": "Regular"})
    builder.setupOS2()
    builder.setupPost()
    for code in (font.features + "\n" + kerning_fea(font), kerning_fea(font)):
        if not code.strip():
            break
        try:
            builder.addOpenTypeFeatures(code)
            break
        except (FeatureLibError, KeyError, ValueError):
            continue  # the font's own feature code does not compile here: kerning alone
    data = io.BytesIO()
    builder.save(data)
    return data.getvalue(), order


def glyph_text(font: Font, glyph) -> str:
    """Preview text around a glyph: the glyph between 'H's and 'o's (or 'n's) when the font has them."""
    if not glyph.unicodes:
        return DEFAULT_TEXT
    char = chr(glyph.unicodes[0])
    has = {chr(c) for g in font.glyphs.values() for c in g.unicodes}
    upper, lower = ("H" if "H" in has else ""), ("o" if "o" in has else "n" if "n" in has else "")
    return f"{upper}{upper}{char}{upper}{lower}{lower}{char}{lower}"


class Shaper(QObject):
    """Shapes text in one document's font; ``changed`` after the font was rebuilt following an edit."""

    changed = pyqtSignal()

    def __init__(self, doc) -> None:
        super().__init__(doc)
        self.doc = doc
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(REBUILD_DELAY_MS)
        self.timer.timeout.connect(self.rebuild)
        doc.glyphChanged.connect(self.timer.start)
        doc.glyphListChanged.connect(self.timer.start)
        doc.infoChanged.connect(self.timer.start)
        self.rebuild()

    def rebuild(self) -> None:
        data, self.order = shaping_font(self.doc.font)
        self.hb_font = hb.Font(hb.Face(hb.Blob(data)))
        self.changed.emit()

    def shape(self, text: str) -> list[tuple[str, float, float, float]]:
        """(glyph name, x offset, y offset, x advance) for each glyph of the shaped text."""
        if self.timer.isActive():  # an edit is pending: shape with what the font is now
            self.timer.stop()
            self.rebuild()
        buffer = hb.Buffer()
        buffer.add_str(text)
        buffer.guess_segment_properties()
        hb.shape(self.hb_font, buffer, {"kern": True, "liga": True})
        return [
            (self.order[info.codepoint], pos.x_offset, pos.y_offset, pos.x_advance)
            for info, pos in zip(buffer.glyph_infos, buffer.glyph_positions, strict=True)
        ]


class PreviewLine(QWidget):
    """Paints the shaped text: outlines from the model, scaled so the em fits the widget's height."""

    def __init__(self, doc, parent=None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.text = DEFAULT_TEXT
        self.setMinimumHeight(70)
        doc.shaper.changed.connect(self.update)
        doc.glyphChanged.connect(lambda _name: self.update())

    def set_text(self, text: str) -> None:
        self.text = text
        self.update()

    def paintEvent(self, event) -> None:
        painter = QPainter(self)
        painter.fillRect(self.rect(), QColor(255, 255, 255))
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        info = self.doc.font.info
        em = max(info.ascender - info.descender, 1.0)
        scale = (self.height() - 12) / em
        painter.translate(8, 6 + info.ascender * scale)
        painter.scale(scale, -scale)
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(0, 0, 0))
        x = 0.0
        for name, dx, dy, advance in self.doc.shaper.shape(self.text):
            if name in self.doc.font.glyphs:
                painter.save()
                painter.translate(x + dx, dy)
                painter.drawPath(self.doc.outlines.path(name))
                painter.restore()
            elif name == ".notdef":  # the conventional empty box
                box = QRectF(x + 50, 0, max(advance - 100, 60), info.cap_height)
                frame = QPainterPath()
                frame.addRect(box)
                frame.addRect(box.adjusted(30, 30, -30, -30))
                painter.drawPath(frame)
            x += advance
        painter.end()


def default_text(font: Font) -> str:
    """The usual proofing word when the font has its letters, else the characters the font has."""
    have = {chr(c) for g in font.glyphs.values() for c in g.unicodes if c > 0x20}
    if set(DEFAULT_TEXT.replace(" ", "")) <= have:
        return DEFAULT_TEXT
    return "".join(sorted(have, key=lambda ch: (not ch.isalpha(), not ch.isupper(), ch)))[:40] or DEFAULT_TEXT


class PreviewPanel(QDockWidget):
    """A dock with a text field and the line of text set in the current font."""

    def __init__(self, doc, parent=None) -> None:
        super().__init__("Preview", parent)
        self.setObjectName("preview")
        body = QWidget()
        layout = QVBoxLayout(body)
        self.line = PreviewLine(doc)
        self.line.set_text(default_text(doc.font))
        self.field = QLineEdit(self.line.text)
        self.field.textChanged.connect(self.line.set_text)
        layout.addWidget(self.field)
        layout.addWidget(self.line, 1)
        self.setWidget(body)
