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
SPLIT_ABOVE = 64  # a piece asking for more chords than this is halved (see _refine)
MAX_HALVINGS = 30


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


def _refine(owner, start, width, ctrl, tol):
    """Halve the pieces whose bound asks for more than SPLIT_ABOVE chords, up to MAX_HALVINGS times.

    Uniform chords suit a piece whose |x''| is about even; where it is not (a heavy weight, a nearly
    retracted handle) halving isolates the fast part, so the rest needs far fewer points.
    """
    chords = segment_counts(ctrl, tol)
    split = chords > SPLIT_ABOVE
    if not split.any():  # the usual case: pieces of a curve are already in order
        order = np.argsort(owner, kind="stable")
        return owner[order], ctrl[order], chords[order]
    for _ in range(MAX_HALVINGS):
        if not split.any():
            break
        halves = bernstein.pieces(ctrl[split], 2)
        keep = ~split
        half = width[split] / 2
        owner = np.concatenate([owner[keep], np.repeat(owner[split], 2)])
        start = np.concatenate([start[keep], np.column_stack([start[split], start[split] + half]).ravel()])
        width = np.concatenate([width[keep], np.repeat(half, 2)])
        ctrl = np.concatenate([ctrl[keep], halves])
        chords = np.concatenate([chords[keep], segment_counts(halves, tol)])
        split = chords > SPLIT_ABOVE
    order = np.lexsort((start, owner))
    return owner[order], ctrl[order], chords[order]


def _batched(curves: Sequence, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """All polylines concatenated (in curve order) and the number of points of each.

    Rational curves are cut into RATIONAL_PIECES equal-parameter pieces first, each with its own bound:
    the pieces' weights are closer to equal, which makes the bound tighter (about 1.4 times the points
    that the true max|x''| of each piece would need, instead of up to 5 times). Pieces still needing
    many chords are halved further (``_refine``).
    """
    tol = check_tolerance(tolerance)
    hs = [c.homogeneous for c in curves]
    by_size: dict[int, list[int]] = {}
    for i, h in enumerate(hs):
        by_size.setdefault(len(h), []).append(i)
    units = []  # (owner curve per piece, control points, chords per piece), pieces in curve order
    for size, idx in by_size.items():
        members = np.array(idx)
        ctrl = np.stack([hs[i] for i in idx])
        if size == 2:
            units.append((members, ctrl, np.ones(len(idx), dtype=np.int64)))
            continue
        w = ctrl[:, :, 2]
        rational = w.max(axis=1) - w.min(axis=1) > 1e-14 * w.max(axis=1)
        poly, k = ~rational, RATIONAL_PIECES
        owner = np.concatenate([members[poly], np.repeat(members[rational], k)])
        start = np.concatenate([np.zeros(poly.sum()), np.tile(np.arange(k) / k, rational.sum())])
        width = np.concatenate([np.ones(poly.sum()), np.full(k * rational.sum(), 1.0 / k)])
        if rational.any():
            ctrl = np.concatenate([ctrl[poly], bernstein.pieces(ctrl[rational], k)])
        units.append(_refine(owner, start, width, ctrl, tol))
    counts = 1 + sum(np.bincount(owner, weights=chords, minlength=len(curves)) for owner, _, chords in units)
    counts = counts.astype(np.int64)
    total = int(counts.sum())
    if total > MAX_POINTS:
        raise ValueError(f"tolerance {tol:g} needs {total} points for curves this large; use a larger one")
    offsets = np.cumsum(counts) - counts
    out = np.empty((total, 2))
    for owner, ctrl, chords in units:
        # each piece's chords start after those of its curve's earlier pieces
        before = np.cumsum(chords) - chords
        _, first = np.unique(owner, return_index=True)
        base = np.repeat(before[first], np.diff(np.append(first, len(owner))))
        at = offsets[owner] + before - base
        last = np.append(first[1:], len(owner)) - 1
        end = ctrl[last, -1]
        out[offsets[owner[last]] + counts[owner[last]] - 1] = end[:, :2] / end[:, 2:]
        if ctrl.shape[1] == 2:
            out[at] = ctrl[:, 0, :2] / ctrl[:, 0, 2:]
            continue
        unit = np.repeat(np.arange(len(chords)), chords)
        step = np.arange(len(unit)) - np.repeat(before, chords)
        (x,) = bernstein.evaluate(ctrl, step / chords[unit], 0, unit)
        out[at[unit] + step] = x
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
