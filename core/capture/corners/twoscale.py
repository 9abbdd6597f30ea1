"""Two-scale chord-angle corner detector for sub-pixel boundaries (ours; Sarfraz ch.11 sets the frame).

The chord angle theta(a) at a point is the turn between the chords to the points one arc length ``a`` behind
and ahead. On a smooth arc of curvature k it grows like k * a; at a corner of turn phi with smooth arms it is
phi + O(a). Richardson extrapolation to a = 0 from two scales, phi = 2 theta(a) - theta(2a), keeps the
corner's own turn and cancels the part any curvature explains, so round bowls and tight curves do not fire
while corners between curves still do. Working in arc length (not point counts) suits unevenly spaced
sub-pixel points. Corners are the local maxima of |phi| within +-a that exceed ``angle`` degrees.

Two corners closer than one arm (a serif's foot 2.5 px tall at text sizes, a bar's end) read as one broad
turn at scale a. Each candidate is therefore also tested against three straight runs through its
neighbourhood: where they fit far better than one smooth arc or two lines, both joins become corners.
"""

from __future__ import annotations

import numpy as np

from core.capture import _twoscale
from core.capture.arclength import cumulative_length, points_at
from core.capture.corners.base import Corners, as_boundary, make_corners


def chord_angle(points: np.ndarray, s: np.ndarray, total: float, a: float) -> np.ndarray:
    """Signed turn (radians) between the chords of arc length a behind and ahead of each point."""
    back = points_at(points, s, total, s - a)
    ahead = points_at(points, s, total, s + a)
    u = points - back
    v = ahead - points
    cross = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    dot = (u * v).sum(axis=1)
    return np.arctan2(cross, dot)


def corner_strength(points: np.ndarray, scale: float) -> np.ndarray:
    """Turn in degrees at every point of a closed boundary: the smaller of |theta(a)| and the extrapolated
    |2 theta(a) - theta(2a)|, zero where they disagree in sign (beside a corner theta(2a) already sees it
    while theta(a) does not: the extrapolation alone would ring there)."""
    s, total = cumulative_length(points)
    if total <= 4 * scale:
        return np.zeros(len(points))
    t1 = chord_angle(points, s, total, scale)
    t2 = chord_angle(points, s, total, 2 * scale)
    phi = 2 * t1 - t2
    return np.degrees(np.where(phi * t1 > 0, np.minimum(np.abs(phi), np.abs(t1)), 0.0))


def twoscale(
    points, closed: bool = True, scale: float = 2.5, angle: float = 35.0, tolerance: float = 0.0
) -> Corners:
    """Corners (strength = degrees of turn) of a closed sub-pixel boundary; arm length ``scale`` in px.

    With a ``tolerance`` (the boundary's noise, px), a candidate that one smooth arc over +-2 scale explains
    within it is dropped, unless three straight runs explain it far better (a corner pair, both kept).
    The candidate loop (strongest first: the arc and arm fits, the corner pairs, the blocking of
    neighbours) is in C, core/capture/_twoscale.c.
    """
    pts = np.ascontiguousarray(as_boundary(points))
    n = len(pts)
    if n < 5 or not closed:
        return Corners()
    strength = corner_strength(pts, scale)
    s, total = cumulative_length(pts)
    taken = np.empty(n, np.int64)
    count = _twoscale.corners(pts, n, s, total, strength, scale, angle, tolerance, taken)
    idx = np.sort(taken[:count])
    return make_corners(idx, strength[idx])
