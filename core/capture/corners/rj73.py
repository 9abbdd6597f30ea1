"""RJ73: Rosenfeld & Johnston k-cosine corner detector (Sarfraz §11.3.1).

The corner strength is the k-cosine c_ik = a_ik.b_ik / (|a_ik||b_ik|) of the k-vectors a_ik = P_i - P_{i+k},
b_ik = P_i - P_{i-k} (11.1)-(11.3): -1 on a straight run, rising toward +1 at a sharp corner. Each point's
best k is found by starting at m = kappa*N and decreasing k while c keeps increasing; i is a corner if its
best cosine is strictly larger than every point's within n/2 of it (a run of equal neighbours counts as
one point, at its middle: a sub-pixel boundary cuts an axis-aligned corner into two equal points). There
is no threshold: the single parameter kappa bounds the arm length as a fraction of N.
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, offset_indices, suppress_non_maxima

OFF_CURVE = -2.0  # cosine given to k-vectors that run off an open curve's end: below any real cosine


CHUNK = 2_000_000  # cosines held at once: long boundaries are done in row blocks


def k_cosines(points: np.ndarray, kmax: int, closed: bool, rows=None) -> np.ndarray:
    """c[r, k-1] = k-cosine of point rows[r] (default: every point) for k = 1..kmax (OFF_CURVE where an
    arm leaves an open curve)."""
    n = len(points)
    rows = np.arange(n) if rows is None else np.asarray(rows, dtype=int)
    ks = np.arange(1, kmax + 1)
    fwd, fwd_ok = offset_indices(n, ks, closed, rows)
    back, back_ok = offset_indices(n, -ks, closed, rows)
    a = points[rows, None, :] - points[fwd]
    b = points[rows, None, :] - points[back]
    norm = np.hypot(a[..., 0], a[..., 1]) * np.hypot(b[..., 0], b[..., 1])
    dot = (a * b).sum(axis=-1)
    c = np.where(norm > 0, dot / np.where(norm > 0, norm, 1.0), OFF_CURVE)
    return np.where(fwd_ok & back_ok, c, OFF_CURVE)


def best_support(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per point the best k (1-based) and its cosine: from k = kmax down while c_{i,k-1} > c_{i,k}."""
    n, kmax = c.shape
    best = np.full(n, kmax - 1)
    going = np.ones(n, dtype=bool)
    for k in range(kmax - 1, 0, -1):
        going &= c[:, k - 1] > c[:, k]
        best[going] = k - 1
    return best + 1, c[np.arange(n), best]


def max_arm(n: int, kappa: float) -> int:
    if not 0 < kappa <= 0.5:
        raise ValueError(f"kappa is a fraction of the boundary length in (0, 0.5], got {kappa}")
    return max(1, int(round(kappa * n)))


def select_by_support(points: np.ndarray, kmax: int, closed: bool, transform=None) -> Corners:
    """Corners where the best cosine (after `transform`, RW75's averaging) strictly beats every other
    point's within half its best k (RJ73/RW75)."""
    n = len(points)
    k, strength = np.empty(n, dtype=int), np.empty(n)
    step = max(1, CHUNK // kmax)
    for first in range(0, n, step):
        rows = np.arange(first, min(n, first + step))
        c = k_cosines(points, kmax, closed, rows)
        k[rows], strength[rows] = best_support(c if transform is None else transform(c))
    corners = suppress_non_maxima(strength, np.arange(len(points)), k // 2, closed, ties="plateau")
    corners = corners[strength[corners] > -1.0 + 1e-9]  # a point on a straight run is never a corner
    return make_corners(corners, strength[corners])


def rj73(points: np.ndarray, closed: bool = True, kappa: float = 0.05) -> Corners:
    """Corners by RJ73; strengths are the best k-cosines (in (-1, 1], larger = sharper).

    kappa: the largest arm as a fraction of the number of points N (default 0.05).
    """
    return select_by_support(points, max_arm(len(points), kappa), closed)
