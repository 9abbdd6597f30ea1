"""Flattening curves to polylines with a guaranteed tolerance, batched over many curves.

The polyline has its vertices on the curve at equal parameter steps h = 1/m. Between two vertices the
chord interpolates the curve linearly in t, so the distance is at most h^2/8 * max|x''| (linear
interpolation error), which bounds the Hausdorff distance in both directions. max|x''| is bounded from
the control points:

* polynomial: |x''| <= n(n-1) max|Δ²b_i| (hodograph convex hull, Farin (4.20));
* rational, with x = P/W, x' = (P' - W'x)/W and x'' = (P'' - 2W'x' - W''x)/W (digest D§11.2), every
  term bounded by the same convex-hull argument on translated homogeneous points, and W >= min w_i.
"""

from collections.abc import Sequence

import numpy as np

from core.geometry import bernstein

# Refuse to produce more than this many points for one call: the tolerance is absurd for the size.
MAX_POINTS = 2_000_000


def second_derivative_bound(ctrl: np.ndarray) -> np.ndarray:
    """Upper bound of |x''(t)| on [0, 1] for each curve of a (M, n+1, 3) homogeneous stack."""
    n = ctrl.shape[1] - 1
    if n < 2:
        return np.zeros(len(ctrl))
    w = ctrl[:, :, 2]
    pts = ctrl[:, :, :2] / w[:, :, None]
    centre = (pts.min(axis=1) + pts.max(axis=1)) / 2
    rel = pts - centre[:, None, :]
    radius = np.sqrt((rel**2).sum(axis=2)).max(axis=1)
    wb = rel * w[:, :, None]

    def max_norm(diff):
        return np.sqrt((diff**2).sum(axis=2)).max(axis=1)

    a2 = n * (n - 1) * max_norm(np.diff(wb, 2, axis=1))
    if np.all(np.ptp(w, axis=1) == 0):
        return a2 / w[:, 0]
    a1 = n * max_norm(np.diff(wb, axis=1))
    w1 = n * np.abs(np.diff(w, axis=1)).max(axis=1)
    w2 = n * (n - 1) * np.abs(np.diff(w, 2, axis=1)).max(axis=1)
    wmin = w.min(axis=1)
    v1 = (a1 + w1 * radius) / wmin
    return (a2 + 2 * w1 * v1 + w2 * radius) / wmin


def segment_counts(ctrl: np.ndarray, tolerance: float) -> np.ndarray:
    """Chords per curve so that h^2/8 * max|x''| <= tolerance."""
    bound = second_derivative_bound(ctrl)
    return np.maximum(1, np.ceil(np.sqrt(bound / (8.0 * tolerance)))).astype(np.int64)


def check_tolerance(tolerance: float) -> float:
    tol = float(tolerance)
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tolerance must be a positive finite number, got {tolerance!r}")
    return tol


def _batched(curves: Sequence, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """All polylines concatenated (in curve order) and the number of points of each."""
    tol = check_tolerance(tolerance)
    degrees = np.array([c.degree for c in curves])
    counts = np.empty(len(curves), dtype=np.int64)
    groups = {}
    for n in np.unique(degrees):
        members = np.flatnonzero(degrees == n)
        ctrl = np.stack([curves[i].homogeneous for i in members])
        groups[n] = (members, ctrl)
        counts[members] = segment_counts(ctrl, tol) + 1
    total = int(counts.sum())
    if total > MAX_POINTS:
        raise ValueError(f"tolerance {tol:g} needs {total} points for curves this large; use a larger one")
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    out = np.empty((total, 2))
    for members, ctrl in groups.values():
        local = np.repeat(np.arange(len(members)), counts[members])
        starts = np.repeat(offsets[members], counts[members])
        first = np.repeat(np.cumsum(counts[members]) - counts[members], counts[members])
        step = np.arange(len(local)) - first
        t = step / (counts[members][local] - 1)
        (x,) = bernstein.evaluate(ctrl, t, 0, local)
        out[starts + step] = x
    return out, counts


def flatten_curves(curves: Sequence, tolerance: float) -> list[np.ndarray]:
    """One polyline (N_i, 2) per curve, each within ``tolerance`` of its curve (bound, see module doc)."""
    if not curves:
        return []
    out, counts = _batched(curves, tolerance)
    return np.split(out, np.cumsum(counts)[:-1])


def flatten_contour(curves: Sequence, tolerance: float) -> np.ndarray:
    """One polyline through consecutive joined curves (each shared end point once), within ``tolerance``."""
    if not curves:
        return np.empty((0, 2))
    out, counts = _batched(curves, tolerance)
    ends = np.cumsum(counts)
    starts = ends - counts
    scale = max(float(np.abs(out).max()), 1.0)
    gaps = np.hypot(*(out[starts[1:]] - out[ends[:-1] - 1]).T)
    if np.any(gaps > 1e-9 * scale):
        i = int(np.argmax(gaps > 1e-9 * scale))
        raise ValueError(f"curve {i + 1} does not start where curve {i} ends (gap {gaps[i]:.3g})")
    keep = np.ones(len(out), dtype=bool)
    keep[starts[1:]] = False
    return out[keep]
