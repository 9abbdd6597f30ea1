"""Conversion of any curve to polynomial cubics (CFF) or quadratics (TrueType) for export.

Exact where the kind allows it (degree elevation, Farin (5.1)); cubic -> quadratic through fontTools'
cu2qu; everything else (conics, rational cubics, higher degrees) by the fitter in ``fit``. The error
returned with each conversion is the geometric distance measured by ``fit.Pieces.measure``.
"""

from collections.abc import Sequence

import numpy as np
from fontTools.cu2qu import curve_to_quadratic
from fontTools.cu2qu.cu2qu import SPLINE_MAX_D3

from core.geometry import bernstein
from core.geometry.fit import RELATIVE_FLOOR, Pieces, fit_curves
from core.geometry.flatten import check_tolerance


def _check_floor(curve, tol: float) -> None:
    """Refuse a tolerance that rounding alone would exceed for a curve that has to be approximated."""
    if tol < RELATIVE_FLOOR * curve.scale():
        size = curve.scale()
        raise ValueError(f"max_error {tol:g} is below floating-point resolution for a curve of size {size:g}")


def _elevated(curve, degree: int) -> np.ndarray:
    h = curve.homogeneous
    while len(h) - 1 < degree:
        h = bernstein.elevate(h)
    return h[:, :2] / h[:, 2:]


def _fit_groups(curves: Sequence, todo: list[int], tol: float, degree: int, results: list) -> None:
    by_degree: dict[int, list[int]] = {}
    for i in todo:
        _check_floor(curves[i], tol)
        by_degree.setdefault(curves[i].degree, []).append(i)
    for members in by_degree.values():
        ctrl = np.stack([curves[i].homogeneous for i in members])
        for i, res in zip(members, fit_curves(ctrl, tol, degree), strict=True):
            results[i] = res


def curves_to_cubics(curves: Sequence, max_error: float) -> list[tuple[list[np.ndarray], float]]:
    """For each curve: the fewest cubics (each (4, 2)) within ``max_error`` and the measured error.

    Lines, polynomial quadratics and cubics are exact (error 0); the rest are fitted in one batch.
    """
    tol = check_tolerance(max_error)
    results: list = [None] * len(curves)
    todo = []
    for i, c in enumerate(curves):
        if c.degree <= 3 and c.is_polynomial:
            results[i] = ([_elevated(c, 3)], 0.0)
        else:
            todo.append(i)
    _fit_groups(curves, todo, tol, 3, results)
    return results


def _spline_pieces(spline: list) -> np.ndarray:
    """Quadratic segments (k, 3, 2) of a TrueType spline with implied on-curve points."""
    pts = np.asarray(spline, dtype=float)
    off = pts[1:-1]
    on = np.vstack([pts[:1], (off[:-1] + off[1:]) / 2, pts[-1:]])
    return np.stack([on[:-1], off, on[1:]], axis=1)


def _cu2qu_candidates(cubic: np.ndarray, tol: float) -> list[np.ndarray]:
    """cu2qu's splines for the cubic, from its own answer at ``tol`` down to fewer quadratics.

    cu2qu accepts a spline by a parametric distance, which is never below the geometric one, so a spline
    of fewer quadratics may already be within ``tol`` geometrically; the caller measures them.
    """
    own = curve_to_quadratic(cubic.tolist(), tol)
    candidates = [_spline_pieces(own)]
    count = len(own) - 2
    if count > 1:
        d3 = float(np.hypot(*(cubic[3] - 3 * cubic[2] + 3 * cubic[1] - cubic[0])))
        for n in range(count - 1, 1, -1):
            spline = curve_to_quadratic(cubic.tolist(), d3 / SPLINE_MAX_D3[n] * 1.000001)
            candidates.append(_spline_pieces(spline))
        single = curve_to_quadratic(cubic.tolist(), 1e300)
        if len(single) == 3:
            candidates.append(_spline_pieces(single))
    return candidates


def _cubics_to_quadratics(cubics: list[np.ndarray], tol: float) -> list[tuple[list[np.ndarray], float]]:
    """cu2qu per cubic; of its candidate splines the fewest quadratics whose measured error is <= tol."""
    cands = [_cu2qu_candidates(c, tol) for c in cubics]
    ctrl = np.stack([np.column_stack([c, np.ones(4)]) for c in cubics])
    cidx, a, b, owner = [], [], [], []
    for i, cs in enumerate(cands):
        for j, pieces in enumerate(cs):
            k = len(pieces)
            cidx.append(np.full(k, i))
            a.append(np.arange(k) / k)
            b.append(np.arange(1, k + 1) / k)
            owner.extend([(i, j)] * k)
    cidx, a, b = np.concatenate(cidx), np.concatenate(a), np.concatenate(b)
    pc = Pieces(ctrl, cidx, a, b)
    cp = np.concatenate([p for cs in cands for p in cs])
    u = np.arange(1, pc.t.shape[1] + 1) / (pc.t.shape[1] + 1)
    err = pc.measure(cp, np.broadcast_to(u, pc.t.shape).copy())
    worst: dict = {}
    for key, e in zip(owner, err, strict=True):
        worst[key] = max(worst.get(key, 0.0), float(e))
    out = []
    for i, cs in enumerate(cands):
        fits = [(len(cs[j]), worst[(i, j)], j) for j in range(len(cs)) if worst[(i, j)] <= tol]
        _, e, j = min(fits) if fits else (len(cs[0]), worst[(i, 0)], 0)
        out.append((list(cs[j]), e))
    return out


def curves_to_quadratics(curves: Sequence, max_error: float) -> list[tuple[list[np.ndarray], float]]:
    """For each curve: the fewest quadratics (each (3, 2)) within ``max_error`` and the measured error.

    Lines and polynomial quadratics are exact; polynomial cubics go through cu2qu (D§13.5); the rest are
    fitted in one batch (conics: tangent-intersection parabolas, D§13.3).
    """
    tol = check_tolerance(max_error)
    results: list = [None] * len(curves)
    todo, cubic_idx = [], []
    for i, c in enumerate(curves):
        if c.degree <= 2 and c.is_polynomial:
            results[i] = ([_elevated(c, 2)], 0.0)
        elif c.degree == 3 and c.is_polynomial:
            cubic_idx.append(i)
        else:
            todo.append(i)
    if cubic_idx:
        for i in cubic_idx:
            _check_floor(curves[i], tol)
        converted = _cubics_to_quadratics([curves[i].points for i in cubic_idx], tol)
        for i, res in zip(cubic_idx, converted, strict=True):
            results[i] = res
    _fit_groups(curves, todo, tol, 2, results)
    return results
