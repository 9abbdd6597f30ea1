"""SVG previews: one glyph, or a string of text set in the font, with the model's exact outlines.

Text is shaped by HarfBuzz (uharfbuzz) on the font compiled in memory, so kerning, ligatures and the rest
of features.fea apply exactly as in an application using the exported font; the glyphs are then drawn
from the model (conics and rational cubics within ``CUBIC_MAX_ERROR``), not from the rounded binary.
Coordinates are font units; the y axis is flipped once, by a group transform, so paths keep font
coordinates and stay readable.
"""

from __future__ import annotations

import io
import os
from xml.sax.saxutils import quoteattr

import uharfbuzz as hb
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.pens.svgPathPen import SVGPathPen

from core.io.atomic_file import write_text
from core.io.export import compile_font
from core.io.export.build import with_required_glyphs
from core.io.export.outlines import ModelGlyphSet
from core.io.export.tables import checked_metrics
from core.model import Font


def _num(v: float) -> str:
    return f"{v:.2f}".rstrip("0").rstrip(".") if v != int(v) else str(int(v))


def glyph_path(font: Font, name: str) -> str:
    """The glyph's outline (components decomposed) as SVG path data in font units, y up."""
    glyph_set = ModelGlyphSet(font.glyphs)
    rec = DecomposingRecordingPen(glyph_set, skipMissingComponents=True)
    glyph_set[name].draw(rec)
    pen = SVGPathPen(None, ntos=_num)
    rec.replay(pen)
    return pen.getCommands()


def _document(min_x, min_y, width, height, body: str, size: float | None, upem: int) -> str:
    dims = ""
    if size is not None:
        dims = f' width="{_num(width * size / upem)}" height="{_num(height * size / upem)}"'
    box = " ".join(_num(v) for v in (min_x, min_y, width, height))
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{box}"{dims}>\n'
        f'<g transform="scale(1 -1)">\n{body}</g>\n</svg>\n'
    )


def glyph_svg(font: Font, name: str, size: float | None = None) -> str:
    """An SVG of one glyph: its advance width wide, from descender to ascender (``size`` px per em)."""
    if name not in font.glyphs:
        raise ValueError(f"no glyph named {name!r}")
    m = checked_metrics(font.info, lambda message: None)
    glyph = font.glyphs[name]
    body = f"<path id={quoteattr(name)} d={quoteattr(glyph_path(font, name))}/>\n"
    return _document(0, -m.ascender, glyph.width, m.ascender - m.descender, body, size, m.units_per_em)


def shape(font: Font, text: str) -> tuple[list[list[tuple[str, float, float]]], float]:
    """(glyph name, x, y) of every glyph on each line of ``text``, shaped by HarfBuzz, and the widest
    line's advance, in font units. Lines are stacked by ascender - descender + line gap."""
    tt_font, _ = compile_font(font, "otf", keep_overlaps=True)
    data = io.BytesIO()
    tt_font.save(data)
    hb_font = hb.Font(hb.Face(hb.Blob(data.getvalue())))
    order = tt_font.getGlyphOrder()
    line_height = _line_height(font)
    lines, width = [], 0.0
    for k, line in enumerate(text.split("\n")):
        buf = hb.Buffer()
        buf.add_str(line)
        buf.guess_segment_properties()
        hb.shape(hb_font, buf)
        x, y = 0.0, -k * line_height
        placed = []
        for info, pos in zip(buf.glyph_infos, buf.glyph_positions, strict=True):
            placed.append((order[info.codepoint], x + pos.x_offset, y + pos.y_offset))
            x += pos.x_advance
            y += pos.y_advance
        lines.append(placed)
        width = max(width, x)
    return lines, width


def _line_height(font: Font) -> int:
    m = checked_metrics(font.info, lambda message: None)
    return m.ascender - m.descender + m.line_gap


def text_svg(font: Font, text: str, size: float | None = None) -> str:
    """An SVG of ``text`` set in the font (HarfBuzz shaping; ``size`` px per em).

    Each glyph's path is defined once and placed with ``<use>``; characters the font lacks show as its
    .notdef (the generated box when the font has none).
    """
    lines, width = shape(font, text)
    m = checked_metrics(font.info, lambda message: None)
    glyphs, _ = with_required_glyphs(font, m, lambda message: None)
    drawn = Font(font.info, glyphs)
    ids: dict[str, str] = {}
    defs, uses = [], []
    for placed in lines:
        for name, x, y in placed:
            if name not in ids:
                ids[name] = f"g{len(ids)}"
                defs.append(f"<path id={quoteattr(ids[name])} d={quoteattr(glyph_path(drawn, name))}/>")
            uses.append(f'<use href="#{ids[name]}" x="{_num(x)}" y="{_num(y)}"/>')
    body = "<defs>\n" + "\n".join(defs) + "\n</defs>\n" + "\n".join(uses) + "\n"
    height = m.ascender - m.descender + (len(lines) - 1) * _line_height(font)
    return _document(0, -m.ascender, width, height, body, size, m.units_per_em)


def write_svg(svg: str, path: str | os.PathLike) -> None:
    """Write an SVG document atomically (UTF-8)."""
    write_text(path, svg)
