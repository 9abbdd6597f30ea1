"""RW75: Rosenfeld & Weszka averaged k-cosine corner detector (Sarfraz §11.3.2).

As RJ73, on the k-cosine averaged over t = k/2..k (k even) or (k-1)/2..k (k odd): the book's weights
2/(k+2) and 2/(k+3) are one over the number of terms. t = 0 has no k-vector and is left out.
"""

import numpy as np

from core.capture.corners.base import Corners
from core.capture.corners.rj73 import OFF_CURVE, max_arm, select_by_support


def averaged_k_cosines(c: np.ndarray) -> np.ndarray:
    """cbar[i, k-1] = mean of c[i, t-1] over t = max(1, floor(k/2))..k; OFF_CURVE if any term is.
    Running sums along k keep it O(N kmax)."""
    kmax = c.shape[1]
    ks = np.arange(1, kmax + 1)
    lo = np.maximum(1, ks // 2)  # first t of each average
    off = c == OFF_CURVE
    total = np.concatenate([np.zeros((len(c), 1)), np.cumsum(np.where(off, 0.0, c), axis=1)], axis=1)
    offs = np.concatenate([np.zeros((len(c), 1), dtype=int), np.cumsum(off, axis=1)], axis=1)
    mean = (total[:, ks] - total[:, lo - 1]) / (ks - lo + 1)
    return np.where(offs[:, ks] - offs[:, lo - 1] > 0, OFF_CURVE, mean)


def rw75(points: np.ndarray, closed: bool = True, kappa: float = 0.05) -> Corners:
    """Corners by RW75; strengths are the best averaged k-cosines (larger = sharper).

    kappa: the largest arm as a fraction of the number of points N (default 0.05).
    """
    return select_by_support(points, max_arm(len(points), kappa), closed, averaged_k_cosines)
