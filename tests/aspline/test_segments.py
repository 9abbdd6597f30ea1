"""A-spline segments in the glyph model: what they store, how they come back after a node moves, the
drag handles of every family, and a UFO round trip."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.aspline import families, handles
from core.aspline.cell import EdgeData
from core.aspline.chain import polyline_distance
from core.aspline.curve import curve_of
from core.aspline.families import Family
from core.aspline.segment import clamp_bounds, make_segment, piece_of, segment_of
from core.geometry import Bezier
from core.io.ufo import read_font, write_font
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import spline_cubics
from core.splines import build_contour

SETTINGS = settings(max_examples=20, derandomize=True, deadline=None)
C, S = np.cos(0.7), np.sin(0.7)
START, END = (0.0, 0.0), (100.0, 10.0)


def edge_for(convex: bool, g2: bool = False) -> EdgeData:
    chord = np.subtract(END, START) / np.hypot(*np.subtract(END, START))
    t0 = np.array([C * chord[0] - S * chord[1], S * chord[0] + C * chord[1]])
    a = -0.5 if convex else 0.4
    t1 = np.array([np.cos(a) * chord[0] - np.sin(a) * chord[1], np.sin(a) * chord[0] + np.cos(a) * chord[1]])
    k = (-0.02, -0.03) if convex else (-0.03, 0.02)
    return EdgeData.make(START, t0, END, t1, *(k if g2 else (0.0, 0.0)))


CASES = [
    (Family.G1_CONVEX_D4, True, None),
    (Family.G1_NONCONVEX_D4, False, 15.0),
    (Family.G2_CONVEX_D4, True, None),
    (Family.G2_NONCONVEX_D4, False, 15.0),
    (Family.G1_CONVEX_D3, True, 6.0),
    (Family.G1_NONCONVEX_D3, False, 6.0),
]
IDS = [c[0].value for c in CASES]


def piece(family, convex, size, value=None):
    edge = edge_for(convex, family.continuity == 2)
    if value is None:
        value = families.default_value(family, edge, size)
    return families.build(family, edge, value, size)


def spread(family, edge, size):
    """The admissible interval, an infinite end cut 50 from the other end."""
    lo, hi = families.interval(family, edge, size)
    c_lo, c_hi = clamp_bounds(lo, hi)
    if not np.isfinite(lo):
        c_lo = (c_hi - 50) if np.isfinite(hi) else -50.0
    if not np.isfinite(hi):
        c_hi = c_lo + 50
    return c_lo, c_hi


@pytest.mark.parametrize(("family", "convex", "size"), CASES, ids=IDS)
def test_segment_round_trip_gives_the_same_curve(family, convex, size):
    p = piece(family, convex, size)
    seg = segment_of(p)
    assert seg.kind is SegmentKind.ASPLINE and seg.params["family"] == float(family.value)
    back = piece_of(START, END, seg)
    assert back.family is family and back.value == pytest.approx(p.value)
    t = np.linspace(0, 1, 50)
    np.testing.assert_allclose(curve_of(back).point(t), curve_of(p).point(t), atol=1e-9)


def test_a_node_move_that_flips_the_edge_class_switches_to_the_sibling_family():
    seg = segment_of(piece(Family.G1_CONVEX_D3, True, 6.0))
    # move the end node up: its tangent handle stays, so the end tangent now leaves the chord on the
    # same side as the start tangent
    moved = piece_of(START, (100.0, 40.0), seg)
    assert moved.family is Family.G1_NONCONVEX_D3
    uv = moved.cell.to_uv(curve_of(moved).point(np.linspace(0, 1, 200)))
    assert uv.min() > -1e-9 and uv.max() < 1 + 1e-9


def test_a_parameter_outside_its_interval_is_clamped():
    seg = segment_of(piece(Family.G1_CONVEX_D3, True, 6.0))
    seg.params["b11"] = 1e9
    p = piece_of(START, END, seg)
    assert p.value < families.interval(p.family, p.edge, 6.0)[1]


def test_make_segment_picks_the_family_by_edge_class():
    chord = np.subtract(END, START)
    up, down = (chord[0] - chord[1], chord[0] + chord[1]), (chord[0] + chord[1], chord[1] - chord[0])
    assert make_segment(START, END, up, down).params["family"] == 5.1
    assert make_segment(START, END, up, up).params["family"] == 5.2
    assert make_segment(START, END, up, down, cell="parallelogram").params["family"] == 4.1
    assert (
        make_segment(START, END, up, down, 2, "parallelogram", curvatures=(-0.02, -0.02)).params["family"]
        == 4.3
    )
    with pytest.raises(ValueError, match="no G2 rectangle"):
        make_segment(START, END, up, down, continuity=2)


@pytest.mark.parametrize(("family", "convex", "size"), CASES, ids=IDS)
def test_handle_round_trip(family, convex, size):
    p = piece(family, convex, size)
    assert handles.drag(p, handles.position(p)) == pytest.approx(p.value, rel=1e-7, abs=1e-9)


@pytest.mark.parametrize(("family", "convex", "size"), CASES, ids=IDS)
@SETTINGS
@given(x=st.floats(0.02, 0.98))
def test_dragging_to_a_members_handle_selects_that_member(family, convex, size, x):
    p = piece(family, convex, size)
    lo, hi = spread(family, p.edge, size)
    target = piece(family, convex, size, lo + x * (hi - lo))
    assert handles.drag(p, handles.position(target)) == pytest.approx(target.value, rel=1e-6, abs=1e-7)


@pytest.mark.parametrize(("family", "convex", "size"), CASES, ids=IDS)
@SETTINGS
@given(dx=st.floats(-400, 400), dy=st.floats(-400, 400))
def test_any_drag_keeps_the_curve_in_its_cell_with_its_inflections(family, convex, size, dx, dy):
    p = piece(family, convex, size)
    value = handles.drag(p, handles.position(p) + np.array([dx, dy]))
    lo, hi = clamp_bounds(*families.interval(family, p.edge, size))
    assert lo <= value <= hi
    q = piece(family, convex, size, value)
    curve = curve_of(q)
    uv = q.cell.to_uv(curve.point(np.linspace(0, 1, 401)))
    assert uv.min() > -1e-9 and uv.max() < 1 + 1e-9
    k = curve.curvature(np.linspace(0.002, 0.998, 600))
    s = np.sign(k[np.abs(k) > 1e-7 * np.abs(k).max()])  # flatter than that is straight to rounding
    assert int(np.sum(s[1:] != s[:-1])) == family.inflections


def test_set_handle_returns_params_for_the_editor():
    seg = segment_of(piece(Family.G1_CONVEX_D4, True, None))
    h = handles.handle_position(START, END, seg)
    params = handles.set_handle(START, END, seg, (h[0] + 3.0, h[1] + 3.0))
    assert params["family"] == 4.1 and params["lam"] != seg.params["lam"]


def aspline_contour() -> Contour:
    """A closed lens: two convex D3 segments."""
    a, b = (0.0, 0.0), (100.0, 0.0)
    top = make_segment(a, b, (1.0, 1.0), (1.0, -1.0), size=8.0)
    bottom = make_segment(b, a, (-1.0, -1.0), (-1.0, 1.0), size=8.0)
    return Contour([Node(*a, NodeType.CORNER), Node(*b, NodeType.CORNER)], [top, bottom], True)


def test_build_contour_and_pens_draw_asplines():
    contour = aspline_contour()
    curves = build_contour(contour)
    cubics = spline_cubics(contour)
    for i, curve in enumerate(curves):
        dense = curve.point(np.linspace(0, 1, 2001))
        for c in cubics[i]:
            q = Bezier(c).point(np.linspace(0, 1, 9))
            assert np.min(np.hypot(*(q[:, None] - dense[None]).transpose(2, 0, 1)), axis=1).max() < 0.05


def test_ufo_round_trip_keeps_the_aspline_data(tmp_path):
    font = Font()
    font.glyphs["o"] = Glyph("o", contours=[aspline_contour()])
    write_font(font, tmp_path / "A.ufo")
    back = read_font(tmp_path / "A.ufo").glyphs["o"].contours[0]
    for s0, s1 in zip(aspline_contour().segments, back.segments, strict=True):
        assert s1.kind is SegmentKind.ASPLINE and s1.params == pytest.approx(s0.params)
        np.testing.assert_allclose(s1.handles, s0.handles)
    assert isinstance(back.segments[0], Segment)


@pytest.mark.parametrize(("family", "convex", "size"), CASES, ids=IDS)
def test_reversing_a_contour_keeps_each_aspline_curve(family, convex, size):
    seg = segment_of(piece(family, convex, size))
    contour = Contour([Node(*START), Node(*END)], [seg], closed=False)
    back = contour.reversed()
    a, b = back.segment_ends(0)
    reversed_curve = curve_of(piece_of(a.pos, b.pos, back.segments[0]))
    dense = curve_of(piece_of(START, END, seg)).point(np.linspace(0, 1, 20001))
    assert polyline_distance(reversed_curve.point(np.linspace(0, 1, 200)), dense).max() < 1e-5
