"""Glyph outlines for a binary font: model glyph -> cleaned, oriented, format-ready pen commands.

One pass per glyph, in this order, so each step sees what the previous one guarantees:

1. draw the glyph with its components decomposed (TrueType keeps pure composites as references);
2. close open contours and drop degenerate ones (fewer than three points, or no area), with a warning
   naming the glyph; lone points (one-point contours, hinting anchors) are dropped with a warning too;
3. remove overlaps with skia-pathops, which also orients the result (outer contours clockwise for
   TrueType, counter-clockwise for CFF); with ``keep_overlaps`` the glyph keeps its fill as drawn and is
   only turned as a whole to the format's direction;
4. for TrueType, cubics become quadratic splines with fontTools' cu2qu within ``max_error``.

Coordinates are rounded to integers when the table is written (T2CharStringPen, TTGlyphPen), which moves
any point of the outline by at most sqrt(2)/2 units; ``ROUNDING_ERROR`` states that bound.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field

import pathops
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.boundsPen import ControlBoundsPen
from fontTools.pens.cu2quPen import Cu2QuPen
from fontTools.pens.recordingPen import DecomposingRecordingPen, RecordingPen
from fontTools.pens.reverseContourPen import ReverseContourPen

from core.model import Glyph
from core.model.pens import draw_glyph

ROUNDING_ERROR = math.sqrt(2) / 2
# A contour enclosing less than this many square font units has no visible area.
MIN_AREA = 1e-3

Ops = list[tuple[str, tuple]]
Transform = tuple[float, float, float, float, float, float]


@dataclass(slots=True)
class Outline:
    """A glyph ready for one table: closed contours as pen commands, or references to other glyphs."""

    contours: list[Ops] = field(default_factory=list)
    components: list[tuple[str, Transform]] = field(default_factory=list)

    def draw(self, pen) -> None:
        for ops in self.contours:
            for op, args in ops:
                getattr(pen, op)(*args)
        for base, transform in self.components:
            pen.addComponent(base, transform)


class ModelGlyphSet(Mapping):
    """The font's glyphs as a fontTools glyph set (objects with ``draw(pen)``), for decomposition; it
    remembers each glyph's control box (components decomposed) once asked."""

    def __init__(self, glyphs: Mapping[str, Glyph]):
        self._glyphs = glyphs
        self._boxes: dict[str, tuple | None] = {}

    def __getitem__(self, name: str):
        glyph = self._glyphs[name]
        return _Drawable(glyph)

    def __iter__(self):
        return iter(self._glyphs)

    def __len__(self) -> int:
        return len(self._glyphs)

    def control_box(self, name: str, transform: Transform = (1, 0, 0, 1, 0, 0)) -> tuple | None:
        """(xmin, ymin, xmax, ymax) around the glyph's control points under ``transform``, or None."""
        if name not in self._boxes:
            pen = ControlBoundsPen(None)
            rec = DecomposingRecordingPen(self)
            self[name].draw(rec)
            rec.replay(pen)
            self._boxes[name] = pen.bounds
        box = self._boxes[name]
        if box is None:
            return None
        a, b, c, d, dx, dy = transform
        xs = [a * x + c * y + dx for x in (box[0], box[2]) for y in (box[1], box[3])]
        ys = [b * x + d * y + dy for x in (box[0], box[2]) for y in (box[1], box[3])]
        return min(xs), min(ys), max(xs), max(ys)


@dataclass(slots=True)
class _Drawable:
    glyph: Glyph

    def draw(self, pen) -> None:
        draw_glyph(self.glyph, pen)


def split_contours(ops: Ops) -> list[Ops]:
    """Pen commands cut into one list per contour, each starting with ``moveTo``.

    A TrueType contour of off-curve points only (``qCurveTo(..., None)`` with no ``moveTo``) starts at
    its implied on-curve point between the last and first off-curve points, and ends there.
    """
    contours: list[Ops] = []
    for op, args in ops:
        if op == "qCurveTo" and args[-1] is None:
            offs = args[:-1]
            start = ((offs[-1][0] + offs[0][0]) / 2, (offs[-1][1] + offs[0][1]) / 2)
            contours.append([("moveTo", (start,)), ("qCurveTo", (*offs, start))])
            continue
        if op == "moveTo":
            contours.append([])
        if op == "addComponent" or not contours:
            continue
        contours[-1].append((op, args))
    return contours


def is_lone_point(ops: Ops) -> bool:
    """Whether the closed contour is a single on-curve point (``moveTo`` + ``closePath``).

    TrueType fonts keep such points as anchors for their hinting programs (DejaVu Sans has 14). The
    export writes no hinting programs, and fontTools' TTGlyphPen, the glyf writer (as in ufo2ft), drops
    one-point paths as anchors; CFF has no use for them. So both formats drop them, naming the glyph.
    """
    return len(ops) == 2 and ops[0][0] == "moveTo" and ops[1][0] == "closePath"


def _close(ops: Ops) -> Ops:
    """The contour with its last command a ``closePath`` (an open contour gets its closing line)."""
    if ops and ops[-1][0] in ("closePath", "endPath"):
        ops = ops[:-1]
    return [*ops, ("closePath", ())]


def _fmt(p) -> str:
    return f"({p[0]:g}, {p[1]:g})"


def _replay(ops: Ops, pen) -> None:
    for op, args in ops:
        getattr(pen, op)(*args)


def _area(ops: Ops) -> float:
    """Signed area (positive = counter-clockwise in y-up font coordinates)."""
    pen = AreaPen()
    _replay(ops, pen)
    return pen.value


def _points(ops: Ops) -> int:
    return sum(len(args) for op, args in ops if op != "closePath")


def encloses_area(ops: Ops) -> bool:
    """Whether the contour fills any area: its signed area, or for a zero net area (a bow tie), its
    filled area after pathops resolves the crossing."""
    if abs(_area(ops)) >= MIN_AREA:
        return True
    path = pathops.Path()
    _replay(ops, path.getPen())
    return abs(pathops.simplify(path, fix_winding=True).area) >= MIN_AREA


def _reverse(ops: Ops) -> Ops:
    rec = RecordingPen()
    _replay(ops, ReverseContourPen(rec))
    return rec.value


def orient_as_drawn(contours: list[Ops], clockwise: bool) -> list[Ops]:
    """All contours reversed together when the glyph's net area runs against the format's direction.

    Reversing every contour keeps the non-zero fill exactly as drawn, overlaps included; turning
    contours one by one could not (a contour inside another may be an overlap or a counter, and only its
    direction says which). ``glyphsmith check`` reports contours whose own direction looks wrong.
    """
    net = sum(_area(ops) for ops in contours)
    if (net < 0) == clockwise:
        return contours
    return [_reverse(ops) for ops in contours]


def remove_overlaps(contours: list[Ops], clockwise: bool) -> list[Ops]:
    """The union of the contours under the non-zero rule, oriented (skia-pathops ``simplify``)."""
    path = pathops.Path()
    pen = path.getPen()
    for ops in contours:
        _replay(ops, pen)
    path.simplify(fix_winding=True, keep_starting_points=True, clockwise=clockwise)
    rec = RecordingPen()
    path.draw(rec)
    return split_contours(rec.value)


def to_quadratic(ops: Ops, max_error: float) -> Ops:
    """Cubics replaced by quadratic splines within ``max_error`` font units (fontTools cu2qu), with
    on-curve points that sit exactly between their off-curve neighbours left implied (TrueType's
    compact form; pathops makes them explicit when it splits a spline into single quadratics)."""
    rec = RecordingPen()
    _replay(ops, Cu2QuPen(rec, max_error, reverse_direction=False, all_quadratic=True))
    out: Ops = []
    for op, args in rec.value:
        if op == "qCurveTo" and out and out[-1][0] == "qCurveTo" and len(out[-1][1]) >= 2:
            *offs, on = out[-1][1]
            a, b = offs[-1], args[0]
            if on == ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2):
                out[-1] = ("qCurveTo", (*offs, *args))
                continue
        out.append((op, args))
    return out


def _is_flipped(transform: Transform) -> bool:
    a, b, c, d = transform[:4]
    return a * d - b * c < 0


def _fits_f2dot14(transform: Transform) -> bool:
    return all(-2.0 <= v < 2.0 for v in transform[:4])


def _stays_composite(
    glyph: Glyph, glyph_set: ModelGlyphSet, *, truetype: bool, keep_overlaps: bool, decompose: Collection[str]
) -> bool:
    """Whether a TrueType glyph keeps its components as references rather than being decomposed.

    Only glyphs made of components alone, none of them based on a glyph in ``decompose``, unflipped (a flip
    would reverse the contours' direction) and with transforms that fit F2Dot14; unless overlaps are kept,
    the components' control boxes must also be disjoint (not even touching), so that there is no overlap or
    shared edge a reference would hide from overlap removal.
    """
    comps = glyph.components
    if not (truetype and comps and not glyph.contours) or any(c.base in decompose for c in comps):
        return False
    if not all(_fits_f2dot14(c.transform) and not _is_flipped(c.transform) for c in comps):
        return False
    if keep_overlaps:
        return True
    boxes = [b for b in (glyph_set.control_box(c.base, c.transform) for c in comps) if b is not None]
    return not any(
        a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]
        for i, a in enumerate(boxes)
        for b in boxes[i + 1 :]
    )


def glyph_outline(
    glyph: Glyph,
    glyph_set: ModelGlyphSet,
    *,
    truetype: bool,
    max_error: float,
    keep_overlaps: bool,
    warn: Callable[[str], None],
    decompose: Collection[str] = (),
) -> Outline:
    """The glyph's outline for a CFF (``truetype=False``) or glyf table; ``glyph_set`` resolves components.

    Components must already be valid (bases exist, no cycles): see ``build.valid_components``. Components
    based on a glyph in ``decompose`` (one that is not exported) are always drawn in as outlines.
    """
    stays = _stays_composite(
        glyph, glyph_set, truetype=truetype, keep_overlaps=keep_overlaps, decompose=decompose
    )
    if stays:
        return Outline(components=[(c.base, tuple(c.transform)) for c in glyph.components])
    rec = DecomposingRecordingPen(glyph_set)
    draw_glyph(glyph, rec)
    contours = []
    for ops in split_contours(rec.value):
        is_open = ops[-1][0] != "closePath"
        ops = _close(ops)
        if is_lone_point(ops):
            warn(f"glyph {glyph.name!r}: lone point at {_fmt(ops[0][1][0])} dropped (a hinting anchor)")
            continue
        if _points(ops) < 3 or not encloses_area(ops):
            start = _fmt(ops[0][1][0])
            warn(f"glyph {glyph.name!r}: degenerate contour at {start} (no area) dropped")
            continue
        if is_open:
            warn(f"glyph {glyph.name!r}: open contour at {_fmt(ops[0][1][0])} closed for export")
        contours.append(ops)
    if not keep_overlaps and contours:
        try:
            contours = remove_overlaps(contours, clockwise=truetype)
        except pathops.PathOpsError as exc:
            warn(f"glyph {glyph.name!r}: overlaps kept, skia-pathops failed ({exc})")
            contours = orient_as_drawn(contours, clockwise=truetype)
    else:
        contours = orient_as_drawn(contours, clockwise=truetype)
    if truetype:
        contours = [to_quadratic(ops, max_error) for ops in contours]
    return Outline(contours=contours)
