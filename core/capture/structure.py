"""Stage 6: font structure of fitted pieces: no tiny segments, node types, model contours."""

from __future__ import annotations

import numpy as np

from core.capture.fit import Piece
from core.model import Contour, Node, NodeType, Segment, SegmentKind

TINY = 0.25  # px: a segment shorter than this is merged away


def clean_pieces(pieces: list[Piece]) -> list[Piece]:
    """Drop nodes that start a line shorter than TINY px (the previous segment then runs on to the next)."""
    out = list(pieces)
    changed = True
    while changed and len(out) > 2:
        changed = False
        for k, p in enumerate(out):
            nxt = out[(k + 1) % len(out)]
            if p.kind == "line" and float(np.hypot(*(nxt.start - p.start))) < TINY:
                del out[k]
                changed = True
                break
    return out


def pieces_to_contour(pieces: list[Piece]) -> Contour:
    """A closed model contour (pixel frame) of fitted pieces."""
    nodes, segments = [], []
    for p in pieces:
        kind = NodeType.G2 if p.g2 else NodeType.SMOOTH if p.smooth_start else NodeType.CORNER
        nodes.append(Node(float(p.start[0]), float(p.start[1]), kind))
        handles = [(float(h[0]), float(h[1])) for h in p.handles]
        segments.append(Segment(SegmentKind(p.kind), handles, dict(p.params)))
    return Contour(nodes, segments, closed=True)
