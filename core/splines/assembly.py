"""From a contour to per-segment control data: fixed segments, circular arcs by tangent, rational cubic runs.

The outline assembly of digest §5.9. Lines, hand-set cubics and conics are built from their own data and fix
the tangents at their end nodes. A *run* is a maximal chain of scheme-driven rational cubics between corner
nodes, fixed segments and open ends; its tangents come from the contour's scheme (C1 local or C2 global) with
the fixed tangents as clamped ends. Node types are honoured everywhere:

* smooth: the tangent at the node is shared (G1). A fixed neighbour's tangent enters a run as d/|chord|
  scaled by the run segment's chord, which is C1 in the chord-length parametrisation, (5.13)-(5.14) with h.
* g2: inside a run the node takes the C2 row (3.27), so curvature is continuous as well; next to a fixed
  segment the tangent's length s at the node is solved so that the run's curvature equals the fixed
  segment's there (Farin (12.5) as kappa_- = kappa_+: 2 cross(T, w Delta - D_1(s)) = h kappa s^2), and in
  the C1 scheme the next node takes a C2 row so that s has something to act on.
* corner: the run ends there with an estimated end tangent.

Circular arcs by tangent continue the previous segment's end tangent; a run end that feeds one uses its
points-only end estimate, so no cycle of dependencies can arise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.model import Contour, NodeType, SegmentKind
from core.splines import conics, tangents
from core.splines.ends import end_curvature, end_derivative
from core.splines.parameters import ConicSpec, Settings, conic_spec, is_auto, settings, shape
from core.splines.rational_cubic import hermite_controls
from core.splines.rows import Rows

# A tangent shorter than this fraction of its segment's chord (per unit parameter) counts as zero.
_MIN_TANGENT = 1e-9


@dataclass(slots=True)
class Run:
    """A chain of scheme-driven rational cubic segments: segments[j] joins nodes[j] to nodes[j+1]."""

    segments: list[int]
    nodes: list[int]
    cyclic: bool


@dataclass(slots=True)
class Plan:
    """What does not change while nodes move: settings, segment roles, runs."""

    settings: Settings
    closed: bool
    n: int
    fixed: list[int]
    arcs: list[int]
    runs: list[Run]
    conic_specs: dict[int, ConicSpec]
    v: np.ndarray
    w: np.ndarray
    node_types: list[NodeType]


def plan(contour: Contour) -> Plan:
    contour.validate()
    s = settings(contour)
    n = len(contour.nodes)
    nseg = len(contour.segments)
    if n < 2:
        raise ValueError("a contour needs at least two nodes")
    v = np.full(nseg, 3.0)
    w = np.full(nseg, 3.0)
    fixed, arcs, specs = [], [], {}
    for i, seg in enumerate(contour.segments):
        if seg.kind == SegmentKind.RATIONAL_CUBIC:
            v[i], w[i] = shape(seg)
        if is_auto(seg):
            continue
        if seg.kind == SegmentKind.CONIC:
            specs[i] = conic_spec(seg)
            if specs[i].form == "tangent_arc":
                arcs.append(i)
                continue
        fixed.append(i)
    types = [nd.type for nd in contour.nodes]
    p = Plan(s, contour.closed, n, fixed, arcs, _runs(contour, types), specs, v, w, types)
    if s.continuity == "c2":
        bad = [i for r in p.runs for i in r.segments if not (v[i] > 2.0 and w[i] > 2.0)]
        if bad:
            raise ValueError(f"the C2 scheme needs v, w > 2 (Sarfraz (3.28)); segment {bad[0]} has less")
    return p


def _runs(contour: Contour, types: list[NodeType]) -> list[Run]:
    n = len(contour.nodes)
    nseg = len(contour.segments)
    auto = [is_auto(s) for s in contour.segments]
    if not any(auto):
        return []

    def breaks_at(node: int) -> bool:
        """A run cannot continue through this node."""
        if types[node] == NodeType.CORNER:
            return True
        if not contour.closed and node in (0, n - 1):
            return True
        return not (auto[(node - 1) % nseg] and auto[node % nseg])

    if contour.closed and all(auto) and not any(breaks_at(k) for k in range(n)):
        return [Run(list(range(n)), list(range(n)) + [0], True)]
    starts = [k for k in range(nseg) if auto[k] and (breaks_at(k) or (not contour.closed and k == 0))]
    runs = []
    for k in starts:
        segs = [k]
        j = k
        while True:
            nxt = (j + 1) % n
            if not contour.closed and nxt >= nseg:
                break
            if breaks_at(nxt) or nxt == k:
                break
            segs.append(nxt)
            j = nxt
        nodes = segs + [(segs[-1] + 1) % n]
        runs.append(Run(segs, nodes, False))
    return runs


@dataclass(slots=True)
class Fit:
    """Control data of every segment: (points, weights) with weights None for polynomial curves."""

    controls: list[tuple[np.ndarray, np.ndarray | None]]
    run_points: list[np.ndarray]  # per run: (m, 4, 2), in run order
    run_weights: list[np.ndarray]


def _chord(f: np.ndarray, i: int, n: int) -> float:
    return float(np.hypot(*(f[(i + 1) % n] - f[i])))


def _fixed_controls(contour: Contour, f: np.ndarray, i: int, spec: ConicSpec | None, tangent=None):
    seg = contour.segments[i]
    n = len(f)
    f0, f1 = f[i], f[(i + 1) % n]
    kind = seg.kind
    if kind == SegmentKind.LINE:
        return np.array([f0, f1]), None
    if kind in (SegmentKind.CUBIC, SegmentKind.QUADRATIC):
        need = 2 if kind == SegmentKind.CUBIC else 1
        if len(seg.handles) != need:
            have = len(seg.handles)
            raise ValueError(f"segment {i}: a {kind.value} segment needs {need} handle(s), has {have}")
        return np.vstack([f0, np.asarray(seg.handles, float), f1]), None
    if kind == SegmentKind.RATIONAL_CUBIC:
        if len(seg.handles) != 2:
            raise ValueError(f"segment {i}: a rational cubic takes 0 or 2 handles, has {len(seg.handles)}")
        v, w = shape(seg)
        return np.vstack([f0, np.asarray(seg.handles, float), f1]), np.array([1.0, v / 3, w / 3, 1.0])
    apex, weight = _conic(spec, f0, f1, tangent)
    return np.vstack([f0, apex, f1]), np.array([1.0, weight, 1.0])


def _conic(spec: ConicSpec, f0: np.ndarray, f1: np.ndarray, tangent) -> tuple[np.ndarray, float]:
    val = spec.values
    if spec.form == "tangent_arc":
        return conics.tangent_arc(f0, f1, tangent)
    if spec.form == "radius":
        return conics.radius_arc(f0, f1, val["radius"])
    if spec.form == "centre":
        return conics.centre_arc(f0, f1, np.array([val["centre_x"], val["centre_y"]]))
    if spec.form == "ellipse":
        centre = np.array([val["centre_x"], val["centre_y"]])
        return conics.elliptic_arc(f0, f1, centre, val["rx"], val["ry"], val["angle"])
    if spec.form == "through":
        point = np.array([val["through_x"], val["through_y"]])
        return conics.through_point(f0, f1, point, val["weight"], val.get("u"))
    return conics.general(f0, f1, spec.apex, val["weight"])


def fit(contour: Contour, p: Plan) -> Fit:
    """Compute every segment's control data for the contour's current node positions."""
    f = np.array([nd.pos for nd in contour.nodes], float)
    nseg = len(contour.segments)
    controls: list = [None] * nseg
    for i in p.fixed:
        try:
            controls[i] = _fixed_controls(contour, f, i, p.conic_specs.get(i))
        except ValueError as exc:
            raise ValueError(f"segment {i}: {exc}") from None
    auto_end = _points_only_run_ends(f, p)
    for i in _arc_order(p, nseg):
        prev = (i - 1) % nseg
        if i == 0 and not p.closed:
            raise ValueError("segment 0: a circular arc by tangent needs a segment before it")
        if controls[prev] is not None:
            pts, wts = controls[prev]
            t = end_derivative(pts, _ones(pts, wts), True)
        else:
            t = auto_end[prev]
        try:
            controls[i] = _fixed_controls(contour, f, i, p.conic_specs[i], t)
        except ValueError as exc:
            raise ValueError(f"segment {i}: {exc}") from None
    run_points, run_weights = [], []
    for run in p.runs:
        pts, wts = _fit_run(f, p, run, controls, contour)
        for j, i in enumerate(run.segments):
            controls[i] = (pts[j], None if np.all(wts[j] == 1.0) else wts[j])
        run_points.append(pts)
        run_weights.append(wts)
    return Fit(controls, run_points, run_weights)


def _ones(pts: np.ndarray, wts: np.ndarray | None) -> np.ndarray:
    return np.ones(len(pts)) if wts is None else wts


def _arc_order(p: Plan, nseg: int) -> list[int]:
    """Tangent arcs in an order where each one's predecessor comes first (chains follow the contour)."""
    arcs = set(p.arcs)
    if arcs and len(arcs) == nseg and p.closed:
        raise ValueError("a contour made only of circular arcs by tangent has no tangent to start from")
    order = []
    for i in sorted(arcs):
        if (i > 0 or p.closed) and (i - 1) % nseg in arcs:
            continue
        j = i
        while j in arcs and j not in order:
            order.append(j)
            j = (j + 1) % nseg
    return order


def _points_only_run_ends(f: np.ndarray, p: Plan) -> dict[int, np.ndarray]:
    """For each run that ends where a tangent arc starts: its last segment -> the points-only end tangent."""
    nseg = len(p.v)
    ends = {}
    for run in p.runs:
        last = run.segments[-1]
        if (last + 1) % nseg in p.arcs:
            pts = f[run.nodes]
            third = pts[-3] if len(pts) > 2 else None
            ends[last] = -tangents.end_estimate(p.settings.ends, pts[-1], pts[-2], third)
    return ends


def _knots(chords: np.ndarray, s: Settings) -> np.ndarray:
    if s.continuity == "c2" and s.knots == "chord":
        return chords
    return np.ones_like(chords)


def _fit_run(f: np.ndarray, p: Plan, run: Run, controls: list, contour: Contour):
    s = p.settings
    n = p.n
    nseg = len(p.v)
    segs = np.array(run.segments)
    pts = f[run.nodes]
    chords = np.hypot(*(pts[1:] - pts[:-1]).T)
    if np.any(chords == 0.0):
        j = int(np.argmin(chords))
        raise ValueError(f"nodes {run.nodes[j]} and {run.nodes[j + 1] % n} coincide")
    h = _knots(chords, s)
    v, w = p.v[segs], p.w[segs]
    m = len(segs)
    big_n = m if run.cyclic else m + 1
    node_ids = run.nodes[:big_n]
    types = [p.node_types[k] for k in node_ids]
    g2end: list[tuple[int, np.ndarray, float, float]] = []  # (row, unit tangent, target curvature, guess)

    # the two ends: a fixed neighbour clamps the tangent (or, at a g2 node, its direction); else free
    ends = {}
    if not run.cyclic:
        for row, other_seg, at_end in ((0, (segs[0] - 1) % nseg, True), (m, (segs[-1] + 1) % nseg, False)):
            node = node_ids[row]
            free = (not p.closed and node in (0, n - 1)) or p.node_types[node] == NodeType.CORNER
            ends[row] = None if free else (controls[other_seg], at_end, _chord(f, other_seg, n))
    marching = s.continuity == "c1" and s.tangents == "conic_marching"
    columns = 2 + 2 * sum(1 for r, e in ends.items() if e is not None and types[r] == NodeType.G2)
    rows = Rows(big_n, columns, run.cyclic)
    d_known = np.zeros((big_n, 2))
    col = 2
    for row, e in ends.items():
        seg_j = 0 if row == 0 else m - 1
        scale = chords[seg_j] / h[seg_j]
        if e is None:
            continue
        (npts, nwts), at_end, nchord = e
        if nchord == 0.0:
            raise ValueError(f"node {node_ids[row]}: the neighbouring segment has zero length")
        d = end_derivative(npts, _ones(npts, nwts), at_end) / nchord * scale
        if types[row] == NodeType.G2:
            length = float(np.hypot(*d))
            if length == 0.0:
                raise ValueError(f"node {node_ids[row]}: the neighbouring segment has no tangent there")
            kappa = end_curvature(npts, _ones(npts, nwts), at_end)
            g2end.append((row, d / length, kappa, length))
            rows.rhs[row, col : col + 2] = d / length
            rows.rhs[row, :2] = 0.0
            col += 2
        else:
            d_known[row] = d
    # free ends (corner / open end): estimates or natural rows
    for row, e in ends.items():
        if e is not None:
            continue
        seg_j = 0 if row == 0 else m - 1
        node = node_ids[row]
        if s.ends == "natural" and not marching:
            (rows.natural_start if row == 0 else rows.natural_end)(pts, h, v, w)
            continue
        other = m if row == 0 else 0
        if m == 1 and ends.get(other) is not None and types[other] != NodeType.G2:
            c = pts[1] - pts[0]
            c = c / np.hypot(*c)
            dk = d_known[other]
            d_known[row] = 2.0 * (c @ dk) * c - dk  # the clamped tangent mirrored: an isosceles arc
        elif s.tangents == "kochanek_bartels" and (p.closed or 0 < node < n - 1):
            t_in, t_out = tangents.kochanek_bartels(
                f[(node - 1) % n][None], f[node][None], f[(node + 1) % n][None], **_kb(s.numbers)
            )
            d_known[row] = (t_out if row == 0 else t_in)[0] / h[seg_j]
        elif row == 0:
            third = pts[2] if m > 1 else None
            d_known[row] = tangents.end_estimate(s.ends, pts[0], pts[1], third) / h[seg_j]
        else:
            third = pts[-3] if m > 1 else None
            d_known[row] = -tangents.end_estimate(s.ends, pts[-1], pts[-2], third) / h[seg_j]

    if marching:
        d = _march(pts, v, w, d_known, ends, types, node_ids, run.cyclic, g2end)
    else:
        interior = np.arange(0 if run.cyclic else 1, big_n if run.cyclic else m)
        if s.continuity == "c2":
            c2_rows = interior
        else:
            is_c2 = np.array([types[k] == NodeType.G2 for k in interior], dtype=bool)
            for row, *_ in g2end:
                near = 1 if row == 0 else m - 1
                if 0 < near < m:
                    is_c2[interior == near] = True
            c2_rows = interior[is_c2]
            local = interior[~is_c2]
            if len(local):
                prev = pts[(local - 1) % m] if run.cyclic else pts[local - 1]
                d_known[local] = tangents.interior(s.tangents, prev, pts[local], pts[local + 1], s.numbers)
        for row in range(big_n):
            if rows.known[row] and not any(row == g[0] for g in g2end):
                rows.rhs[row, :2] = d_known[row]
        rows.consistency(c2_rows, pts, h, v, w)
        x = rows.solve()
        d = x[:, :2].copy()
        if g2end:
            amounts = _solve_g2_lengths(x, g2end, pts, h, v, w, m, node_ids)
            for k, a in enumerate(amounts):
                d += a * x[:, 2 + 2 * k : 4 + 2 * k]
    if run.cyclic:
        d = np.vstack([d, d[:1]])
    lengths = np.hypot(*d.T)
    seg_for_node = np.minimum(np.arange(len(d)), m - 1)
    small = lengths * h[seg_for_node] < _MIN_TANGENT * chords[seg_for_node]
    if np.any(small):
        k = run.nodes[int(np.argmax(small))]
        raise ValueError(f"node {k}: the tangent has zero length (the contour turns back); make it a corner")
    return hermite_controls(pts[:-1], pts[1:], d[:-1], d[1:], h, v, w)


def _kb(numbers: dict[str, float]) -> dict[str, float]:
    return {"tension": numbers["tension"], "bias": numbers["bias"], "continuity": numbers["continuity"]}


def _march(pts, v, w, d_known, ends, types, node_ids, cyclic, g2end):
    m = len(pts) - 1
    gamma = 0.5 * (v + w) - 1.0
    interior_g2 = [node_ids[k] for k in range(1, m) if types[k] == NodeType.G2]
    if interior_g2 or g2end:
        node = interior_g2[0] if interior_g2 else node_ids[g2end[0][0]]
        raise ValueError(f"node {node}: conic-marching tangents give C1 only, not g2")
    if cyclic:
        start = tangents.conic_marching_periodic(pts, gamma)
        return tangents.conic_marching(pts, gamma, start)[:-1]
    if ends.get(m) is not None:
        raise ValueError(
            f"node {node_ids[m]}: conic-marching tangents are all fixed by the first; this smooth node "
            "cannot also follow its neighbour: make it a corner"
        )
    return tangents.conic_marching(pts, gamma, d_known[0])


def _solve_g2_lengths(x, g2end, pts, h, v, w, m, node_ids) -> list[float]:
    """Tangent lengths at g2 nodes next to fixed segments: kappa of the run there = kappa of the neighbour.

    At the start: 2 cross(T, w_0 Delta_0 - D_1) = h_0 kappa s^2; at the end: 2 cross(T, D_{m-1} - v Delta) =
    h kappa r^2 (from corrected (3.26)); D_1 and D_{m-1} are affine in the unknown lengths (superposition).
    """
    q = len(g2end)

    def cross(a, b):
        return a[0] * b[1] - a[1] * b[0]

    # residual_k(a) = c0_k + sum_j c_kj a_j - hk kappa_k a_k^2
    c0 = np.zeros(q)
    c = np.zeros((q, q))
    quad = np.zeros(q)
    for k, (row, t, kappa, _) in enumerate(g2end):
        if row == 0:
            delta = (pts[1] - pts[0]) / h[0]
            c0[k] = 2 * cross(t, w[0] * delta - x[1, :2])
            for j in range(q):
                c[k, j] = -2 * cross(t, x[1, 2 + 2 * j : 4 + 2 * j])
            quad[k] = h[0] * kappa
        else:
            delta = (pts[m] - pts[m - 1]) / h[m - 1]
            c0[k] = 2 * cross(t, x[m - 1, :2] - v[m - 1] * delta)
            for j in range(q):
                c[k, j] = 2 * cross(t, x[m - 1, 2 + 2 * j : 4 + 2 * j])
            quad[k] = h[m - 1] * kappa
    guess = np.array([g[3] for g in g2end])

    def fail(k):
        raise ValueError(
            f"node {node_ids[g2end[k][0]]}: no tangent length makes the curvature equal across this g2 node "
            "(the curves bend apart); make it smooth or move a node"
        )

    if q == 1:
        a2, a1, a0 = -quad[0], c[0, 0], c0[0]
        roots = np.roots([a2, a1, a0]) if abs(a2) > 1e-300 else np.array([-a0 / a1] if a1 else [])
        roots = roots[np.isreal(roots)].real if len(roots) else roots
        roots = roots[roots > 0]
        if len(roots) == 0:
            fail(0)
        return [float(roots[np.argmin(abs(roots - guess[0]))])]
    a = guess.copy()
    for _ in range(60):
        res = c0 + c @ a - quad * a * a
        jac = c - np.diag(2 * quad * a)
        try:
            step = np.linalg.solve(jac, -res)
        except np.linalg.LinAlgError:
            fail(0)
        a = a + step
        if np.all(np.abs(step) <= 1e-14 * (1 + np.abs(a))):
            break
    res = c0 + c @ a - quad * a * a
    scale = np.abs(c0) + np.abs(c) @ np.abs(a) + np.abs(quad) * a * a + 1e-300
    bad = np.flatnonzero((a <= 0) | ~np.isfinite(a) | (np.abs(res) > 1e-9 * scale))
    if len(bad):
        fail(int(bad[0]))
    return [float(t) for t in a]
