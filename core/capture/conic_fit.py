"""Circle and conic-arc fits: a disc becomes four circular arcs, a span between two known tangents a conic.

A conic arc from P0 to P2 is the rational quadratic with apex A (where the end tangents meet) and weight w:
Q(t) = ((1-t)^2 P0 + 2 w t (1-t) A + t^2 P2) / ((1-t)^2 + 2 w t (1-t) + t^2). A circular arc of opening
angle theta has w = cos(theta / 2), so a quarter circle has w = sqrt(1/2).
"""

from __future__ import annotations

import numpy as np

from core.capture import _conic

SQRT_HALF = 0.5**0.5
# the weights a conic fit scans before refining the best (flat hyperbola-like to sharp ellipse-like arcs;
# a circular arc of up to 180 degrees has w = cos(theta / 2) in (0, 1])
_COARSE_WEIGHTS = np.geomspace(0.1, 3.0, 25)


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


def fit_conic_weight(
    points, p0, p2, d0, d2, tolerance: float = np.inf
) -> tuple[np.ndarray, float, float] | None:
    """Best conic from p0 (tangent d0) to p2 (arriving along d2): (apex, max deviation, weight), or None
    when the tangents do not meet in front of both ends, or when even the best of a coarse scan of weights
    is more than twice ``tolerance`` off (refining the weight does not gain that much). The deviation is the
    largest distance of the points to the arc (to a polyline through 129 of its points); the weight is
    refined by golden-section steps within 15% of the best coarse one (_conic.fit_weight)."""
    p0, p2 = np.ascontiguousarray(p0, float), np.ascontiguousarray(p2, float)
    cross = d0[0] * d2[1] - d0[1] * d2[0]
    if abs(cross) < 1e-3:
        return None
    w_ = p2 - p0
    # the apex p0 + t0 d0 = p2 - t2 d2: ahead of p0 along its tangent and behind p2 along the way it arrives
    t0 = (w_[0] * d2[1] - w_[1] * d2[0]) / cross
    t2 = -(w_[0] * d0[1] - w_[1] * d0[0]) / cross
    if t0 <= 0 or t2 <= 0:
        return None
    apex = p0 + t0 * np.asarray(d0, float)
    pts = np.ascontiguousarray(points, float)
    found = _conic.fit_weight(pts, len(pts), p0, apex, p2, _COARSE_WEIGHTS, len(_COARSE_WEIGHTS), tolerance)
    if found is None:
        return None
    w, deviation = found
    return apex, deviation, w
