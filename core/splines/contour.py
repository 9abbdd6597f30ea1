"""The entry points: a contour's curves, and a live spline that refits only what a node drag changed."""

from __future__ import annotations

import numpy as np

from core.geometry import Bezier, Line, RationalBezier
from core.model import Contour, SegmentKind
from core.splines.assembly import Fit, fit, plan


def _curve(kind: SegmentKind, points: np.ndarray, weights: np.ndarray | None):
    if kind == SegmentKind.LINE:
        return Line(points[0], points[1])
    if weights is None:
        return Bezier(points)
    return RationalBezier(points, weights)


def build_contour(contour: Contour) -> list:
    """One curve of core.geometry per segment, in order: Line, Bezier or RationalBezier (conics: degree 2).

    Rational cubics whose weights all come out 1 (v = w = 3) are returned as polynomial Béziers, so they
    export exactly (digest §14). Bad input (coincident nodes, impossible arcs, parameters out of range, a g2
    node whose curvature cannot be matched) is a ValueError naming the node or segment.
    """
    data = fit(contour, plan(contour))
    return [_curve(s.kind, *c) for s, c in zip(contour.segments, data.controls, strict=True)]


class SplineContour:
    """A contour's curves kept up to date while nodes move.

    ``update(changed_node_indices)`` refits after the named nodes moved (positions only; for any other
    edit, make a new SplineContour) and rebuilds only the curves whose control data changed, returning their
    segment indices. In the C1 scheme a moved node changes the tangents at itself and its two neighbours
    (and an end estimate two nodes away), so at most the four segments around it are rebuilt; in the C2
    scheme the whole run is solved again (O(n), banded) and every segment whose control points moved by
    more than ``tolerance`` times the contour's size is rebuilt (the influence decays by about 0.27 per node,
    digest §4.1).
    """

    def __init__(self, contour: Contour, tolerance: float = 1e-12) -> None:
        self.contour = contour
        self.tolerance = tolerance
        self._plan = plan(contour)
        self._fit: Fit = fit(contour, self._plan)
        kinds = [s.kind for s in contour.segments]
        self._kinds = kinds
        self.curves = [_curve(k, *c) for k, c in zip(kinds, self._fit.controls, strict=True)]

    def update(self, changed_node_indices) -> list[int]:
        old = self._fit
        new = fit(self.contour, self._plan)
        self._fit = new
        changed: set[int] = set()
        pos = np.array([nd.pos for nd in self.contour.nodes]) if self._plan.n else np.zeros((0, 2))
        size = float(np.ptp(pos, axis=0).max()) if len(pos) else 0.0
        tol = self.tolerance * size
        for run, p_old, p_new, w_old, w_new in zip(
            self._plan.runs, old.run_points, new.run_points, old.run_weights, new.run_weights, strict=True
        ):
            moved = np.abs(p_new - p_old).max(axis=(1, 2)) > tol
            moved |= np.any(w_new != w_old, axis=1)
            changed.update(run.segments[j] for j in np.flatnonzero(moved))
        in_runs = {i for r in self._plan.runs for i in r.segments}
        for i, (a, b) in enumerate(zip(old.controls, new.controls, strict=True)):
            if i in in_runs:
                continue
            if (
                not np.array_equal(a[0], b[0])
                or (a[1] is None) != (b[1] is None)
                or (a[1] is not None and not np.array_equal(a[1], b[1]))
            ):
                changed.add(i)
        out = sorted(changed)
        for i in out:
            self.curves[i] = _curve(self._kinds[i], *new.controls[i])
        return out
