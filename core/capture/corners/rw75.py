"""RW75: Rosenfeld & Weszka averaged k-cosine corner detector (Sarfraz §11.3.2).

As RJ73, on the k-cosine averaged over t = k/2..k (k even) or (k-1)/2..k (k odd): the book's weights
2/(k+2) and 2/(k+3) are one over the number of terms. t = 0 has no k-vector and is left out.
"""

import numpy as np

from core.capture.corners.base import Corners
from core.capture.corners.rj73 import OFF_CURVE, k_cosines, max_arm, select_by_support


def averaged_k_cosines(c: np.ndarray) -> np.ndarray:
    """cbar[i, k-1] = mean of c[i, t-1] over t = max(1, floor(k/2))..k; OFF_CURVE if any term is."""
    kmax = c.shape[1]
    out = np.empty_like(c)
    for k in range(1, kmax + 1):
        terms = c[:, max(1, k // 2) - 1 : k]
        out[:, k - 1] = np.where((terms == OFF_CURVE).any(axis=1), OFF_CURVE, terms.mean(axis=1))
    return out


def rw75(points: np.ndarray, closed: bool = True, kappa: float = 0.05) -> Corners:
    """Corners by RW75; strengths are the best averaged k-cosines (larger = sharper).

    kappa: the largest arm as a fraction of the number of points N (default 0.05).
    """
    c = averaged_k_cosines(k_cosines(points, max_arm(len(points), kappa), closed))
    return select_by_support(points, c, closed)
