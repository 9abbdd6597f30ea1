"""Outlines as Bezier control-point arrays, contour by contour, for measuring and checking them."""

from __future__ import annotations

import math

import numpy as np
from fontTools.pens.basePen import BasePen


class SegmentPen(BasePen):
    """Collects each contour drawn into it as a list of segments, each an array of control points.

    Lines have 2 points, quadratics 3, cubics 4 (BasePen splits TrueType splines and super-Beziers);
    a closed contour ends with its closing line when the last point is not the first. ``closed`` records
    which contours were closed. Components are decomposed through ``glyph_set``.
    """

    def __init__(self, glyph_set=None) -> None:
        super().__init__(glyph_set)
        self.contours: list[list[np.ndarray]] = []
        self.closed: list[bool] = []

    def _moveTo(self, pt) -> None:
        self._start = pt
        self.contours.append([])
        self.closed.append(False)

    def _add(self, *pts) -> None:
        self.contours[-1].append(np.array([self._getCurrentPoint(), *pts], float))

    def _lineTo(self, pt) -> None:
        self._add(pt)

    def _curveToOne(self, p1, p2, p3) -> None:
        self._add(p1, p2, p3)

    def _qCurveToOne(self, p1, p2) -> None:
        self._add(p1, p2)

    def _closePath(self) -> None:
        if self._getCurrentPoint() != self._start:
            self._add(self._start)
        self.closed[-1] = True

    @property
    def segments(self) -> list[np.ndarray]:
        return [s for contour in self.contours for s in contour]


def bernstein_basis(degree: int, t: np.ndarray) -> np.ndarray:
    """The Bernstein polynomials of ``degree`` at each t: shape (len(t), degree + 1)."""
    k = np.arange(degree + 1)
    coeff = np.array([math.comb(degree, i) for i in k], float)
    return coeff * t[:, None] ** k * (1 - t[:, None]) ** (degree - k)


def point_at(ctrl: np.ndarray, t: float) -> np.ndarray:
    """The point at t of the Bezier segment with control points ``ctrl``."""
    return bernstein_basis(len(ctrl) - 1, np.array([t]))[0] @ ctrl


def axis_extrema(ctrl: np.ndarray) -> list[float]:
    """Sorted t in (0, 1) where x' or y' of a quadratic or cubic segment vanishes, in closed form.

    (core.geometry's ``extrema`` serves any degree and rational curves; checking a whole font's
    polynomial segments wants the two-line formulas.)
    """
    d = np.diff(ctrl, axis=0)
    found = []
    for k in range(2):
        if len(d) == 2:
            den = d[0, k] - d[1, k]
            if den != 0:
                found.append(d[0, k] / den)
            continue
        a, b, c = d[0, k] - 2 * d[1, k] + d[2, k], 2 * (d[1, k] - d[0, k]), d[0, k]
        if abs(a) < 1e-12:
            if b != 0:
                found.append(-c / b)
            continue
        disc = b * b - 4 * a * c
        if disc >= 0:
            root = math.sqrt(disc)
            found += [(-b + root) / (2 * a), (-b - root) / (2 * a)]
    return sorted(float(t) for t in found if 0 < t < 1)


def sample_segments(segments: list[np.ndarray], spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Points along every segment, about ``spacing`` apart (both ends included), and each point's segment.

    Returns ``(points (N, 2), owner (N,))`` with each segment's points contiguous and in order of t;
    segments of one degree are evaluated together in Bernstein form.
    """
    if not segments:
        return np.empty((0, 2)), np.empty(0, int)
    points, owners = [], []
    for degree in sorted({len(s) - 1 for s in segments}):
        group = np.array([i for i, s in enumerate(segments) if len(s) == degree + 1])
        ctrl = np.stack([segments[i] for i in group])
        length = np.linalg.norm(np.diff(ctrl, axis=1), axis=2).sum(axis=1)
        n = np.maximum(2, np.ceil(length / spacing).astype(int) + 1)
        local = np.repeat(np.arange(len(group)), n)
        first = np.repeat(np.cumsum(n) - n, n)
        t = (np.arange(n.sum()) - first) / np.repeat(n - 1, n)
        points.append(np.einsum("mk,mkj->mj", bernstein_basis(degree, t), ctrl[local]))
        owners.append(group[local])
    owner = np.concatenate(owners)
    order = np.argsort(owner, kind="stable")
    return np.concatenate(points)[order], owner[order]
