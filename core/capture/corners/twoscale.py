"""Two-scale chord-angle corner detector for sub-pixel boundaries (ours; Sarfraz ch.11 sets the frame).

The chord angle theta(a) at a point is the turn between the chords to the points one arc length ``a`` behind
and ahead. On a smooth arc of curvature k it grows like k * a; at a corner of turn phi with smooth arms it is
phi + O(a). Richardson extrapolation to a = 0 from two scales, phi = 2 theta(a) - theta(2a), keeps the
corner's own turn and cancels the part any curvature explains, so round bowls and tight curves do not fire
while corners between curves still do. Working in arc length (not point counts) suits unevenly spaced
sub-pixel points. Corners are the local maxima of |phi| within +-a that exceed ``angle`` degrees.
"""

from __future__ import annotations

import numpy as np

from core.capture.arclength import cumulative_length, points_at
from core.capture.corners.base import Corners, make_corners
from core.capture.small_fits import line_rms, parabola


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


def smooth_explains(
    points: np.ndarray, s: np.ndarray, total: float, i: int, reach: float, tol: float
) -> bool:
    """Does one smooth arc (x and y quadratic in arc length) explain the points within reach of i as well as
    two straight arms meeting at i do?

    Pixel steps on a tight curve read as a sharp turn at small scale, but a parabola fits them no worse than
    two lines; a real corner's two straight arms fit two lines much better than one parabola.
    """
    d = s - s[i]
    d = (d + 0.5 * total) % total - 0.5 * total
    near = np.abs(d) <= reach
    before, after = near & (d <= 0), near & (d >= 0)
    if before.sum() < 3 or after.sum() < 3:
        return False
    u = d[near] / reach
    v = np.column_stack([np.ones_like(u), u, u * u])
    coef = parabola(u, points[near])
    smooth = float(np.sqrt(((v @ coef - points[near]) ** 2).sum(axis=1).mean()))
    nb, na = before.sum(), after.sum()
    corner = np.sqrt((nb * line_rms(points[before]) ** 2 + na * line_rms(points[after]) ** 2) / (nb + na))
    return smooth <= max(0.35 * tol, 1.25 * corner)


def twoscale(
    points, closed: bool = True, scale: float = 2.5, angle: float = 35.0, tolerance: float = 0.0
) -> Corners:
    """Corners (strength = degrees of turn) of a closed sub-pixel boundary; arm length ``scale`` in px.

    With a ``tolerance`` (the boundary's noise, px), a candidate that one smooth arc over +-2 scale explains
    within it is dropped.
    """
    pts = np.asarray(points, float)
    n = len(pts)
    if n < 5 or not closed:
        return Corners()
    strength = corner_strength(pts, scale)
    s, total = cumulative_length(pts)
    order = np.argsort(-strength, kind="stable")
    taken: list[int] = []
    blocked = np.zeros(n, bool)
    for i in order:
        if strength[i] < angle:
            break
        if blocked[i]:
            continue
        if tolerance > 0 and smooth_explains(pts, s, total, int(i), 2.0 * scale, tolerance):
            continue
        taken.append(int(i))
        d = np.abs(s - s[i])
        d = np.minimum(d, total - d)
        blocked |= d < scale
    idx = np.array(sorted(taken), int)
    return make_corners(idx, strength[idx])
