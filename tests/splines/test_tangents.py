import numpy as np
import pytest

from core.model import Contour, Node, NodeType, Segment, SegmentKind
from core.splines import TANGENT_METHODS, build_contour
from core.splines import tangents as tg


def test_distance_tangent_bisects_the_chords():
    """T-5.9: (5.7) for F = (0,0), (1,0.3), (1.5,2)."""
    f = np.array([[0.0, 0.0], [1.0, 0.3], [1.5, 2.0]])
    d = tg.distance(f[:1], f[1:2], f[2:])[0]
    u1 = (f[1] - f[0]) / np.hypot(*(f[1] - f[0]))
    u2 = (f[2] - f[1]) / np.hypot(*(f[2] - f[1]))
    bisector = u1 + u2
    assert abs(d[0] * bisector[1] - d[1] * bisector[0]) < 1e-12
    assert np.hypot(*d) == pytest.approx(1.155184, abs=1e-6)


def test_conic_end_tangent_is_exact_on_equally_spaced_circle_points():
    """T-5.8: (5.9) at points 0.2, 0.6, 1.0 rad on a radius-3 circle: the circle's tangent, isosceles apex."""
    a = np.array([0.2, 0.6, 1.0])
    f = 3 * np.column_stack([np.cos(a), np.sin(a)])
    d = tg.conic_end(f[0], f[1], f[2])
    exact = np.array([-np.sin(0.2), np.cos(0.2)])
    assert abs(d[0] * exact[1] - d[1] * exact[0]) / np.hypot(*d) < 1e-12 and d @ exact > 0
    apex = f[0] + d / 2
    assert np.hypot(*(apex - f[0])) == pytest.approx(np.hypot(*(apex - f[1])), rel=1e-12)


def test_kochanek_bartels_without_parameters_is_catmull_rom():
    rng = np.random.default_rng(2)
    p, c, n = rng.normal(size=(3, 5, 2))
    t_in, t_out = tg.kochanek_bartels(p, c, n)
    assert np.allclose(t_in, tg.cardinal(p, c, n)) and np.allclose(t_out, t_in)


def test_kochanek_bartels_continuity_makes_corners_only():
    """Continuity c != 0 gives a corner at corner nodes while smooth nodes stay G1."""
    pts = [(0, 0), (200, -30), (380, 60), (300, 260), (90, 240)]
    types = [NodeType.CORNER, NodeType.SMOOTH, NodeType.SMOOTH, NodeType.CORNER, NodeType.SMOOTH]
    nodes = [Node(x, y, t) for (x, y), t in zip(pts, types, strict=True)]
    segs = [Segment(SegmentKind.RATIONAL_CUBIC) for _ in pts]
    params = {"tangents": "kochanek_bartels", "kb_continuity": "0.6"}
    curves = build_contour(Contour(nodes, segs, True, params))
    d_in, d_out = curves[2].derivative(1.0), curves[3].derivative(0.0)
    assert abs(np.arctan2(d_in[0] * d_out[1] - d_in[1] * d_out[0], d_in @ d_out)) > 0.05


def test_conic_marching_makes_every_segment_a_conic():
    """T-5.3/T6: D_i + D_{i+1} = gamma_i (F_{i+1} - F_i), and an odd closed run closes up G1."""
    pts = [(0, 0), (200, -30), (380, 60), (300, 260), (90, 240)]
    nodes = [Node(x, y, NodeType.SMOOTH) for x, y in pts]
    segs = [Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 2.5, "w": 2.5}) for _ in pts]
    contour = Contour(nodes, segs, True, {"tangents": "conic_marching"})
    curves = build_contour(contour)
    for c in curves:
        d0, d1 = c.derivative(0.0), c.derivative(1.0)
        assert np.allclose(d0 + d1, 1.5 * (c.end - c.start), atol=1e-9)
    with pytest.raises(ValueError, match="odd number"):
        build_contour(Contour(nodes[:4], segs[:4], True, {"tangents": "conic_marching"}))


@pytest.mark.parametrize("method", TANGENT_METHODS)
@pytest.mark.parametrize("ends", tg.END_CONDITIONS)
def test_every_method_gives_a_valid_open_curve(method, ends, valid):
    pts = [(0, 0), (120, 80), (260, 90), (400, 10), (520, -60), (600, 40)]
    nodes = [Node(x, y, NodeType.SMOOTH) for x, y in pts]
    segs = [Segment(SegmentKind.RATIONAL_CUBIC) for _ in pts[:-1]]
    contour = Contour(nodes, segs, False, {"tangents": method, "ends": ends, "tension": 0.2})
    valid(contour, build_contour(contour))


def test_unknown_method_is_named():
    contour = Contour(
        [Node(0, 0), Node(1, 0)], [Segment(SegmentKind.RATIONAL_CUBIC)], False, {"tangents": "x"}
    )
    with pytest.raises(ValueError, match="choose one of"):
        build_contour(contour)
