"""SAM06: Sarfraz, Asim & Masood chord-distance corner detector (Sarfraz §11.5).

Pass 1 slides a chord P_i P_{i+L} along the boundary; the point between them farthest from the chord is a
candidate if that distance exceeds D, and keeps the largest distance any chord gave it (11.10)-(11.12).
Pass 2 drops a candidate when another candidate with a larger distance lies within R points on either side.
Only distances are computed: no angles, no curvature.
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, suppress_non_maxima


def candidate_distances(points: np.ndarray, L: int, closed: bool) -> np.ndarray:
    """Pass 1: per point, the largest distance of any chord whose farthest point it is (else 0)."""
    n = len(points)
    span = min(L, n - 1) if closed else L
    if span < 2 or (not closed and n <= span):
        return np.zeros(n)
    starts = np.arange(n) if closed else np.arange(n - span)
    a = points[starts]
    b = points[(starts + span) % n]
    inner = (starts[:, None] + np.arange(1, span)[None, :]) % n
    chord = b - a
    rel = points[inner] - a[:, None, :]
    length = np.hypot(chord[:, 0], chord[:, 1])
    cross = np.abs(chord[:, None, 0] * rel[..., 1] - chord[:, None, 1] * rel[..., 0])
    dist = np.where(
        length[:, None] > 0,
        cross / np.where(length > 0, length, 1.0)[:, None],
        np.hypot(rel[..., 0], rel[..., 1]),
    )
    farthest = np.argmax(dist, axis=1)
    rows = np.arange(len(starts))
    best = np.zeros(n)
    np.maximum.at(best, inner[rows, farthest], dist[rows, farthest])
    return best


def sam06(
    points: np.ndarray, closed: bool = True, L: int = 14, D: float = 2.6, R: int | None = None
) -> Corners:
    """Corners of a boundary by SAM06; strengths are the chord distances d_j in boundary units (px).

    L: chord length in points (default 14); D: distance threshold (default 2.6); R: domination range in
    points (default L; lower it to separate close corners).
    """
    if L < 2:
        raise ValueError(f"SAM06 needs a chord length L >= 2, got {L}")
    reach = L if R is None else R
    if reach < 0:
        raise ValueError(f"SAM06 domination range R must be >= 0, got {R}")
    best = candidate_distances(points, int(L), closed)
    candidates = np.flatnonzero(best > D)
    kept = suppress_non_maxima(best, candidates, int(reach), closed)
    return make_corners(kept, best[kept])
