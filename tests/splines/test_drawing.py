import numpy as np
from fontTools.pens.recordingPen import RecordingPen

from core.model import Contour, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import draw_glyph


def test_a_circle_of_arcs_draws_as_cubics_on_the_circle():
    """Conic segments reach fontTools pens (UFO, export) as cubics through the spline engine's curves."""
    a = np.linspace(0, 2 * np.pi, 4, endpoint=False)
    nodes = [Node(500 * np.cos(t), 500 * np.sin(t), NodeType.SMOOTH) for t in a]
    segs = [Segment(SegmentKind.CONIC, [], {"radius": 500.0}) for _ in nodes]
    pen = RecordingPen()
    draw_glyph(Glyph("o", contours=[Contour(nodes, segs)]), pen)
    curves = [args for op, args in pen.value if op == "curveTo"]
    assert len(curves) >= 4
    pts = np.array([p for args in curves for p in args[-1:]])
    assert np.allclose(np.hypot(*pts.T), 500, atol=1e-9)
    # the handles of each cubic piece make a near-circle: check its midpoint
    start = np.array(pen.value[0][1][0])
    for args in curves:
        b = np.vstack([start, np.array(args)])
        mid = (b[0] + 3 * b[1] + 3 * b[2] + b[3]) / 8
        assert abs(np.hypot(*mid) - 500) < 0.02
        start = b[3]
