"""Corner-preserving smoothing of a closed boundary (Sarfraz §13.4).

Each pass replaces every non-corner point by 0.25 p[i-1] + 0.5 p[i] + 0.25 p[i+1]; corner points stay where
they are, so corners keep their sharpness while the quantisation staircase between them flattens out.
"""

from __future__ import annotations

import numpy as np

from core.capture import _smooth


def smooth_boundary(points: np.ndarray, corners: np.ndarray, passes: int) -> np.ndarray:
    """The closed boundary after ``passes`` passes of the (1/4, 1/2, 1/4) filter, corners fixed (_smooth)."""
    p = np.array(points, float, order="C")  # a copy, smoothed in place
    if passes <= 0 or len(p) < 3:
        return p
    fixed = np.ascontiguousarray(corners, np.int64)
    _smooth.smooth(p, len(p), fixed, len(fixed), passes)
    return p
