import numpy as np
import pytest
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.recordingPen import RecordingPen, RecordingPointPen
from hypothesis import given, settings
from hypothesis import strategies as st

from core.model import Component, Contour, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import (
    CUBIC_MAX_ERROR,
    IMPLIED_NODE,
    ModelPen,
    ModelPointPen,
    draw_glyph,
    draw_points,
    spline_cubics,
)


def square_with_bowl() -> Glyph:
    closed = Contour(
        [Node(0, 0), Node(100, 0, NodeType.SMOOTH), Node(100, 100), Node(0, 100)],
        [
            Segment(),
            Segment(SegmentKind.CUBIC, [(150, 0), (150, 100)]),
            Segment(SegmentKind.QUADRATIC, [(80, 130), (20, 130)]),
            Segment(),
        ],
    )
    open_ = Contour([Node(0, 200), Node(50, 250)], [Segment(SegmentKind.QUADRATIC, [(0, 250)])], closed=False)
    return Glyph("a", contours=[closed, open_], components=[Component("b", (1, 0, 0, 1, 10, 20))])


def read_points(glyph: Glyph) -> ModelPointPen:
    pen = ModelPointPen()
    draw_points(glyph, pen)
    return pen


def test_segment_pen_sees_each_kind_as_its_pen_call():
    pen = RecordingPen()
    draw_glyph(square_with_bowl(), pen)
    assert pen.value == [
        ("moveTo", ((0, 0),)),
        ("lineTo", ((100, 0),)),
        ("curveTo", ((150, 0), (150, 100), (100, 100))),
        ("qCurveTo", ((80, 130), (20, 130), (0, 100))),
        ("closePath", ()),
        ("moveTo", ((0, 200),)),
        ("qCurveTo", ((0, 250), (50, 250))),
        ("endPath", ()),
        ("addComponent", ("b", (1, 0, 0, 1, 10, 20))),
    ]


def test_point_pen_round_trip_keeps_kinds_node_types_and_components():
    glyph = square_with_bowl()
    pen = read_points(glyph)
    assert pen.contours == glyph.contours
    assert pen.components == glyph.components


def test_smooth_flag_is_written_and_read():
    rec = RecordingPointPen()
    draw_points(square_with_bowl(), rec)
    smooth = [(args[0], args[2]) for op, args, _ in rec.value if op == "addPoint" and args[1]]
    assert ((100, 0), True) in smooth and ((0, 0), False) in smooth


def test_truetype_all_off_curve_contour_round_trips():
    pen = ModelPen()
    pen.qCurveTo((0, 100), (100, 100), (100, 0), (0, 0), None)
    pen.closePath()
    (contour,) = pen.contours
    assert contour.params[IMPLIED_NODE] and contour.nodes[0].pos == (0, 50)
    out = RecordingPen()
    draw_glyph(Glyph("o", contours=pen.contours), out)
    assert out.value == [("qCurveTo", ((0, 100), (100, 100), (100, 0), (0, 0), None)), ("closePath", ())]


def test_moved_implied_node_is_drawn_explicitly():
    pen = ModelPen()
    pen.qCurveTo((0, 100), (100, 100), (100, 0), (0, 0), None)
    pen.closePath()
    contour = pen.contours[0]
    contour.nodes[0].x = -10
    out = RecordingPen()
    draw_glyph(Glyph("o", contours=[contour]), out)
    assert out.value[0] == ("moveTo", ((-10, 50),))


def test_segment_pen_reading_guesses_smooth_nodes():
    pen = ModelPen()
    pen.moveTo((0, 0))
    pen.curveTo((0, 50), (50, 100), (100, 100))
    pen.curveTo((150, 100), (200, 50), (200, 0))
    pen.closePath()
    types = [n.type for n in pen.contours[0].nodes]
    assert types == [NodeType.CORNER, NodeType.SMOOTH, NodeType.CORNER]


def test_super_bezier_becomes_cubics_with_the_same_area():
    pen = ModelPen()
    pen.moveTo((0, 0))
    pen.curveTo((0, 100), (50, 150), (100, 150), (200, 0))
    pen.closePath()
    kinds = [s.kind for s in pen.contours[0].segments]
    assert kinds == [SegmentKind.CUBIC, SegmentKind.CUBIC, SegmentKind.LINE]
    expected, got = AreaPen(), AreaPen()
    expected.moveTo((0, 0))
    expected.curveTo((0, 100), (50, 150), (100, 150), (200, 0))
    expected.closePath()
    draw_glyph(Glyph("x", contours=pen.contours), got)
    assert got.value == pytest.approx(expected.value)


def test_cubic_with_one_handle_is_rejected():
    bad = Contour([Node(0, 0), Node(1, 1)], [Segment(SegmentKind.CUBIC, [(1, 0)]), Segment()])
    with pytest.raises(ValueError, match="cubic segment cannot have 1 handles"):
        draw_glyph(Glyph("x", contours=[bad]), RecordingPen())


coord = st.integers(-1000, 1000)
point = st.tuples(coord, coord)
segment = st.one_of(
    st.builds(Segment, st.just(SegmentKind.LINE)),
    st.builds(Segment, st.just(SegmentKind.CUBIC), st.lists(point, min_size=2, max_size=2)),
    st.builds(Segment, st.just(SegmentKind.QUADRATIC), st.lists(point, min_size=1, max_size=4)),
)
node = st.builds(Node, coord, coord, st.sampled_from([NodeType.CORNER, NodeType.SMOOTH]))


@st.composite
def contours(draw):
    closed = draw(st.booleans())
    nodes = draw(st.lists(node, min_size=1, max_size=6))
    segs = draw(st.lists(segment, min_size=len(nodes) - (not closed), max_size=len(nodes) - (not closed)))
    return Contour(nodes, segs, closed)


@settings(max_examples=60, derandomize=True)
@given(st.lists(contours(), max_size=3))
def test_any_line_cubic_quadratic_outline_survives_a_point_pen(cs):
    assert read_points(Glyph("g", contours=cs)).contours == cs


def spline_contour() -> Contour:
    """A conic quarter circle, a rational cubic with shape parameters, a line and a plain rational cubic."""
    return Contour(
        [Node(0, 0), Node(100, 100, NodeType.SMOOTH), Node(200, 0), Node(100, -50)],
        [
            Segment(SegmentKind.CONIC, [(0, 100)], {"weight": 0.5**0.5}),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 2.0, "w": 4.0}),
            Segment(),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 3.0, "w": 3.0}),
        ],
    )


def test_conic_and_rational_cubic_segments_become_cubics_within_the_stated_error():
    from core.geometry import Bezier
    from core.splines import build_contour

    contour = spline_contour()
    curves = build_contour(contour)
    pieces = spline_cubics(contour)
    assert sorted(pieces) == [0, 1, 3]
    for i, cubics in pieces.items():
        start, end = contour.segment_ends(i)
        assert np.allclose(cubics[0][0], start.pos) and np.allclose(cubics[-1][-1], end.pos)
        for cubic in cubics:
            samples = Bezier(np.asarray(cubic)).point(np.linspace(0, 1, 9))
            assert max(curves[i].nearest(p)[1] for p in samples) <= CUBIC_MAX_ERROR * 1.01


def test_conic_midpoint_is_on_the_circle():
    pen = RecordingPen()
    draw_glyph(Glyph("x", contours=[spline_contour()]), pen)
    points = [args[-1] for op, args in pen.value if op == "curveTo"]
    first_segment = points[: points.index((100, 100)) + 1]
    for x, y in first_segment:  # quarter circle of radius 100 about (100, 0)
        assert abs(np.hypot(x - 100, y) - 100) <= CUBIC_MAX_ERROR
