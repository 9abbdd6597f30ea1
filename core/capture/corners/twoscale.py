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

import math
from collections.abc import Callable
from functools import partial

import numpy as np

from core.capture.arclength import cumulative_length, indices_near, points_at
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


PAIR_ANGLE = 50.0  # degrees each join of a corner pair turns at least: a binary staircase's own steps turn 45


def within(s: np.ndarray, total: float, i: int, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """Indices (ascending) of the points of a closed loop within arc length reach of point i, and their
    signed arc length from it."""
    near = indices_near(s, total, i, reach)  # a window round i, not the whole loop
    d = s[near] - s[i]
    d = (d + 0.5 * total) % total - 0.5 * total
    keep = np.abs(d) <= reach
    return near[keep], d[keep]


def arc_fits(points: np.ndarray, near: np.ndarray, d: np.ndarray, reach: float) -> tuple[float, float]:
    """RMS distances of the points ``near`` a candidate (within reach, at signed arc lengths d from it) to
    one smooth arc (x and y quadratic in arc length) and to two straight arms meeting at the candidate (inf
    when either side has under three points)."""
    before, after = near[d <= 0], near[d >= 0]
    if len(before) < 3 or len(after) < 3:
        return np.inf, np.inf
    u = d / reach
    v = np.column_stack([np.ones_like(u), u, u * u])
    pts = points[near]
    coef = parabola(u, pts)
    square = np.add.reduce((v @ coef - pts) ** 2, axis=1)
    smooth = math.sqrt(
        float(np.add.reduce(square)) / len(square)
    )  # np.mean's arithmetic, without its overhead
    nb, na = len(before), len(after)
    corner = np.sqrt((nb * line_rms(points[before]) ** 2 + na * line_rms(points[after]) ** 2) / (nb + na))
    return smooth, float(corner)


def _run_scatter(pts: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The scatter (vxx, vyy, vxy) about its centroid of each run pts[a:b] (b exclusive; a and b index
    arrays), from prefix sums."""
    m = len(pts)
    c = pts - pts.mean(axis=0)
    x, y = c[:, 0], c[:, 1]
    sums = np.vstack([np.zeros(6), np.cumsum(np.column_stack([np.ones(m), x, y, x * x, y * y, x * y]), 0)])
    n, sx, sy, sxx, syy, sxy = (sums[b] - sums[a]).T
    return sxx - sx * sx / n, syy - sy * sy / n, sxy - sx * sy / n


def _run_sse(vxx: np.ndarray, vyy: np.ndarray, vxy: np.ndarray) -> np.ndarray:
    """Squared residual sums of the runs' total least-squares lines, from their scatter."""
    return np.maximum(0.5 * (vxx + vyy) - np.hypot(0.5 * (vxx - vyy), vxy), 0.0)


def _run_angles(pts, a, b, vxx, vyy, vxy) -> np.ndarray:
    """Directions (radians) of the runs' total least-squares lines, oriented from pts[a] towards
    pts[b - 1]."""
    theta = 0.5 * np.arctan2(2 * vxy, vxx - vyy)
    chord = pts[b - 1] - pts[a]
    return np.where(chord[:, 0] * np.cos(theta) + chord[:, 1] * np.sin(theta) < 0, theta + np.pi, theta)


def _middle_runs(at: np.ndarray, cut: np.ndarray, shortest: float, longest: float):
    """Every (j, k) of cut x cut, in row-major order, whose middle run at[j] .. at[k - 1] (``at`` ascending)
    may be from ``shortest`` to ``longest`` long, a few more at the margins (the caller tests exactly)."""
    first = np.maximum(np.searchsorted(at, at[cut] + shortest - 1e-9) + 1, cut + 2)
    end = np.minimum(np.searchsorted(at, at[cut] + longest + 1e-9, side="right") + 1, cut[-1] + 1)
    counts = np.maximum(end - first, 0)
    j = np.repeat(cut, counts)
    start = np.repeat(first - np.concatenate([[0], np.cumsum(counts)[:-1]]), counts)
    return j, start + np.arange(len(j))


def _signed_turn(a1: np.ndarray, a2: np.ndarray) -> np.ndarray:
    """Degrees from direction a1 to direction a2 (radians), in (-180, 180]."""
    return np.degrees((a2 - a1 + np.pi) % (2 * np.pi) - np.pi)


def corner_pair(
    points: np.ndarray,
    near: np.ndarray,
    d: np.ndarray,
    reach: float,
    angle: float,
    bar: Callable[[float], float] | None = None,
) -> tuple[int, int, float, float] | None:
    """Two corners less than reach / 2 apart near a candidate (a serif's foot, a bar's end, a notch), which
    one arm length cannot tell apart: the best three straight runs through the points ``near`` it (within
    reach, at signed arc lengths d from it) whose joins both turn by more than ``angle`` degrees around a
    middle run at least a pixel long.

    Returns the boundary indices of the two joins, the rms distance to those three lines and the rms to the
    best two lines meeting anywhere in reach (None when no such three runs exist). ``bar``, if given, maps
    that two-line rms to the largest three-line rms the caller takes: None, too, when no three runs at all
    come within it (the turns of the joins are then not measured).
    """
    if len(near) < 6:
        return None
    order = np.argsort(d)
    idx = near[order]
    pts, at = points[idx], d[order]
    m = len(pts)
    cut = np.arange(2, m - 1)  # a run has at least two points
    j, k = _middle_runs(at, cut, 1.0, 0.5 * reach)  # runs pts[:j], pts[j:k], pts[k:]
    middle = at[k - 1] - at[j]
    maybe = (k - j >= 2) & (middle >= 1.0) & (middle <= 0.5 * reach)
    j, k, middle = j[maybe], k[maybe], middle[maybe]
    c = len(cut)
    a, b = np.concatenate([np.zeros(c, int), cut, j]), np.concatenate([cut, [m] * c, k])
    scatter = _run_scatter(pts, a, b)
    sse = _run_sse(*scatter)
    head, tail = sse[:c], sse[c : 2 * c]  # runs pts[:cut] and pts[cut:]
    best2 = float(np.minimum.reduce(head + tail))
    three = head[j - 2] + sse[2 * c :] + tail[k - 2]
    if len(three) == 0:
        return None
    if bar is not None and float(np.sqrt(np.minimum.reduce(three) / m)) > bar(float(np.sqrt(best2 / m))):
        return None
    ang = _run_angles(pts, a, b, *scatter)
    first, last = ang[j - 2], ang[c + k - 2]  # the runs pts[:j] and pts[k:]
    t1, t2 = _signed_turn(first, ang[2 * c :]), _signed_turn(ang[2 * c :], last)
    # a step (joins turning opposite ways) shorter than 1.5 px is a staircase's own jog, not a feature
    shortest = np.where(t1 * t2 > 0, 1.0, 1.5)
    ok = (middle >= shortest) & (np.abs(t1) > angle) & (np.abs(t2) > angle)
    three = np.where(ok, three, np.inf)
    best = int(np.argmin(three))
    if not np.isfinite(three[best]):
        return None
    jj, kk = int(j[best]), int(k[best])
    return int(idx[jj]), int(idx[kk]), float(np.sqrt(three[best] / m)), float(np.sqrt(best2 / m))


def _pair_bar(smooth: float, corner: float, explained: bool, two: float) -> float:
    """The largest rms to three straight runs that makes a corner pair of a candidate whose points are
    ``smooth`` from one arc, ``corner`` from two arms meeting at it and ``two`` from the best two lines:
    three runs must fit far better than one arc or two lines; splitting a corner that two arms already
    explain needs more (a jagged corner's noise buys a third line cheaply)."""
    bar = 0.7 * min(smooth, two)
    return bar if explained else min(bar, 0.4 * corner)


def twoscale(
    points, closed: bool = True, scale: float = 2.5, angle: float = 35.0, tolerance: float = 0.0
) -> Corners:
    """Corners (strength = degrees of turn) of a closed sub-pixel boundary; arm length ``scale`` in px.

    With a ``tolerance`` (the boundary's noise, px), a candidate that one smooth arc over +-2 scale explains
    within it is dropped, unless three straight runs explain it far better (a corner pair, both kept).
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
        found = [int(i)]
        if tolerance > 0:
            reach = 2.0 * scale
            near, d = within(s, total, int(i), reach)
            smooth, corner = arc_fits(pts, near, d, reach)
            explained = np.isfinite(smooth) and smooth <= max(0.35 * tolerance, 1.25 * corner)
            bar = partial(_pair_bar, smooth, corner, explained)
            pair = corner_pair(pts, near, d, reach, max(angle, PAIR_ANGLE), bar)
            if pair is not None and pair[2] <= bar(pair[3]):
                found = list(pair[:2])
            elif explained:
                continue
        for c in found:
            d = np.abs(s - s[c])
            d = np.minimum(d, total - d)
            if not any(d[t] < 1.0 for t in taken):
                taken.append(c)
                blocked |= d < scale
    idx = np.array(sorted(taken), int)
    return make_corners(idx, strength[idx])
