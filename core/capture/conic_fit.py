"""Circle and conic-arc fits: a disc becomes four circular arcs, a span between two known tangents a conic.

A conic arc from P0 to P2 is the rational quadratic with apex A (where the end tangents meet) and weight w:
Q(t) = ((1-t)^2 P0 + 2 w t (1-t) A + t^2 P2) / ((1-t)^2 + 2 w t (1-t) + t^2). A circular arc of opening
angle theta has w = cos(theta / 2), so a quarter circle has w = sqrt(1/2).
"""

from __future__ import annotations

import numpy as np

from core.capture import _conic

SQRT_HALF = 0.5**0.5


def fit_circle(points: np.ndarray) -> tuple[np.ndarray, float, float] | None:
    """Least-squares circle (Kasa's algebraic fit, refined by Gauss-Newton): centre, radius, max deviation;
    None for fewer than 8 points, points not finite, or points no single circle fits (_conic.fit_circle)."""
    p = np.ascontiguousarray(points, float)
    out = np.empty(4)
    if not _conic.fit_circle(p, len(p), out):
        return None
    return out[:2], float(out[2]), float(out[3])


def circle_nodes(centre: np.ndarray, radius: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """(node, apex) of four quarter arcs at the circle's extrema, counter-clockwise on screen (y down).

    Ink on the left of travel in the image frame: bottom -> right -> top -> left.
    """
    cx, cy = centre
    r = radius
    nodes = [np.array([cx, cy + r]), np.array([cx + r, cy]), np.array([cx, cy - r]), np.array([cx - r, cy])]
    apexes = [
        np.array([cx + r, cy + r]),
        np.array([cx + r, cy - r]),
        np.array([cx - r, cy - r]),
        np.array([cx - r, cy + r]),
    ]
    return list(zip(nodes, apexes, strict=True))


def fit_conic_weight(points, p0, p2, d0, d2) -> tuple[np.ndarray, float, float] | None:
    """Best conic from p0 (tangent d0) to p2 (arriving along d2): (apex, max deviation, weight), or None
    when the tangents do not meet in front of both ends."""
    p0, p2 = np.ascontiguousarray(p0, float), np.ascontiguousarray(p2, float)
    cross = d0[0] * d2[1] - d0[1] * d2[0]
    if abs(cross) < 1e-3:
        return None
    w_ = p2 - p0
    t0 = (w_[0] * d2[1] - w_[1] * d2[0]) / cross
    t2 = (w_[0] * d0[1] - w_[1] * d0[0]) / cross
    if t0 <= 0 or t2 <= 0:
        return None
    apex = p0 + t0 * d0
    pts = np.ascontiguousarray(points, float)

    def deviations(weights) -> np.ndarray:
        # max distance of the points to the conic of each weight, measured to its vertices at t = k / 128
        # (fine enough at 129; _conic.max_deviations)
        w = np.asarray(weights, float)
        out = np.empty(len(w))
        _conic.max_deviations(pts, len(pts), p0, apex, p2, w, len(w), out)
        return out

    coarse = np.geomspace(0.1, 3.0, 25)
    best = coarse[int(np.argmin(deviations(coarse)))]  # the first of equal deviations, as a scan keeps
    lo, hi = best / 1.15, best * 1.15
    for _ in range(12):  # golden-section refinement of the weight
        m1, m2 = lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo)
        e1, e2 = deviations([m1, m2])
        lo, hi = (lo, m2) if e1 < e2 else (m1, hi)
    w = 0.5 * (lo + hi)
    return apex, float(deviations([w])[0]), float(w)
