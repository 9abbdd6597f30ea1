"""Draw the bundled sample font, resources/Sample.ufo: ``python resources/make_sample.py [OUTPUT.ufo]``.

A small sans (caps A B C D E H I L O S, lower case a e n o, figures zero one, period, space, acute and a
composite aacute) on a 1000-unit em: cap height 700, x height 500, 10 units of overshoot on round shapes.
Outer contours run counter-clockwise, counters clockwise (the PostScript convention UFO follows).

It shows every segment kind: lines; exact elliptic arcs as conics (O o zero period C e S); cubic arcs (B D,
control distance 4/3 tan(angle/4) of the radius); rational cubics with hand-set handles and shape parameters
(the shoulders of n); and rational cubics whose tangents come from a spline scheme (the bowl of a: C2
global, Sarfraz ch.3). Nodes where the outline turns without a corner are smooth.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from core.io.ufo import write_font
from core.model import Anchor, Component, Contour, Font, FontInfo, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.contour import Point

STROKE = 80  # stem and bowl thickness


class Outline:
    """Contours built segment by segment, as the designer means them (nodes, segment kinds, parameters)."""

    def __init__(self) -> None:
        self.contours: list[Contour] = []
        self._nodes: list[Node] = []
        self._segments: list[Segment] = []

    def move(self, p: Point) -> None:
        self._nodes, self._segments = [Node(*_round(p))], []

    def _to(self, p: Point, segment: Segment, node_type: NodeType = NodeType.CORNER) -> None:
        self._segments.append(segment)
        self._nodes.append(Node(*_round(p), node_type))

    def line(self, p: Point) -> None:
        self._to(p, Segment())

    def cubic(self, h0: Point, h1: Point, p: Point) -> None:
        self._to(p, Segment(SegmentKind.CUBIC, [_round(h0), _round(h1)]))

    def rational(self, h0: Point, h1: Point, p: Point, v: float, w: float) -> None:
        """A rational cubic with hand-set handles; v = w = 3 is the cubic, larger v, w pull to the handles."""
        self._to(p, Segment(SegmentKind.RATIONAL_CUBIC, [_round(h0), _round(h1)], {"v": v, "w": w}))

    def arc(self, cx: float, cy: float, rx: float, ry: float, a0: float, a1: float) -> None:
        """Elliptic arc from angle a0 to a1 (degrees) as conics of at most 90 degrees each: apex where the end
        tangents meet, weight cos(half the angle) (an affine image of a circular arc, Farin §12.5)."""
        pieces = max(1, math.ceil(abs(a1 - a0) / 90 - 1e-9))
        step = (a1 - a0) / pieces
        for k in range(pieces):
            mid, half = math.radians(a0 + (k + 0.5) * step), math.radians(step / 2)
            apex = (cx + rx * math.cos(mid) / math.cos(half), cy + ry * math.sin(mid) / math.cos(half))
            segment = Segment(SegmentKind.CONIC, [_round(apex)], {"weight": math.cos(half)})
            self._to(on_ellipse(cx, cy, rx, ry, a0 + (k + 1) * step), segment)

    def cubic_arc(self, cx: float, cy: float, rx: float, ry: float, a0: float, a1: float) -> None:
        """Elliptic arc from angle a0 to a1 (degrees) as cubics of at most 90 degrees each."""
        pieces = max(1, math.ceil(abs(a1 - a0) / 90 - 1e-9))
        step = math.radians(a1 - a0) / pieces
        k = 4 / 3 * math.tan(step / 4)
        t = math.radians(a0)
        for _ in range(pieces):
            t1 = t + step
            p0, p1 = on_ellipse(cx, cy, rx, ry, math.degrees(t)), on_ellipse(cx, cy, rx, ry, math.degrees(t1))
            h0 = (p0[0] - k * rx * math.sin(t), p0[1] + k * ry * math.cos(t))
            h1 = (p1[0] + k * rx * math.sin(t1), p1[1] - k * ry * math.cos(t1))
            self.cubic(h0, h1, p1)
            t = t1

    def spline_ring(self, cx: float, cy: float, rx: float, ry: float, **params: str) -> Outline:
        """Four smooth nodes at the ellipse's extremes joined by rational cubics whose tangents the contour's
        spline scheme estimates (``params``: core.splines.parameters)."""
        self.move((cx + rx, cy))
        for degrees in (90, 180, 270, 360):
            self._to(
                on_ellipse(cx, cy, rx, ry, degrees), Segment(SegmentKind.RATIONAL_CUBIC), NodeType.SMOOTH
            )
        self._nodes[0].type = NodeType.SMOOTH
        return self.close(**params)

    def close(self, **params: str) -> Outline:
        """Close the contour (a last node back on the first merges into it); smooth where tangents agree."""
        nodes, segments = self._nodes, self._segments
        if len(nodes) > 1 and nodes[-1].pos == nodes[0].pos:
            nodes.pop()
        else:
            segments.append(Segment())
        contour = Contour(nodes, segments, True, params)
        _mark_smooth(contour)
        self.contours.append(contour)
        return self

    def polygon(self, *points: Point) -> Outline:
        self.move(points[0])
        for p in points[1:]:
            self.line(p)
        return self.close()

    def ring(self, cx: float, cy: float, rx: float, ry: float) -> Outline:
        """A closed ellipse of four conic quarters: counter-clockwise outer contour (clockwise if ry < 0)."""
        self.move((cx + rx, cy))
        self.arc(cx, cy, rx, ry, 0, 360)
        return self.close()


def _round(p: Point) -> Point:
    return (round(p[0], 2), round(p[1], 2))


def _mark_smooth(contour: Contour) -> None:
    """Nodes where the incoming and outgoing tangent directions agree become smooth."""
    n = len(contour.nodes)
    for i, node in enumerate(contour.nodes):
        before, after = contour.segments[i - 1], contour.segments[i]
        prev_end, next_end = contour.nodes[i - 1].pos, contour.nodes[(i + 1) % n].pos
        a = before.handles[-1] if before.handles else prev_end
        b = after.handles[0] if after.handles else next_end
        din = (node.x - a[0], node.y - a[1])
        dout = (b[0] - node.x, b[1] - node.y)
        cross = din[0] * dout[1] - din[1] * dout[0]
        dot = din[0] * dout[0] + din[1] * dout[1]
        if dot > 0 and abs(cross) <= 1e-3 * math.hypot(*din) * math.hypot(*dout):
            node.type = NodeType.SMOOTH


def on_ellipse(cx: float, cy: float, rx: float, ry: float, degrees: float) -> tuple[float, float]:
    t = math.radians(degrees)
    return (cx + rx * math.cos(t), cy + ry * math.sin(t))


def angle_at_height(cy: float, ry: float, y: float, left: bool) -> float:
    a = math.degrees(math.asin((y - cy) / ry))
    return 180 - a if left else a


def glyph(name: str, width: float, outline: Outline | None = None, unicode: int | None = None) -> Glyph:
    g = Glyph(name, [unicode] if unicode is not None else [], width)
    if outline is not None:
        g.contours = outline.contours
    return g


def letter_a() -> Outline:
    return (
        Outline()
        .polygon((20, 0), (110, 0), (170, 200), (430, 200), (490, 0), (580, 0), (345, 700), (255, 700))
        .polygon((195, 280), (300, 610), (405, 280))
    )


def letter_b() -> Outline:
    o = Outline()
    o.move((90, 0))
    o.line((360, 0))
    o.cubic_arc(360, 185, 190, 185, -90, 90)
    o.line((340, 370))
    o.cubic_arc(340, 535, 165, 165, -90, 90)
    o.line((90, 700))
    o.close()
    # Counters leave an 80-unit bar around the outer waist at y = 370, as thick as the stems.
    o.move((170, 410))
    o.line((170, 620))
    o.line((340, 620))
    o.cubic_arc(340, 515, 85, 105, 90, -90)
    o.close()
    o.move((170, 80))
    o.line((170, 330))
    o.line((360, 330))
    o.cubic_arc(360, 205, 110, 125, 90, -90)
    o.close()
    return o


def letter_c() -> Outline:
    cx, cy, rx, ry = 370, 350, 310, 360
    o = Outline()
    o.move(on_ellipse(cx, cy, rx, ry, 40))
    o.arc(cx, cy, rx, ry, 40, 320)
    o.line(on_ellipse(cx, cy, rx - STROKE, ry - STROKE, 320))
    o.arc(cx, cy, rx - STROKE, ry - STROKE, 320, 40)
    o.close()
    return o


def letter_d() -> Outline:
    o = Outline()
    o.move((90, 0))
    o.line((330, 0))
    o.cubic_arc(330, 350, 300, 350, -90, 90)
    o.line((90, 700))
    o.close()
    o.move((170, 80))
    o.line((170, 620))
    o.line((330, 620))
    o.cubic_arc(330, 350, 220, 270, 90, -90)
    o.close()
    return o


def letter_e_cap() -> Outline:
    return Outline().polygon(
        (90, 0), (530, 0), (530, 80), (170, 80), (170, 320), (480, 320), (480, 400), (170, 400),
        (170, 620), (520, 620), (520, 700), (90, 700),
    )  # fmt: skip


def letter_h() -> Outline:
    return Outline().polygon(
        (90, 0), (170, 0), (170, 320), (490, 320), (490, 0), (570, 0), (570, 700), (490, 700),
        (490, 400), (170, 400), (170, 700), (90, 700),
    )  # fmt: skip


def letter_s() -> Outline:
    """Two bowls joined where the top bowl's outer edge runs on as the bottom bowl's inner edge."""
    top, bottom = (300, 510, 220, 200), (300, 190, 240, 200)
    o = Outline()
    o.move(on_ellipse(*top, 30))
    o.arc(*top, 30, 270)
    o.arc(bottom[0], bottom[1], bottom[2] - STROKE, bottom[3] - STROKE, 90, -150)
    o.line(on_ellipse(*bottom, -150))
    o.arc(*bottom, -150, 90)
    o.arc(top[0], top[1], top[2] - STROKE, top[3] - STROKE, 270, 30)
    o.close()
    return o


def letter_o(cx: float, cy: float, rx: float, ry: float, stroke_x: float = STROKE) -> Outline:
    return Outline().ring(cx, cy, rx, ry).ring(cx, cy, rx - stroke_x, -(ry - STROKE))


def letter_e() -> Outline:
    cx, cy, rx, ry = 280, 250, 230, 260
    irx, iry = rx - STROKE, ry - STROKE
    bar_bottom, bar_top = 230, 300
    o = Outline()
    start = angle_at_height(cy, ry, bar_bottom, left=False)
    o.move(on_ellipse(cx, cy, rx, ry, start))
    o.arc(cx, cy, rx, ry, start, 320)
    o.line(on_ellipse(cx, cy, irx, iry, 320))
    o.arc(cx, cy, irx, iry, 320, angle_at_height(cy, iry, bar_bottom, left=True))
    o.close()
    left, right = (angle_at_height(cy, iry, bar_top, left=side) for side in (True, False))
    o.move(on_ellipse(cx, cy, irx, iry, left))
    o.arc(cx, cy, irx, iry, left, right)
    o.close()
    return o


def letter_n() -> Outline:
    o = Outline()
    o.move((80, 0))
    o.line((160, 0))
    o.line((160, 360))
    o.rational((190, 415), (240, 440), (290, 440), 3.6, 3.6)
    o.rational((360, 440), (390, 400), (390, 330), 3.6, 3.6)
    o.line((390, 0))
    o.line((470, 0))
    o.line((470, 340))
    o.rational((470, 455), (410, 515), (315, 515), 3.6, 3.6)
    o.rational((245, 515), (195, 485), (160, 435), 3.6, 3.6)
    o.line((160, 500))
    o.line((80, 500))
    o.close()
    return o


def build() -> Font:
    info = FontInfo(
        family_name="Glyphsmith Sample",
        style_name="Regular",
        units_per_em=1000,
        ascender=750,
        descender=-250,
        x_height=500,
        cap_height=700,
        extra={
            "copyright": "Drawn by the Glyphsmith project; public domain.",
            "openTypeOS2WeightClass": 400,
            "guidelines": [{"y": 350, "name": "middle"}],
        },
    )
    font = Font(info=info)
    glyphs = [
        glyph("space", 250, unicode=0x20),
        glyph("A", 600, letter_a(), 0x41),
        glyph("B", 600, letter_b(), 0x42),
        glyph("C", 680, letter_c(), 0x43),
        glyph("D", 680, letter_d(), 0x44),
        glyph("E", 580, letter_e_cap(), 0x45),
        glyph("H", 660, letter_h(), 0x48),
        glyph("I", 260, Outline().polygon((90, 0), (170, 0), (170, 700), (90, 700)), 0x49),
        glyph(
            "L", 560, Outline().polygon((90, 0), (520, 0), (520, 80), (170, 80), (170, 700), (90, 700)), 0x4C
        ),
        glyph("O", 740, letter_o(370, 350, 320, 360), 0x4F),
        glyph("S", 600, letter_s(), 0x53),
        glyph("a", 560, _letter_a_lower(), 0x61),
        glyph("e", 560, letter_e(), 0x65),
        glyph("n", 550, letter_n(), 0x6E),
        glyph("o", 560, letter_o(280, 250, 230, 260), 0x6F),
        glyph("zero", 600, letter_o(300, 350, 240, 360), 0x30),
        glyph(
            "one",
            600,
            Outline().polygon((260, 0), (340, 0), (340, 700), (280, 700), (140, 590), (170, 540), (260, 610)),
            0x31,
        ),
        glyph("period", 240, Outline().ring(120, 50, 50, 50), 0x2E),
        glyph("acute", 300, Outline().polygon((120, 560), (190, 560), (280, 720), (190, 720)), 0xB4),
    ]
    for g in glyphs:
        font.add_glyph(g)
    aacute = Glyph(
        "aacute", [0xE1], 560, components=[Component("a"), Component("acute", (1, 0, 0, 1, 110, 0))]
    )
    font.add_glyph(aacute)
    for name, x, y in [("A", 300, 700), ("a", 280, 500), ("e", 280, 500), ("o", 280, 500)]:
        font.glyphs[name].anchors.append(Anchor("top", x, y))
    font.groups = {"public.kern1.round": ["O", "C", "D"], "public.kern2.round": ["O", "C"]}
    font.kerning = {("A", "public.kern2.round"): -30, ("public.kern1.round", "A"): -30, ("L", "O"): -20}
    return font


def _letter_a_lower() -> Outline:
    """A single-storey a: a bowl (scheme-driven rational cubics) and a stem on its right."""
    o = (
        Outline()
        .spline_ring(250, 250, 200, 260, continuity="c2")
        .spline_ring(250, 250, 120, -180, continuity="c2")
    )
    return o.polygon((400, 0), (480, 0), (480, 500), (400, 500))


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else Path(__file__).with_name("Sample.ufo")
    font = build()
    write_font(font, out)
    print(f"{out}: {len(font.glyphs)} glyphs")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
