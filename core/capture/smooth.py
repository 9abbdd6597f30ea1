"""Corner-preserving smoothing of a closed boundary (Sarfraz §13.4).

Each pass replaces every non-corner point by 0.25 p[i-1] + 0.5 p[i] + 0.25 p[i+1]; corner points stay where
they are, so corners keep their sharpness while the quantisation staircase between them flattens out.
"""

from __future__ import annotations

import numpy as np


def smooth_boundary(points: np.ndarray, corners: np.ndarray, passes: int) -> np.ndarray:
    """The closed boundary after ``passes`` passes of the (1/4, 1/2, 1/4) filter, corners fixed."""
    p = np.asarray(points, float).copy()
    if passes <= 0 or len(p) < 3:
        return p
    fixed = np.zeros(len(p), bool)
    fixed[np.asarray(corners, int)] = True
    keep = p[fixed]
    around = np.empty_like(p)  # p[i - 1] + p[i + 1], wrapping
    for _ in range(passes):
        np.add(p[:-2], p[2:], out=around[1:-1])
        np.add(p[-1], p[1], out=around[0])
        np.add(p[-2], p[0], out=around[-1])
        p = 0.5 * p + 0.25 * around
        p[fixed] = keep
    return p
