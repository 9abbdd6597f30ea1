"""Medians and percentiles as numpy computes them (partition, then the middle values' mean; the linear
method's interpolation), for the pipeline's finite values: without np.median's and np.percentile's NaN
checks, whose first use imports numpy.ma, ~8 ms of every batch worker's start-up."""

from __future__ import annotations

import numpy as np


def _flat(values) -> np.ndarray:
    flat = np.asarray(values).ravel()
    if not flat.size:
        raise ValueError("no values")
    return flat


def median(values) -> float:
    """The median of a non-empty array or sequence of finite numbers (the same float np.median gives)."""
    flat = _flat(values)
    half = flat.size // 2
    if flat.size % 2:
        return float(np.partition(flat, half)[half : half + 1].mean())
    return float(np.partition(flat, [half - 1, half])[half - 1 : half + 1].mean())


def percentile(values, q: float) -> np.floating:
    """The q-th percentile (0-100) of a non-empty array of finite numbers, by numpy's default "linear"
    method (Hyndman & Fan's 7th): the same numpy scalar, in the values' own precision, np.percentile gives."""
    flat = _flat(values)
    n = flat.size
    virtual = (n - 1) * np.true_divide(q, 100)  # numpy's virtual index for the linear method
    below = np.floor(virtual)
    above = below + 1
    if virtual >= n - 1:
        below = above = -1
    elif virtual < 0:
        below = above = 0
    weight = float(virtual - below)
    ordered = np.partition(flat, sorted({0, n - 1, int(below) % n, int(above) % n}))
    a, b = ordered[int(below)], ordered[int(above)]
    step = b - a
    return b - step * (1 - weight) if weight >= 0.5 else a + step * weight
