"""Least-squares cubic fitting with Newton reparameterisation (Sarfraz §13.5-13.6, the digest's §3.5-3.7).

The end points are given. Each end tangent is either a fixed unit direction (a smooth node: only the handle
length is solved, which keeps G1 with the neighbour, Schneider's variant of the scheme) or free (a corner: the
handle point itself is solved, Sarfraz's 2 x 2 system). After each solve every parameter t_i is refined by one
Newton step on (Q(t) - p) . Q'(t) = 0 and the curve is solved again, for a capped number of rounds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class CubicFit:
    control: np.ndarray  # (4, 2)
    error: float  # max distance (px) of the points to the curve at their parameters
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


def _solve(points, t, p0, p3, d0, d3):
    """Control polygon minimising sum |Q(t_i) - p_i|^2 with the given end constraints.

    d0 and d3 are the directions of travel at the ends (unit vectors) or None for a free handle.
    """
    if d3 is not None:
        d3 = -np.asarray(d3, float)  # the end handle points back along the curve
    b = bernstein(t)
    w0 = b[:, 0] + (b[:, 1] if d0 is not None else 0.0)  # a fixed-direction handle starts at its end point
    w3 = b[:, 3] + (b[:, 2] if d3 is not None else 0.0)
    rhs = points - np.outer(w0, p0) - np.outer(w3, p3)
    cols = []
    # unknowns: for a fixed direction a length (one column spanning x and y), for a free handle x and y
    if d0 is not None:
        cols.append(np.concatenate([b[:, 1] * d0[0], b[:, 1] * d0[1]]))
    else:
        z = np.zeros_like(t)
        cols += [np.concatenate([b[:, 1], z]), np.concatenate([z, b[:, 1]])]
    if d3 is not None:
        cols.append(np.concatenate([b[:, 2] * d3[0], b[:, 2] * d3[1]]))
    else:
        z = np.zeros_like(t)
        cols += [np.concatenate([b[:, 2], z]), np.concatenate([z, b[:, 2]])]
    a = np.column_stack(cols)
    y = np.concatenate([rhs[:, 0], rhs[:, 1]])
    sol = np.linalg.lstsq(a, y, rcond=None)[0]
    chord = float(np.hypot(*(p3 - p0)))
    k = 0
    if d0 is not None:
        l0 = sol[0]
        k = 1
        if not (0.0 < l0 < 2.0 * chord):  # a backwards or runaway handle: Schneider's fallback
            l0 = chord / 3.0
        p1 = p0 + l0 * d0
    else:
        p1 = sol[0:2]
        k = 2
    if d3 is not None:
        l3 = sol[k]
        if not (0.0 < l3 < 2.0 * chord):
            l3 = chord / 3.0
        p2 = p3 + l3 * d3
    else:
        p2 = sol[k : k + 2]
    return np.array([p0, p1, p2, p3], float)


def _newton(control: np.ndarray, points: np.ndarray, t: np.ndarray) -> np.ndarray:
    q = evaluate(control, t)
    d1 = 3 * np.diff(control, axis=0)
    d2 = 2 * np.diff(d1, axis=0)
    s = 1.0 - t
    q1 = np.outer(s * s, d1[0]) + np.outer(2 * s * t, d1[1]) + np.outer(t * t, d1[2])
    q2 = np.outer(s, d2[0]) + np.outer(t, d2[1])
    diff = q - points
    num = (diff * q1).sum(axis=1)
    den = (q1 * q1).sum(axis=1) + (diff * q2).sum(axis=1)
    step = np.where(np.abs(den) > 1e-12, num / np.where(den == 0, 1, den), 0.0)
    out = np.clip(t - step, 0.0, 1.0)
    out[0], out[-1] = 0.0, 1.0
    return np.maximum.accumulate(out)


def distances_to_curve(control: np.ndarray, points: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Distance of each point to the curve: to the nearer of its parametric foot and a dense polyline."""
    m = int(np.clip(len(points), 24, 96))
    poly = evaluate(control, np.linspace(0.0, 1.0, m + 1))
    a, ab = poly[:-1], np.diff(poly, axis=0)
    ll = np.maximum((ab * ab).sum(axis=1), 1e-12)
    w = points[:, None, :] - a[None, :, :]
    u = np.clip((w * ab[None]).sum(axis=2) / ll[None], 0.0, 1.0)
    d = np.hypot(*(w - u[..., None] * ab[None]).transpose(2, 0, 1)).min(axis=1)
    return np.minimum(d, np.hypot(*(evaluate(control, t) - points).T))


def fit_cubic(points, p0, p3, d0=None, d3=None, rounds: int = 4, tolerance: float = 0.0) -> CubicFit:
    """Fit one cubic from p0 to p3 to the points (p0 and p3 are not among them necessarily)."""
    pts = np.asarray(points, float)
    p0, p3 = np.asarray(p0, float), np.asarray(p3, float)
    allp = np.vstack([p0, pts, p3])
    t = chord_parameters(allp)[1:-1]
    best = None
    for _ in range(rounds + 1):
        ctrl = _solve(pts, t, p0, p3, d0, d3)
        # the distance at the point's own parameter bounds the true distance from above: cheap and enough
        # to accept; the true distance is measured once, for the best fit, when that bound is too high
        err = np.hypot(*(evaluate(ctrl, t) - pts).T) if len(pts) else np.zeros(1)
        fit = CubicFit(ctrl, float(err.max()), int(np.argmax(err)), t)
        if best is None or fit.error < best.error:
            best = fit
        if best.error <= tolerance:
            return best
        t = _newton(ctrl, pts, t)
    err = distances_to_curve(best.control, pts, best.t)
    return CubicFit(best.control, float(err.max()), int(np.argmax(err)), best.t)
