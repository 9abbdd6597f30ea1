"""Interactive shape handles of A-spline segments (Bajaj-Xu III L261-263, L334-343, L446-448; digest
03 §6): each family's free parameter as one point the designer drags.

For the editor (app/ owns the tool): ``handle_position(start, end, segment) -> (x, y)`` gives the point
to draw; ``set_handle(start, end, segment, point) -> params`` gives the segment's new params for a
drag to ``point``. (The model's Segment has no end points, so both take the segment's two nodes.)

The handle is the piece's crossing of a fixed guide across its cell, so the curve passes through the
handle: the median from the chord midpoint to the tangent apex (4.1, 4.3), the cell's other diagonal
(4.2, 4.4), the perpendicular at the middle of the edge (5.1). For 5.2 every member passes through
one common point, and the handle sets the tangent direction there (the paper's normal handle). A drag
is projected onto the guide and turned into the parameter by the digest's point maps (corrected
(4.4) and (4.7), explicit (4.11), G(p;1,0)/G(p;0,1), §4.1, slope -> b20); a point outside the family's
region E_k snaps to the nearer end of the admissible interval, held a relative 1e-6 inside it, so the
curve never leaves its cell and never gains inflections.
"""

from __future__ import annotations

import numpy as np

from core.aspline import bernstein, families, implicit, parallelogram, rectangle
from core.aspline.cell import Cell, EdgeData, tangent_intersection, unit
from core.aspline.families import Family, Piece
from core.aspline.segment import clamp_bounds, piece_of, segment_of
from core.model.contour import Point, Segment


def _on_segment(point: np.ndarray, a: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The point of segment a-z nearest to ``point``."""
    d = z - a
    s = np.clip((point - a) @ d / (d @ d), 0.0, 1.0)
    return a + s * d


def _basic_cell(piece: Piece) -> Cell:
    apex = tangent_intersection(piece.edge)
    return Cell(piece.edge.p0, apex, piece.edge.p0 + piece.edge.p1 - apex)


def _guide(piece: Piece) -> tuple[np.ndarray, np.ndarray]:
    f = piece.family
    if f in (Family.G1_CONVEX_D4, Family.G2_CONVEX_D4):
        cell = _basic_cell(piece)
        return cell.to_xy(0.5, 0.5), cell.p2
    if f in (Family.G1_NONCONVEX_D4, Family.G2_NONCONVEX_D4):
        return piece.cell.p2, piece.cell.p3
    return piece.cell.to_xy(0.5, 0.5), piece.cell.to_xy(0.5, 1.0)


def _common_point(piece: Piece) -> tuple[np.ndarray, float]:
    """Thm 5.2's common point (u*, 1/2), u* = alpha/(alpha + beta) (L427), and the handle radius."""
    alpha, beta, _ = rectangle.slopes(piece.edge, _half_width(piece))
    return np.array([alpha / (alpha + beta), 0.5]), float(np.hypot(*piece.edge.chord)) / 4


def _half_width(piece: Piece) -> float:
    return float(np.hypot(*(piece.cell.p2 - piece.cell.p1))) / 2


def position(piece: Piece) -> np.ndarray:
    """Where the handle of a piece is drawn."""
    f = piece.family
    if f is Family.G1_CONVEX_D3:
        return piece.cell.to_xy(0.5, rectangle.graph(piece.b, 0.5))
    if f is Family.G1_NONCONVEX_D3:
        uv, radius = _common_point(piece)
        gu, gv = bernstein.gradient(piece.b, uv[0], uv[1])
        direction = piece.cell.A @ (np.array([gv, -gu]) * np.sign(gv or 1.0))
        return piece.cell.to_xy(*uv) + radius * unit(direction)
    uv = implicit.solve(piece.b, 0.5, piece.triangle)
    return piece.cell.to_xy(uv[0], uv[1])


def _project(piece: Piece, point: np.ndarray) -> np.ndarray:
    if piece.family is Family.G1_NONCONVEX_D3:
        uv, radius = _common_point(piece)
        centre = piece.cell.to_xy(*uv)
        d = point - centre
        if not np.hypot(*d) > 0:
            return position(piece)
        if d @ piece.edge.chord < 0:
            d = -d
        return centre + radius * unit(d)
    return _on_segment(point, *_guide(piece))


def _raw_value(piece: Piece, point: np.ndarray) -> float:
    """The digest's point-to-parameter map at a (projected) point; nan where it has no value."""
    f, edge = piece.family, piece.edge
    with np.errstate(all="ignore"):
        if f is Family.G1_CONVEX_D4:  # corrected (4.4), in the basic cell's (s, t)
            s, t = _basic_cell(piece).to_uv(point)
            q = (s + t) ** 2 - 4 * s
            return 0.5 + (t - s) / (2 * np.sqrt(q)) if q > 0 else np.nan
        u, v = piece.cell.to_uv(point)
        if f is Family.G1_NONCONVEX_D4:  # corrected (4.7)
            da, db = parallelogram.cone(piece.cell, edge)
            delta, gamma = da[0] / da[1], db[0] / db[1]
            return -(1 - v) * (u * (1 - v) - delta * (1 - u) * v) / (v * ((1 - u) * v - gamma * u * (1 - v)))
        if f is Family.G2_CONVEX_D4:  # (4.11) made explicit (digest §3.3)
            b10, b21 = piece.b[1, 0], piece.b[2, 1]
            bu, bv = bernstein.bernstein(2, u), bernstein.bernstein(2, v)
            num = (
                bu[0] * bv[2]
                - b10 * bu[1] * bv[0]
                - b21 * bu[2] * bv[1]
                - (2 * b10 + 2 * b21 + 1) * bu[1] * bv[1] / 4
            )
            return num / (u * (1 - v) * (u - v))
        if f is Family.G2_NONCONVEX_D4:  # linear structure (L324-326)
            g10, g01, _ = parallelogram.thm44_basis(edge, _height(piece))
            return bernstein.evaluate(g10, u, v) / bernstein.evaluate(g01, u, v)
        alpha, beta, _ = rectangle.slopes(edge, _half_width(piece))
        if f is Family.G1_CONVEX_D3:  # E5 point map (digest §4.1)
            return ((1 - u) ** 2 - alpha / beta * u**2) / (2 * u * (1 - u)) - 2 * alpha * (1 - v) / (
                2 * v - 1
            )
        # Thm 5.2 normal handle: slope k = dv/du at the common point -> G_v -> b20 (digest §4.2)
        uv, _ = _common_point(piece)
        du, dv = u - uv[0], v - uv[1]
        gv = 2 * alpha * beta / ((alpha + beta) * (dv / du))
        ab = alpha * beta
        return (-gv * (alpha + beta) ** 2 / 2 - alpha**2 - beta**2 + ab - 2 * alpha * beta**2) / (3 * ab)


def _height(piece: Piece) -> float:
    e = unit(piece.edge.chord)
    d = piece.cell.p2 - piece.cell.p1
    return float(abs(e[0] * d[1] - e[1] * d[0]))


def _size(piece: Piece) -> float | None:
    return {"eps": _half_width, "height": _height}.get(piece.family.size, lambda p: None)(piece)


def drag(piece: Piece, point) -> float:
    """The clamped parameter value for a drag of the piece's handle to ``point``."""
    point = np.asarray(point, float)
    size = _size(piece)
    lo, hi = clamp_bounds(*families.interval(piece.family, piece.edge, size))
    q = _project(piece, point)
    raw = _raw_value(piece, q)
    if np.isfinite(raw) and lo <= raw <= hi:
        return float(raw)
    ends = [families.build(piece.family, piece.edge, x, size) for x in (lo, hi)]
    near_lo = np.hypot(*(q - position(ends[0]))) <= np.hypot(*(q - position(ends[1])))
    return lo if near_lo else hi


def handle_position(start: Point, end: Point, segment: Segment) -> Point:
    """The handle point of an A-spline segment."""
    x, y = position(piece_of(start, end, segment))
    return (float(x), float(y))


def set_handle(start: Point, end: Point, segment: Segment, point: Point) -> dict[str, float]:
    """The segment's params after dragging its handle to ``point`` (the family may differ from the
    stored one when the edge changed class since, see core.aspline.segment)."""
    piece = piece_of(start, end, segment)
    params = dict(segment.params)
    params["family"] = float(piece.family.value)
    params[piece.family.parameter] = drag(piece, point)
    return params


def reversed_segment(start: Point, end: Point, segment: Segment) -> Segment:
    """The segment from ``end`` to ``start`` drawing the same curve: tangents and curvatures reversed,
    and the parameter of the reversed family's member through the same handle (the D4 families keep
    their value; the guides and Thm 5.2's common point are symmetric under reversal)."""
    piece = piece_of(start, end, segment)
    e = piece.edge
    back = EdgeData.make(e.p1, -e.t1, e.p0, -e.t0, -e.k1, -e.k0)
    size = _size(piece)
    trial = families.build(piece.family, back, families.default_value(piece.family, back, size), size)
    return segment_of(families.build(piece.family, back, drag(trial, position(piece)), size))
