"""The rational cubic Hermite segment with two shape parameters, Sarfraz (3.1)/(3.4).

Segment i runs from F_i to F_{i+1} over a knot interval of length h_i with end derivatives D_i, D_{i+1}
and shape parameters v_i, w_i. In Bézier form (digest §2.1-2.2) its control points are

    F_i,  V_i = F_i + h_i D_i / v_i,  W_i = F_{i+1} - h_i D_{i+1} / w_i,  F_{i+1}

with standard weights (1, v_i/3, w_i/3, 1) (the book's basis omits the binomial 3s). v = w = 3 is the
ordinary cubic Hermite segment (1.23); growing v, w pull the segment to its chord (3.12), (3.25).
"""

from __future__ import annotations

import numpy as np


def hermite_controls(
    f0: np.ndarray,
    f1: np.ndarray,
    d0: np.ndarray,
    d1: np.ndarray,
    h: np.ndarray,
    v: np.ndarray,
    w: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Control points (m, 4, 2) and weights (m, 4) of m segments at once, (3.4)."""
    h = np.asarray(h, float)[:, None]
    v = np.asarray(v, float)
    w = np.asarray(w, float)
    points = np.stack([f0, f0 + h * d0 / v[:, None], f1 - h * d1 / w[:, None], f1], axis=1)
    ones = np.ones_like(v)
    weights = np.stack([ones, v / 3.0, w / 3.0, ones], axis=1)
    return points, weights


def second_derivatives(
    f0: np.ndarray, f1: np.ndarray, d0: np.ndarray, d1: np.ndarray, h: float, v: float, w: float
) -> tuple[np.ndarray, np.ndarray]:
    """p''(t_i+) and p''(t_{i+1}-) of one segment, corrected Sarfraz (3.26) (divided by h, Delta not nabla).

    p''(t_i+) = 2[w Delta - D_{i+1} + (1 - v) D_i]/h,  p''(t_{i+1}-) = 2[-v Delta + (w - 1) D_{i+1} + D_i]/h.
    """
    delta = (f1 - f0) / h
    start = 2.0 * (w * delta - d1 + (1.0 - v) * d0) / h
    end = 2.0 * (-v * delta + (w - 1.0) * d1 + d0) / h
    return start, end
