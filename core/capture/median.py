"""The median as ``np.median`` computes it (partition, then the mean of the middle one or two values), for
the pipeline's finite values: without np.median's NaN check, whose first use imports numpy.ma, ~8 ms of every
batch worker's start-up."""

from __future__ import annotations

import numpy as np


def median(values) -> float:
    """The median of a non-empty array or sequence of finite numbers (the same float np.median gives)."""
    flat = np.asarray(values).ravel()
    if not flat.size:
        raise ValueError("median of no values")
    half = flat.size // 2
    if flat.size % 2:
        return float(np.partition(flat, half)[half : half + 1].mean())
    return float(np.partition(flat, [half - 1, half])[half - 1 : half + 1].mean())
