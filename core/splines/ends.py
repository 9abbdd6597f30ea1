"""Derivative and signed curvature at the two ends of a (rational) Bézier, straight from its control points.

The schemes need these before any curve object exists: a line, conic or hand-set cubic fixes the tangent
(and, at a g2 node, the curvature) that the neighbouring rational cubic run must meet. Farin (11.9):
kappa(0) = (n-1)/n * (w0 w2 / w1^2) * det(b1-b0, b2-b1) / |b1-b0|^3, mirrored at t = 1.
"""

from __future__ import annotations

import numpy as np


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def end_derivative(points: np.ndarray, weights: np.ndarray, at_end: bool) -> np.ndarray:
    """d/dt at t = 0 (or 1) of the Bézier on [0, 1]: n (w1/w0)(b1 - b0), or n (w_{n-1}/w_n)(b_n - b_{n-1})."""
    n = len(points) - 1
    if at_end:
        return n * weights[-2] / weights[-1] * (points[-1] - points[-2])
    return n * weights[1] / weights[0] * (points[1] - points[0])


def end_curvature(points: np.ndarray, weights: np.ndarray, at_end: bool) -> float:
    """Signed curvature (positive = turning left along the curve) at t = 0 (or 1), Farin (11.9).

    A line (degree 1) has curvature 0. A zero first leg has no defined curvature: ValueError.
    """
    n = len(points) - 1
    if n < 2:
        return 0.0
    if at_end:
        b0, b1, b2 = points[-1], points[-2], points[-3]
        w0, w1, w2 = weights[-1], weights[-2], weights[-3]
        turn = _cross(b1 - b2, b0 - b1)
    else:
        b0, b1, b2 = points[0], points[1], points[2]
        w0, w1, w2 = weights[0], weights[1], weights[2]
        turn = _cross(b1 - b0, b2 - b1)
    a = float(np.hypot(*(b1 - b0)))
    if a == 0.0:
        raise ValueError("curvature at a segment end with a zero-length handle is undefined")
    return float((n - 1) / n * (w0 * w2 / (w1 * w1)) * turn / a**3)
