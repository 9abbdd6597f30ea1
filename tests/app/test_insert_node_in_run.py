"""Inserting a node into a TrueType run (a quadratic segment of several handles) keeps the drawn curve."""

import numpy as np

from app.editing import insert_node
from core.model import Contour, Node, NodeType, Segment, SegmentKind
from core.splines import build_contour

S = np.linspace(0.0, 1.0, 17)


def run_contour() -> Contour:
    segments = [Segment(SegmentKind.QUADRATIC, [(100, -100), (300, -100)]), Segment(SegmentKind.LINE)]
    return Contour([Node(0, 0), Node(400, 0)], segments)


def test_node_inside_a_piece_splits_it_and_the_implied_point_becomes_a_node():
    contour = run_contour()
    run = build_contour(contour)[0]
    assert insert_node(contour, 0, 0.3, run) == 1
    assert [nd.pos for nd in contour.nodes][2:] == [(200.0, -100.0), (400, 0)]
    assert contour.nodes[2].type == NodeType.SMOOTH
    assert all(s.kind == SegmentKind.QUADRATIC and len(s.handles) == 1 for s in contour.segments[:3])
    first, second, third, _ = build_contour(contour)
    np.testing.assert_allclose(first.point(S), run.point(0.3 * S), atol=1e-9)
    np.testing.assert_allclose(second.point(S), run.point(0.3 + 0.2 * S), atol=1e-9)
    np.testing.assert_allclose(third.point(S), run.point(0.5 + 0.5 * S), atol=1e-9)


def test_node_on_an_implied_point_is_that_point():
    contour = run_contour()
    assert insert_node(contour, 0, 0.5, build_contour(contour)[0]) == 1
    assert len(contour.nodes) == 3 and contour.nodes[1].pos == (200.0, -100.0)


def test_all_off_curve_contour_gets_its_implied_points_as_nodes():
    offs = [(100, 400), (400, 700), (700, 400), (400, 100)]
    contour = Contour([Node(250, 250, NodeType.SMOOTH)], [Segment(SegmentKind.QUADRATIC, offs)])
    (ring,) = build_contour(contour)
    assert insert_node(contour, 0, 0.9, ring) == 4
    assert len(contour.nodes) == len(contour.segments) == 5
    curves = build_contour(contour)
    np.testing.assert_allclose(curves[3].point(S), ring.point(0.75 + 0.15 * S), atol=1e-9)
    np.testing.assert_allclose(curves[4].point(S), ring.point(0.9 + 0.1 * S), atol=1e-9)
