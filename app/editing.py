"""Structural edits of contours, as plain functions on the model (no Qt), used by the tools and menus.

Each function changes the glyph or contour it is given in place; the caller wraps it in an undoable
GlyphEdit. Curves come from core.splines, so that splitting and converting keep the drawn shape.
"""

from __future__ import annotations

import math

import numpy as np

from core.aspline.segment import make_segment
from core.geometry import Bezier, CurveChain, RationalBezier
from core.model import Contour, Glyph, Node, NodeType, Segment, SegmentKind

CURVED = (SegmentKind.CUBIC, SegmentKind.QUADRATIC, SegmentKind.RATIONAL_CUBIC)


def node_sides(contour: Contour, node_index: int) -> tuple[int | None, int | None]:
    """The segments arriving at and leaving a node (None at the ends of an open contour)."""
    n = len(contour.nodes)
    arriving = (node_index - 1) % n if (contour.closed or node_index > 0) else None
    leaving = node_index if (contour.closed or node_index < n - 1) else None
    return (
        arriving if arriving is not None and arriving < len(contour.segments) else None,
        leaving if leaving is not None and leaving < len(contour.segments) else None,
    )


def _own_handles(seg: Segment) -> bool:
    """A curve with a free off-curve point at each end (not a conic's shared apex, not automatic tangents)."""
    return seg.kind in CURVED and len(seg.handles) >= 2


def attached_handles(contour: Contour, node_index: int) -> list[tuple[int, int]]:
    """The handles (segment, handle) that travel with a node: the first handle of the segment leaving it
    and the last handle of the segment arriving at it, when those are separate off-curve points."""
    arriving, leaving = node_sides(contour, node_index)
    out = []
    for seg_index, handle_pick in ((leaving, 0), (arriving, -1)):
        if seg_index is not None and _own_handles(contour.segments[seg_index]):
            seg = contour.segments[seg_index]
            out.append((seg_index, handle_pick % len(seg.handles)))
    return out


def line_tangent(contour: Contour, node_index: int) -> tuple[tuple[int, int], int, np.ndarray] | None:
    """For a smooth node between a line and a curve with its own handle ("tangent" node in Glyphs): the
    handle (segment, index), the line's far node, and the unit direction the handle must point (along the
    line, away from it), so that the curve leaves the line without a kink."""
    if contour.nodes[node_index].type == NodeType.CORNER:
        return None
    arriving, leaving = node_sides(contour, node_index)
    if arriving is None or leaving is None:
        return None
    n = len(contour.nodes)
    sides = [
        (contour.segments[arriving], (node_index - 1) % n),
        (contour.segments[leaving], (node_index + 1) % n),
    ]
    lines = [far for seg, far in sides if seg.kind == SegmentKind.LINE]
    curves = [(k, seg) for k, (seg, _) in enumerate(sides) if _own_handles(seg)]
    if len(lines) != 1 or len(curves) != 1:
        return None
    node, far = contour.nodes[node_index], contour.nodes[lines[0]]
    u = np.array([node.x - far.x, node.y - far.y])
    length = float(np.hypot(*u))
    if length == 0:
        return None
    k, seg = curves[0]
    handle = (arriving, len(seg.handles) - 1) if k == 0 else (leaving, 0)
    return handle, lines[0], u / length


MIN_HANDLE = 1.0  # font units: a handle held to a line stops this far from its node


def align_to_line(contour: Contour, node_index: int, project: bool = False) -> None:
    """Point the curve handle of a smooth node next to a line along the line: turned with its length kept
    (the node or the line moved), or, with ``project``, the dragged handle slid onto the line's extension."""
    found = line_tangent(contour, node_index)
    if found is None:
        return
    (si, hi), _, u = found
    node = contour.nodes[node_index]
    hx, hy = contour.segments[si].handles[hi]
    v = np.array([hx - node.x, hy - node.y])
    length = max(float(v @ u), MIN_HANDLE) if project else float(np.hypot(*v))
    contour.segments[si].handles[hi] = (node.x + length * u[0], node.y + length * u[1])


def make_smooth(contour: Contour, node_index: int) -> None:
    """Give a node just made smooth (or G2) one tangent: the handles either side are turned onto the line
    through them (lengths kept), or the curve's handle onto an adjacent line. Two lines stay as they are."""
    if line_tangent(contour, node_index) is not None:
        align_to_line(contour, node_index)
        return
    handles = attached_handles(contour, node_index)
    if len(handles) != 2:
        return
    node = np.array(contour.nodes[node_index].pos, float)
    (so, ho), (si, hi) = handles  # leaving first, then arriving
    out_h = np.array(contour.segments[so].handles[ho], float)
    in_h = np.array(contour.segments[si].handles[hi], float)
    d = out_h - in_h
    if not np.hypot(*d) > 0:
        return
    d /= np.hypot(*d)
    contour.segments[so].handles[ho] = tuple(node + float(np.hypot(*(out_h - node))) * d)
    contour.segments[si].handles[hi] = tuple(node - float(np.hypot(*(in_h - node))) * d)


def opposite_handle(contour: Contour, seg_index: int, handle_index: int) -> tuple[int, int, int] | None:
    """For a handle next to a smooth node, (node, segment, handle) of the handle on the node's other side."""
    seg = contour.segments[seg_index]
    n = len(contour.nodes)
    if not _own_handles(seg):
        return None
    if handle_index == 0:
        node = seg_index
        other_seg = (seg_index - 1) % n if (contour.closed or seg_index > 0) else None
        pick = -1
    elif handle_index == len(seg.handles) - 1:
        node = (seg_index + 1) % n
        other_seg = node if (contour.closed or node < n - 1) else None
        pick = 0
    else:
        return None
    if other_seg is None or other_seg >= len(contour.segments) or contour.nodes[node].type == NodeType.CORNER:
        return None
    other = contour.segments[other_seg]
    if not _own_handles(other):
        return None
    return node, other_seg, pick % len(other.handles)


def keep_smooth(contour: Contour, seg_index: int, handle_index: int) -> None:
    """After a handle moved, turn the opposite handle of a smooth node to stay collinear (its length kept)."""
    found = opposite_handle(contour, seg_index, handle_index)
    if found is None:
        return
    node_index, other_seg, other_handle = found
    node = contour.nodes[node_index]
    hx, hy = contour.segments[seg_index].handles[handle_index]
    dx, dy = hx - node.x, hy - node.y
    length = math.hypot(dx, dy)
    ox, oy = contour.segments[other_seg].handles[other_handle]
    other_length = math.hypot(ox - node.x, oy - node.y)
    if length > 0:
        contour.segments[other_seg].handles[other_handle] = (
            node.x - dx / length * other_length,
            node.y - dy / length * other_length,
        )


def segment_from_curve(kind: SegmentKind, curve, params: dict[str, float]) -> Segment:
    """A model segment of ``kind`` drawing exactly ``curve`` (a piece of a split segment)."""
    points = [tuple(map(float, p)) for p in np.asarray(curve.points)]
    if kind == SegmentKind.LINE:
        return Segment(SegmentKind.LINE)
    weights = curve.standard_form().weights if isinstance(curve, RationalBezier) else np.ones(len(points))
    if kind == SegmentKind.CONIC:
        return Segment(SegmentKind.CONIC, [points[1]], {"weight": float(weights[1])})
    if kind == SegmentKind.RATIONAL_CUBIC:
        # Sarfraz (3.1): inner weights v/3 and w/3 once the end weights are 1
        v, w = 3.0 * float(weights[1]), 3.0 * float(weights[2])
        return Segment(SegmentKind.RATIONAL_CUBIC, points[1:3], {**params, "v": v, "w": w})
    return Segment(kind, points[1:-1], dict(params))


def insert_node(contour: Contour, seg_index: int, t: float, curve) -> int:
    """Put a new node on segment ``seg_index`` at parameter t of its curve; return the new node's index.
    Lines, cubics, conics and hand-set rational cubics are split exactly; a scheme-driven rational cubic
    (no handles) gets a new interpolation point and its scheme re-derives the tangents."""
    if isinstance(curve, CurveChain):
        # a TrueType run: its implied on-curve points become nodes (the same curve), then the piece is split
        piece, u = curve.piece_at(t)
        _open_run(contour, seg_index, curve)
        if u == 0.0:
            return seg_index + piece
        return insert_node(contour, seg_index + piece, u, curve.curves[piece])
    seg = contour.segments[seg_index]
    if seg.kind == SegmentKind.ASPLINE:
        return _split_aspline(contour, seg_index, t, curve)
    x, y = (float(v) for v in np.asarray(curve.point(t)))
    if seg.kind == SegmentKind.LINE or (seg.kind == SegmentKind.RATIONAL_CUBIC and not seg.handles):
        first, second = seg.copy(), seg.copy()
    else:
        a, b = curve.split(t)
        first, second = (
            segment_from_curve(seg.kind, a, seg.params),
            segment_from_curve(seg.kind, b, seg.params),
        )
    smooth = NodeType.CORNER if seg.kind == SegmentKind.LINE else NodeType.SMOOTH
    contour.nodes.insert(seg_index + 1, Node(x, y, smooth))
    contour.segments[seg_index : seg_index + 1] = [first, second]
    return seg_index + 1


ASPLINE_SPLIT_ERROR = 0.1  # font units: cubics standing for the halves of an implicit A-spline piece


def _exact_pieces(half) -> list[tuple[Segment, tuple[float, float]]]:
    """(segment, end point) of the segments drawing one half of an A-spline piece."""
    if isinstance(half, RationalBezier) and len(half.points) in (3, 4):
        kind = SegmentKind.CONIC if len(half.points) == 3 else SegmentKind.RATIONAL_CUBIC
        return [(segment_from_curve(kind, half, {}), tuple(map(float, half.end)))]
    cubics, _ = half.to_cubics(ASPLINE_SPLIT_ERROR)
    return [(segment_from_curve(SegmentKind.CUBIC, Bezier(c), {}), tuple(map(float, c[3]))) for c in cubics]


def _split_aspline(contour: Contour, seg_index: int, t: float, curve) -> int:
    """Insert a node on an A-spline segment. A sub-arc of a piece is in general no member of a family on
    a smaller cell, so the halves keep the drawn shape in exact form instead: a rational piece (min(m, n) = 1
    families) as its two rational halves (conic or rational cubic segments); an implicit (2,2) piece as
    cubics within ASPLINE_SPLIT_ERROR (smooth nodes where a half needs more than one). Either half can be
    made an A-spline again."""
    first, second = (_exact_pieces(half) for half in curve.split(t))
    pieces = first + second
    contour.nodes[seg_index + 1 : seg_index + 1] = [Node(x, y, NodeType.SMOOTH) for _, (x, y) in pieces[:-1]]
    contour.segments[seg_index : seg_index + 1] = [segment for segment, _ in pieces]
    return seg_index + len(first)


def _open_run(contour: Contour, seg_index: int, run: CurveChain) -> None:
    """Replace a quadratic segment of several handles by one quadratic per handle, with smooth nodes at
    the implied on-curve points in between."""
    pieces = run.curves
    contour.segments[seg_index : seg_index + 1] = [
        Segment(SegmentKind.QUADRATIC, [tuple(map(float, p.points[1]))]) for p in pieces
    ]
    for k, p in enumerate(pieces[:-1]):
        contour.nodes.insert(seg_index + k + 1, Node(float(p.end[0]), float(p.end[1]), NodeType.SMOOTH))


def merged_segment(first: Segment, second: Segment, start: Node, end: Node) -> Segment:
    """One segment standing for two consecutive ones once the node between them is deleted: two lines
    give a line, a scheme-driven rational cubic stays one, anything else becomes a cubic keeping the
    outer handles (a missing handle sits on its node)."""
    if first.kind == SegmentKind.LINE and second.kind == SegmentKind.LINE:
        return Segment(SegmentKind.LINE)
    for seg in (first, second):
        if seg.kind == SegmentKind.RATIONAL_CUBIC and not seg.handles:
            return seg.copy()
    h0 = first.handles[0] if first.handles else start.pos
    h1 = second.handles[-1] if second.handles else end.pos
    return Segment(SegmentKind.CUBIC, [h0, h1])


def delete_nodes(glyph: Glyph, selected: dict[int, set[int]]) -> None:
    """Delete nodes ({contour: {node indices}}); the segments on each side merge into one. A contour left
    with fewer than two nodes is removed."""
    for ci in sorted(selected, reverse=True):
        contour = glyph.contours[ci]
        for ni in sorted(selected[ci], reverse=True):
            n = len(contour.nodes)
            if contour.closed:
                before = (ni - 1) % n
                contour.segments[before] = merged_segment(
                    contour.segments[before],
                    contour.segments[ni],
                    contour.nodes[before],
                    contour.nodes[(ni + 1) % n],
                )
                del contour.segments[ni]
            elif ni in (0, n - 1):
                if contour.segments:  # an end node takes its one segment along
                    contour.segments.pop(0 if ni == 0 else -1)
            else:
                contour.segments[ni - 1] = merged_segment(
                    contour.segments[ni - 1],
                    contour.segments[ni],
                    contour.nodes[ni - 1],
                    contour.nodes[ni + 1],
                )
                del contour.segments[ni]
            del contour.nodes[ni]
        if len(contour.nodes) < 2:
            del glyph.contours[ci]
        else:
            contour.validate()


def break_contour(glyph: Glyph, ci: int, ni: int) -> None:
    """Cut the contour at node ni: a closed contour opens there (the node becomes both ends); an open
    contour splits into two."""
    contour = glyph.contours[ci]
    node = contour.nodes[ni]
    if contour.closed:
        nodes = contour.nodes[ni:] + contour.nodes[:ni] + [node.copy()]
        segments = contour.segments[ni:] + contour.segments[:ni]
        nodes[0].type = nodes[-1].type = NodeType.CORNER
        glyph.contours[ci] = Contour(nodes, segments, False, dict(contour.params))
        return
    if ni in (0, len(contour.nodes) - 1):
        return
    first = Contour(contour.nodes[: ni + 1], contour.segments[:ni], False, dict(contour.params))
    second = Contour(
        [node.copy()] + contour.nodes[ni + 1 :], contour.segments[ni:], False, dict(contour.params)
    )
    first.nodes[-1].type = second.nodes[0].type = NodeType.CORNER
    glyph.contours[ci : ci + 1] = [first, second]


def _coincide(a: Node, b: Node) -> bool:
    return math.isclose(a.x, b.x, abs_tol=1e-9) and math.isclose(a.y, b.y, abs_tol=1e-9)


def join_contours(glyph: Glyph, end_a: tuple[int, int], end_b: tuple[int, int]) -> None:
    """Join two end nodes of open contours (contour, node). The same contour's two ends close it; ends of
    different contours make one contour. Coincident ends merge into one node, others get a line."""
    (ca, na), (cb, nb) = end_a, end_b
    a, b = glyph.contours[ca], glyph.contours[cb]
    if a.closed or b.closed:
        raise ValueError("only open contours can be joined")
    for c, n in ((a, na), (b, nb)):
        if n not in (0, len(c.nodes) - 1):
            raise ValueError("only the end nodes of open contours can be joined")
    if ca == cb:
        if _coincide(a.nodes[0], a.nodes[-1]):
            last = a.nodes.pop()
            a.nodes[0].type = last.type if last.type != NodeType.CORNER else a.nodes[0].type
        else:
            a.segments.append(Segment(SegmentKind.LINE))
        a.closed = True
        a.validate()
        return
    first = a if na == len(a.nodes) - 1 else a.reversed()
    second = b if nb == 0 else b.reversed()
    nodes = [n.copy() for n in first.nodes]
    segments = [s.copy() for s in first.segments]
    if _coincide(first.nodes[-1], second.nodes[0]):
        nodes.pop()
    else:
        segments.append(Segment(SegmentKind.LINE))
    nodes += [n.copy() for n in second.nodes]
    segments += [s.copy() for s in second.segments]
    joined = Contour(nodes, segments, False, dict(a.params))
    glyph.contours[min(ca, cb)] = joined
    del glyph.contours[max(ca, cb)]


def _tangent_apex(p0, d0, p1, d1) -> tuple[float, float] | None:
    """Where the end tangents of a segment meet, when they meet ahead of the start and behind the end."""
    matrix = np.array([[d0[0], -d1[0]], [d0[1], -d1[1]]], dtype=float)
    if abs(np.linalg.det(matrix)) < 1e-9 * (np.linalg.norm(d0) * np.linalg.norm(d1) + 1e-12):
        return None
    s, u = np.linalg.solve(matrix, np.asarray(p1, float) - np.asarray(p0, float))
    if s <= 0 or u <= 0:
        return None
    x, y = np.asarray(p0, float) + s * np.asarray(d0, float)
    return float(x), float(y)


def convert_segment(contour: Contour, seg_index: int, kind: SegmentKind, curve) -> None:
    """Change a segment's kind, keeping its shape as far as the new kind can: end tangents are taken from
    the current curve (Hermite handles for a cubic, the tangents' intersection as a conic's apex, the
    fitting G1 rectangle family of an A-spline, Bajaj-Xu III Thms 5.1/5.2). Raises DegenerateEdge
    (a ValueError) when the end tangents admit no A-spline, leaving the contour unchanged."""
    seg = contour.segments[seg_index]
    if seg.kind == kind:
        return
    start, end = contour.segment_ends(seg_index)
    p0, p1 = np.array(start.pos), np.array(end.pos)
    d0, d1 = np.asarray(curve.derivative(0.0), float), np.asarray(curve.derivative(1.0), float)
    if kind == SegmentKind.LINE:
        new = Segment(SegmentKind.LINE)
    elif kind == SegmentKind.RATIONAL_CUBIC:
        new = Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 3.0, "w": 3.0})
    elif kind == SegmentKind.ASPLINE:
        new = make_segment(start.pos, end.pos, tuple(d0), tuple(d1))
    elif kind == SegmentKind.CUBIC:
        h0, h1 = p0 + d0 / 3.0, p1 - d1 / 3.0
        new = Segment(SegmentKind.CUBIC, [tuple(map(float, h0)), tuple(map(float, h1))])
    else:  # conic or quadratic: one apex
        apex = _tangent_apex(p0, d0, p1, d1)
        if apex is None:
            chord = p1 - p0
            normal = np.array([-chord[1], chord[0]]) / 2.0
            apex = tuple(map(float, (p0 + p1) / 2 + normal))
        if kind == SegmentKind.QUADRATIC:
            new = Segment(SegmentKind.QUADRATIC, [apex])
        else:
            middle = (p0 + p1) / 2
            axis = np.asarray(apex) - middle
            along = float(
                np.dot(np.asarray(curve.point(0.5), float) - middle, axis) / max(np.dot(axis, axis), 1e-12)
            )
            along = min(max(along, 0.01), 0.99)
            new = Segment(SegmentKind.CONIC, [apex], {"weight": along / (1 - along)})
    contour.segments[seg_index] = new
