"""Stage 6 option: curvature-continuous (G2) smooth joins, ``CaptureOptions.continuity = "g2"``.

The fit leaves every smooth node G1: the handles either side lie on one line through the node. The end
curvature of a (rational) Bézier is kappa = c h / a^2 (Farin (11.9), core.splines.ends): a = the length of
the node's handle, h = the distance of the next control point from the tangent line, c = (n-1)/n times the
weight ratio w0 w2 / w1^2 (2/3 for a cubic, 2w/v^2 and 2v/w^2 at the two ends of a Sarfraz rational cubic,
1/(2 w^2) for a conic). Sliding the node along its handle line, between the two handle points A and B, keeps
the line, the handles' directions and both h; only the two a change, as t L and (1 - t) L (L = |AB|).
kappa_in = kappa_out then has the one solution t = sqrt(c0 h0) / (sqrt(c0 h0) + sqrt(c1 h1)). At a node on
an x/y extremum the line is axis-aligned, so the node stays on an extremum with axis-aligned handles.

Cubics and rational cubics decouple (a node's move changes no other node's curvature), so one pass is exact;
a conic's far-end curvature depends on its other node, so chains of conics take a few passes. Joins where
the curvature changes sign (an inflection: G2 would need a zero curvature, a different shape) or where the
slide would move the two pieces more than ``max_change`` px from their fitted shape stay G1; the others are
marked g2.
"""

from __future__ import annotations

from math import comb

import numpy as np

from core.capture.fit import Piece

PASSES = 4
CURVED = ("cubic", "rational_cubic", "conic")  # piece kinds with Bézier control points
MATCH = 1e-6  # relative curvature mismatch under which a join counts as G2


def _controls(piece: Piece, end: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Control points and standard weights of a curved piece (conic, cubic, Sarfraz rational cubic)."""
    points = np.array([piece.start, *piece.handles, end], float)
    if piece.kind == "conic":
        return points, np.array([1.0, piece.params["weight"], 1.0])
    if piece.kind == "rational_cubic":
        return points, np.array([1.0, piece.params["v"] / 3.0, piece.params["w"] / 3.0, 1.0])
    return points, np.ones(len(points))


def join_curvatures(pieces: list[Piece], k: int) -> tuple[float, float] | None:
    """Signed curvatures arriving at and leaving node k (the start of piece k), or None at a line or a
    zero-length handle."""
    from core.splines.ends import end_curvature  # core.splines loads the spline engine: only for g2

    before, after = pieces[k - 1], pieces[k]
    if before.kind not in CURVED or after.kind not in CURVED:
        return None
    try:
        into = end_curvature(*_controls(before, after.start), at_end=True)
        out = end_curvature(*_controls(after, pieces[(k + 1) % len(pieces)].start), at_end=False)
    except ValueError:
        return None
    return into, out


def _harmonised_node(pieces: list[Piece], k: int) -> np.ndarray | None:
    """Where node k makes its join G2 on its handle line, or None (an inflection, a line or no handle)."""
    kappas = join_curvatures(pieces, k)
    if kappas is None or kappas[0] * kappas[1] <= 0:
        return None
    a, b = pieces[k - 1].handles[-1], pieces[k].handles[0]
    p = pieces[k].start
    a_len, b_len = float(np.hypot(*(p - a))), float(np.hypot(*(b - p)))
    # c h = kappa a^2 on each side (c h stays fixed as the node slides)
    ch_in, ch_out = abs(kappas[0]) * a_len**2, abs(kappas[1]) * b_len**2
    t = np.sqrt(ch_in) / (np.sqrt(ch_in) + np.sqrt(ch_out))
    return a + t * (b - a)


def relative_jump(pieces: list[Piece], k: int) -> float | None:
    """|kappa_in - kappa_out| / max(|kappa_in|, |kappa_out|) at smooth node k, None where undefined."""
    kappas = join_curvatures(pieces, k)
    if kappas is None or not pieces[k].smooth_start:
        return None
    scale = max(abs(kappas[0]), abs(kappas[1]))
    return abs(kappas[0] - kappas[1]) / scale if scale > 0 else 0.0


def _sample(piece: Piece, end: np.ndarray, m: int = 24) -> np.ndarray:
    """m + 1 points of a curved piece (rational Bézier of any degree)."""
    points, weights = _controls(piece, end)
    n = len(points) - 1
    t = np.linspace(0.0, 1.0, m + 1)[:, None]
    basis = np.hstack([comb(n, i) * t**i * (1 - t) ** (n - i) for i in range(n + 1)]) * weights
    return (basis @ points) / basis.sum(axis=1, keepdims=True)


def _change(new: list[Piece], old: list[Piece], k: int) -> float:
    """How far the two pieces at node k moved from the fitted outline there (max distance, px)."""
    from core.capture.bezier_fit import distances_to_polyline

    def run(pieces: list[Piece]) -> np.ndarray:
        return np.vstack([_sample(pieces[j], pieces[(j + 1) % len(pieces)].start) for j in (k - 1, k)])

    return float(distances_to_polyline(run(old), run(new)).max())


def harmonise(pieces: list[Piece], max_change: float) -> list[Piece]:
    """The pieces with their smooth curve-to-curve joins made G2 (marked ``g2``) where sliding the node
    changes the two pieces either side by at most ``max_change`` px."""
    out = [Piece(p.kind, p.start.copy(), list(p.handles), dict(p.params), p.smooth_start) for p in pieces]
    if len(out) < 2:
        return out
    movable = [p.smooth_start for p in out]
    for _ in range(PASSES):
        for k, piece in enumerate(out):
            if not movable[k]:
                continue
            target = _harmonised_node(out, k)
            if target is not None:
                previous, piece.start = piece.start, target
                if _change(out, pieces, k) <= max_change:
                    continue
                piece.start = previous
            movable[k] = False
            piece.start = pieces[k].start.copy()
    for k, piece in enumerate(out):
        jump = relative_jump(out, k)
        piece.g2 = movable[k] and jump is not None and jump < MATCH
    return out
