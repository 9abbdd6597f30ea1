"""BT87: Beus & Tiu corner detector (Sarfraz §11.3.4).

FD77's k-strength with the straight arms t1, t2 capped at tau*N, averaged over k = k1..k2; the same
selection (|S_i| > S, corners k2+1 points apart: the digest's reading of "k+1" for a range of k).
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, separated_strongest
from core.capture.corners.fd77 import k_strength


def bt87(
    points: np.ndarray, closed: bool = True, k1: int = 4, k2: int = 7, tau: float = 0.05, S: float = 1500.0
) -> Corners:
    """Corners by BT87; strengths are the averaged |S_ik|.

    k1, k2: the range of spacings averaged (default 4..7); tau: arm cap as a fraction of N (default
    0.05); S: strength threshold (default 1500).
    """
    if not 2 <= k1 <= k2:
        raise ValueError(f"BT87 needs 2 <= k1 <= k2, got k1={k1}, k2={k2}")
    cap = max(1, int(round(tau * len(points))))
    strength = np.mean([k_strength(points, k, closed, cap) for k in range(int(k1), int(k2) + 1)], axis=0)
    corners = separated_strongest(strength, np.flatnonzero(strength > S), int(k2) + 1, closed)
    return make_corners(corners, strength[corners])
