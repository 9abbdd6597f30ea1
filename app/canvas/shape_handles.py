"""Shape-parameter handles: one knob per shape parameter, drawn on the curve it shapes.

A conic segment has its shoulder point (t = 1/2) as the knob for its weight w: with the apex A and the
chord midpoint M, the shoulder is M + w/(1+w)·(A − M), so dragging it along MA sets w exactly.
A rational cubic has knobs for v (near its start, t = 1/4) and w (near its end, t = 3/4); pulling a knob
towards the chord raises that tension (the segment tends to its chord as v, w grow, Sarfraz Prop 3.4),
pushing it outwards lowers it, on an exponential scale so that the wide useful range stays in reach.
An A-spline segment has one knob for its family's free parameter, placed and dragged by
core.aspline.handles (the drag is held where the curve stays in its cell with its inflection count).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.aspline.handles import handle_position, set_handle
from core.aspline.segment import family_of
from core.model import Contour, SegmentKind

RATIONAL_POSITIONS = {"v": 0.25, "w": 0.75}
ASPLINE_KNOB = "aspline"  # ShapeHandle.param of an A-spline knob (the parameter's name depends on the family)
WEIGHT_RANGE = (0.01, 100.0)
# Sarfraz (3.28): v, w > 2 keep the C2 system diagonally dominant; C1 only needs positive weights.
TENSION_RANGE = {"c2": (2.05, 50.0), "c1": (0.1, 50.0)}


@dataclass(frozen=True)
class ShapeHandle:
    contour: int
    segment: int
    param: str
    x: float
    y: float
    value: float


def tension_range(contour: Contour) -> tuple[float, float]:
    return TENSION_RANGE["c2" if contour.params.get("continuity") == "c2" else "c1"]


def segment_knobs(ci: int, si: int, seg, curve) -> list[ShapeHandle]:
    """The knobs of one segment (none unless it is a conic by weight, a rational cubic or an A-spline)."""
    if seg.kind == SegmentKind.CONIC and "weight" in seg.params and seg.handles:
        x, y = np.asarray(curve.point(0.5), float)
        return [ShapeHandle(ci, si, "weight", float(x), float(y), seg.params["weight"])]
    if seg.kind == SegmentKind.RATIONAL_CUBIC:
        points = np.asarray(curve.point(np.array(list(RATIONAL_POSITIONS.values()))), float)
        return [
            ShapeHandle(ci, si, param, float(x), float(y), seg.params.get(param, 3.0))
            for param, (x, y) in zip(RATIONAL_POSITIONS, points, strict=True)
        ]
    if seg.kind == SegmentKind.ASPLINE:
        try:
            x, y = handle_position(tuple(curve.start), tuple(curve.end), seg)
        except ValueError:  # end data no family fits (drawn as a fallback): no knob
            return []
        value = seg.params.get(family_of(seg).parameter, 0.0)
        return [ShapeHandle(ci, si, ASPLINE_KNOB, float(x), float(y), value)]
    return []


def conic_weight_at(contour: Contour, si: int, x: float, y: float) -> float:
    """The conic weight whose shoulder point is the projection of (x, y) on the line from chord midpoint
    to apex."""
    start, end = contour.segment_ends(si)
    apex = np.asarray(contour.segments[si].handles[0], float)
    middle = (np.asarray(start.pos) + np.asarray(end.pos)) / 2.0
    axis = apex - middle
    length2 = float(np.dot(axis, axis))
    if length2 == 0.0:
        return contour.segments[si].params.get("weight", 1.0)
    s = float(np.dot(np.array([x, y]) - middle, axis)) / length2
    s = min(max(s, WEIGHT_RANGE[0] / (1 + WEIGHT_RANGE[0])), WEIGHT_RANGE[1] / (1 + WEIGHT_RANGE[1]))
    return s / (1.0 - s)


def drag_aspline(contour: Contour, si: int, x: float, y: float) -> tuple[str, float]:
    """Set an A-spline segment's free parameter from a drag of its knob to (x, y); (name, value) for the
    readout."""
    start, end = contour.segment_ends(si)
    seg = contour.segments[si]
    seg.params = set_handle(start.pos, end.pos, seg, (x, y))
    name = family_of(seg).parameter
    return name, seg.params[name]


class TensionDrag:
    """Maps a knob drag on a rational cubic to its parameter: value = start · exp(−Δd / L), where Δd is
    how far the mouse moved away from the chord (towards the bulge) and L a quarter of the chord."""

    def __init__(self, contour: Contour, si: int, param: str, x: float, y: float, bulge_point) -> None:
        start, end = contour.segment_ends(si)
        self.p0 = np.asarray(start.pos, float)
        chord = np.asarray(end.pos, float) - self.p0
        length = float(np.hypot(*chord)) or 1.0
        normal = np.array([-chord[1], chord[0]]) / length
        if float(np.dot(np.asarray(bulge_point, float) - self.p0, normal)) < 0:
            normal = -normal
        self.normal = normal
        self.scale = length / 4.0
        self.start_value = contour.segments[si].params.get(param, 3.0)
        self.start_offset = self._offset(x, y)
        self.range = tension_range(contour)

    def _offset(self, x: float, y: float) -> float:
        return float(np.dot(np.array([x, y]) - self.p0, self.normal))

    def value_at(self, x: float, y: float) -> float:
        value = self.start_value * math.exp(-(self._offset(x, y) - self.start_offset) / self.scale)
        return min(max(value, self.range[0]), self.range[1])
