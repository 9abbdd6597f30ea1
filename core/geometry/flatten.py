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
from core.geometry.chain import CurveChain, pieces_of

# Refuse to produce more than this many points for one call: the tolerance is absurd for the size.
MAX_POINTS = 2_000_000
RATIONAL_PIECES = 4


def _max_norm(v: np.ndarray) -> np.ndarray:
    return np.sqrt((v * v).sum(axis=2)).max(axis=1)


def second_derivative_bound(ctrl: np.ndarray) -> np.ndarray:
    """Upper bound of |x''(t)| on [0, 1] for each curve of a (M, n+1, 3) homogeneous stack."""
    n = ctrl.shape[1] - 1
    if n < 2:
        return np.zeros(len(ctrl))
    w = ctrl[:, :, 2]
    pts = ctrl[:, :, :2] / w[:, :, None]
    centre = (pts.min(axis=1) + pts.max(axis=1)) / 2
    rel = pts - centre[:, None, :]
    wb = rel * w[:, :, None]
    a2 = n * (n - 1) * _max_norm(wb[:, 2:] - 2 * wb[:, 1:-1] + wb[:, :-2])
    radius = np.sqrt((rel * rel).sum(axis=2)).max(axis=1)
    a1 = n * _max_norm(wb[:, 1:] - wb[:, :-1])
    w1 = n * np.abs(w[:, 1:] - w[:, :-1]).max(axis=1)
    w2 = n * (n - 1) * np.abs(w[:, 2:] - 2 * w[:, 1:-1] + w[:, :-2]).max(axis=1)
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
    """All polylines concatenated (in curve order) and the number of points of each.

    Rational curves are cut into RATIONAL_PIECES equal-parameter pieces first, each with its own bound:
    the pieces' weights are closer to equal, which makes the bound tighter (about 1.4 times the
    points that the true max|x''| of each piece would need, instead of up to 5 times).
    """
    tol = check_tolerance(tolerance)
    hs = [c.homogeneous for c in curves]
    by_size: dict[int, list[int]] = {}
    for i, h in enumerate(hs):
        by_size.setdefault(len(h), []).append(i)
    # units: (curves, stacked control points, chords per unit (curves, k))
    units = []
    counts = np.ones(len(curves), dtype=np.int64)
    for size, idx in by_size.items():
        members = np.array(idx)
        ctrl = np.stack([hs[i] for i in idx])
        if size == 2:
            units.append((members, ctrl, np.ones((len(idx), 1), dtype=np.int64)))
            continue
        w = ctrl[:, :, 2]
        rational = w.max(axis=1) - w.min(axis=1) > 1e-14 * w.max(axis=1)
        if rational.any():
            k = RATIONAL_PIECES
            split = bernstein.pieces(ctrl[rational], k)
            units.append((members[rational], split, segment_counts(split, tol).reshape(-1, k)))
            members, ctrl = members[~rational], ctrl[~rational]
        if len(members):
            units.append((members, ctrl, segment_counts(ctrl, tol)[:, None]))
    for members, _, chords in units:
        counts[members] += chords.sum(axis=1)
    total = int(counts.sum())
    if total > MAX_POINTS:
        raise ValueError(f"tolerance {tol:g} needs {total} points for curves this large; use a larger one")
    offsets = np.cumsum(counts) - counts
    out = np.empty((total, 2))
    for members, ctrl, chords in units:
        # each unit's chords start after those of its curve's earlier units
        first = (offsets[members][:, None] + np.cumsum(chords, axis=1) - chords).ravel()
        m = chords.ravel()
        end = ctrl[chords.shape[1] - 1 :: chords.shape[1], -1]
        out[offsets[members] + counts[members] - 1] = end[:, :2] / end[:, 2:]
        if ctrl.shape[1] == 2:
            out[first] = ctrl[:, 0, :2] / ctrl[:, 0, 2:]
            continue
        unit = np.repeat(np.arange(len(m)), m)
        step = np.arange(len(unit)) - np.repeat(np.cumsum(m) - m, m)
        (x,) = bernstein.evaluate(ctrl, step / m[unit], 0, unit)
        out[first[unit] + step] = x
    return out, counts


def flatten_curves(curves: Sequence, tolerance: float) -> list[np.ndarray]:
    """One polyline (N_i, 2) per curve, each within ``tolerance`` of its curve (bound, see module doc)."""
    if not curves:
        return []
    if any(isinstance(c, CurveChain) for c in curves):
        return flatten_contours([pieces_of(c) for c in curves], tolerance)
    out, counts = _batched(curves, tolerance)
    return np.split(out, np.cumsum(counts)[:-1])


def flatten_contours(contours: Sequence[Sequence], tolerance: float) -> list[np.ndarray]:
    """One polyline per chain of joined curves (shared end points once), all computed in one batch.

    Each is within ``tolerance`` of its curves (bound, see module doc); a closed chain's polyline ends
    where it starts.
    """
    contours = [[p for c in chain for p in pieces_of(c)] for chain in contours]
    curves = [c for chain in contours for c in chain]
    if not curves:
        return [np.empty((0, 2)) for _ in contours]
    out, counts = _batched(curves, tolerance)
    ends = np.cumsum(counts)
    starts = ends - counts
    chain_of = np.repeat(np.arange(len(contours)), [len(chain) for chain in contours])
    joined = np.flatnonzero(chain_of[1:] == chain_of[:-1])
    scale = max(float(np.abs(out).max()), 1.0)
    gaps = np.hypot(*(out[starts[joined + 1]] - out[ends[joined] - 1]).T)
    if np.any(gaps > 1e-9 * scale):
        i = int(joined[np.argmax(gaps > 1e-9 * scale)])
        raise ValueError(f"curve {i + 1} does not start where curve {i} ends (gap {np.max(gaps):.3g})")
    keep = np.ones(len(out), dtype=bool)
    keep[starts[joined + 1]] = False
    lengths = np.array([len(chain) for chain in contours])
    sizes = np.bincount(chain_of, weights=counts, minlength=len(contours)).astype(np.int64)
    sizes -= np.maximum(lengths - 1, 0)
    return np.split(out[keep], np.cumsum(sizes)[:-1])


def flatten_contour(curves: Sequence, tolerance: float) -> np.ndarray:
    """One polyline through consecutive joined curves (each shared end point once), within ``tolerance``."""
    return flatten_contours([curves], tolerance)[0]
