"""Conversion of any curve to polynomial cubics (CFF) or quadratics (TrueType) for export.

Curves without a Bernstein form (core.aspline's implicit arcs) convert themselves through the protocol's
``to_cubics`` / ``to_quadratics``.

Exact where the kind allows it (degree elevation, Farin (5.1)); cubic -> quadratic through fontTools'
cu2qu; everything else (conics, rational cubics, higher degrees) by the fitter in ``fit``. The error
returned with each conversion is the geometric distance measured by ``fit.Pieces.measure``.
"""

from collections.abc import Sequence

import numpy as np
from fontTools.cu2qu import curve_to_quadratic
from fontTools.cu2qu.cu2qu import SPLINE_MAX_D3

from core.geometry import bernstein
from core.geometry.chain import pieces_of, quadratic_pieces
from core.geometry.fit import RELATIVE_FLOOR, Pieces, fit_curves
from core.geometry.flatten import check_tolerance


def _groups(curves: Sequence):
    """Curves by degree: (degree, indices, stacked homogeneous points, rational mask)."""
    by_size: dict[int, list[int]] = {}
    for i, c in enumerate(curves):
        by_size.setdefault(len(c.homogeneous), []).append(i)
    for size, idx in by_size.items():
        ctrl = np.stack([curves[i].homogeneous for i in idx])
        w = ctrl[:, :, 2]
        yield size - 1, np.array(idx), ctrl, w.max(axis=1) - w.min(axis=1) > 1e-14 * w.max(axis=1)


def _check_floor(ctrl: np.ndarray, tol: float) -> None:
    """Refuse a tolerance that rounding alone would exceed for curves that have to be approximated."""
    pts = ctrl[:, :, :2] / ctrl[:, :, 2:]
    size = float(np.abs(pts - pts[:, :1]).max()) if len(ctrl) else 0.0
    if tol < RELATIVE_FLOOR * size:
        raise ValueError(f"max_error {tol:g} is below floating-point resolution for a curve of size {size:g}")


def _convert(curves: Sequence, max_error: float, degree: int, cubic_route=None) -> list:
    """Shared driver over the curves' pieces (a chain's results are its pieces' results in order, with
    the largest error)."""
    pieces = [pieces_of(c) for c in curves]
    flat = [p for ps in pieces for p in ps]
    results = _convert_pieces(flat, max_error, degree, cubic_route)
    if len(flat) == len(curves):
        return results
    out, k = [], 0
    for ps in pieces:
        part, k = results[k : k + len(ps)], k + len(ps)
        out.append(([c for r in part for c in r[0]], max(r[1] for r in part)))
    return out


def _convert_pieces(curves: Sequence, max_error: float, degree: int, cubic_route) -> list:
    """Exact elevation of low polynomial degrees, ``cubic_route`` for polynomial cubics (when given), the
    fitter for everything else; batched by degree."""
    tol = check_tolerance(max_error)
    results: list = [None] * len(curves)
    bernstein_form = [i for i, c in enumerate(curves) if hasattr(c, "homogeneous")]
    for i in sorted(set(range(len(curves))) - set(bernstein_form)):  # other kinds (A-spline arcs)
        results[i] = curves[i].to_cubics(tol) if degree == 3 else curves[i].to_quadratics(tol)
    for n, local, ctrl, rational in _groups([curves[i] for i in bernstein_form]):
        idx = np.array(bernstein_form)[local]
        if n <= degree:
            exact = ~rational
            raised = bernstein.elevation_matrix(n, degree) @ (ctrl[exact, :, :2] / ctrl[exact, :, 2:])
            for i, pts in zip(idx[exact], raised, strict=True):
                results[i] = ([pts], 0.0)
            idx, ctrl = idx[rational], ctrl[rational]
        elif n == 3 and cubic_route is not None and not rational.all():
            poly = ~rational
            _check_floor(ctrl[poly], tol)
            converted = cubic_route(list(ctrl[poly, :, :2] / ctrl[poly, :, 2:]), tol)
            for i, res in zip(idx[poly], converted, strict=True):
                results[i] = res
            idx, ctrl = idx[rational], ctrl[rational]
        if len(idx):
            _check_floor(ctrl, tol)
            for i, res in zip(idx, fit_curves(ctrl, tol, degree), strict=True):
                results[i] = res
    return results


def curves_to_cubics(curves: Sequence, max_error: float) -> list[tuple[list[np.ndarray], float]]:
    """For each curve: the fewest cubics (each (4, 2)) within ``max_error`` and the measured error.

    Lines, polynomial quadratics and cubics are exact (error 0); the rest are fitted in one batch.
    """
    return _convert(curves, max_error, 3)


def _cu2qu_candidates(cubic: np.ndarray, tol: float) -> list[np.ndarray]:
    """cu2qu's splines for the cubic, from its own answer at ``tol`` down to fewer quadratics.

    cu2qu accepts a spline by a parametric distance, which is never below the geometric one, so a spline
    of fewer quadratics may already be within ``tol`` geometrically; the caller measures them.
    """
    own = curve_to_quadratic(cubic.tolist(), tol)
    candidates = [quadratic_pieces(own)]
    count = len(own) - 2
    if count > 1:
        d3 = float(np.hypot(*(cubic[3] - 3 * cubic[2] + 3 * cubic[1] - cubic[0])))
        for n in range(count - 1, 1, -1):
            spline = curve_to_quadratic(cubic.tolist(), d3 / SPLINE_MAX_D3[n] * 1.000001)
            candidates.append(quadratic_pieces(spline))
        single = curve_to_quadratic(cubic.tolist(), 1e300)
        if len(single) == 3:
            candidates.append(quadratic_pieces(single))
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
    return _convert(curves, max_error, 2, _cubics_to_quadratics)
