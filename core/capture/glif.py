"""GLIF text of a traced glyph (UFO's glyph format) through fontTools' glifLib and a point pen.

Conic arcs have no GLIF form; they are written as the cubic of core.capture.svg.conic_as_cubic.
"""

from __future__ import annotations

from fontTools.ufoLib.glifLib import writeGlyphToString

from core.capture.svg import conic_as_cubic
from core.model import Glyph, NodeType, SegmentKind


def draw_points(glyph: Glyph, pen) -> None:
    """Draw the glyph's contours into a fontTools point pen (lines, cubics, conics as cubics)."""
    for c in glyph.contours:
        n = len(c.nodes)
        if n == 0:
            continue
        pen.beginPath()
        for i, node in enumerate(c.nodes):
            prev = c.segments[(i - 1) % n]
            seg_type = "line" if prev.kind == SegmentKind.LINE else "curve"
            pen.addPoint(node.pos, segmentType=seg_type, smooth=node.type != NodeType.CORNER)
            seg = c.segments[i]
            nxt = c.nodes[(i + 1) % n]
            if seg.kind == SegmentKind.CUBIC:
                for h in seg.handles:
                    pen.addPoint(tuple(h))
            elif seg.kind == SegmentKind.CONIC:
                for h in conic_as_cubic(
                    node.pos, seg.handles[0], nxt.pos, float(seg.params.get("weight", 1.0))
                ):
                    pen.addPoint(h)
        pen.endPath()


class _Shell:
    def __init__(self, glyph: Glyph) -> None:
        self.name = glyph.name
        self.width = glyph.width
        self.unicodes = list(glyph.unicodes)


def glyph_to_glif(glyph: Glyph) -> str:
    return writeGlyphToString(glyph.name, _Shell(glyph), lambda pen: draw_points(glyph, pen), formatVersion=2)
