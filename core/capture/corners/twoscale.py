"""Two-scale chord-angle corner detector for sub-pixel boundaries (ours; Sarfraz ch.11 sets the frame).

The chord angle theta(a) at a point is the turn between the chords to the points one arc length ``a`` behind
and ahead. On a smooth arc of curvature k it grows like k * a; at a corner of turn phi with smooth arms it is
phi + O(a). Richardson extrapolation to a = 0 from two scales, phi = 2 theta(a) - theta(2a), keeps the
corner's own turn and cancels the part any curvature explains, so round bowls and tight curves do not fire
while corners between curves still do. Working in arc length (not point counts) suits unevenly spaced
sub-pixel points. A point's strength is the smaller of |theta(a)| and |phi|, zero where they disagree in sign
(beside a corner theta(2a) already sees it while theta(a) does not: the extrapolation alone would ring
there); corners are the local maxima of it within +-a that exceed ``angle`` degrees.

Two corners closer than one arm (a serif's foot 2.5 px tall at text sizes, a bar's end) read as one broad
turn at scale a. Each candidate is therefore also tested against three straight runs through its
neighbourhood: where they fit far better than one smooth arc or two lines, both joins become corners.
"""

from __future__ import annotations

import numpy as np

from core.capture import _twoscale
from core.capture.arclength import cumulative_length
from core.capture.corners.base import Corners, as_boundary, make_corners


def twoscale(
    points, closed: bool = True, scale: float = 2.5, angle: float = 35.0, tolerance: float = 0.0
) -> Corners:
    """Corners (strength = degrees of turn) of a closed sub-pixel boundary; arm length ``scale`` in px.

    With a ``tolerance`` (the boundary's noise, px), a candidate that one smooth arc over +-2 scale explains
    within it is dropped, unless three straight runs explain it far better (a corner pair, both kept).
    The chords, the strengths and the candidate loop (strongest first: the arc and arm fits, the corner
    pairs, the blocking of neighbours) are in C, core/capture/_twoscale.c.
    """
    pts = np.ascontiguousarray(as_boundary(points))
    n = len(pts)
    if n < 5 or not closed:
        return Corners()
    s, total = cumulative_length(pts)
    chords = np.empty((2, 2, n))  # cross and dot products of the chords at arc lengths scale and 2 scale
    _twoscale.chords(pts, n, s, total, scale, chords)
    turns = np.arctan2(chords[0], chords[1])  # numpy's arctan2: the C library's rounds differently
    strength, taken = np.empty(n), np.empty(n, np.int64)
    count = _twoscale.corners(pts, n, s, total, turns, scale, angle, tolerance, strength, taken)
    idx = np.sort(taken[:count])
    return make_corners(idx, strength[idx])
