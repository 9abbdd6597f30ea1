"""Least-squares cubic fitting with Newton reparameterisation (Sarfraz §13.5-13.6, the digest's §3.5-3.7).

The end points are given. Each end tangent is either a fixed unit direction (a smooth node: only the handle
length is solved, which keeps G1 with the neighbour, Schneider's variant of the scheme) or free (a corner: the
handle point itself is solved, Sarfraz's 2 x 2 system). After each solve every parameter t_i is refined by one
Newton step on (Q(t) - p) . Q'(t) = 0 and the curve is solved again, for a capped number of rounds.

The normal equations are assembled from a handful of sums (the Gram matrix of the basis functions b1, b2
times the dot products of the unknowns' directions), so a round costs a few vector operations on the x and y
coordinates: the fitter is the pipeline's inner loop.
"""

from __future__ import annotations

from dataclasses import dataclass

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


def _solve(px, py, t, p0, p3, d0, d3):
    """Control polygon minimising sum |Q(t_i) - p_i|^2 with the given end constraints.

    d0 and d3 are the directions of travel at the ends (unit vectors) or None for a free handle.
    """
    s = 1.0 - t
    b0, b1, b2, b3 = s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t
    w0 = b0 + b1 if d0 is not None else b0  # a fixed-direction handle starts at its end point
    w3 = b3 + b2 if d3 is not None else b3
    rx = px - w0 * p0[0] - w3 * p3[0]
    ry = py - w0 * p0[1] - w3 * p3[1]
    g11, g12, g22 = float(b1 @ b1), float(b1 @ b2), float(b2 @ b2)
    r1 = (float(b1 @ rx), float(b1 @ ry))
    r2 = (float(b2 @ rx), float(b2 @ ry))
    # unknowns: (basis 1 or 2, direction); a free handle is two unknowns along x and y
    e3 = (-d3[0], -d3[1]) if d3 is not None else None  # the end handle points back along the curve
    unknowns = ([(1, (d0[0], d0[1]))] if d0 is not None else [(1, (1.0, 0.0)), (1, (0.0, 1.0))]) + (
        [(2, e3)] if e3 is not None else [(2, (1.0, 0.0)), (2, (0.0, 1.0))]
    )
    gram = {(1, 1): g11, (1, 2): g12, (2, 1): g12, (2, 2): g22}
    rhs_of = {1: r1, 2: r2}
    k = len(unknowns)
    a = np.empty((k, k))
    b = np.empty(k)
    for i, (bi, ei) in enumerate(unknowns):
        b[i] = rhs_of[bi][0] * ei[0] + rhs_of[bi][1] * ei[1]
        for j, (bj, ej) in enumerate(unknowns):
            a[i, j] = gram[(bi, bj)] * (ei[0] * ej[0] + ei[1] * ej[1])
    det = a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0] if k == 2 else 0.0
    if k == 2 and abs(det) > 1e-12:  # both tangents fixed (the common case): Cramer's rule
        sol = ((b[0] * a[1, 1] - a[0, 1] * b[1]) / det, (a[0, 0] * b[1] - a[1, 0] * b[0]) / det)
    else:
        sol = np.linalg.lstsq(a, b, rcond=None)[0]
    chord = float(np.hypot(p3[0] - p0[0], p3[1] - p0[1]))
    if d0 is not None:
        l0 = float(sol[0])
        if not (0.0 < l0 < 2.0 * chord):  # a backwards or runaway handle: Schneider's fallback
            l0 = chord / 3.0
        p1 = (p0[0] + l0 * d0[0], p0[1] + l0 * d0[1])
        rest = sol[1:]
    else:
        p1 = (float(sol[0]), float(sol[1]))
        rest = sol[2:]
    if e3 is not None:
        l3 = float(rest[0])
        if not (0.0 < l3 < 2.0 * chord):
            l3 = chord / 3.0
        p2 = (p3[0] + l3 * e3[0], p3[1] + l3 * e3[1])
    else:
        p2 = (float(rest[0]), float(rest[1]))
    return np.array([p0, p1, p2, p3], float)


def _newton_and_error(ctrl: np.ndarray, px, py, t):
    """Distance of every point to the curve at its parameter, and the parameters after one Newton step."""
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = ctrl.tolist()
    s = 1.0 - t
    ss, st, tt = s * s, s * t, t * t
    qx = ss * s * x0 + 3 * ss * t * x1 + 3 * s * tt * x2 + tt * t * x3 - px
    qy = ss * s * y0 + 3 * ss * t * y1 + 3 * s * tt * y2 + tt * t * y3 - py
    dx = 3 * (ss * (x1 - x0) + 2 * st * (x2 - x1) + tt * (x3 - x2))
    dy = 3 * (ss * (y1 - y0) + 2 * st * (y2 - y1) + tt * (y3 - y2))
    ex = 6 * (s * (x2 - 2 * x1 + x0) + t * (x3 - 2 * x2 + x1))
    ey = 6 * (s * (y2 - 2 * y1 + y0) + t * (y3 - 2 * y2 + y1))
    num = qx * dx + qy * dy
    den = dx * dx + dy * dy + qx * ex + qy * ey
    safe = np.abs(den) > 1e-12
    step = np.where(safe, num / np.where(safe, den, 1.0), 0.0)
    out = np.clip(t - step, 0.0, 1.0)
    return np.hypot(qx, qy), np.maximum.accumulate(out)


def distances_to_curve(control: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance of each point to the curve (to a dense polyline of it)."""
    m = int(np.clip(len(points) // 2, 24, 64))
    poly = evaluate(control, np.linspace(0.0, 1.0, m + 1))
    a, ab = poly[:-1], np.diff(poly, axis=0)
    ll = np.maximum((ab * ab).sum(axis=1), 1e-12)
    w = points[:, None, :] - a[None, :, :]
    u = np.clip((w * ab[None]).sum(axis=2) / ll[None], 0.0, 1.0)
    return np.hypot(*(w - u[..., None] * ab[None]).transpose(2, 0, 1)).min(axis=1)


def fit_cubic(points, p0, p3, d0=None, d3=None, rounds: int = 4, tolerance: float = 0.0) -> CubicFit:
    """Fit one cubic from p0 to p3 to the points (p0 and p3 need not be among them)."""
    pts = np.asarray(points, float)
    p0 = (float(p0[0]), float(p0[1]))
    p3 = (float(p3[0]), float(p3[1]))
    if len(pts) == 0:
        ctrl = _solve(np.zeros(0), np.zeros(0), np.zeros(0), p0, p3, d0, d3)
        return CubicFit(ctrl, 0.0, 0, np.zeros(0))
    px, py = pts[:, 0].copy(), pts[:, 1].copy()
    t = chord_parameters(np.vstack([p0, pts, p3]))[1:-1]
    best = None
    for _ in range(rounds + 1):
        ctrl = _solve(px, py, t, p0, p3, d0, d3)
        # the distance at the point's own parameter bounds the true distance from above: cheap and enough
        # to accept; the true distance is measured once, for the best fit, when that bound is too high
        err, t_next = _newton_and_error(ctrl, px, py, t)
        worst = int(np.argmax(err))
        if best is None or err[worst] < best.error:
            best = CubicFit(ctrl, float(err[worst]), worst, t)
        if best.error <= tolerance:
            return best
        if tolerance > 0 and best.error > 4.0 * tolerance:
            return best  # hopeless: the caller splits; refining the parameters would not rescue it
        t = t_next
    if tolerance > 0 and best.error > 2.5 * tolerance:
        return best
    err = np.minimum(distances_to_curve(best.control, pts), best.error)
    worst = int(np.argmax(err))
    return CubicFit(best.control, float(err[worst]), worst, best.t)
