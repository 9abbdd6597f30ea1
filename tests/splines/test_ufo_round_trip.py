import numpy as np

from core.io.ufo import read_font, write_font
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind
from core.splines import build_contour


def test_spline_segments_survive_a_ufo_round_trip(tmp_path):
    """Rational cubic shape parameters, every conic form and the scheme settings come back from UFO, so
    the same curves are rebuilt."""
    pts = [(0, 0), (400, 0), (520, 200), (380, 420), (150, 480), (-60, 300)]
    k = SegmentKind
    segs = [
        Segment(k.LINE),
        Segment(k.CONIC, [], {"radius": 250.0}),
        Segment(k.RATIONAL_CUBIC, [], {"v": 2.5, "w": 6.0}),
        Segment(k.CONIC, [], {"weight": 0.8, "through_x": 260.0, "through_y": 500.0}),
        Segment(k.CONIC, [], {"tangent_arc": 1.0}),
        Segment(k.RATIONAL_CUBIC, [(-90.0, 150.0), (-40.0, 40.0)], {"v": 3.0, "w": 4.0}),
    ]
    types = [NodeType.CORNER, NodeType.SMOOTH, NodeType.G2, NodeType.SMOOTH, NodeType.SMOOTH, NodeType.CORNER]
    contour = Contour(
        [Node(x, y, t) for (x, y), t in zip(pts, types, strict=True)],
        segs,
        True,
        {"continuity": "c2", "ends": "natural"},
    )
    font = Font()
    font.add_glyph(Glyph("a", contours=[contour]))
    write_font(font, tmp_path / "t.ufo")
    back = read_font(tmp_path / "t.ufo").glyphs["a"].contours[0]
    assert back == contour
    for a, b in zip(build_contour(contour), build_contour(back), strict=True):
        assert np.allclose(a.points, b.points)
