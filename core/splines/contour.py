"""The entry points: a contour's curves, and a live spline that refits only what a node drag changed."""

from __future__ import annotations

import numpy as np

from core.geometry import Bezier, Line, RationalBezier
from core.model import Contour, SegmentKind
from core.splines.assembly import Fit, fit, plan, segment_controls


def _curve(kind: SegmentKind, data, index: int):
    try:
        return _make(kind, data)
    except ValueError as exc:
        raise ValueError(f"segment {index}: {exc}") from None


def _make(kind: SegmentKind, data):
    if not isinstance(data, tuple):
        return data  # a curve built by another package (assembly.EXTERNAL_KINDS)
    points, weights = data
    if kind == SegmentKind.LINE:
        return Line(points[0], points[1])
    if weights is None:
        return Bezier(points)
    return RationalBezier(points, weights)


def _positions(contour: Contour) -> np.ndarray:
    return np.array([(nd.x, nd.y) for nd in contour.nodes], float)


def build_contour(contour: Contour) -> list:
    """One curve of core.geometry per segment, in order: Line, Bezier or RationalBezier (conics: degree 2),
    and a CurveChain of quadratics for a quadratic segment of several handles (a TrueType run). A lone point
    (``Contour.is_lone_point``, a TrueType hinting anchor) is one zero-length Line, which the curve protocol
    handles (curvature 0, no extrema, one flattened point pair).

    Rational cubics whose weights all come out 1 (v = w = 3) are returned as polynomial Béziers, so they
    export exactly (digest §14). Bad input (coincident nodes, impossible arcs, parameters out of range, a g2
    node whose curvature cannot be matched) is a ValueError naming the node or segment.
    """
    p = plan(contour)
    data = fit(contour, p, _positions(contour))
    return [_curve(s.kind, segment_controls(p, data, i), i) for i, s in enumerate(contour.segments)]


def _inputs(contour: Contour, i: int) -> tuple:
    """Everything a fixed segment's curve is made from: its end nodes, handles and parameters."""
    seg = contour.segments[i]
    a, b = contour.nodes[i], contour.nodes[(i + 1) % len(contour.nodes)]
    return (a.x, a.y, b.x, b.y, tuple(map(tuple, seg.handles)), tuple(sorted(seg.params.items())))


class SplineContour:
    """A contour's curves kept up to date while nodes move.

    ``update(changed_node_indices)`` refits after the named nodes moved (handles of fixed segments are read
    afresh too; after a change of kinds, node types or parameters make a new SplineContour) and rebuilds
    only the curves whose control data changed, returning their segment indices. In the C1 scheme a moved
    node changes the tangents at itself and its two neighbours (and an end estimate two nodes away), so at
    most the four segments around it change (g2 nodes take C2 rows, so a block of consecutive g2 nodes
    changes together, and a chain of arcs by tangent passes a change along).
    In the C2 scheme the run is solved again (O(n), banded) and the
    segments whose control points moved by more than ``tolerance`` times the contour's size are rebuilt
    (the influence decays by about 0.27 per node, digest §4.1). Curve objects are made when ``curves`` is
    read.
    """

    def __init__(self, contour: Contour, tolerance: float = 1e-12) -> None:
        self.contour = contour
        self.tolerance = tolerance
        self._plan = plan(contour)
        self._f = _positions(contour)
        self._fit: Fit = fit(contour, self._plan, self._f)
        self._kinds = [s.kind for s in contour.segments]
        self._curves: list = [None] * len(self._kinds)
        self._made_from = {
            i: _inputs(contour, i)
            for i, c in enumerate(self._fit.controls)
            if c is not None and not isinstance(c, tuple)
        }
        self._size = float(np.ptp(self._f, axis=0).max())

    @property
    def curves(self) -> list:
        for i, c in enumerate(self._curves):
            if c is None:
                self._curves[i] = _curve(self._kinds[i], segment_controls(self._plan, self._fit, i), i)
        return self._curves

    def update(self, changed_node_indices) -> list[int]:
        idx = np.asarray(list(changed_node_indices), dtype=int)
        nodes = self.contour.nodes
        moved = np.array([(nodes[i].x, nodes[i].y) for i in idx], float).reshape(-1, 2)
        if not np.all(np.isfinite(moved)):
            raise ValueError("a moved node is not finite")
        self._f[idx] = moved
        old, new = self._fit, fit(self.contour, self._plan, self._f)
        self._fit = new
        tol = self.tolerance * self._size
        changed: list[int] = []
        for rp, p_old, p_new, w_old, w_new in zip(
            self._plan.runs, old.run_points, new.run_points, old.run_weights, new.run_weights, strict=True
        ):
            diff = np.abs(p_new - p_old).reshape(len(p_new), -1).max(axis=1) > tol
            diff |= (w_new != w_old).any(axis=1)
            changed.extend(rp.segments[diff].tolist())
        for i in self._plan.fixed + self._plan.arcs:
            a, b = old.controls[i], new.controls[i]
            if not isinstance(a, tuple):  # a curve object (TrueType run, A-spline): compare what made it
                key = _inputs(self.contour, i)
                if key != self._made_from.get(i):
                    self._made_from[i] = key
                    changed.append(i)
            elif not np.array_equal(a[0], b[0]) or not (a[1] is b[1] or np.array_equal(a[1], b[1])):
                changed.append(i)
        changed.sort()
        for i in changed:
            self._curves[i] = None
        return changed
