"""Wu's adaptive dominant points (Sarfraz §12.3.3): break points ranked by an averaged k-cosine over an
adaptive region of support.

Candidates are the break points (the chain code changes). Each gets k_i, the k in [k_min, k_max] of the
largest k-cosine (12.16), and the curvature cv_i, the mean k-cosine for k = 1..k_i (12.18). A candidate is
removed if cv_i < eps (12.19), if a candidate within k_i of it has a larger cv (12.20), or on ties with
a neighbouring candidate by the rules (12.21), (12.22). The book gives none of k_min, k_max, eps (digest
erratum 19). Ours (k_min = 1, k_max = 2, eps = -1, i.e. no threshold) come closest to the published
counts on the two shapes, yet no setting of the three reproduces them (bench/bench_catalogue.py).
"""

import numpy as np

from core.capture.corners.base import as_boundary
from core.capture.corners.rj73 import k_cosines
from core.capture.polygon.tehchin import one_curvature


def wu(points, k_min: int = 1, k_max: int = 2, eps: float = -1.0) -> np.ndarray:
    """Dominant point indices (ascending) of a closed 8-connected chain."""
    if not 1 <= k_min <= k_max:
        raise ValueError(f"Wu needs 1 <= k_min <= k_max, got k_min={k_min}, k_max={k_max}")
    points = as_boundary(points)
    n = len(points)
    k_max = min(k_max, (n - 1) // 2)
    k_min = min(k_min, k_max)
    # k_cosines uses a = P_i - P_{i+k}, b = P_i - P_{i-k}: the same cosine as (12.10)
    c = k_cosines(points, k_max, closed=True)
    k = k_min + np.argmax(c[:, k_min - 1 :], axis=1)
    cv = np.array([c[i, : k[i]].mean() for i in range(n)])
    candidate = one_curvature(points) != 0
    keep = candidate & (cv >= eps)
    for i in np.flatnonzero(candidate):
        region = (i + np.arange(-k[i], k[i] + 1)) % n
        if np.any(candidate[region] & (cv[region] > cv[i])):
            keep[i] = False
            continue
        prev, nxt = (i - 1) % n, (i + 1) % n
        if candidate[prev] and cv[i] == cv[prev] and k[i] < k[prev]:
            keep[i] = False
        if candidate[nxt] and cv[i] == cv[nxt] and k[i] <= k[nxt]:
            keep[i] = False
    return np.flatnonzero(keep)
