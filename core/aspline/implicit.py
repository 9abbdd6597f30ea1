"""Evaluation of bidegree (2,2) pieces (Thms 4.3, 4.4), which have no rational parametrisation.

A D4 piece is crossed once by every line parallel to a side of its cell (digest §2.6), so u + v grows
strictly along it: each anti-diagonal u + v = 2 tau meets it once. tau in [0, 1] is the curve
parameter; the point is the one root on that line (the paper's one-quadratic-per-scan-line idea,
L328-330, along the other diagonal), found by a bracketed Newton iteration. For Thm 4.3 with
b20 <= 0 only the part in the triangle u <= v is the piece, and the root is sought there (L330).

``subdivision_points`` is the paper's display by recursive subdivision (L332, digest §5.4).
"""

from __future__ import annotations

import numpy as np

from core.aspline import bernstein
from core.aspline.cell import Cell


def solve(b: np.ndarray, tau, triangle: bool) -> np.ndarray:
    """Cell parameters (..., 2) of the piece on the lines u + v = 2 tau: Newton's method on
    f(u) = G(u, 2 tau - u) kept inside a shrinking sign-change bracket (bisection where Newton leaves it)."""
    tau = np.clip(np.asarray(tau, float), 0.0, 1.0)
    lo = np.maximum(0.0, 2 * tau - 1)
    hi = tau.copy() if triangle else np.minimum(1.0, 2 * tau)
    sign_lo = np.sign(bernstein.evaluate(b, lo, 2 * tau - lo))
    du, dv = bernstein.diff_u(b), bernstein.diff_v(b)
    u = 0.5 * (lo + hi)
    for _ in range(100):
        v = 2 * tau - u
        f = bernstein.evaluate(b, u, v)
        slope = bernstein.evaluate(du, u, v) - bernstein.evaluate(dv, u, v)
        below = np.sign(f) == sign_lo
        lo, hi = np.where(below, u, lo), np.where(below, hi, u)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = u - f / slope
        nxt = np.where((step >= lo) & (step <= hi), step, 0.5 * (lo + hi))
        nxt = np.where(f == 0, u, nxt)
        done = np.all((np.abs(nxt - u) <= 1e-14) | (hi - lo <= 1e-14))
        u = nxt
        if done:
            break
    u = np.where(tau <= 0.0, 0.0, np.where(tau >= 1.0, 1.0, u))
    return np.stack([u, 2 * tau - u], axis=-1)


def velocity(b: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """d(u, v)/d tau from G_u u' + G_v v' = 0 and u' + v' = 2 (implicit differentiation)."""
    gu, gv = bernstein.gradient(b, uv[..., 0], uv[..., 1])
    den = gv - gu
    return np.stack([2 * gv / den, -2 * gu / den], axis=-1)


def curvature_vector(b: np.ndarray, cell: Cell, uv: np.ndarray) -> np.ndarray:
    """Curvature vector (..., 2) in xy of the zero set of G(M (x - p1)) (needs no parametrisation):
    k = -(t' H t) / |grad|^2 grad with t the unit tangent and grad, H the xy gradient and Hessian."""
    m = cell.M
    g = np.moveaxis(bernstein.gradient(b, uv[..., 0], uv[..., 1]), 0, -1) @ m
    h = np.einsum("ai,ab...,bj->...ij", m, bernstein.hessian(b, uv[..., 0], uv[..., 1]), m)
    t = np.stack([-g[..., 1], g[..., 0]], axis=-1)
    t = t / np.linalg.norm(t, axis=-1, keepdims=True)
    tht = np.einsum("...i,...ij,...j->...", t, h, t)
    return -(tht / np.einsum("...i,...i->...", g, g))[..., None] * g


def distance(b: np.ndarray, cell: Cell, xy: np.ndarray) -> np.ndarray:
    """First-order distance |F| / |grad F| of xy points (N, 2) from the curve F(x) = G(M (x - p1)) = 0."""
    uv = cell.to_uv(xy)
    g = np.moveaxis(bernstein.gradient(b, uv[:, 0], uv[:, 1]), 0, -1) @ cell.M
    return np.abs(bernstein.evaluate(b, uv[:, 0], uv[:, 1])) / np.linalg.norm(g, axis=-1)


class FixedDistance:
    """``distance`` for many nets of one bidegree over the same cell and points: the Bernstein bases at
    the points' cell parameters are computed once (for least-squares fitting of a free parameter)."""

    def __init__(self, shape: tuple[int, int], cell: Cell, xy: np.ndarray):
        uv = cell.to_uv(xy)
        m, n = shape[0] - 1, shape[1] - 1
        self.m_t = cell.M
        self.bu = [bernstein.bernstein(k, uv[:, 0]) for k in (m, max(m - 1, 0))]
        self.bv = [bernstein.bernstein(k, uv[:, 1]) for k in (n, max(n - 1, 0))]

    def __call__(self, b: np.ndarray) -> np.ndarray:
        g = np.einsum("in,in->n", self.bu[0], b @ self.bv[0])
        gu = np.einsum("in,in->n", self.bu[1], bernstein.diff_u(b) @ self.bv[0])
        gv = np.einsum("in,in->n", self.bu[0], bernstein.diff_v(b) @ self.bv[1])
        grad = np.stack([gu, gv], axis=-1) @ self.m_t
        return np.abs(g) / np.linalg.norm(grad, axis=-1)


def subdivision_points(b: np.ndarray, depth: int, triangle: bool) -> np.ndarray:
    """Points (N, 2) in uv of G = 0 by recursive subdivision (L332): split the net at 1/2 in u and v
    by de Casteljau, drop sub-squares whose coefficients all share a sign (convex hull property),
    and at the leaves take the bilinear crossings of the corner values (marching squares). Sorted by
    u + v, which orders them along the piece."""
    pts = []
    stack = [(np.asarray(b, float), 0.0, 0.0, 1.0, 0)]
    while stack:
        c, u0, v0, size, d = stack.pop()
        if np.all(c > 0) or np.all(c < 0):
            continue
        if triangle and u0 > v0 + size:
            continue
        if d == depth:
            g = {(0, 0): c[0, 0], (1, 0): c[-1, 0], (0, 1): c[0, -1], (1, 1): c[-1, -1]}
            for a, z in (((0, 0), (1, 0)), ((0, 1), (1, 1)), ((0, 0), (0, 1)), ((1, 0), (1, 1))):
                ga, gz = g[a], g[z]
                if ga == 0 or ga * gz < 0:
                    s = 0.0 if ga == 0 else ga / (ga - gz)
                    du, dv = a[0] + s * (z[0] - a[0]), a[1] + s * (z[1] - a[1])
                    pts.append((u0 + size * du, v0 + size * dv))
            continue
        half = size / 2
        left, right = bernstein.halve(c, 0)
        for cu, uu in ((left, u0), (right, u0 + half)):
            low, high = bernstein.halve(cu, 1)
            stack.append((low, uu, v0, half, d + 1))
            stack.append((high, uu, v0 + half, half, d + 1))
    p = np.array(sorted(set(pts), key=lambda q: q[0] + q[1])).reshape(-1, 2)
    if triangle:
        p = p[p[:, 0] <= p[:, 1] + 1e-12]
    return p
