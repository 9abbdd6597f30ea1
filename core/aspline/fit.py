"""Error-bounded fitting of a polygonal chain by a G1 A-spline (Bajaj-Xu III §2 (c), L79-81, and §5).

1. Simplify the chain by Douglas-Peucker at eps_d (distance to the *segment*): every chain point between
   two kept vertices is within eps_d of their edge, and as the chain runs from one end of the edge to the
   other, every point of the edge is within eps_d of the chain (the digest's advice, §1: repeated
   neighbour tests lose the bound, Douglas-Peucker keeps it).
2. Give each vertex a tangent: the bisector of its two edges (so Assumption 5.1 holds); a corner (a
   listed one, a turn sharper than ``corner_angle``, a reversal, an open end) gets one tangent per side,
   mirrored from the far end of the edge as a circular arc would be; an edge with corners at both ends
   is a straight line.
3. Fit each edge with the D3 family of its class, Thm 5.1 (convex) or 5.2 (nonconvex), in the rectangle
   of half-width eps_i round it; the free parameter is chosen inside its admissible interval to fit the
   chain points of the edge (least squares across the edge). Every piece is a graph over its edge inside
   the rectangle, so chain and spline are within eps_d + eps_i = eps of each other (Hausdorff, both
   ways) by construction; ``FitResult.error`` is the distance measured on dense samples.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from core.aspline import families, rectangle
from core.aspline.cell import DegenerateEdge, EdgeData
from core.aspline.curve import curve_of
from core.aspline.families import Family
from core.aspline.segment import MARGIN, clamp_bounds, segment_of
from core.model.contour import Contour, Node, NodeType, Segment, SegmentKind

# Turns sharper than this (degrees) are treated as reversals: the bisector tangent is undefined there.
REVERSAL_ANGLE = 170.0


@dataclass(frozen=True)
class FitResult:
    """A fitted contour, the chain indices of its nodes, the bound by construction and the measured
    symmetric (Hausdorff) distance between chain and spline."""

    contour: Contour
    vertices: np.ndarray
    bound: float
    error: float


def _clean(points, closed: bool) -> np.ndarray:
    pts = np.asarray(points, float)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"a chain is an (N, 2) array of points, got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("chain points must be finite")
    keep = np.ones(len(pts), bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 0
    pts = pts[keep]
    if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) < (3 if closed else 2):
        raise ValueError(
            f"a {'closed' if closed else 'open'} chain needs more distinct points, got {len(pts)}"
        )
    return pts


def segment_distance(q: np.ndarray, a: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Distances of points q (N, 2) from the segment a-z."""
    d = z - a
    dd = float(d @ d)
    s = np.clip((q - a) @ d / dd, 0.0, 1.0) if dd > 0 else np.zeros(len(q))
    return np.hypot(*(q - a - s[:, None] * d).T)


def polyline_distance(q: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distances of points q (N, 2) from the polyline (M, 2), in blocks of points."""
    a, d = line[:-1], np.diff(line, axis=0)
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    out = []
    for block in np.array_split(q, max(1, len(q) * len(a) // 200_000)):
        r = block[:, None, :] - a[None]
        s = np.clip(np.einsum("nmi,mi->nm", r, d) / dd, 0.0, 1.0)
        out.append(np.hypot(*np.moveaxis(r - s[..., None] * d, -1, 0)).min(axis=1))
    return np.concatenate(out)


def douglas_peucker(pts: np.ndarray, tol: float) -> np.ndarray:
    """Indices of the points Douglas-Peucker keeps from an open run (its ends always)."""
    keep = np.zeros(len(pts), bool)
    keep[[0, -1]] = True
    stack = [(0, len(pts) - 1)]
    while stack:
        a, z = stack.pop()
        if z - a < 2:
            continue
        d = segment_distance(pts[a + 1 : z], pts[a], pts[z])
        k = int(np.argmax(d))
        if d[k] > tol:
            keep[a + 1 + k] = True
            stack += [(a, a + 1 + k), (a + 1 + k, z)]
    return np.nonzero(keep)[0]


def simplify(pts: np.ndarray, tol: float, closed: bool, keep=()) -> np.ndarray:
    """Vertex indices of the simplified chain, ``keep`` among them; a closed chain is cut at its kept
    points (or at point 0 and the point farthest from it)."""
    n = len(pts)
    anchors = sorted({int(k) % n for k in keep} | ({0, n - 1} if not closed else set()))
    if closed and len(anchors) < 2:
        first = anchors[0] if anchors else 0
        far = int(np.argmax(np.hypot(*(pts - pts[first]).T)))
        anchors = sorted({first, far})
    runs = list(zip(anchors[:-1], anchors[1:], strict=True))
    if closed:
        runs.append((anchors[-1], anchors[0] + n))
    out = []
    ext = np.vstack([pts, pts]) if closed else pts
    for a, z in runs:
        out += [a + int(i) for i in douglas_peucker(ext[a : z + 1], tol)[:-1]]
    if not closed:
        out.append(n - 1)
    return np.array(sorted(i % n for i in out))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _mirror(t: np.ndarray, e: np.ndarray) -> np.ndarray:
    """t reflected in the edge direction e (unit): the other end tangent of a symmetric arc."""
    return 2 * (t @ e) * e - t


def tangents(verts: np.ndarray, closed: bool, corners: np.ndarray, corner_angle: float):
    """Unit tangents (t_out, t_in) per vertex, and the corner flags actually used."""
    n = len(verts)
    nxt = np.roll(verts, -1, axis=0) - verts
    e_out = nxt / np.hypot(*nxt.T)[:, None]
    e_in = np.roll(e_out, 1, axis=0)
    sin = e_in[:, 0] * e_out[:, 1] - e_in[:, 1] * e_out[:, 0]
    turn = np.degrees(np.abs(np.arctan2(sin, np.einsum("ij,ij->i", e_in, e_out))))
    corner = corners | (turn > min(corner_angle, REVERSAL_ANGLE))
    if not closed:
        corner[[0, -1]] = True
    t_out, t_in = np.empty_like(e_out), np.empty_like(e_out)
    smooth = ~corner
    bis = e_in[smooth] + e_out[smooth]
    t_out[smooth] = t_in[smooth] = bis / np.hypot(*bis.T)[:, None]
    edges = n if closed else n - 1
    for i in np.nonzero(corner)[0]:
        t_out[i] = e_out[i]
        t_in[i] = e_in[i]
    for i in np.nonzero(corner)[0]:
        j, h = (i + 1) % n, (i - 1) % n
        if i < edges or closed:
            t_out[i] = _mirror(t_in[j], e_out[i]) if smooth[j] else e_out[i]
        if i > 0 or closed:
            t_in[i] = _mirror(t_out[h], e_in[i]) if smooth[h] else e_in[i]
    return t_out, t_in, corner


def _fit_parameter(family: Family, edge: EdgeData, eps: float, data: np.ndarray) -> float:
    """The admissible free parameter whose piece is nearest (least squares across the edge) to data."""
    alpha, beta, cell = rectangle.slopes(edge, eps)
    lo, hi = clamp_bounds(*families.interval(family, edge, eps))
    uv = cell.to_uv(data)
    inside = (uv[:, 0] > 0) & (uv[:, 0] < 1)
    u, v = uv[inside, 0], uv[inside, 1]
    if family is Family.G1_CONVEX_D3:

        def value(x):
            return hi - np.exp(x)

        def net(x):
            return rectangle.thm51_net(alpha, beta, value(x))

    else:

        def value(x):
            return lo + np.exp(x)

        def net(x):
            return rectangle.thm52_net(alpha, beta, value(x))

    if not len(u):
        return families.default_value(family, edge, eps)
    best = minimize_scalar(
        lambda x: float(np.sum((rectangle.graph(net(x), u) - v) ** 2)),
        bounds=(np.log(MARGIN), np.log(hi - lo)),
        method="bounded",
        options={"xatol": 1e-4},
    )
    return float(np.clip(value(best.x), lo, hi))


def _densify(chain: np.ndarray, step: float) -> np.ndarray:
    """The polyline with extra points so that no gap exceeds step."""
    out = [chain[:1]]
    for a, z in zip(chain[:-1], chain[1:], strict=True):
        k = max(1, int(np.ceil(np.hypot(*(z - a)) / step)))
        out.append(a + np.outer(np.arange(1, k + 1) / k, z - a))
    return np.vstack(out)


def fit_chain(
    points,
    epsilon: float,
    closed: bool = True,
    corners=(),
    corner_angle: float = 75.0,
    simplify_share: float = 0.5,
) -> FitResult:
    """A G1 A-spline contour within ``epsilon`` of the chain ``points`` (N, 2). ``corners``: chain
    indices that must be corner nodes; ``simplify_share``: the part of epsilon given to simplification
    (the rest is the rectangles' half-width)."""
    if not epsilon > 0:
        raise ValueError(f"epsilon must be positive, got {epsilon}")
    if not 0 < simplify_share < 1:
        raise ValueError(f"simplify_share must lie in (0, 1), got {simplify_share}")
    raw = np.asarray(points, float)
    pts = _clean(raw, closed)
    remap = _index_map(raw, pts)
    eps_d, eps_i = simplify_share * epsilon, (1 - simplify_share) * epsilon
    keep = [remap[int(c)] for c in corners]
    idx = simplify(pts, eps_d, closed, keep)
    verts = pts[idx]
    flags = np.isin(idx, keep)
    t_out, t_in, corner = tangents(verts, closed, flags, corner_angle)
    n = len(verts)
    edges = n if closed else n - 1
    segments, worst = [], 0.0
    for i in range(edges):
        j = (i + 1) % n
        a, z = idx[i], idx[j] if j or not closed else idx[j] + len(pts)
        chain = np.vstack([pts, pts])[a : z + 1] if closed else pts[a : z + 1]
        seg, err = _fit_edge(verts[i], t_out[i], verts[j], t_in[j], eps_i, chain, epsilon / 10)
        segments.append(seg)
        worst = max(worst, err)
    nodes = [
        Node(float(x), float(y), NodeType.CORNER if c else NodeType.SMOOTH)
        for (x, y), c in zip(verts, corner, strict=True)
    ]
    return FitResult(Contour(nodes, segments, closed), idx, epsilon, float(worst))


def _index_map(raw: np.ndarray, pts: np.ndarray) -> dict[int, int]:
    """Index in the cleaned chain of each raw index (duplicates map to the point they repeat)."""
    out, j = {}, 0
    for i, p in enumerate(raw):
        if j + 1 < len(pts) and np.array_equal(p, pts[j + 1]):
            j += 1
        out[i] = j
    return out


def _fit_edge(p0, t0, p1, t1, eps: float, chain: np.ndarray, step: float) -> tuple[Segment, float]:
    """The segment of one edge (a line when no D3 family fits the end data) and its measured distance
    from the sub-chain."""
    data = _densify(chain, step)
    try:
        edge = EdgeData.make(p0, t0, p1, t1)
        if edge.side() == 0:
            raise DegenerateEdge("straight edge")
        family = Family.G1_CONVEX_D3.sibling(edge.convex())
        piece = families.build(family, edge, _fit_parameter(family, edge, eps, data), eps)
    except DegenerateEdge:
        return Segment(SegmentKind.LINE), float(segment_distance(data, np.asarray(p0), np.asarray(p1)).max())
    return segment_of(piece), measure(piece, chain, data)


def measure(piece, chain: np.ndarray, data: np.ndarray) -> float:
    """Symmetric distance between a D3 piece and its sub-chain (data = the chain densified): each data
    point's offset across the edge to the graph v(u) (an upper bound of its distance), or beyond the
    edge's ends its distance to the nearer end; and the distance to the chain of dense curve samples
    plus half their largest gap."""
    uv = piece.cell.to_uv(data)
    width = float(np.hypot(*(piece.cell.p2 - piece.cell.p1)))
    inside = (uv[:, 0] >= 0) & (uv[:, 0] <= 1)
    across = np.abs(rectangle.graph(piece.b, uv[inside, 0]) - uv[inside, 1]) * width
    beyond = data[~inside]
    ends = np.minimum(*(np.hypot(*(beyond - p).T) for p in (piece.edge.p0, piece.edge.p1)))
    length = float(np.hypot(*piece.edge.chord))
    samples = curve_of(piece).point(np.linspace(0.0, 1.0, int(np.clip(4 * length / width, 32, 4000))))
    gap = float(np.hypot(*np.diff(samples, axis=0).T).max()) / 2
    to_chain = polyline_distance(samples, chain).max() + gap
    return float(max(across.max(initial=0.0), ends.max(initial=0.0), to_chain))
