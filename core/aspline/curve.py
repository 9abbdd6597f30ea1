"""A-spline pieces behind the curve protocol of core.geometry.

Where min(m, n) = 1 (Thms 4.1, 4.2, 5.1, 5.2) the piece is exactly a rational Bezier curve (conic or
rational cubic, core.aspline.rational) and is returned as a ``RationalBezier``. The bidegree (2,2)
pieces (Thms 4.3, 4.4) have no rational parametrisation; ``ImplicitArc`` implements the protocol on
the implicit form: points by one root per anti-diagonal (core.aspline.implicit), derivatives by implicit
differentiation, curvature from the gradient and Hessian, drawing by the paper's recursive subdivision
(L332), and conversion to cubics by Hermite interpolation of the parametrisation with the error measured.
"""

from __future__ import annotations

import numpy as np

from core.aspline import bernstein, implicit
from core.aspline.families import Piece
from core.aspline.rational import rational_form
from core.geometry import Bezier, RationalBezier
from core.geometry.bernstein import parameters

# Depths of the subdivision display tried by ImplicitArc.flatten before giving up.
MAX_DEPTH = 14


def curve_of(piece: Piece):
    """The protocol curve of a piece: a RationalBezier when min(m, n) = 1, else an ImplicitArc."""
    if min(piece.b.shape) == 2:
        points, weights = rational_form(piece.b, piece.cell)
        return RationalBezier(points, weights).standard_form()
    return ImplicitArc(piece)


class ImplicitArc:
    """The part tau in [t0, t1] of a (2,2) piece, reparametrised to t in [0, 1]."""

    __slots__ = ("piece", "t0", "t1")

    def __init__(self, piece: Piece, t0: float = 0.0, t1: float = 1.0):
        if not 0.0 <= t0 < t1 <= 1.0:
            raise ValueError(f"need 0 <= t0 < t1 <= 1, got {t0}, {t1}")
        self.piece, self.t0, self.t1 = piece, float(t0), float(t1)

    def __repr__(self) -> str:
        return f"ImplicitArc(Thm {self.piece.family}, {self.piece.value:.6g}, [{self.t0:.6g}, {self.t1:.6g}])"

    # --- evaluation ---------------------------------------------------------------------------------
    def _tau(self, t: np.ndarray) -> np.ndarray:
        return self.t0 + t * (self.t1 - self.t0)

    def _uv(self, t: np.ndarray) -> np.ndarray:
        return implicit.solve(self.piece.b, self._tau(t), self.piece.triangle)

    @property
    def start(self) -> np.ndarray:
        return self.point(0.0)

    @property
    def end(self) -> np.ndarray:
        return self.point(1.0)

    def point(self, t):
        arr, scalar = parameters(t)
        uv = self._uv(arr)
        xy = self.piece.cell.to_xy(uv[:, 0], uv[:, 1])
        return xy[0] if scalar else xy

    def derivative(self, t, order: int = 1):
        """d/dt (order 1) or d2/dt2 (order 2), from G_u u' + G_v v' = 0 with u + v = 2 tau."""
        if order not in (1, 2):
            raise ValueError("ImplicitArc has derivatives of order 1 and 2")
        arr, scalar = parameters(t)
        b, uv = self.piece.b, self._uv(arr)
        vel = implicit.velocity(b, uv)
        if order == 1:
            d = vel
        else:
            gu, gv = bernstein.gradient(b, uv[:, 0], uv[:, 1])
            h = bernstein.hessian(b, uv[:, 0], uv[:, 1])
            q = np.einsum("ni,ijn,nj->n", vel, h, vel)
            acc = q / (gv - gu)
            d = np.stack([acc, -acc], axis=-1)
        d = d @ self.piece.cell.A.T * (self.t1 - self.t0) ** order
        return d[0] if scalar else d

    def curvature(self, t):
        """Signed curvature (> 0 turns left), from the implicit form."""
        arr, scalar = parameters(t)
        uv = self._uv(arr)
        k = implicit.curvature_vector(self.piece.b, self.piece.cell, uv)
        d = self.derivative(arr)
        n = np.stack([-d[:, 1], d[:, 0]], axis=-1) / np.linalg.norm(d, axis=-1, keepdims=True)
        kappa = np.einsum("ni,ni->n", k, n)
        return float(kappa[0]) if scalar else kappa

    # --- geometry -----------------------------------------------------------------------------------
    def split(self, t: float):
        if not 0.0 < t < 1.0:
            raise ValueError(f"split parameter must lie in (0, 1), got {t}")
        mid = float(self._tau(np.asarray(t)))
        return ImplicitArc(self.piece, self.t0, mid), ImplicitArc(self.piece, mid, self.t1)

    def _roots(self, f, samples: int = 257) -> np.ndarray:
        """Parameters where the sampled function f(t) (N,) changes sign, refined by bisection."""
        t = np.linspace(0.0, 1.0, samples)
        v = f(t)
        idx = np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]
        lo, hi = t[idx], t[idx + 1]
        s_lo = np.sign(v[idx])
        for _ in range(50):
            if not len(lo):
                break
            mid = 0.5 * (lo + hi)
            same = np.sign(f(mid)) == s_lo
            lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
        return 0.5 * (lo + hi)

    def extrema(self) -> np.ndarray:
        """Parameters in (0, 1) where x' or y' vanishes."""
        roots = [self._roots(lambda t, k=k: self.derivative(t)[:, k]) for k in (0, 1)]
        return np.sort(np.concatenate(roots))

    def bounds(self) -> tuple[float, float, float, float]:
        p = self.point(np.concatenate([[0.0, 1.0], self.extrema()]))
        return float(p[:, 0].min()), float(p[:, 1].min()), float(p[:, 0].max()), float(p[:, 1].max())

    def nearest(self, p) -> tuple[float, float]:
        """(t, distance) of the arc point nearest p: best of 129 samples, then Newton's method on
        (x(t) - p) . x'(t) = 0 kept inside the neighbouring samples."""
        p = np.asarray(p, float)
        if p.shape != (2,):
            raise ValueError(f"nearest() takes one point (x, y), got shape {p.shape}")
        grid = np.linspace(0.0, 1.0, 129)
        i = int(np.argmin(np.hypot(*(self.point(grid) - p).T)))
        lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
        t = grid[i]
        for _ in range(20):
            r, d1, d2 = self.point(t) - p, self.derivative(t), self.derivative(t, 2)
            slope = d1 @ d1 + r @ d2
            step = t - (r @ d1) / slope if slope > 0 else 0.5 * (lo + hi)
            step = float(np.clip(step, lo, hi))
            if abs(step - t) < 1e-14:
                break
            t = step
        return float(t), float(np.hypot(*(self.point(t) - p)))

    # --- conversion ---------------------------------------------------------------------------------
    def flatten(self, tolerance: float) -> np.ndarray:
        """Polyline by the subdivision display (L332), one level deeper until its vertices and chord
        midpoints are within ``tolerance`` of the curve (first-order distance)."""
        if not tolerance > 0:
            raise ValueError(f"tolerance must be positive, got {tolerance}")
        b, cell = self.piece.b, self.piece.cell
        for depth in range(3, MAX_DEPTH + 1):
            uv = implicit.subdivision_points(b, depth, self.piece.triangle)
            tau = uv.sum(axis=1) / 2
            inside = uv[(tau > self.t0) & (tau < self.t1)]
            xy = np.vstack([self.start, cell.to_xy(inside[:, 0], inside[:, 1]), self.end])
            mids = 0.5 * (xy[1:] + xy[:-1])
            if max(implicit.distance(b, cell, xy).max(), implicit.distance(b, cell, mids).max()) <= tolerance:
                return xy
        raise ValueError(f"tolerance {tolerance} is too small for subdivision to depth {MAX_DEPTH}")

    def _hermite(self, a: float, z: float) -> np.ndarray:
        """Cubic control points matching position and derivative at t = a and t = z."""
        p = self.point(np.array([a, z]))
        d = self.derivative(np.array([a, z])) * (z - a) / 3
        return np.array([p[0], p[0] + d[0], p[1] - d[1], p[1]])

    def to_cubics(self, max_error: float) -> tuple[list[np.ndarray], float]:
        """Cubic Beziers within ``max_error``: Hermite pieces, halved until the parametric distance on
        17 samples per piece (an upper bound of the geometric one at those samples) is small enough."""
        if not max_error > 0:
            raise ValueError(f"max_error must be positive, got {max_error}")
        out, worst = [], 0.0
        stack = [(0.0, 1.0)]
        s = np.linspace(0.0, 1.0, 17)
        while stack:
            a, z = stack.pop()
            cubic = self._hermite(a, z)
            err = float(np.hypot(*(Bezier(cubic).point(s) - self.point(a + s * (z - a))).T).max())
            if err > max_error and z - a > 1e-6:
                mid = 0.5 * (a + z)
                stack += [(mid, z), (a, mid)]
                continue
            out.append(cubic)
            worst = max(worst, err)
        return out, worst

    def to_quadratics(self, max_error: float) -> tuple[list[np.ndarray], float]:
        """Quadratic Beziers: cubics at max_error/2, each converted by core.geometry; the errors add."""
        cubics, err = self.to_cubics(max_error / 2)
        out, worst = [], 0.0
        for c in cubics:
            quads, e = Bezier(c).to_quadratics(max_error / 2)
            out += quads
            worst = max(worst, e)
        return out, err + worst
