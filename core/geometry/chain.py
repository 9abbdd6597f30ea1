"""Joined curves behind the curve protocol (``CurveChain``), and TrueType quadratic splines.

A TrueType contour may put several off-curve points between two on-curve ones; between consecutive
off-curve points an on-curve point is implied at their midpoint (OpenType 'glyf' table), so the run is a
chain of quadratic Béziers and no single Bézier curve. ``quadratic_spline`` builds that chain.

A chain delegates everything to its pieces: piece i covers the parameters [breaks[i], breaks[i+1]]
(uniform for a new chain), mapped affinely onto its own [0, 1]. Splitting keeps the breaks, so the
halves of ``split(t)`` are exactly the chain over [0, t] and [t, 1]. The batched conversions (flatten,
to_cubics, to_quadratics) work on the pieces, so a chain of quadratics converts to quadratics exactly.
"""

from __future__ import annotations

import numpy as np

from core.geometry import bernstein
from core.geometry.curves import BatchConverted, Bezier

# Largest gap between one piece's end and the next one's start, relative to the coordinates' size.
JOIN_TOLERANCE = 1e-9


class CurveChain(BatchConverted):
    """Curves joined end to start, one curve of parameter t in [0, 1]. Converted piece by piece: the
    pieces' polylines joined, their cubics or quadratics in order with the largest error (a quadratic
    piece is itself, error 0)."""

    __slots__ = ("breaks", "curves")

    def __init__(self, curves, breaks=None):
        curves = tuple(curves)
        if not curves:
            raise ValueError("a curve chain needs at least one curve")
        k = len(curves)
        b = np.linspace(0.0, 1.0, k + 1) if breaks is None else np.array(breaks, dtype=float)
        if b.shape != (k + 1,) or b[0] != 0.0 or b[-1] != 1.0 or not np.all(np.diff(b) > 0):
            raise ValueError(f"breaks must rise strictly from 0 to 1 in {k + 1} values, got {b.tolist()}")
        if k > 1:
            ends = np.array([c.end for c in curves[:-1]])
            starts = np.array([c.start for c in curves[1:]])
            gaps = np.hypot(*(starts - ends).T)
            scale = max(float(np.abs(ends).max()), float(np.abs(starts).max()), 1.0)
            if np.any(gaps > JOIN_TOLERANCE * scale):
                i = int(np.argmax(gaps))
                raise ValueError(f"curve {i + 1} does not start where curve {i} ends (gap {gaps[i]:.3g})")
        b.setflags(write=False)
        self.curves, self.breaks = curves, b

    def __repr__(self) -> str:
        return f"CurveChain({list(self.curves)!r})"

    @property
    def start(self) -> np.ndarray:
        return self.curves[0].start

    @property
    def end(self) -> np.ndarray:
        return self.curves[-1].end

    # --- evaluation -------------------------------------------------------------------------------
    def _global(self, i: int, u):
        """Chain parameter of piece i's parameter u."""
        return self.breaks[i] + u * (self.breaks[i + 1] - self.breaks[i])

    def _locate(self, t) -> tuple[np.ndarray, np.ndarray, bool]:
        """Piece index and piece parameter of each t (a break belongs to the piece it starts)."""
        arr, scalar = bernstein.parameters(t)
        b = self.breaks
        i = np.clip(np.searchsorted(b, arr, side="right") - 1, 0, len(self.curves) - 1)
        u = np.clip((arr - b[i]) / (b[i + 1] - b[i]), 0.0, 1.0)
        return i, u, scalar

    def piece_at(self, t: float) -> tuple[int, float]:
        """(index of the piece, its parameter) at the chain's parameter t."""
        (i,), (u,), _ = self._locate(float(t))
        return int(i), float(u)

    def _each(self, t, evaluate):
        """evaluate(piece index, piece parameters) gathered over the pieces the t fall on."""
        i, u, scalar = self._locate(t)
        if not len(i):
            return np.asarray(evaluate(0, u))
        out = None
        for j in np.unique(i):
            mask = i == j
            values = np.asarray(evaluate(int(j), u[mask]))
            if out is None:
                out = np.empty((len(i),) + values.shape[1:])
            out[mask] = values
        return out[0] if scalar else out

    def point(self, t):
        return self._each(t, lambda j, u: self.curves[j].point(u))

    def derivative(self, t, order: int = 1):
        """The order-th derivative with respect to the chain's t (piece derivatives over piece widths)."""
        if order < 1:
            raise ValueError("derivative order must be >= 1")
        widths = np.diff(self.breaks)
        return self._each(t, lambda j, u: self.curves[j].derivative(u, order) / widths[j] ** order)

    def curvature(self, t):
        """Signed curvature (> 0 turns left); it does not depend on the parametrisation."""
        value = self._each(t, lambda j, u: self.curves[j].curvature(u))
        return float(value) if np.ndim(value) == 0 else value

    # --- geometry ---------------------------------------------------------------------------------
    def split(self, t: float) -> tuple[CurveChain, CurveChain]:
        """The chain over [0, t] and over [t, 1]; only the piece t falls inside is split."""
        t = float(t)
        if not 0.0 < t < 1.0:
            raise ValueError(f"split parameter must be inside (0, 1), got {t}")
        i, u = self.piece_at(t)
        b, curves = self.breaks, self.curves
        if u == 0.0:
            left, right = curves[:i], curves[i:]
            left_breaks, right_breaks = b[: i + 1], b[i:]
        else:
            a, c = curves[i].split(u)
            left, right = (*curves[:i], a), (c, *curves[i + 1 :])
            left_breaks, right_breaks = np.append(b[: i + 1], t), np.insert(b[i + 1 :], 0, t)
        left_breaks = left_breaks / t
        right_breaks = (right_breaks - t) / (1.0 - t)
        left_breaks[-1], right_breaks[0] = 1.0, 0.0
        return CurveChain(left, left_breaks), CurveChain(right, right_breaks)

    def bounds(self) -> tuple[float, float, float, float]:
        """Tight (xmin, ymin, xmax, ymax): the union of the pieces' bounds."""
        box = np.array([c.bounds() for c in self.curves])
        return float(box[:, 0].min()), float(box[:, 1].min()), float(box[:, 2].max()), float(box[:, 3].max())

    def extrema(self) -> np.ndarray:
        """Sorted t where x'(t) = 0 or y'(t) = 0 inside a piece."""
        found = [self._global(j, c.extrema()) for j, c in enumerate(self.curves)]
        return np.sort(np.concatenate(found))

    def nearest(self, p) -> tuple[float, float]:
        """(t, distance) of the chain point closest to p: the best of the pieces' nearest points."""
        found = [c.nearest(p) for c in self.curves]
        j = min(range(len(found)), key=lambda k: found[k][1])
        return float(self._global(j, found[j][0])), found[j][1]


def pieces_of(curve) -> list:
    """The curves a chain is made of (nested chains opened too); any other curve is its own piece."""
    if isinstance(curve, CurveChain):
        return [p for c in curve.curves for p in pieces_of(c)]
    return [curve]


def quadratic_pieces(points) -> np.ndarray:
    """Control points (k, 3, 2) of the quadratic Béziers of a TrueType run [on, off_1..off_k, on]."""
    pts = np.asarray(points, dtype=float)
    off = pts[1:-1]
    on = np.vstack([pts[:1], (off[:-1] + off[1:]) / 2, pts[-1:]])
    return np.stack([on[:-1], off, on[1:]], axis=1)


def quadratic_spline(start, offcurves, end) -> CurveChain:
    """The TrueType quadratic run from ``start`` through off-curve points to ``end``: one quadratic
    Bézier per off-curve point, joined at the implied on-curve midpoints."""
    offs = np.asarray(offcurves, dtype=float)
    if offs.ndim != 2 or offs.shape[1] != 2 or len(offs) < 1:
        raise ValueError(f"a quadratic spline needs off-curve points of shape (k >= 1, 2), got {offs.shape}")
    points = np.vstack([np.asarray(start, dtype=float), offs, np.asarray(end, dtype=float)])
    return CurveChain([Bezier(p) for p in quadratic_pieces(points)])
