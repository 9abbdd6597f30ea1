"""Tangents and control points of one run of scheme-driven rational cubics (digest §5.9, step 4).

A run's structure (which rows are estimated, clamped, C2, natural; which ends meet fixed segments) is planned
once per contour (``plan_run``); ``fit_run`` then only does numpy work on the current node positions, so that
refitting after a drag is cheap. Node types:

* smooth: one tangent at the node (G1). A fixed neighbour's tangent d enters as d/|chord| scaled by the run
  segment's chord: C1 in the chord-length parametrisation, Sarfraz (5.13)-(5.14) with h.
* g2: inside a run the node takes the C2 row (3.27). Next to a fixed segment (curvature kappa, unit tangent T)
  the tangent's length s is solved so that the curvatures agree (Farin (12.5) as kappa- = kappa+; from the
  corrected (3.26): 2 cross(T, w Delta - D_1) = h kappa s^2 at a run start), or, if the next node is smooth,
  that node's tangent turns instead (``_g2_ends``).
* corner: the run ends with an estimated end tangent (``core.splines.tangents``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.model import NodeType
from core.splines import tangents
from core.splines.ends import end_curvature, end_derivative
from core.splines.parameters import Settings
from core.splines.rational_cubic import hermite_controls
from core.splines.rows import Rows

# A tangent shorter than this fraction of its segment's chord (per unit parameter) counts as zero.
_MIN_TANGENT = 1e-9
# A g2 tangent length outside these multiples of the C1 length is a near-cusp or a loop, not a solution.
_G2_RATIO = (1e-3, 1e3)


@dataclass(slots=True)
class End:
    """One end of an open run: row 0 or m, and what lies beyond its node."""

    row: int
    node: int
    kind: str  # "free" (corner or open end), "clamp" (smooth, fixed neighbour) or "g2" (g2, fixed neighbour)
    neighbour: int  # the segment beyond the node
    natural: bool  # a free end with the natural end row
    kb_nodes: tuple[int, int] | None  # contour neighbours for a Kochanek-Bartels corner tangent


@dataclass(slots=True)
class RunPlan:
    """A chain of scheme-driven rational cubics: segments[j] joins nodes[j] to nodes[j+1]."""

    segments: np.ndarray
    nodes: np.ndarray  # m + 1 node indices (a cyclic run repeats its first node at the end)
    cyclic: bool
    v: np.ndarray
    w: np.ndarray
    ends: list[End]
    c2_rows: np.ndarray
    local_rows: np.ndarray
    smooth: np.ndarray  # per row: the node is smooth (may turn its tangent for a g2 neighbour)
    g2: np.ndarray  # per row: the node is g2
    settings: Settings

    @property
    def marching(self) -> bool:
        return self.settings.continuity == "c1" and self.settings.tangents == "conic_marching"


def plan_run(
    segments: list[int],
    cyclic: bool,
    n: int,
    closed: bool,
    types: list[NodeType],
    v: np.ndarray,
    w: np.ndarray,
    s: Settings,
) -> RunPlan:
    segs = np.array(segments)
    m = len(segs)
    nseg = len(v)
    nodes = np.append(segs, (segs[-1] + 1) % n)
    big_n = m if cyclic else m + 1
    rows_types = [types[k] for k in nodes[:big_n]]
    ends = []
    if not cyclic:
        for row, neighbour in ((0, (segs[0] - 1) % nseg), (m, (segs[-1] + 1) % nseg)):
            node = int(nodes[row])
            open_end = not closed and node in (0, n - 1)
            if open_end or types[node] == NodeType.CORNER:
                kind = "free"
            else:
                kind = "g2" if types[node] == NodeType.G2 else "clamp"
            kb = None
            if kind == "free" and s.tangents == "kochanek_bartels" and not open_end:
                kb = ((node - 1) % n, (node + 1) % n)
            natural = (
                kind == "free"
                and s.ends == "natural"
                and not (s.continuity == "c1" and s.tangents == "conic_marching")
            )
            ends.append(End(row, node, kind, neighbour, natural, kb))
    interior = np.arange(0, big_n) if cyclic else np.arange(1, m)
    g2 = np.array([t == NodeType.G2 for t in rows_types], dtype=bool)
    smooth = np.array([t == NodeType.SMOOTH for t in rows_types], dtype=bool)
    if s.continuity == "c2":
        c2_rows, local_rows = interior, interior[:0]
    else:
        c2_rows, local_rows = interior[g2[interior]], interior[~g2[interior]]
    return RunPlan(segs, nodes, cyclic, v[segs], w[segs], ends, c2_rows, local_rows, smooth, g2, s)


def end_tangent(data, at_end: bool) -> tuple[np.ndarray, float]:
    """A fixed segment's derivative at its start (or end) and its chord length; ``data`` is control data
    (points, weights or None) or, for kinds built elsewhere, a curve of the core.geometry protocol."""
    if isinstance(data, tuple):
        pts, wts = data
        wts = np.ones(len(pts)) if wts is None else wts
        return end_derivative(pts, wts, at_end), float(np.hypot(*(pts[-1] - pts[0])))
    return np.asarray(data.derivative(1.0 if at_end else 0.0)), float(np.hypot(*(data.end - data.start)))


def end_kappa(data, at_end: bool) -> float:
    """A fixed segment's signed curvature at its start (or end), Farin (11.9) on control data."""
    if isinstance(data, tuple):
        pts, wts = data
        return end_curvature(pts, np.ones(len(pts)) if wts is None else wts, at_end)
    return float(data.curvature(1.0 if at_end else 0.0))


def knots(chords: np.ndarray, s: Settings) -> np.ndarray:
    """Knot intervals h_i: chord lengths in the C2 scheme by default, else the book's unit spacing."""
    if s.continuity == "c2" and s.knots == "chord":
        return chords
    return np.ones_like(chords)


def points_only_end(rp: RunPlan, f: np.ndarray) -> np.ndarray:
    """The run's end tangent (per unit parameter of its last segment) from its points alone."""
    pts = f[rp.nodes]
    third = pts[-3] if len(pts) > 2 else None
    return -tangents.end_estimate(rp.settings.ends, pts[-1], pts[-2], third)


def fit_run(rp: RunPlan, f: np.ndarray, controls: list) -> tuple[np.ndarray, np.ndarray]:
    """Control points (m, 4, 2) and weights (m, 4) of the run for node positions f."""
    s = rp.settings
    pts = f[rp.nodes]
    diff = pts[1:] - pts[:-1]
    chords = np.hypot(diff[:, 0], diff[:, 1])
    if not chords.all():
        j = int(np.argmin(chords))
        raise ValueError(f"nodes {rp.nodes[j]} and {rp.nodes[j + 1]} coincide")
    h = knots(chords, s)
    v, w = rp.v, rp.w
    m = len(rp.segments)
    big_n = m if rp.cyclic else m + 1
    d = np.zeros((big_n, 2))
    g2end: list[tuple[int, np.ndarray, float, float]] = []  # (row, unit tangent, curvature, C1 length)
    for e in rp.ends:
        if e.kind == "free":
            continue
        at_end = e.row == 0
        derivative, chord = end_tangent(controls[e.neighbour], at_end)
        if chord == 0.0:
            raise ValueError(f"node {e.node}: the neighbouring segment has zero length")
        seg_j = 0 if e.row == 0 else m - 1
        dn = derivative / chord * (chords[seg_j] / h[seg_j])
        if e.kind == "clamp":
            d[e.row] = dn
            continue
        length = float(np.hypot(*dn))
        if length == 0.0:
            raise ValueError(f"node {e.node}: the neighbouring segment has no tangent there")
        g2end.append((e.row, dn / length, end_kappa(controls[e.neighbour], at_end), length))
    for e in rp.ends:
        if e.kind == "free" and not e.natural:
            d[e.row] = _free_end(rp, e, pts, f, h, d)
    if rp.marching:
        d = _march(rp, pts, v, w, d, g2end)
    else:
        if len(rp.local_rows):
            k = rp.local_rows
            prev = pts[(k - 1) % m] if rp.cyclic else pts[k - 1]
            d[k] = tangents.interior(s.tangents, prev, pts[k], pts[k + 1], s.numbers)
        if len(rp.c2_rows) or g2end or any(e.natural for e in rp.ends):
            d = _solve(rp, pts, h, d, g2end)
    if rp.cyclic:
        d = np.vstack([d, d[:1]])
    lengths = np.hypot(d[:, 0], d[:, 1])
    seg_for_node = np.minimum(np.arange(len(d)), m - 1)
    small = lengths * h[seg_for_node] < _MIN_TANGENT * chords[seg_for_node]
    if small.any():
        k = rp.nodes[int(np.argmax(small))]
        raise ValueError(f"node {k}: the tangent has zero length (the contour turns back); make it a corner")
    return hermite_controls(pts[:-1], pts[1:], d[:-1], d[1:], h, v, w)


def _free_end(rp: RunPlan, e: End, pts: np.ndarray, f: np.ndarray, h: np.ndarray, d: np.ndarray):
    m = len(rp.segments)
    seg_j = 0 if e.row == 0 else m - 1
    other = rp.ends[1] if e.row == 0 else rp.ends[0]
    if m == 1 and other.kind == "clamp":
        c = pts[1] - pts[0]
        c = c / np.hypot(*c)
        dk = d[other.row]
        return 2.0 * (c @ dk) * c - dk  # the clamped tangent mirrored in the chord: an isosceles arc
    if e.kb_nodes is not None:
        a, b = e.kb_nodes
        t_in, t_out = tangents.kochanek_bartels(
            f[a][None], f[e.node][None], f[b][None], **_kb(rp.settings.numbers)
        )
        return (t_out if e.row == 0 else t_in)[0] / h[seg_j]
    if e.row == 0:
        third = pts[2] if m > 1 else None
        return tangents.end_estimate(rp.settings.ends, pts[0], pts[1], third) / h[seg_j]
    third = pts[-3] if m > 1 else None
    return -tangents.end_estimate(rp.settings.ends, pts[-1], pts[-2], third) / h[seg_j]


def _kb(numbers: dict[str, float]) -> dict[str, float]:
    return {"tension": numbers["tension"], "bias": numbers["bias"], "continuity": numbers["continuity"]}


def _solve(rp: RunPlan, pts, h, d, g2end) -> np.ndarray:
    """The run's rows: known tangents, C2 rows (3.27), natural ends; g2 ends by superposition."""
    big_n = len(d)
    rows = Rows(big_n, 2 + 2 * len(g2end), rp.cyclic)
    rows.rhs[:, :2] = d
    for k, (row, t, _, _) in enumerate(g2end):
        rows.rhs[row, :2] = 0.0
        rows.rhs[row, 2 + 2 * k : 4 + 2 * k] = t
    for e in rp.ends:
        if e.natural:
            (rows.natural_start if e.row == 0 else rows.natural_end)(pts, h, rp.v, rp.w)
    rows.consistency(rp.c2_rows, pts, h, rp.v, rp.w)
    x = rows.solve()
    if not g2end:
        return x[:, :2]
    return _g2_ends(rp, rows, x, g2end, pts, h)


def _march(rp: RunPlan, pts, v, w, d, g2end) -> np.ndarray:
    m = len(rp.segments)
    gamma = 0.5 * (v + w) - 1.0
    interior = rp.g2[1:m] if not rp.cyclic else rp.g2
    if interior.any() or g2end:
        raise ValueError("conic-marching tangents give C1 only: a g2 node needs another tangent method")
    if rp.cyclic:
        start = tangents.conic_marching_periodic(pts, gamma)
        return tangents.conic_marching(pts, gamma, start)[:-1]
    if rp.ends[1].kind != "free":
        raise ValueError(
            f"node {rp.ends[1].node}: conic-marching tangents are all fixed by the first; this smooth node "
            "cannot also follow its neighbour: make it a corner"
        )
    return tangents.conic_marching(pts, gamma, d[0])


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _g2_ends(rp: RunPlan, rows: Rows, x, g2end, pts, h) -> np.ndarray:
    """Tangents of a run with g2 nodes next to fixed segments.

    Either the tangent lengths there are solved (``_solve_g2_lengths``; the C2 scheme's first choice, so C2
    holds at every interior node), or the length keeps its C1 value and the next node, if it is smooth, turns
    its tangent so that the curvature matches: 2 cross(T, w Delta - D_1 - lambda n) = h kappa s^2 is linear in
    lambda (n the normal of T), so this always succeeds; it is the C1 scheme's choice (local) and the C2
    scheme's fallback (that node is then G1 instead of C2).
    """
    m = len(h)
    v, w = rp.v, rp.w
    neighbours = [1 if row == 0 else m - 1 for row, *_ in g2end]
    relaxable = len(set(neighbours)) == len(neighbours) and all(
        0 < nb < m and rp.smooth[nb] for nb in neighbours
    )
    if rp.settings.continuity == "c2" or not relaxable:
        try:
            amounts = _solve_g2_lengths(x, g2end, pts, h, v, w, rp.nodes)
            d = x[:, :2].copy()
            for k, a in enumerate(amounts):
                d += a * x[:, 2 + 2 * k : 4 + 2 * k]
            return d
        except ValueError:
            if not relaxable:
                raise
    for row, t, _, length in g2end:
        rows.rhs[row, :2] = length * t
    d = rows.solve()[:, :2]
    for (row, t, kappa, s), nb in zip(g2end, neighbours, strict=True):
        normal = np.array([-t[1], t[0]])
        if row == 0:
            target = w[0] * _cross(t, (pts[1] - pts[0]) / h[0]) - 0.5 * h[0] * kappa * s * s
        else:
            target = v[m - 1] * _cross(t, (pts[m] - pts[m - 1]) / h[m - 1]) + 0.5 * h[m - 1] * kappa * s * s
        rows.known[nb] = True
        rows.rhs[nb, :2] = d[nb] + (target - _cross(t, d[nb])) * normal
    return rows.solve()[:, :2]


def _solve_g2_lengths(x, g2end, pts, h, v, w, nodes) -> list[float]:
    """Tangent lengths at g2 nodes next to fixed segments: kappa of the run there = kappa of the neighbour.

    At the start: 2 cross(T, w_0 Delta_0 - D_1) = h_0 kappa s^2; at the end: 2 cross(T, D_{m-1} - v Delta) =
    h kappa r^2 (from corrected (3.26)); D_1 and D_{m-1} are affine in the unknown lengths (superposition).
    """
    m = len(h)
    q = len(g2end)
    # residual_k(a) = c0_k + sum_j c_kj a_j - quad_k a_k^2
    c0, c, quad = np.zeros(q), np.zeros((q, q)), np.zeros(q)
    for k, (row, t, kappa, _) in enumerate(g2end):
        near, seg, sign = (1, 0, -1.0) if row == 0 else (m - 1, m - 1, 1.0)
        delta = (pts[seg + 1] - pts[seg]) / h[seg]
        own = w[0] * delta if row == 0 else v[m - 1] * delta
        c0[k] = 2 * _cross(t, sign * x[near, :2] - sign * own)
        for j in range(q):
            c[k, j] = 2 * sign * _cross(t, x[near, 2 + 2 * j : 4 + 2 * j])
        quad[k] = h[seg] * kappa
    guess = np.array([g[3] for g in g2end])
    lo, hi = _G2_RATIO[0] * guess, _G2_RATIO[1] * guess

    def fail(k: int):
        return ValueError(
            f"node {nodes[g2end[k][0]]}: no tangent length makes the curvature equal across this g2 node "
            "(the curves bend apart); make it smooth or move a node"
        )

    if q == 1:
        roots = np.roots([-quad[0], c[0, 0], c0[0]])
        roots = roots[np.isreal(roots)].real
        roots = roots[(roots > lo[0]) & (roots < hi[0])]
        if len(roots) == 0:
            raise fail(0)
        return [float(roots[np.argmin(abs(roots - guess[0]))])]
    a = guess.copy()
    for _ in range(60):
        res = c0 + c @ a - quad * a * a
        try:
            step = np.linalg.solve(c - np.diag(2 * quad * a), -res)
        except np.linalg.LinAlgError:
            raise fail(0) from None
        a = a + step
        if np.all(np.abs(step) <= 1e-14 * (1 + np.abs(a))):
            break
    res = c0 + c @ a - quad * a * a
    scale = np.abs(c0) + np.abs(c) @ np.abs(a) + np.abs(quad) * a * a + 1e-300
    bad = np.flatnonzero((a <= lo) | (a >= hi) | ~np.isfinite(a) | (np.abs(res) > 1e-9 * scale))
    if len(bad):
        raise fail(int(bad[0]))
    return [float(t) for t in a]
