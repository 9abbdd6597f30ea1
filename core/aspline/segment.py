"""A-spline pieces as segments of the glyph model (SegmentKind.ASPLINE).

A segment from node ``start`` to node ``end`` stores:

- ``handles``: two points, one on each end tangent line (``start + t0 L/3`` and ``end - t1 L/3``,
  L the chord length); only their directions matter, so neighbouring segments join G1 where the
  editor keeps the handles at a smooth node collinear.
- ``params["family"]``: the theorem number, 4.1, 4.2, 4.3, 4.4, 5.1 or 5.2 (core.aspline.families);
- the free parameter under the family's name: ``lam`` (4.1), ``b02`` (4.2), ``b11`` (5.1), ``b20``;
- the cell size: ``eps`` (half-width of the rectangle, 5.1/5.2) or ``height`` (distance of the skew
  parallelogram's corners from the edge, 4.2/4.4); the other cells follow from the tangents;
- ``k0``, ``k1`` for the G2 families: signed curvature at the start and at the end.

Reading is forgiving, so that moving a node never breaks a segment: if the edge changed class
(convex <-> nonconvex) the sibling family with its default parameter is used (digest §6 UI rule),
and a parameter outside its admissible interval is clamped into it.
"""

from __future__ import annotations

import numpy as np

from core.aspline import families
from core.aspline.cell import EdgeData
from core.aspline.families import Family, Piece
from core.model.contour import Point, Segment, SegmentKind

# Open intervals are clamped to closed ones this far inside (relative), an infinite end BIG times the
# other end's size away (at 1e3 a piece is about 1e-3 from its limit curve, and rational weights stay
# moderate).
MARGIN = 1e-6
BIG = 1e3


def clamp_bounds(lo: float, hi: float) -> tuple[float, float]:
    """A closed sub-interval of the open admissible interval (lo, hi)."""
    if not (np.isfinite(lo) or np.isfinite(hi)):
        return -BIG, BIG
    lo_c = lo + MARGIN * max(1.0, abs(lo)) if np.isfinite(lo) else None
    hi_c = hi - MARGIN * max(1.0, abs(hi)) if np.isfinite(hi) else None
    if lo_c is None:
        lo_c = hi_c - BIG * max(1.0, abs(hi_c))
    if hi_c is None:
        hi_c = lo_c + BIG * max(1.0, abs(lo_c))
    return lo_c, hi_c


def family_of(segment: Segment) -> Family:
    if segment.kind is not SegmentKind.ASPLINE:
        raise ValueError(f"not an A-spline segment: {segment.kind}")
    return Family(f"{float(segment.params['family']):.1f}")


def edge_of(start: Point, end: Point, segment: Segment) -> EdgeData:
    """End data of the segment: points, tangents from the handles, curvatures for G2."""
    if len(segment.handles) != 2:
        raise ValueError("an A-spline segment needs two tangent handles")
    p0, p1 = np.asarray(start, float), np.asarray(end, float)
    h0, h1 = np.asarray(segment.handles[0], float), np.asarray(segment.handles[1], float)
    k0, k1 = segment.params.get("k0", 0.0), segment.params.get("k1", 0.0)
    return EdgeData.make(p0, h0 - p0, p1, p1 - h1, k0, k1)


def piece_of(start: Point, end: Point, segment: Segment) -> Piece:
    """The piece a segment stands for (reclassified and clamped as the module docstring says);
    DegenerateEdge when no family of its kind fits the end data."""
    edge = edge_of(start, end, segment)
    stored = family_of(segment)
    family = stored.sibling(edge.convex())
    size = segment.params.get(family.size) if family.size else None
    if family.size and size is None:
        raise ValueError(f"A-spline family {family} needs the cell size {family.size!r}")
    if family is stored and family.parameter in segment.params:
        lo, hi = clamp_bounds(*families.interval(family, edge, size))
        value = float(np.clip(segment.params[family.parameter], lo, hi))
    else:
        value = families.default_value(family, edge, size)
    return families.build(family, edge, value, size)


def segment_of(piece: Piece) -> Segment:
    """The model segment of a piece."""
    edge = piece.edge
    third = float(np.hypot(*edge.chord)) / 3
    handles = [tuple(edge.p0 + third * edge.t0), tuple(edge.p1 - third * edge.t1)]
    params = {"family": float(piece.family.value), piece.family.parameter: piece.value}
    if piece.family.size == "eps":
        params["eps"] = _half_width(piece)
    elif piece.family.size == "height":
        params["height"] = _height(piece)
    if piece.family.continuity == 2:
        params["k0"], params["k1"] = edge.k0, edge.k1
    return Segment(SegmentKind.ASPLINE, [(float(x), float(y)) for x, y in handles], params)


def _half_width(piece: Piece) -> float:
    return float(np.hypot(*(piece.cell.p2 - piece.cell.p1))) / 2


def _height(piece: Piece) -> float:
    e = piece.edge.chord / np.hypot(*piece.edge.chord)
    d = piece.cell.p2 - piece.cell.p1
    return float(abs(e[0] * d[1] - e[1] * d[0]))


def make_segment(
    start: Point,
    end: Point,
    tangent0: Point,
    tangent1: Point,
    continuity: int = 1,
    cell: str = "rectangle",
    size: float | None = None,
    curvatures: tuple[float, float] = (0.0, 0.0),
) -> Segment:
    """A new A-spline segment for the given end tangents (directions of travel): the family of the
    requested join (1 or 2) and cell ("rectangle" or "parallelogram"; G2 needs a parallelogram) that
    fits the edge's class, with its default parameter. ``size`` defaults to a quarter of the chord."""
    edge = EdgeData.make(start, tangent0, end, tangent1, *curvatures)
    if continuity == 2 and cell == "rectangle":
        raise ValueError("there is no G2 rectangle family (Bajaj-Xu III, L347)")
    table = {
        (1, "parallelogram"): Family.G1_CONVEX_D4,
        (2, "parallelogram"): Family.G2_CONVEX_D4,
        (1, "rectangle"): Family.G1_CONVEX_D3,
    }
    family = table[(continuity, cell)].sibling(edge.convex())
    if family.size and size is None:
        size = float(np.hypot(*edge.chord)) / 4
    value = families.default_value(family, edge, size)
    return segment_of(families.build(family, edge, value, size if family.size else None))


def scaled_params(params: dict[str, float], scale: float, mirrored: bool) -> dict[str, float]:
    """An A-spline segment's params after a similarity (uniform ``scale``, reflected if ``mirrored``)
    of its nodes and handles: the nets live in cell coordinates and do not change, the cell sizes scale,
    and the curvatures scale by 1/scale and change sign under a reflection."""
    if not scale > 0:
        raise ValueError(f"scale must be positive, got {scale}")
    out = dict(params)
    for key in ("eps", "height"):
        if key in out:
            out[key] = out[key] * scale
    for key in ("k0", "k1"):
        if key in out:
            out[key] = out[key] / scale * (-1.0 if mirrored else 1.0)
    return out
