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


def bezier_points(ctrl: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of the Bezier curve with control points ``ctrl`` (k, 2) at parameters ``t`` (Bernstein form)."""
    degree = len(ctrl) - 1
    k = np.arange(degree + 1)
    coeff = np.array([math.comb(degree, i) for i in k], float)
    return (coeff * t[:, None] ** k * (1 - t[:, None]) ** (degree - k)) @ ctrl


def polyline(ctrl: np.ndarray, spacing: float) -> np.ndarray:
    """The segment as a polyline with vertices at most about ``spacing`` apart along the curve."""
    length = float(np.linalg.norm(np.diff(ctrl, axis=0), axis=1).sum())
    n = max(2, math.ceil(length / spacing) + 1)
    return bezier_points(ctrl, np.linspace(0.0, 1.0, n))
