"""Least-squares fits of a handful of points in closed form, for the inner loops of capture stages.

numpy.linalg's SVD-based solvers cost tens of microseconds a call whatever the size; these fits are a few
sums: a total least-squares line from the eigen-decomposition of the 2 x 2 scatter matrix, a parabola from
its 3 x 3 normal equations solved by cofactors (abscissae scaled to [-1, 1] first, which keeps them well
conditioned). The total least-squares line (its direction, the points' rms and largest distance from it),
which corner detection and refinement ask for in their inner loops, is in C only (_small_fits.h, by the
same method, beside a C copy of this parabola for the loops that need one there).
"""

from __future__ import annotations

import numpy as np


def parabola(u: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Least-squares coefficients (c0, c1, c2) of values ~ c0 + c1 u + c2 u^2, per column of values (at
    least three distinct u)."""
    scale = float(np.maximum.reduce(np.abs(u))) or 1.0
    x = u / scale
    x2 = x * x
    s0, s1, s2 = len(x), float(np.add.reduce(x)), float(np.add.reduce(x2))
    s3, s4 = float(x2 @ x), float(x2 @ x2)
    # the inverse of the symmetric Gram matrix [[s0 s1 s2] [s1 s2 s3] [s2 s3 s4]] by cofactors
    a00, a01, a02 = s2 * s4 - s3 * s3, s2 * s3 - s1 * s4, s1 * s3 - s2 * s2
    det = s0 * a00 + s1 * a01 + s2 * a02
    if not abs(det) > 1e-12 * max(s0, 1.0) ** 3:  # (nearly) singular: u takes fewer than three values
        v = np.column_stack([np.ones_like(x), x, x2])
        coef = np.linalg.lstsq(v, values, rcond=None)[0]
    else:
        a11, a12, a22 = s0 * s4 - s2 * s2, s1 * s2 - s0 * s3, s0 * s2 - s1 * s1
        inverse = np.array([[a00, a01, a02], [a01, a11, a12], [a02, a12, a22]]) / det
        coef = inverse @ np.array([np.add.reduce(values, axis=0), x @ values, x2 @ values])
    return coef / np.array([1.0, scale, scale * scale]).reshape((3,) + (1,) * (coef.ndim - 1))
