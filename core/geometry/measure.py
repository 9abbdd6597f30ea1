"""Measurements between and along curves: symmetric Hausdorff distance and arc length."""

import numpy as np
from numpy.polynomial.legendre import leggauss

from core.geometry import bernstein


def hausdorff(a, b, samples: int = 512) -> float:
    """Symmetric Hausdorff distance between two curves from ``samples`` points of each.

    Each sample's distance to the other curve is a Newton-refined foot point (``foot_points``), so the
    result is exact at the samples and approaches the true distance as ``samples`` grows.
    """
    if samples < 2:
        raise ValueError("need at least 2 samples per curve")
    t = np.linspace(0.0, 1.0, samples)
    _, d_ab = b.foot_points(a.point(t))
    _, d_ba = a.foot_points(b.point(t))
    return float(max(d_ab.max(), d_ba.max()))


def arc_length(curve, pieces: int = 16) -> float:
    """Length of the curve, s = integral |x'(t)| dt (Farin (11.3)), by 8-point Gauss-Legendre on pieces.

    The pieces are doubled until two estimates agree to 1e-12 relative (at most 4096 pieces).
    """
    nodes, weights = leggauss(8)
    previous = None
    while True:
        edges = np.linspace(0.0, 1.0, pieces + 1)
        half = (edges[1:] - edges[:-1])[:, None] / 2
        t = ((edges[:-1, None] + edges[1:, None]) / 2 + half * nodes).ravel()
        _, d1 = bernstein.evaluate(curve.homogeneous, t, 1)
        length = float((np.hypot(d1[:, 0], d1[:, 1]).reshape(pieces, 8) * weights * half).sum())
        if previous is not None and abs(length - previous) <= 1e-12 * max(length, 1e-300):
            return length
        if pieces >= 4096:
            return length
        previous, pieces = length, pieces * 2
