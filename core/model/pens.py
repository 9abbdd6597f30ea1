"""The model meets fontTools pens: it draws into any pen and reads back from any pen or point pen.

The point-pen form is the primary one because it carries each node's smooth flag; ``draw_glyph`` into a
segment pen goes through fontTools' PointToSegmentPen, and reading from a segment pen goes through
SegmentToPointPen (which guesses smooth flags from collinear handles). Lines, cubics and quadratics map one to
one onto pen segments. The other kinds (conic, rational cubic, ...) have no pen equivalent: they are drawn
as their cubic approximation (``spline_cubics``), with the joins between the cubic pieces as extra smooth
on-curve points.

A TrueType contour made only of off-curve points becomes one node at the implied on-curve point between its
last and first off-curve points, with a single quadratic segment through all of them, marked by
``IMPLIED_NODE`` in the contour's params; it draws back as an all-off-curve contour while that node still
sits at the implied point.

Identifiers travel both ways: contours, points (nodes' own, the rest as their segment's ``point_labels``) and
components are drawn with the identifiers and names they were read with, and a closed contour starts its
points where it did in the file (``Contour.leading_offcurves``). ``slotted_points`` says which node or
segment each drawn point belongs to.
"""

from __future__ import annotations

import contextlib
from collections import Counter
from collections.abc import Sequence
from typing import Any

from fontTools.pens.basePen import decomposeSuperBezierSegment
from fontTools.pens.pointPen import AbstractPointPen, PointToSegmentPen, SegmentToPointPen

from core.model.contour import NO_LABEL, Contour, Node, NodeType, Point, PointLabel, Segment, SegmentKind
from core.model.glyph import Component, Glyph

# Contour params key marking a node that stands for TrueType's implied on-curve point (see module doc).
IMPLIED_NODE = "implied_node"

_POINT_TYPES = {SegmentKind.LINE: "line", SegmentKind.CUBIC: "curve", SegmentKind.QUADRATIC: "qcurve"}

# Segment kinds with no pen equivalent (conic, rational cubic, A-spline...): drawn by way of spline_cubics.
SPLINE_KINDS = frozenset(SegmentKind) - frozenset(_POINT_TYPES)

# Largest distance, in font units, between a SPLINE_KINDS segment and the cubics drawn for it.
CUBIC_MAX_ERROR = 0.01

# A point as a point pen sees it: position, segment type (None for off-curve), smooth flag.
PenPoint = tuple[Point, str | None, bool]


def draw_glyph(glyph: Glyph, pen: Any) -> None:
    """Draw the glyph's contours and components into a fontTools segment pen."""
    adapter = PointToSegmentPen(pen)
    for contour in glyph.contours:
        if contour.is_lone_point:
            pen.moveTo(contour.nodes[0].pos)  # a closed lone point, which the adapter would draw open
            pen.closePath()
        else:
            draw_contour_points(contour, adapter)
    for component in glyph.components:
        pen.addComponent(component.base, component.transform)


def draw_points(glyph: Glyph, point_pen: Any) -> None:
    """Draw the glyph's contours and components into a fontTools point pen, with their identifiers and the
    identifiers and names of their points."""
    for contour in glyph.contours:
        draw_contour_points(contour, point_pen)
    for component in glyph.components:
        point_pen.addComponent(component.base, component.transform, identifier=component.identifier)


def draw_contour_points(contour: Contour, point_pen: Any) -> None:
    slotted = slotted_points(contour)
    if not slotted:
        return
    labels = _labels_by_slot(contour, [slot for _, slot in slotted])
    point_pen.beginPath(identifier=contour.identifier)
    for ((pt, segment_type, smooth), _slot), (identifier, name) in zip(slotted, labels, strict=True):
        point_pen.addPoint(pt, segment_type, smooth=smooth, name=name, identifier=identifier)
    point_pen.endPath()


def contour_points(contour: Contour) -> list[PenPoint]:
    """The contour as point-pen points: on-curve nodes with their segment types, off-curve handles between."""
    return [point for point, _slot in slotted_points(contour)]


# Where a drawn point comes from: (node index, -1) for a node, (segment index, k) for the k-th point the
# segment draws before its end node (a handle, or a point of the cubics drawn for a SPLINE_KINDS segment).
Slot = tuple[int, int]


def slotted_points(contour: Contour) -> list[tuple[PenPoint, Slot]]:
    """``contour_points`` with the slot each point comes from (see ``Slot``)."""
    nodes, segments = contour.nodes, contour.segments
    if not nodes:
        return []
    if _is_implied_start(contour):
        return [((h, None, False), (0, k)) for k, h in enumerate(segments[0].handles)]
    cubics = spline_cubics(contour) if any(s.kind in SPLINE_KINDS for s in segments) else {}
    flat: list[tuple[PenPoint, Slot]] = []
    for i, seg in enumerate(segments):
        end_index = (i + 1) % len(nodes)
        end = nodes[end_index]
        end_smooth = end.type != NodeType.CORNER
        if seg.kind in SPLINE_KINDS:
            inner: list[PenPoint] = []
            pieces = cubics[i]
            for k, piece in enumerate(pieces):
                inner += [(_pt(piece[1]), None, False), (_pt(piece[2]), None, False)]
                if k < len(pieces) - 1:
                    inner.append((_pt(piece[3]), "curve", True))
            flat += [(p, (i, k)) for k, p in enumerate(inner)]
            flat.append(((end.pos, "curve", end_smooth), (end_index, -1)))
            continue
        _check_handles(seg)
        flat += [((h, None, False), (i, k)) for k, h in enumerate(seg.handles)]
        flat.append(((end.pos, _POINT_TYPES[seg.kind], end_smooth), (end_index, -1)))
    first = nodes[0]
    if not contour.closed:
        return [((first.pos, "move", first.type != NodeType.CORNER), (0, -1)), *flat]
    ordered = [flat[-1], *flat[:-1]]
    lead = 0
    while lead < min(contour.leading_offcurves, len(ordered) - 1) and ordered[-1 - lead][0][1] is None:
        lead += 1
    return ordered[len(ordered) - lead :] + ordered[: len(ordered) - lead]


def _labels_by_slot(contour: Contour, slots: list[Slot]) -> list[PointLabel]:
    """The (identifier, name) to draw each slot with: a node's own, a segment's while it has one per point."""
    drawn = Counter(i for i, k in slots if k >= 0)
    labels: list[PointLabel] = []
    for i, k in slots:
        if k < 0:
            node = contour.nodes[i]
            labels.append((node.identifier, node.name))
        else:
            seg_labels = contour.segments[i].point_labels
            labels.append(seg_labels[k] if len(seg_labels) == drawn[i] else NO_LABEL)
    return labels


def label_points(contour: Contour, labels: Sequence[PointLabel]) -> None:
    """Give the contour's nodes and segments the (identifier, name) of the points it draws, in drawing
    order (as read from a .glif whose points it draws); ValueError unless there is one label per point."""
    slotted = slotted_points(contour)
    if len(slotted) != len(labels):
        raise ValueError(f"{len(labels)} point labels for a contour of {len(slotted)} points")
    inner: dict[int, list[PointLabel]] = {}
    for (_point, (i, k)), label in zip(slotted, labels, strict=True):
        if k < 0:
            contour.nodes[i].identifier, contour.nodes[i].name = label
        else:
            inner.setdefault(i, []).append(label)
    for i, seg in enumerate(contour.segments):
        got = inner.get(i, [])
        seg.point_labels = tuple(got) if any(label != NO_LABEL for label in got) else ()


def spline_cubics(contour: Contour) -> dict[int, list[Any]]:
    """Cubic pieces (arrays of 4 points) for each SPLINE_KINDS segment of the contour, by segment index.

    This is the one place where segment kinds without a pen equivalent become drawable: the spline engine
    (core.splines) builds the contour's curves and core.geometry approximates them by cubics within
    CUBIC_MAX_ERROR, all of the contour's curves in one batch.
    """
    from core.geometry import curves_to_cubics
    from core.splines import build_contour

    curves = build_contour(contour)
    indices = [i for i, seg in enumerate(contour.segments) if seg.kind in SPLINE_KINDS]
    converted = curves_to_cubics([curves[i] for i in indices], CUBIC_MAX_ERROR)
    return {i: pieces for i, (pieces, _error) in zip(indices, converted, strict=True)}


def _pt(p: Sequence[float]) -> Point:
    return (float(p[0]), float(p[1]))


def _check_handles(seg: Segment) -> None:
    n = len(seg.handles)
    if (
        (seg.kind == SegmentKind.LINE and n)
        or (seg.kind == SegmentKind.CUBIC and n != 2)
        or (seg.kind == SegmentKind.QUADRATIC and not n)
    ):
        raise ValueError(f"a {seg.kind} segment cannot have {n} handles")


def _is_implied_start(contour: Contour) -> bool:
    if not (contour.params.get(IMPLIED_NODE) and contour.closed and len(contour.nodes) == 1):
        return False
    seg = contour.segments[0]
    if seg.kind != SegmentKind.QUADRATIC or len(seg.handles) < 2:
        return False
    return contour.nodes[0].pos == _midpoint(seg.handles[-1], seg.handles[0])


def _midpoint(a: Point, b: Point) -> Point:
    return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)


class ModelPointPen(AbstractPointPen):
    """A point pen that collects what is drawn into it as model contours and components, with the
    identifiers of contours, points and components.

    ``labels`` holds, per contour, the (identifier, name) of its points as drawn, for a reader that puts
    them on contours of its own that draw the same points (``label_points``).
    """

    def __init__(self) -> None:
        self.contours: list[Contour] = []
        self.components: list[Component] = []
        self.labels: list[list[PointLabel]] = []
        self._points: list[PenPoint] | None = None
        self._labels: list[PointLabel] = []
        self._labelled = False  # whether any point of the current path has an identifier or a name
        self._identifier: str | None = None

    def beginPath(self, identifier: str | None = None, **kwargs: Any) -> None:
        self._points, self._labels, self._identifier, self._labelled = [], [], identifier, False

    def addPoint(
        self,
        pt: tuple[float, float],
        segmentType: str | None = None,
        smooth: bool = False,
        name: str | None = None,
        identifier: str | None = None,
        **kwargs: Any,
    ) -> None:
        if self._points is None:
            raise ValueError("addPoint outside beginPath/endPath")
        self._points.append(((pt[0], pt[1]), segmentType, bool(smooth)))
        if identifier is None and name is None:
            self._labels.append(NO_LABEL)  # shared, so that unlabelled points allocate nothing
        else:
            self._labels.append((identifier, name))
            self._labelled = True

    def endPath(self) -> None:
        if self._points is None:
            raise ValueError("endPath without beginPath")
        if self._points:
            contour = contour_from_points(self._points)
            contour.identifier = self._identifier
            if self._labelled:
                # a curve of more than two handles draws back as several cubics: its labels cannot be placed
                with contextlib.suppress(ValueError):
                    label_points(contour, self._labels)
            self.contours.append(contour)
            self.labels.append(self._labels)
        self._points = None

    def addComponent(self, baseGlyphName: str, transformation: Any, identifier: str | None = None, **kw):
        self.components.append(Component(baseGlyphName, tuple(transformation), identifier))


class ModelPen(SegmentToPointPen):
    """A segment pen that collects what is drawn into it as model contours (smooth flags guessed)."""

    def __init__(self) -> None:
        self.model = ModelPointPen()
        super().__init__(self.model, guessSmooth=True)

    @property
    def contours(self) -> list[Contour]:
        return self.model.contours

    @property
    def components(self) -> list[Component]:
        return self.model.components


def contour_from_points(points: Sequence[PenPoint]) -> Contour:
    """Build a contour from one point-pen path (UFO point types: move, line, curve, qcurve, None)."""
    if all(t is None for _, t, _ in points):
        handles = [p for p, _, _ in points]
        node = Node(*_midpoint(handles[-1], handles[0]), NodeType.SMOOTH)
        return Contour([node], [Segment(SegmentKind.QUADRATIC, handles)], True, {IMPLIED_NODE: "true"})
    closed = points[0][1] != "move"
    lead = 0
    if closed:
        lead = next(i for i, (_, t, _) in enumerate(points) if t is not None)
        points = [*points[lead:], *points[:lead]]
    nodes = [_node(points[0])]
    segments: list[Segment] = []
    offs: list[Point] = []
    for p in [*points[1:], points[0]] if closed else points[1:]:
        pt, segment_type, _ = p
        if segment_type is None:
            offs.append(pt)
            continue
        if segment_type == "move":
            raise ValueError("a 'move' point in the middle of a contour")
        _add_segment(nodes, segments, segment_type, offs, p)
        offs = []
    if offs:
        raise ValueError("an open contour ends with off-curve points")
    if closed:
        nodes.pop()  # the loop came back to the first node
    return Contour(nodes, segments, closed, leading_offcurves=lead)


def _node(p: PenPoint) -> Node:
    (x, y), _, smooth = p
    return Node(x, y, NodeType.SMOOTH if smooth else NodeType.CORNER)


def _add_segment(
    nodes: list[Node], segments: list[Segment], segment_type: str, offs: list[Point], end: PenPoint
) -> None:
    """Append the segment ending at ``end`` (and its end node); a curve with more than two off-curve
    points (a 'super Bezier') becomes several cubics, as fontTools' BasePen draws it."""
    if segment_type == "line" or not offs:
        if segment_type == "line" and offs:
            raise ValueError("off-curve points before a 'line' point")
        segments.append(Segment(SegmentKind.LINE))
    elif segment_type == "qcurve" or len(offs) == 1:
        segments.append(Segment(SegmentKind.QUADRATIC, list(offs)))
    elif segment_type == "curve" and len(offs) == 2:
        segments.append(Segment(SegmentKind.CUBIC, list(offs)))
    elif segment_type == "curve":
        pieces = decomposeSuperBezierSegment([*offs, end[0]])
        for h1, h2, on in pieces[:-1]:
            segments.append(Segment(SegmentKind.CUBIC, [h1, h2]))
            nodes.append(Node(on[0], on[1], NodeType.SMOOTH))
        segments.append(Segment(SegmentKind.CUBIC, list(pieces[-1][:2])))
    else:
        raise ValueError(f"unknown point type {segment_type!r}")
    nodes.append(_node(end))
