"""The curve protocol and its three kinds: Line, Bezier (any degree) and RationalBezier (any degree).

All three store homogeneous control points and share one implementation (``BernsteinCurve``); they differ
in what they promise (a Line is straight, a Bezier has unit weights) and in the exact conversions they
allow. A conic is a RationalBezier of degree 2 (Farin §13.2 (13.5)).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
from numpy.polynomial import polynomial as npoly

from core.geometry import bernstein


@runtime_checkable
class Curve(Protocol):
    """What every segment offers the canvas, the fitter and the exporter (see ARCHITECTURE.md)."""

    @property
    def start(self) -> np.ndarray: ...

    @property
    def end(self) -> np.ndarray: ...

    def point(self, t): ...

    def derivative(self, t, order: int = 1): ...

    def curvature(self, t): ...

    def split(self, t: float) -> tuple[Curve, Curve]: ...

    def bounds(self) -> tuple[float, float, float, float]: ...

    def extrema(self) -> np.ndarray: ...

    def nearest(self, p) -> tuple[float, float]: ...

    def flatten(self, tolerance: float) -> np.ndarray: ...

    def to_cubics(self, max_error: float) -> tuple[list[np.ndarray], float]: ...

    def to_quadratics(self, max_error: float) -> tuple[list[np.ndarray], float]: ...


class BatchConverted:
    """flatten / to_cubics / to_quadratics of one curve through the batched functions, which handle every
    kind (and open chains into their pieces)."""

    __slots__ = ()

    def flatten(self, tolerance: float) -> np.ndarray:
        """Polyline (N, 2) within ``tolerance`` of the curve, guaranteed by a derivative bound."""
        from core.geometry.flatten import flatten_curves

        return flatten_curves([self], tolerance)[0]

    def to_cubics(self, max_error: float) -> tuple[list[np.ndarray], float]:
        """Fewest cubic Béziers within ``max_error`` (measured geometric distance) and that distance."""
        from core.geometry.convert import curves_to_cubics

        return curves_to_cubics([self], max_error)[0]

    def to_quadratics(self, max_error: float) -> tuple[list[np.ndarray], float]:
        """Fewest quadratic Béziers within ``max_error`` (measured geometric distance) and that distance."""
        from core.geometry.convert import curves_to_quadratics

        return curves_to_quadratics([self], max_error)[0]


class BernsteinCurve(BatchConverted):
    """Shared code of the three kinds: a (rational) Bézier curve on homogeneous control points."""

    __slots__ = ("_h",)

    def __init__(self, h: np.ndarray):
        self._h = h
        self._h.setflags(write=False)

    @classmethod
    def _from_homogeneous(cls, h: np.ndarray) -> BernsteinCurve:
        curve = cls.__new__(cls)
        BernsteinCurve.__init__(curve, h)
        return curve

    # --- data -------------------------------------------------------------------------------------
    @property
    def homogeneous(self) -> np.ndarray:
        """The (n+1, 3) array of [w x, w y, w]."""
        return self._h

    @property
    def points(self) -> np.ndarray:
        return self._h[:, :2] / self._h[:, 2:]

    @property
    def weights(self) -> np.ndarray:
        return self._h[:, 2].copy()

    @property
    def degree(self) -> int:
        return len(self._h) - 1

    @property
    def start(self) -> np.ndarray:
        return self._h[0, :2] / self._h[0, 2]

    @property
    def end(self) -> np.ndarray:
        return self._h[-1, :2] / self._h[-1, 2]

    @property
    def is_polynomial(self) -> bool:
        """True when all weights are equal, i.e. the curve is a polynomial Bézier curve."""
        w = self._h[:, 2]
        return bool(np.ptp(w) <= 1e-14 * w.max())

    def scale(self) -> float:
        """Size of the control polygon (at least 1e-300), used to make tolerances relative."""
        pts = self.points
        return max(float(np.max(np.abs(pts - pts[0]))), 1e-300)

    def __repr__(self) -> str:
        pts = np.round(self.points, 6).tolist()
        if isinstance(self, RationalBezier):
            return f"{type(self).__name__}({pts}, {np.round(self.weights, 9).tolist()})"
        return f"{type(self).__name__}({pts})"

    def __eq__(self, other) -> bool:
        return type(self) is type(other) and np.array_equal(self._h, other._h)

    def __hash__(self) -> int:
        return hash((type(self), self._h.tobytes()))

    # --- evaluation -------------------------------------------------------------------------------
    def _evaluate(self, t, order: int) -> tuple[list, bool]:
        arr, scalar = bernstein.parameters(t)
        return bernstein.evaluate(self._h, arr, order), scalar

    def point(self, t):
        """Point(s) at t: (2,) for a scalar t, (N, 2) for an array (rational de Casteljau, Farin (14.2))."""
        (x,), scalar = self._evaluate(t, 0)
        return x[0] if scalar else x

    def derivative(self, t, order: int = 1):
        """The order-th derivative with respect to t (Farin (4.20); rational: digest D§11.2)."""
        if order < 1:
            raise ValueError("derivative order must be >= 1")
        values, scalar = self._evaluate(t, order)
        d = values[order]
        return d[0] if scalar else d

    def curvature(self, t):
        """Signed curvature det(x', x'')/|x'|^3 (Farin (11.7), 2D sign per Remark 9); > 0 turns left.

        Where the speed vanishes (coincident control points at an end, a cusp) the value is taken a
        hair (1e-6) inside the curve, so it stays finite: large near a cusp, 0 for a point-like curve.
        """
        arr, scalar = bernstein.parameters(t)
        kappa = self._curvature(arr)
        return float(kappa[0]) if scalar else kappa

    def _curvature(self, t: np.ndarray) -> np.ndarray:
        _, d1, d2 = bernstein.evaluate(self._h, t, 2)
        speed = np.hypot(d1[:, 0], d1[:, 1])
        tiny = speed <= 1e-12 * self.scale()
        if np.any(tiny):
            nudged = np.where(t[tiny] < 0.5, t[tiny] + 1e-6, t[tiny] - 1e-6)
            _, e1, e2 = bernstein.evaluate(self._h, nudged, 2)
            d1[tiny], d2[tiny] = e1, e2
            speed[tiny] = np.hypot(e1[:, 0], e1[:, 1])
        cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            kappa = cross / speed**3
        return np.where(speed > 1e-12 * self.scale(), kappa, 0.0)

    # --- subdivision ------------------------------------------------------------------------------
    def split(self, t: float) -> tuple[BernsteinCurve, BernsteinCurve]:
        """Two curves of the same kind over [0, t] and [t, 1] (de Casteljau, Farin §4.6; weights: D§10.3)."""
        t = float(t)
        if not 0.0 < t < 1.0:
            raise ValueError(f"split parameter must be inside (0, 1), got {t}")
        left, right = bernstein.subdivide(self._h, t)
        return self._from_homogeneous(left), self._from_homogeneous(right)

    def segment(self, t0: float, t1: float) -> BernsteinCurve:
        """The piece of the curve over [t0, t1], as a curve of the same kind reparametrised to [0, 1]."""
        if not 0.0 <= t0 < t1 <= 1.0:
            raise ValueError(f"need 0 <= t0 < t1 <= 1, got {t0}, {t1}")
        h = self._h
        if t1 < 1.0:
            h, _ = bernstein.subdivide(h, t1)
        if t0 > 0.0:
            _, h = bernstein.subdivide(h, t0 / t1)
        return self._from_homogeneous(h)

    def reversed(self) -> BernsteinCurve:
        """The same curve traced from end to start (Farin (4.11))."""
        return self._from_homogeneous(self._h[::-1].copy())

    # --- extrema and bounds -----------------------------------------------------------------------
    def extrema(self) -> np.ndarray:
        """Sorted t in (0, 1) where x'(t) = 0 or y'(t) = 0.

        The numerator of x' = (P'W - PW')/W^2 is a polynomial (degree 2n-2, or n-1 when polynomial);
        its real roots are found in the power basis of the normalised curve and polished by Newton.
        """
        n = self.degree
        pts = (self.points - self.points[0]) / self.scale()
        w = self._h[:, 2] / self._h[:, 2].max()
        m = bernstein.power_matrix(n)
        wp = m @ w
        roots = []
        for c in range(2):
            p = m @ (pts[:, c] * w)
            num = npoly.polysub(npoly.polymul(npoly.polyder(p), wp), npoly.polymul(p, npoly.polyder(wp)))
            num = npoly.polytrim(num, tol=1e-13 * max(float(np.max(np.abs(num))), 1e-300))
            if len(num) < 2 or not np.any(num[1:]):
                continue
            r = npoly.polyroots(num)
            r = r.real[np.abs(r.imag) <= 1e-7]
            dnum = npoly.polyder(num)
            for _ in range(2):
                slope = npoly.polyval(r, dnum)
                ok = slope != 0
                r[ok] -= npoly.polyval(r[ok], num) / slope[ok]
            roots.append(r[(r > 1e-12) & (r < 1 - 1e-12)])
        if not roots:
            return np.empty(0)
        return np.unique(np.concatenate(roots))

    def bounds(self) -> tuple[float, float, float, float]:
        """Tight (xmin, ymin, xmax, ymax): the end points and the points at the extrema."""
        t = np.concatenate([[0.0, 1.0], self.extrema()])
        pts = self.point(t)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    # --- distance ---------------------------------------------------------------------------------
    def foot_points(self, points, samples: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """For each point (Q, 2): the parameter of the nearest curve point and the distance to it.

        The distances to ``samples`` curve points (default 24n + 9) have local minima; from the best three,
        safeguarded Newton steps on (x(t) - p)·x'(t) = 0 within the neighbouring samples find the true
        minima, and the least wins. The result is never worse than the best sample (end points included).
        """
        q = np.atleast_2d(np.asarray(points, dtype=float))
        if q.ndim != 2 or q.shape[1] != 2 or not np.all(np.isfinite(q)):
            raise ValueError("query points must be finite with shape (Q, 2)")
        grid = np.linspace(0.0, 1.0, samples or 24 * self.degree + 9)
        on = self.point(grid)
        d2 = ((q[:, None, :] - on[None, :, :]) ** 2).sum(axis=2)
        padded = np.pad(d2, ((0, 0), (1, 1)), constant_values=np.inf)
        local = np.where((d2 < padded[:, :-2]) & (d2 <= padded[:, 2:]), d2, np.inf)
        local[np.arange(len(q)), np.argmin(d2, axis=1)] = -1.0  # the best sample always competes
        k = min(3, len(grid))
        j = np.argpartition(local, k - 1, axis=1)[:, :k]
        valid = np.isfinite(local[np.arange(len(q))[:, None], j])
        t = grid[j]
        lo, hi = grid[np.maximum(j - 1, 0)], grid[np.minimum(j + 1, len(grid) - 1)]
        target = np.broadcast_to(q[:, None, :], j.shape + (2,))
        for _ in range(14):
            # safeguarded Newton on g = (x - p)·x' inside the bracket around the sample (rtsafe)
            x, d1, dd = bernstein.evaluate(self._h, t, 2)
            r = x - target
            g = (r * d1).sum(axis=2)
            h = (d1 * d1).sum(axis=2) + (r * dd).sum(axis=2)
            lo, hi = np.where(g < 0, t, lo), np.where(g > 0, t, hi)
            newton = t - g / np.where(h > 0, h, 1.0)
            inside = (h > 0) & (newton >= lo) & (newton <= hi)
            t = np.where(inside, newton, (lo + hi) / 2)
        (x,) = bernstein.evaluate(self._h, t, 0)
        dist = np.where(valid, np.hypot(*(x - target).transpose(2, 0, 1)), np.inf)
        sample = np.sqrt(d2[np.arange(len(q))[:, None], j])
        t = np.where(dist < sample, t, grid[j])
        dist = np.minimum(dist, np.where(valid, sample, np.inf))
        pick = np.argmin(dist, axis=1)
        rows = np.arange(len(q))
        return t[rows, pick], dist[rows, pick]

    def nearest(self, p) -> tuple[float, float]:
        """(t, distance) of the curve point closest to p."""
        p = np.asarray(p, dtype=float)
        if p.shape != (2,):
            raise ValueError(f"nearest() takes one point (x, y), got shape {p.shape}")
        t, d = self.foot_points(p[None])
        return float(t[0]), float(d[0])


class Line(BernsteinCurve):
    """Straight segment from p0 to p1 (a degree-1 Bézier)."""

    __slots__ = ()

    def __init__(self, p0, p1):
        super().__init__(bernstein.homogeneous([p0, p1]))

    def extrema(self) -> np.ndarray:
        return np.empty(0)

    def elevate(self) -> Bezier:
        """The same segment as a quadratic Bézier."""
        return Bezier._from_homogeneous(bernstein.elevate(self._h))


class Bezier(BernsteinCurve):
    """Polynomial Bézier curve of any degree n >= 1 from its n+1 control points."""

    __slots__ = ()

    def __init__(self, points):
        super().__init__(bernstein.homogeneous(points))

    def elevate(self) -> Bezier:
        """The same curve with one degree more (Farin (5.1))."""
        return Bezier._from_homogeneous(bernstein.elevate(self._h))


class RationalBezier(BernsteinCurve):
    """Rational Bézier curve of any degree n >= 1: control points and positive weights (Farin (14.1)).

    A conic is degree 2; a circular arc of sweep theta has weights (1, cos(theta/2), 1) (Farin §13.7).
    """

    __slots__ = ()

    def __init__(self, points, weights):
        super().__init__(bernstein.homogeneous(points, weights))

    def elevate(self) -> RationalBezier:
        """The same curve with one degree more: (5.1) on homogeneous points (digest D§11.2, T26)."""
        return RationalBezier._from_homogeneous(bernstein.elevate(self._h))

    def standard_form(self) -> RationalBezier:
        """The same curve with end weights 1: w_i <- rho^(n-i) w_i, rho = (w_n/w_0)^(1/n) (D§11.2, T12).

        This reparametrises the curve (t changes), the shape stays the same.
        """
        w = self._h[:, 2]
        n = self.degree
        rho = (w[-1] / w[0]) ** (1.0 / n)
        new_w = rho ** (n - np.arange(n + 1)) * w
        new_w = new_w / new_w[-1]
        return RationalBezier(self.points, new_w)
