"""Least-squares cubic fitting with Newton reparameterisation (Sarfraz §13.5-13.6, the digest's §3.5-3.7).

The end points are given. Each end tangent is either a fixed unit direction (a smooth node: only the handle
length is solved, which keeps G1 with the neighbour, Schneider's variant of the scheme) or free (a corner: the
handle point itself is solved, Sarfraz's 2 x 2 system). After each solve every parameter t_i is refined by one
Newton step on (Q(t) - p) . Q'(t) = 0 and the curve is solved again, for a capped number of rounds.

The fitter is the pipeline's inner loop (tens of points per fit, a few rounds each), so a round is a handful
of array operations: the powers t^0..t^6 of the parameters give, by constant matrices, both the normal
equations (the Gram matrix of the Bernstein basis functions b1, b2 is a combination of the power sums
sum t_i^k, the right-hand sides of the moments sum t_i^k p_i; the 2 x 2 algebra is plain floats) and, by one
matrix product, Q, Q' and Q'' at every point for the Newton step. Coordinates are taken relative to the
start point, which keeps the power form's cancellations small.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from core.capture import _bezier


@dataclass(frozen=True, slots=True)
class CubicFit:
    control: np.ndarray  # (4, 2)
    error: float  # max distance (px) of the points to the curve
    worst: int  # index of the point farthest from the curve
    t: np.ndarray  # parameters of the points


def chord_parameters(points: np.ndarray) -> np.ndarray:
    d = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    return d / d[-1] if d[-1] > 0 else np.linspace(0.0, 1.0, len(points))


def bernstein(t: np.ndarray) -> np.ndarray:
    s = 1.0 - t
    return np.column_stack([s**3, 3 * s * s * t, 3 * s * t * t, t**3])


# The cubic Bernstein basis in powers of t: b_j(t) = sum_k _BERNSTEIN[j, k] t^k.
_BERNSTEIN = np.array([[1, -3, 3, -1], [0, 3, -6, 3], [0, 0, 3, -3], [0, 0, 0, 1]], float)
# The Gram entries the solve needs, <b_a, b_b> = sum_{k,l} B[a,k] B[b,l] S_(k+l) for these (a, b), as rows of
# a map from the power sums S_0..S_6.
_GRAM_PAIRS = ((1, 0), (1, 1), (1, 2), (1, 3), (2, 0), (2, 2), (2, 3))
_GRAM = np.array(
    [
        [
            sum(_BERNSTEIN[a, k] * _BERNSTEIN[b, m - k] for k in range(max(0, m - 3), min(3, m) + 1))
            for m in range(7)
        ]
        for a, b in _GRAM_PAIRS
    ]
)
_DERIVATIVE = np.diag([1.0, 2.0, 3.0], 1)  # power coefficients of a polynomial -> those of its derivative
# Control points -> power coefficients of Q, Q' and Q'': row 3 k + j holds t^k of the j-th derivative, so the
# (12, 2) product reshapes to the (4, 6) matrix whose product with [1, t, t^2, t^3] rows is (Q, Q', Q'').
_VALUES = np.stack(
    [_BERNSTEIN.T, _DERIVATIVE @ _BERNSTEIN.T, _DERIVATIVE @ _DERIVATIVE @ _BERNSTEIN.T], axis=1
).reshape(12, 4)


def _powers(t: np.ndarray) -> np.ndarray:
    """Rows t^0 .. t^6 (7, n)."""
    out = np.empty((7, len(t)))
    out[0] = 1.0
    out[1] = t
    np.multiply(t, t, out=out[2])
    np.multiply(out[2], t, out=out[3])
    np.multiply(out[2], out[2], out=out[4])
    np.multiply(out[4], t, out=out[5])
    np.multiply(out[3], out[3], out=out[6])
    return out


def _handle_length(value: float, chord: float) -> float:
    """A solved handle length, or Schneider's fallback (a third of the chord) for a backwards or runaway
    one."""
    return value if 0.0 < value < 2.0 * chord else chord / 3.0


def _solve(powers: np.ndarray, ones_pts: np.ndarray, p0, p3, d0, d3, chord: float) -> np.ndarray:
    """Control polygon minimising sum |Q(t_i) - p_i|^2 with the given end constraints.

    ``powers`` are the rows t^0..t^6 of the points' parameters, ``ones_pts`` the points with a column of
    ones before them (n, 3); p0, p3 are (x, y) tuples, d0 and d3 the directions of travel at the ends (unit
    (x, y) tuples) or None for a free handle; ``chord`` is |p3 - p0|. One product gives every sum the normal
    equations need (the power sums and moments); the 2 x 2 algebra is plain floats.
    """
    sums = powers @ ones_pts
    g10, g11, g12, g13, g20, g22, g23 = (_GRAM @ sums[:, 0]).tolist()  # Gram rows of b1, b2
    (c1x, c1y), (c2x, c2y) = (_BERNSTEIN[1:3] @ sums[:4, 1:]).tolist()
    # a fixed-direction handle starts at its end point: its basis joins the end point's weight
    v1, v2 = (g10 + g11, g20 + g12) if d0 is not None else (g10, g20)
    u1, u2 = (g13 + g12, g23 + g22) if d3 is not None else (g13, g23)
    (x0, y0), (x3, y3) = p0, p3
    r1x, r1y = c1x - v1 * x0 - u1 * x3, c1y - v1 * y0 - u1 * y3  # b1 . (p - ends), b2 . (p - ends)
    r2x, r2y = c2x - v2 * x0 - u2 * x3, c2y - v2 * y0 - u2 * y3
    # normal equations g11 V1 + g12 V2 = r1, g12 V1 + g22 V2 = r2, V = a handle (free) or its length times
    # its direction (fixed; the equation then projected on that direction)
    det_g = g11 * g22 - g12 * g12
    if d0 is not None and d3 is not None:  # both tangents fixed (the common case): Cramer's rule on 2 x 2
        (ax, ay), (bx, by) = d0, d3
        a00, a11 = g11 * (ax * ax + ay * ay), g22 * (bx * bx + by * by)
        a01 = -g12 * (ax * bx + ay * by)
        c0, c1 = r1x * ax + r1y * ay, -(r2x * bx + r2y * by)
        det = a00 * a11 - a01 * a01
        if abs(det) > 1e-12:
            l0, l3 = (c0 * a11 - a01 * c1) / det, (a00 * c1 - a01 * c0) / det
        else:
            l0, l3 = np.linalg.lstsq(np.array([[a00, a01], [a01, a11]]), np.array([c0, c1]), rcond=None)[0]
        l0, l3 = _handle_length(float(l0), chord), _handle_length(float(l3), chord)
        return np.array([p0, (x0 + l0 * ax, y0 + l0 * ay), (x3 - l3 * bx, y3 - l3 * by), p3])
    if det_g <= 1e-9 * g11 * g22:  # the two bases nearly proportional: the minimum-norm solution
        g, rb = np.array([[g11, g12], [g12, g22]]), np.array([[r1x, r1y], [r2x, r2y]])
        return _solve_singular(g, rb, np.array(p0), np.array(p3), d0, d3, chord)
    if d0 is not None:
        ax, ay = d0
        l0 = (g22 * (r1x * ax + r1y * ay) - g12 * (r2x * ax + r2y * ay)) / ((ax * ax + ay * ay) * det_g)
        p2 = ((r2x - g12 * l0 * ax) / g22, (r2y - g12 * l0 * ay) / g22)  # the joint solution's free handle
        l0 = _handle_length(l0, chord)
        return np.array([p0, (x0 + l0 * ax, y0 + l0 * ay), p2, p3])
    if d3 is not None:
        bx, by = d3
        l3 = (g12 * (r1x * bx + r1y * by) - g11 * (r2x * bx + r2y * by)) / ((bx * bx + by * by) * det_g)
        p1 = ((r1x + g12 * l3 * bx) / g11, (r1y + g12 * l3 * by) / g11)
        l3 = _handle_length(l3, chord)
        return np.array([p0, p1, (x3 - l3 * bx, y3 - l3 * by), p3])
    p1 = ((g22 * r1x - g12 * r2x) / det_g, (g22 * r1y - g12 * r2y) / det_g)
    p2 = ((g11 * r2x - g12 * r1x) / det_g, (g11 * r2y - g12 * r1y) / det_g)
    return np.array([p0, p1, p2, p3])


def _solve_singular(g, rb, p0, p3, d0, d3, chord) -> np.ndarray:
    """The solve of a free-handle system whose Gram matrix is (nearly) singular, by least squares."""
    eye = np.eye(2)
    dirs = [np.array([d0]) if d0 is not None else eye, -np.array([d3]) if d3 is not None else eye]
    basis = np.repeat([0, 1], [len(dirs[0]), len(dirs[1])])
    e = np.vstack(dirs)
    sol = np.linalg.lstsq(g[np.ix_(basis, basis)] * (e @ e.T), (rb[basis] * e).sum(axis=1), rcond=None)[0]
    if d0 is not None:
        p1, rest = p0 + _handle_length(float(sol[0]), chord) * np.array(d0), sol[1:]
    else:
        p1, rest = sol[:2], sol[2:]
    p2 = p3 - _handle_length(float(rest[0]), chord) * np.array(d3) if d3 is not None else rest[:2]
    return np.array([p0, p1, p2, p3])


def _residuals(ctrl: np.ndarray, pts_t: np.ndarray, powers: np.ndarray):
    """Rows (Q - p, Q', Q'') at every point's parameter (x and y each): ``pts_t`` are the points as rows x
    and y (2, n), ``powers`` the rows t^0..t^3 (and more) of their parameters."""
    (qx, qy, dx, dy, ex, ey) = (_VALUES @ ctrl).reshape(4, 6).T @ powers[:4]
    return qx - pts_t[0], qy - pts_t[1], dx, dy, ex, ey


def _newton_step(t: np.ndarray, qx, qy, dx, dy, ex, ey) -> np.ndarray:
    """The parameters after one Newton step on (Q(t) - p) . Q'(t) = 0, kept in [0, 1] and in order."""
    num = qx * dx + qy * dy
    den = dx * dx + dy * dy + qx * ex + qy * ey
    step = num / np.where(np.abs(den) > 1e-12, den, np.inf)  # no step where the derivative vanishes
    return np.maximum.accumulate(np.minimum(np.maximum(t - step, 0.0), 1.0))


@lru_cache(maxsize=64)
def _dense_basis(m: int) -> np.ndarray:
    """Cubic Bernstein basis at m + 1 even parameters (the distance polyline), computed once per m."""
    return bernstein(np.linspace(0.0, 1.0, m + 1))


def _polyline_segments(points: int) -> int:
    return int(np.clip(points // 2, 24, 64))


def distances_to_curve(control: np.ndarray, points: np.ndarray, m: int | None = None) -> np.ndarray:
    """Distance of each point to the curve (to a dense polyline of it, m segments: by default from the
    number of points)."""
    m = _polyline_segments(len(points)) if m is None else m
    return distances_to_polyline(_dense_basis(m) @ control, points)


def distances_to_polyline(poly: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance of each point to an open polyline (m, 2)."""
    poly = np.ascontiguousarray(poly, float)
    points = np.ascontiguousarray(points, float)
    out = np.empty(len(points))
    _bezier.polyline_distances(poly, len(poly), points, len(points), out)
    return out


def _worst_distance(
    control: np.ndarray, points: np.ndarray, own: np.ndarray, factor=1.0
) -> tuple[float, int]:
    """The largest of min(polyline distance / factor, max(own)) over the points, and its first index.

    ``own`` are the distances to the curve at each point's own parameter (divided by ``factor``, a number
    or one per point). A point's polyline distance is at most its own distance plus the polyline's sag (an
    m-segment chord polygon of a cubic strays at most |Q''| / (8 m^2) <= 6 max |second difference| / (8 m^2)
    from it), so points are measured in order of falling bound until the worst value found beats the bound
    of every point not yet measured: the answer of measuring them all, ties included, for a fraction of the
    work.
    """
    m = _polyline_segments(len(points))
    cap = float(own.max())
    second = control[:-2] - 2.0 * control[1:-1] + control[2:]
    sag = 0.75 * float(np.hypot(second[:, 0], second[:, 1]).max()) / (m * m) + 1e-9
    factor = np.broadcast_to(np.asarray(factor, float), own.shape)
    bound = np.minimum(own + sag / factor, cap)
    order = np.argsort(-bound, kind="stable")
    n = len(order)
    k = min(n, 8)
    while True:
        idx = order[:k]
        v = np.minimum(distances_to_curve(control, points[idx], m) / factor[idx], cap)
        top = float(v.max())
        if k == n or top > bound[order[k]]:
            return top, int(idx[v == top].min())
        k = min(n, 2 * k)


AXIS_FLOOR = 0.5  # offsets at more than 60 degrees to a point's axis count as if at 60


def _axis_factor(qx: np.ndarray, qy: np.ndarray, dist: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """|cos| of the angle between each point's offset (qx, qy) from the curve and its axis, floored: the
    offset divided by it is the offset along the axis, where a boundary point's own uncertainty lies."""
    along = np.abs(qx * axes[:, 0] + qy * axes[:, 1])
    return np.maximum(along / np.maximum(dist, 1e-12), AXIS_FLOOR)


def fit_cubic(
    points, p0, p3, d0=None, d3=None, rounds: int = 4, tolerance: float = 0.0, axes=None
) -> CubicFit:
    """Fit one cubic from p0 to p3 to the points (p0 and p3 need not be among them).

    With ``axes`` (a unit vector per point: the axis along which that point is uncertain, e.g. the pixel
    pair a boundary crossing lies between) errors are offsets along those axes.
    """
    origin = np.array([float(p0[0]), float(p0[1])])
    pts = np.asarray(points, float) - origin
    p3 = (float(p3[0]) - origin[0], float(p3[1]) - origin[1])
    p0 = (0.0, 0.0)
    d0 = None if d0 is None else (float(d0[0]), float(d0[1]))
    d3 = None if d3 is None else (float(d3[0]), float(d3[1]))
    chord = float(np.hypot(p3[0], p3[1]))
    if len(pts) == 0:
        ctrl = _solve(np.zeros((7, 0)), np.zeros((0, 3)), p0, p3, d0, d3, chord)
        return CubicFit(ctrl + origin, 0.0, 0, np.zeros(0))
    pts_t = np.ascontiguousarray(pts.T)
    ones_pts = np.column_stack([np.ones(len(pts)), pts])
    t = chord_parameters(np.vstack([p0, pts, p3]))[1:-1]
    best = None  # (control, error, worst, t, distances, axis factors) of the best round
    for k in range(rounds + 1):
        powers = _powers(t)
        ctrl = _solve(powers, ones_pts, p0, p3, d0, d3, chord)
        # the distance at the point's own parameter bounds the true distance from above: cheap and enough
        # to accept; the true distance is measured once, for the best fit, when that bound is too high
        rows = _residuals(ctrl, pts_t, powers)
        err = np.hypot(rows[0], rows[1])
        factor = 1.0 if axes is None else _axis_factor(rows[0], rows[1], err, axes)
        err = err / factor
        worst = int(np.argmax(err))
        if best is None or err[worst] < best[1]:
            best = (ctrl, float(err[worst]), worst, t, err, factor)
        if best[1] <= tolerance or (tolerance > 0 and best[1] > 4.0 * tolerance):
            break  # good enough; or hopeless: the caller splits, refining the parameters would not rescue it
        if k < rounds:
            t = _newton_step(t, *rows)
    else:
        if not (tolerance > 0 and best[1] > 2.5 * tolerance):
            error, worst = _worst_distance(best[0], pts, best[4], best[5])
            best = (best[0], error, worst, best[3], best[4], best[5])
    return CubicFit(best[0] + origin, best[1], best[2], best[3])
