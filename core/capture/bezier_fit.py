"""Least-squares cubic fitting with Newton reparameterisation (Sarfraz §13.5-13.6, the digest's §3.5-3.7).

The end points are given. Each end tangent is either a fixed unit direction (a smooth node: only the handle
length is solved, which keeps G1 with the neighbour, Schneider's variant of the scheme) or free (a corner: the
handle point itself is solved, Sarfraz's 2 x 2 system). After each solve every parameter t_i is refined by one
Newton step on (Q(t) - p) . Q'(t) = 0 and the curve is solved again, for a capped number of rounds.

The normal equations are assembled from a handful of sums (the Gram matrix of the basis functions b1, b2
times the dot products of the unknowns' directions), and a round's Bernstein basis serves both the solve and
the Newton step, so a round costs a few small matrix products: the fitter is the pipeline's inner loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np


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


def evaluate(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    return bernstein(t) @ control


def _bases(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rows of the cubic (4, n), quadratic (3, n) and linear (2, n) Bernstein bases at t: Q, Q'/3, Q''/6."""
    s = 1.0 - t
    ss, st, tt = s * s, s * t, t * t
    cubic = np.array([ss * s, 3.0 * ss * t, 3.0 * st * t, tt * t])
    return cubic, np.array([ss, 2.0 * st, tt]), np.array([s, t])


def _handle_length(value: float, chord: float) -> float:
    """A solved handle length, or Schneider's fallback (a third of the chord) for a backwards or runaway
    one."""
    return value if 0.0 < value < 2.0 * chord else chord / 3.0


def _solve(pts: np.ndarray, cubic: np.ndarray, p0, p3, d0, d3) -> np.ndarray:
    """Control polygon minimising sum |Q(t_i) - p_i|^2 with the given end constraints.

    ``pts`` are the points (n, 2), ``cubic`` the basis rows at their parameters; p0, p3 are (x, y) tuples,
    d0 and d3 the directions of travel at the ends (unit (x, y) tuples) or None for a free handle. Two
    products over the points give every sum the normal equations need; the 2 x 2 algebra is plain floats.
    """
    (g10, g11, g12, g13), (g20, _, g22, g23) = (cubic[1:3] @ cubic.T).tolist()  # Gram rows of b1, b2
    (c1x, c1y), (c2x, c2y) = (cubic[1:3] @ pts).tolist()
    # a fixed-direction handle starts at its end point: its basis joins the end point's weight
    v1, v2 = (g10 + g11, g20 + g12) if d0 is not None else (g10, g20)
    u1, u2 = (g13 + g12, g23 + g22) if d3 is not None else (g13, g23)
    (x0, y0), (x3, y3) = p0, p3
    r1x, r1y = c1x - v1 * x0 - u1 * x3, c1y - v1 * y0 - u1 * y3  # b1 . (p - ends), b2 . (p - ends)
    r2x, r2y = c2x - v2 * x0 - u2 * x3, c2y - v2 * y0 - u2 * y3
    chord = float(np.hypot(x3 - x0, y3 - y0))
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


def _newton_and_error(ctrl: np.ndarray, pts_t: np.ndarray, t: np.ndarray, bases):
    """Distance of every point to the curve at its parameter, and the parameters after one Newton step."""
    cubic, quad, lin = bases
    dc = ctrl[1:] - ctrl[:-1]
    q = ctrl.T @ cubic - pts_t
    d = (3.0 * dc.T) @ quad
    e = (6.0 * (dc[1:] - dc[:-1]).T) @ lin
    num = np.einsum("ij,ij->j", q, d)
    den = np.einsum("ij,ij->j", d, d) + np.einsum("ij,ij->j", q, e)
    step = num / np.where(np.abs(den) > 1e-12, den, np.inf)  # no step where the derivative vanishes
    out = np.minimum(np.maximum(t - step, 0.0), 1.0)
    return np.hypot(q[0], q[1]), np.maximum.accumulate(out), q


@lru_cache(maxsize=64)
def _dense_basis(m: int) -> np.ndarray:
    """Cubic Bernstein basis at m + 1 even parameters (the distance polyline), computed once per m."""
    return bernstein(np.linspace(0.0, 1.0, m + 1))


def distances_to_curve(control: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance of each point to the curve (to a dense polyline of it)."""
    m = int(np.clip(len(points) // 2, 24, 64))
    poly = _dense_basis(m) @ control
    a, ab = poly[:-1], np.diff(poly, axis=0)
    ll = np.maximum((ab * ab).sum(axis=1), 1e-12)
    wx = points[:, 0, None] - a[:, 0]
    wy = points[:, 1, None] - a[:, 1]
    u = np.clip((wx * ab[:, 0] + wy * ab[:, 1]) / ll, 0.0, 1.0)
    return np.hypot(wx - u * ab[:, 0], wy - u * ab[:, 1]).min(axis=1)


def _axis_factor(q: np.ndarray, dist: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """|cos| of the angle between each point's offset from the curve and its crossing axis (floored): the
    offset divided by it is the offset along the axis, where a boundary point's own uncertainty lies."""
    along = np.abs(q[0] * axes[:, 0] + q[1] * axes[:, 1])
    return np.maximum(along / np.maximum(dist, 1e-12), AXIS_FLOOR)


AXIS_FLOOR = 0.5  # offsets at more than 60 degrees to the axis count as if at 60


def fit_cubic(
    points, p0, p3, d0=None, d3=None, rounds: int = 4, tolerance: float = 0.0, axes=None
) -> CubicFit:
    """Fit one cubic from p0 to p3 to the points (p0 and p3 need not be among them).

    With ``axes`` (a unit vector per point: the axis along which that point is uncertain, e.g. the pixel
    pair a boundary crossing lies between) the error is measured along those axes.
    """
    pts = np.asarray(points, float)
    p0 = (float(p0[0]), float(p0[1]))
    p3 = (float(p3[0]), float(p3[1]))
    d0 = None if d0 is None else (float(d0[0]), float(d0[1]))
    d3 = None if d3 is None else (float(d3[0]), float(d3[1]))
    if len(pts) == 0:
        ctrl = _solve(np.zeros((0, 2)), np.zeros((4, 0)), p0, p3, d0, d3)
        return CubicFit(ctrl, 0.0, 0, np.zeros(0))
    pts_t = np.ascontiguousarray(pts.T)
    t = chord_parameters(np.vstack([p0, pts, p3]))[1:-1]
    best = None
    factor = None
    for _ in range(rounds + 1):
        bases = _bases(t)
        ctrl = _solve(pts, bases[0], p0, p3, d0, d3)
        # the distance at the point's own parameter bounds the true distance from above: cheap and enough
        # to accept; the true distance is measured once, for the best fit, when that bound is too high
        dist, t_next, q = _newton_and_error(ctrl, pts_t, t, bases)
        f = _axis_factor(q, dist, axes) if axes is not None else 1.0
        err = dist / f
        worst = int(np.argmax(err))
        if best is None or err[worst] < best.error:
            best = CubicFit(ctrl, float(err[worst]), worst, t)
            factor = f
        if best.error <= tolerance:
            return best
        if tolerance > 0 and best.error > 4.0 * tolerance:
            return best  # hopeless: the caller splits; refining the parameters would not rescue it
        t = t_next
    if tolerance > 0 and best.error > 2.5 * tolerance:
        return best
    err = np.minimum(distances_to_curve(best.control, pts) / factor, best.error)
    worst = int(np.argmax(err))
    return CubicFit(best.control, float(err[worst]), worst, best.t)
