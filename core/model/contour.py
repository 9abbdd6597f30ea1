"""Contours: on-curve nodes in order, and the segment that leaves each node.

A closed contour of n nodes has n segments (segment i runs from node i to node i+1 mod n);
an open one has n-1. A segment stores only design data: its kind, its free off-curve handles and
its shape parameters (e.g. ``{"v": 3.0, "w": 3.0}`` for a rational cubic, ``{"weight": w}`` for a
conic). Handles that a spline scheme derives (tangents it estimates) are not stored; the scheme
in ``core.splines`` turns a contour into curve segments of ``core.geometry``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

Point = tuple[float, float]
# A UFO point's identifier and name (either may be None): kept so that what other tools attach to points
# (public.objectLibs entries, TrueType instructions, names) survives a round trip.
PointLabel = tuple[str | None, str | None]
NO_LABEL: PointLabel = (None, None)


class NodeType(StrEnum):
    """Continuity promised at a node: none, tangent (G1) or curvature (G2)."""

    CORNER = "corner"
    SMOOTH = "smooth"
    G2 = "g2"


class SegmentKind(StrEnum):
    """Kinds of segment between two nodes.

    ``aspline``: a Bajaj-Xu regular algebraic piece (core.aspline.segment documents its data):
    handles = one point on each end tangent line, params = {"family": theorem number 4.1 ... 5.2,
    the family's free parameter ("lam", "b02", "b11" or "b20"), its cell size ("eps" rectangle
    half-width or "height" of a skew parallelogram, when the family has one), and for the G2
    families "k0", "k1" (signed end curvatures)}.
    """

    LINE = "line"
    CUBIC = "cubic"
    QUADRATIC = "quadratic"
    CONIC = "conic"
    RATIONAL_CUBIC = "rational_cubic"
    ASPLINE = "aspline"


@dataclass(slots=True)
class Node:
    """An on-curve point, with the UFO identifier and name it was read with (None when it has none)."""

    x: float
    y: float
    type: NodeType = NodeType.CORNER
    identifier: str | None = None
    name: str | None = None

    @property
    def pos(self) -> Point:
        return (self.x, self.y)

    def copy(self) -> Node:
        return Node(self.x, self.y, self.type, self.identifier, self.name)


@dataclass(slots=True)
class Segment:
    """The piece of contour leaving a node: kind, free handles (off-curve points) and shape parameters.

    ``handles`` holds off-curve points in order: two for a cubic, one or more for a quadratic
    (TrueType implied on-curve points between them), the apex for a conic, and for a rational
    cubic either none (tangents come from the contour's scheme) or two (tangents set by hand).

    ``point_labels``: the (identifier, name) of each off-curve or intermediate .glif point this segment
    writes before its end node (its handles, or for the kinds drawn as cubics the points of those cubics),
    as read; empty when none had any. They are written back only while the count still matches. A tuple,
    so that the many segments without labels share the empty one (no per-segment list for the collector).
    """

    kind: SegmentKind = SegmentKind.LINE
    handles: list[Point] = field(default_factory=list)
    params: dict[str, float] = field(default_factory=dict)
    point_labels: tuple[PointLabel, ...] = ()

    def copy(self) -> Segment:
        return Segment(self.kind, list(self.handles), dict(self.params), self.point_labels)


@dataclass(slots=True)
class Contour:
    """Nodes in order, one segment after each node (none after the last node of an open contour).

    ``params`` holds the contour's scheme settings for rational cubic runs, e.g.
    ``{"continuity": "c2", "tangents": "bessel"}``; empty means the scheme's defaults.

    ``identifier`` is the UFO contour identifier. ``leading_offcurves``: how many off-curve points of the
    last segment the closed contour's .glif point list starts with, before node 0 (TrueType-derived UFOs
    often start so); kept because point order is what TrueType instructions and interpolation go by.
    """

    nodes: list[Node] = field(default_factory=list)
    segments: list[Segment] = field(default_factory=list)
    closed: bool = True
    params: dict[str, str] = field(default_factory=dict)
    identifier: str | None = None
    leading_offcurves: int = 0

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Raise ValueError unless the contour is well formed (counts match, coordinates finite)."""
        n = len(self.nodes)
        expected = n if self.closed else max(n - 1, 0)
        if len(self.segments) != expected:
            raise ValueError(
                f"contour with {n} nodes ({'closed' if self.closed else 'open'}) needs {expected} "
                f"segments, has {len(self.segments)}"
            )
        for node in self.nodes:
            if not (math.isfinite(node.x) and math.isfinite(node.y)):
                raise ValueError(f"node at ({node.x}, {node.y}) is not finite")
        for seg in self.segments:
            for hx, hy in seg.handles:
                if not (math.isfinite(hx) and math.isfinite(hy)):
                    raise ValueError(f"handle at ({hx}, {hy}) is not finite")
            for key, value in seg.params.items():
                if isinstance(value, float) and not math.isfinite(value):
                    raise ValueError(f"segment parameter {key}={value} is not finite")

    @property
    def is_lone_point(self) -> bool:
        """A closed one-node contour whose segment is a line: a single on-curve point, as TrueType fonts
        keep for their hinting programs (DejaVu Sans "u", "dotlessi"). fontTools draws it as moveTo +
        closePath and FontForge keeps it; its one segment is the zero-length line from the node to itself."""
        return self.closed and len(self.nodes) == 1 and self.segments[0].kind == SegmentKind.LINE

    def segment_ends(self, i: int) -> tuple[Node, Node]:
        """The nodes at the start and end of segment i."""
        return self.nodes[i], self.nodes[(i + 1) % len(self.nodes)]

    def copy(self) -> Contour:
        return Contour(
            [n.copy() for n in self.nodes],
            [s.copy() for s in self.segments],
            self.closed,
            dict(self.params),
            self.identifier,
            self.leading_offcurves,
        )

    def reversed(self) -> Contour:
        """The same outline drawn the other way round, each segment reversed by its kind's reverser
        (``SEGMENT_REVERSERS``): handles in reverse order, rational cubic v and w swapped, and for kinds
        defined in other packages whatever their reverser computes. ValueError for a kind with none.
        Nodes keep their identifiers; a segment's point labels go with it, reversed, while the reversed
        segment has as many handles."""
        n = len(self.nodes)
        if n == 0:
            return self.copy()
        if self.closed:
            nodes = [self.nodes[0].copy()] + [self.nodes[i].copy() for i in range(n - 1, 0, -1)]
            segs = [self.segments[(n - 1 - k) % n] for k in range(n)]
        else:
            nodes = [nd.copy() for nd in reversed(self.nodes)]
            segs = list(reversed(self.segments))
        out = []
        for k, s in enumerate(segs):
            reverser = SEGMENT_REVERSERS.get(s.kind)
            if reverser is None:
                raise ValueError(f"no reverser registered for {s.kind} segments (see register_reverser)")
            flipped = reverser(nodes[(k + 1) % n].pos, nodes[k].pos, s)
            if len(flipped.handles) == len(s.handles):
                flipped.point_labels = s.point_labels[::-1]
            out.append(flipped)
        return Contour(nodes, out, self.closed, dict(self.params), self.identifier)


SegmentReverser = Callable[[Point, Point, Segment], Segment]


def _reversed_plain(start: Point, end: Point, segment: Segment) -> Segment:
    """Handles in reverse order and shape parameters v and w swapped (the rational cubic (3.4) of Sarfraz
    is symmetric under t -> 1 - t with v and w exchanged); other params (a conic's weight) unchanged."""
    params = dict(segment.params)
    if "v" in params or "w" in params:
        params["v"], params["w"] = segment.params.get("w", 3.0), segment.params.get("v", 3.0)
    return Segment(segment.kind, list(reversed(segment.handles)), params)


# Segment kind -> function of (start, end, segment) giving the segment from ``end`` to ``start`` that
# draws the same curve. The model fills in the kinds whose params it defines; a package that defines a
# kind's params (core.aspline: A-spline families, whose parameters change meaning under reversal)
# registers its reverser when imported. So the model depends on no geometry or spline package, and a
# kind nobody registered is an error rather than a silently different curve.
SEGMENT_REVERSERS: dict[SegmentKind, SegmentReverser] = {
    kind: _reversed_plain
    for kind in (
        SegmentKind.LINE,
        SegmentKind.CUBIC,
        SegmentKind.QUADRATIC,
        SegmentKind.CONIC,
        SegmentKind.RATIONAL_CUBIC,
    )
}


def register_reverser(kind: SegmentKind, reverser: SegmentReverser) -> None:
    """Make ``Contour.reversed`` reverse segments of ``kind`` with ``reverser``."""
    SEGMENT_REVERSERS[kind] = reverser
