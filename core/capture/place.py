"""Placement: contours from the image's pixel frame (y down) into font units (y up).

With ``em_px`` the scale is units_per_em / em_px and the baseline is image row ``baseline_px`` (default: the
bottom of the ink); otherwise the ink box is scaled to ``ink_height`` units and stands on the baseline. The
advance width is the ink box plus a side bearing each side; x = 0 is one side bearing left of the ink.
Flipping y keeps each contour's direction as drawn, so outer contours stay counter-clockwise.
"""

from __future__ import annotations

from core.capture.options import CaptureOptions
from core.model import Contour, Node, Segment, SegmentKind


def ink_box(contours: list[Contour]) -> tuple[float, float, float, float] | None:
    xs = [n.x for c in contours for n in c.nodes] + [
        h[0] for c in contours for s in c.segments for h in s.handles
    ]
    ys = [n.y for c in contours for n in c.nodes] + [
        h[1] for c in contours for s in c.segments for h in s.handles
    ]
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


def _params(segment: Segment, scale: float) -> dict[str, float]:
    """Shape parameters in font units: A-spline cell sizes and curvatures follow the scale and the y flip."""
    if segment.kind is SegmentKind.ASPLINE:
        from core.aspline.segment import scaled_params

        return scaled_params(segment.params, scale, mirrored=True)
    return dict(segment.params)


def place_contours(
    contours: list[Contour], size: tuple[int, int], options: CaptureOptions
) -> tuple[list[Contour], float]:
    """Contours in font units and the advance width."""
    box = ink_box(contours)
    if box is None:
        return [], 0.0
    x0, y0, x1, y1 = box
    if options.em_px:
        scale = options.units_per_em / options.em_px
    else:
        scale = options.ink_height / max(y1 - y0, 1e-9)
    base = options.baseline_px if options.baseline_px is not None else y1
    left = x0 - options.side_bearing / scale

    def tx(x: float, y: float) -> tuple[float, float]:
        return (x - left) * scale, (base - y) * scale

    out = []
    for c in contours:
        nodes = [Node(*tx(n.x, n.y), n.type) for n in c.nodes]
        segs = [Segment(s.kind, [tx(*h) for h in s.handles], _params(s, scale)) for s in c.segments]
        out.append(Contour(nodes, segs, c.closed, dict(c.params)))
    width = (x1 - x0) * scale + 2 * options.side_bearing
    return out, width
