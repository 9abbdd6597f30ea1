"""Error-bounded fitting of a polygonal chain by an A-spline (Bajaj-Xu III §2, L55-91, with §4 and §5).

1. Simplify the chain by Douglas-Peucker at eps_d: chain and simplified chain are within eps_d of each
   other both ways (core.aspline.chain).
2. Vertex tangents (bisectors; per side at corners) and, for G2, curvatures.
3. Fit each edge inside a cell whose points are all within eps_i of the edge:
   - G1 (``continuity=1``, the paper's choice for image contours, L79-81): the D3 families on rectangles
     of half-width eps_i, Thm 5.1 (convex edge) or 5.2 (nonconvex);
   - G2 (``continuity=2``): the D4 families, Thm 4.3 (convex; the piece lies in the tangent triangle) or
     4.4 (nonconvex; skew cell of height eps_i), falling back to G1 Thm 4.1 / 4.2 where the curvature data
     do not fit, and to the G1 rectangle families where no parallelogram cell stays within eps_i of the
     edge (digest §6: such nodes become G1). A convex edge whose tangent triangle is taller than eps_i
     is split at its middle chain point (digest §7) and the tangents are estimated again.
   The free parameter is chosen inside its admissible interval to fit the edge's chain points.
4. Each piece runs from one end of its edge to the other inside its cell, so every edge point has a piece
   point on its perpendicular within eps_i, and every piece point is within eps_i of the edge: the spline
   and the chain are within eps_d + eps_i = epsilon of each other (Hausdorff) by construction.
   ``FitResult.error`` is that distance measured on dense samples (an upper bound of it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.spatial import cKDTree

from core.aspline import chain as chains
from core.aspline import families, implicit
from core.aspline.cell import DegenerateEdge, EdgeData, skew_cell, tangent_intersection
from core.aspline.curve import curve_of
from core.aspline.families import Family, Piece
from core.aspline.segment import BIG, MARGIN, clamp_bounds, segment_of
from core.model.contour import Contour, Node, NodeType, Segment, SegmentKind

# A convex G2 edge is split at most this many times over (each split halves its chain span).
MAX_SPLIT_ROUNDS = 12


@dataclass(frozen=True)
class FitResult:
    """A fitted contour, the chain indices of its nodes, the bound by construction and the measured
    symmetric (Hausdorff) distance between chain and spline."""

    contour: Contour
    vertices: np.ndarray
    bound: float
    error: float


def fit_chain(
    points,
    epsilon: float,
    closed: bool = True,
    corners=(),
    continuity: int = 1,
    corner_angle: float = 75.0,
    simplify_share: float = 0.5,
) -> FitResult:
    """An A-spline contour within ``epsilon`` of the chain ``points`` (N, 2), G1 or G2 at smooth nodes.

    ``corners``: chain indices that must be corner nodes; a turn sharper than ``corner_angle`` degrees
    also makes one. ``simplify_share``: the part of epsilon given to simplification, the rest to the cells.
    """
    if not epsilon > 0:
        raise ValueError(f"epsilon must be positive, got {epsilon}")
    if not 0 < simplify_share < 1:
        raise ValueError(f"simplify_share must lie in (0, 1), got {simplify_share}")
    if continuity not in (1, 2):
        raise ValueError(f"continuity must be 1 or 2, got {continuity}")
    raw = np.asarray(points, float)
    pts = chains.clean(raw, closed)
    remap = chains.index_map(raw, pts)
    eps_d, eps_i = simplify_share * epsilon, (1 - simplify_share) * epsilon
    keep = sorted({remap[int(c) % len(raw)] for c in corners})
    idx = chains.simplify(pts, eps_d, closed, keep)
    done: dict[bytes, tuple | None] = {}  # edges unchanged by a split round keep their fit
    for _ in range(MAX_SPLIT_ROUNDS):
        verts = pts[idx]
        t_out, t_in, corner = chains.tangents(verts, closed, np.isin(idx, keep), corner_angle)
        kappa = chains.curvatures(verts, corner) if continuity == 2 else np.zeros(len(verts))
        n = len(verts)
        fitted, splits = [], []
        for i in range(n if closed else n - 1):
            j = (i + 1) % n
            a, z = idx[i], idx[j] if j or not closed else idx[j] + len(pts)
            span = np.vstack([pts, pts])[a : z + 1] if closed else pts[a : z + 1]
            edge = (verts[i], t_out[i], kappa[i], verts[j], t_in[j], kappa[j])
            key = np.hstack([a, z, *edge]).tobytes()
            if key not in done:
                done[key] = _fit_edge(edge, continuity, eps_i, span, epsilon)
            out = done[key]
            if out is None:
                splits.append((a + z) // 2 % len(pts))
            fitted.append(out)
        if not splits:
            break
        idx = np.array(sorted(set(idx.tolist()) | set(splits)))
    else:
        raise ValueError("could not bring every tangent triangle within epsilon")
    segments = [seg for seg, _ in fitted]
    nodes = []
    for i, ((x, y), c) in enumerate(zip(verts, corner, strict=True)):
        g2 = _is_g2(segments[i - 1]) and _is_g2(segments[i]) if closed or 0 < i < n - 1 else False
        kind = NodeType.CORNER if c else (NodeType.G2 if g2 else NodeType.SMOOTH)
        nodes.append(Node(float(x), float(y), kind))
    error = max(err for _, err in fitted)
    return FitResult(Contour(nodes, segments, closed), idx, epsilon, float(error))


def _is_g2(segment: Segment) -> bool:
    return segment.kind is SegmentKind.ASPLINE and Family(f"{segment.params['family']:.1f}").continuity == 2


def _fit_edge(data, continuity: int, eps: float, span: np.ndarray, epsilon: float):
    """(segment, measured distance) of one edge; None when a convex G2 edge must be split first.
    A line where no family fits the end data (both tangents along the edge)."""
    p0, t0, k0, p1, t1, k1 = data
    dense = chains.densify(span, epsilon / 10)
    try:
        edge = EdgeData.make(p0, t0, p1, t1, k0, k1)
        if edge.side() == 0:
            raise DegenerateEdge("straight edge")
        if continuity == 1:
            piece = _fit_rectangle(edge, eps, dense)
        else:
            piece = _fit_parallelogram(edge, eps, dense)
            if piece is None:
                if len(span) > 2:
                    return None
                piece = _fit_rectangle(edge, eps, dense)
    except DegenerateEdge:
        return Segment(SegmentKind.LINE), float(chains.segment_distance(dense, p0, p1).max())
    return segment_of(piece), measure(piece, span, dense, epsilon / 20)


def _fit_rectangle(edge: EdgeData, eps: float, dense: np.ndarray) -> Piece:
    family = Family.G1_CONVEX_D3.sibling(edge.convex())
    return _best(family, edge, eps, dense)


def _fit_parallelogram(edge: EdgeData, eps: float, dense: np.ndarray) -> Piece | None:
    """The G2 family of the edge's class, else its G1 sibling, where the cell stays within eps of the
    edge; else the G1 rectangle family (the node then joins G1). None when a convex edge's tangent
    triangle is taller than eps: the caller splits the edge."""
    reach = eps * (1 + 1e-9)
    try:
        if edge.convex():
            if _segment_distance(tangent_intersection(edge), edge) > reach:
                return None
        else:
            cell = skew_cell(edge, eps)
            if max(_segment_distance(cell.p2, edge), _segment_distance(cell.p3, edge)) > reach:
                return _fit_rectangle(edge, eps, dense)  # tangents so flat that the cell overhangs the edge
    except DegenerateEdge:  # Assumption 4.1 fails
        return _fit_rectangle(edge, eps, dense)
    for family in (Family.G2_CONVEX_D4, Family.G1_CONVEX_D4):
        family = family.sibling(edge.convex())
        try:
            return _best(family, edge, eps if family.size else None, dense)
        except DegenerateEdge:
            continue
    return _fit_rectangle(edge, eps, dense)


def _segment_distance(p: np.ndarray, edge: EdgeData) -> float:
    return float(chains.segment_distance(p[None], edge.p0, edge.p1)[0])


def _best(family: Family, edge: EdgeData, size: float | None, dense: np.ndarray) -> Piece:
    """The member nearest the chain points (least squares of the first-order distance |G| / |grad G|),
    searched on a log scale from each finite end of the admissible interval."""
    lo, hi = families.interval(family, edge, size)
    c_lo, c_hi = clamp_bounds(lo, hi)
    if np.isfinite(lo):
        x_range, value = (np.log(MARGIN * max(1.0, abs(lo))), np.log(c_hi - lo)), lambda x: lo + np.exp(x)
    elif np.isfinite(hi):
        x_range, value = (np.log(MARGIN * max(1.0, abs(hi))), np.log(hi - c_lo)), lambda x: hi - np.exp(x)
    else:
        x_range, value = (-np.arcsinh(BIG), np.arcsinh(BIG)), np.sinh
    if family is Family.G1_CONVEX_D4:  # the cell stretches with lam

        def cost(x):
            piece = families.build(family, edge, float(np.clip(value(x), c_lo, c_hi)), size)
            return float(np.sum(implicit.distance(piece.b, piece.cell, dense) ** 2))

    else:  # one cell, and a net that is affine in the free parameter (every other family)
        a, z = (families.build(family, edge, v, size) for v in (c_lo, c_hi))
        slope = (z.b - a.b) / (c_hi - c_lo)
        distance = implicit.FixedDistance(a.b.shape, a.cell, dense)

        def cost(x):
            return float(np.sum(distance(a.b + (np.clip(value(x), c_lo, c_hi) - c_lo) * slope) ** 2))

    best = minimize_scalar(cost, bounds=x_range, method="bounded", options={"xatol": 1e-4})
    return families.build(family, edge, float(np.clip(value(best.x), c_lo, c_hi)), size)


def measure(piece: Piece, span: np.ndarray, dense: np.ndarray, step: float) -> float:
    """Symmetric distance between a piece and its sub-chain, as an upper bound: each dense chain point's
    distance to the nearest of the piece's samples (spaced at most 2 step), and each sample's distance to
    the chain plus half the largest gap between samples."""
    curve = curve_of(piece)
    k = int(np.clip(np.hypot(*piece.edge.chord) / step, 64, 20000))
    samples = curve.point(np.linspace(0.0, 1.0, k))
    gaps = np.hypot(*np.diff(samples, axis=0).T)
    while gaps.max() > 2 * step and len(samples) < 200_000:
        samples = curve.point(np.linspace(0.0, 1.0, 2 * len(samples)))
        gaps = np.hypot(*np.diff(samples, axis=0).T)
    to_curve = cKDTree(samples).query(dense)[0].max()
    to_chain = chains.polyline_distance(samples, span).max() + gaps.max() / 2
    return float(max(to_curve, to_chain))
