import pytest

from core.model import Contour, Node, Segment, SegmentKind


def test_closed_contour_needs_one_segment_per_node():
    with pytest.raises(ValueError, match="needs 3 segments"):
        Contour([Node(0, 0), Node(1, 0), Node(1, 1)], [Segment(), Segment()])


def test_non_finite_node_is_rejected():
    with pytest.raises(ValueError, match="not finite"):
        Contour([Node(float("nan"), 0)], [Segment()])


def test_reverse_twice_is_identity():
    c = Contour(
        [Node(0, 0), Node(100, 0), Node(100, 100)],
        [
            Segment(),
            Segment(SegmentKind.CUBIC, [(120, 30), (120, 60)]),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 2.0, "w": 5.0}),
        ],
    )
    r = c.reversed()
    assert [n.pos for n in r.nodes] == [(0, 0), (100, 100), (100, 0)]
    assert r.segments[1].handles == [(120, 60), (120, 30)]
    assert r.segments[0].params == {"v": 5.0, "w": 2.0}
    assert r.reversed() == c
