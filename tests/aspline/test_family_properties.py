"""Properties every member of every family promises (Bajaj-Xu III Thms 4.1-4.4, 5.1-5.2), on random
edges: it interpolates the end points with the end tangents (and curvatures for G2), satisfies its
implicit equation, stays in its cell, and has as many inflections as its family says (0 or 1)."""

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from core.aspline.cell import DegenerateEdge, EdgeData
from core.aspline.curve import curve_of
from core.aspline.families import Family, build, interval
from core.aspline.segment import clamp_bounds

SETTINGS = settings(max_examples=25, derandomize=True, deadline=None)
T = np.linspace(0.0, 1.0, 801)


def rot(v, angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


@st.composite
def edges(draw, convex: bool, g2: bool = False):
    direction = draw(st.floats(-np.pi, np.pi))
    length = draw(st.floats(0.5, 200.0))
    chord = length * np.array([np.cos(direction), np.sin(direction)])
    a0 = draw(st.floats(5.0, 80.0)) * np.pi / 180
    a1 = draw(st.floats(5.0, 80.0)) * np.pi / 180 * (-1 if convex else 1)
    side = draw(st.sampled_from([1.0, -1.0]))
    t0, t1 = rot(chord, side * a0), rot(chord, side * a1)
    k0 = k1 = 0.0
    if g2:
        k0 = -side * draw(st.floats(0.2, 4.0)) / length
        k1 = (-side if convex else side) * draw(st.floats(0.2, 4.0)) / length
    start = np.array([draw(st.floats(-100, 100)), draw(st.floats(-100, 100))])
    return EdgeData.make(start, t0, start + chord, t1, k0, k1)


def value_in(family, edge, size, x):
    """A parameter inside the admissible interval, spread by x in [0, 1]."""
    lo, hi = interval(family, edge, size)
    c_lo, c_hi = clamp_bounds(lo, hi)
    c_lo = c_lo if np.isfinite(lo) else c_hi - 60.0
    c_hi = c_hi if np.isfinite(hi) else c_lo + 60.0
    return c_lo + x * (c_hi - c_lo)


def inflections(curve) -> int:
    k = curve.curvature(T[1:-1])
    s = np.sign(k[np.abs(k) > 1e-9 * np.abs(k).max()])
    return int(np.sum(s[1:] != s[:-1]))


def check_piece(piece):
    curve, e = curve_of(piece), piece.edge
    scale = float(np.hypot(*e.chord))
    np.testing.assert_allclose(curve.start, e.p0, atol=1e-9 * scale)
    np.testing.assert_allclose(curve.end, e.p1, atol=1e-9 * scale)
    for t, tangent in ((0.0, e.t0), (1.0, e.t1)):
        d = curve.derivative(t)
        d = d / np.linalg.norm(d)
        assert abs(d[0] * tangent[1] - d[1] * tangent[0]) < 1e-7 and d @ tangent > 0
    pts = curve.point(T)
    assert np.abs(piece.implicit(pts)).max() < 1e-8 * max(1.0, np.abs(piece.b).max())
    uv = piece.cell.to_uv(pts)
    assert uv.min() > -1e-9 and uv.max() < 1 + 1e-9, "left its cell"
    if piece.family in (Family.G1_CONVEX_D4, Family.G2_CONVEX_D4):
        assert np.all(uv[:, 0] <= uv[:, 1] + 1e-9), "left the tangent triangle"
    assert inflections(curve) == piece.family.inflections
    if piece.family.continuity == 2:
        for t, k in ((0.0, e.k0), (1.0, e.k1)):
            assert abs(curve.curvature(t) - k) < 1e-6 * abs(k)


@SETTINGS
@given(edges(convex=True), st.floats(0.0, 1.0))
def test_thm41(edge, x):
    check_piece(build(Family.G1_CONVEX_D4, edge, 1.0 + 1e-3 + 40 * x**2))


@SETTINGS
@given(edges(convex=False), st.floats(0.0, 1.0), st.floats(0.05, 1.0))
def test_thm42(edge, x, h):
    size = h * float(np.hypot(*edge.chord))
    check_piece(build(Family.G1_NONCONVEX_D4, edge, -(1e-2 + 30 * x**2), size))


@SETTINGS
@given(edges(convex=True, g2=True), st.floats(-3.0, 40.0))
def test_thm43(edge, b20):
    try:
        piece = build(Family.G2_CONVEX_D4, edge, b20)
    except DegenerateEdge:
        assume(False)
    check_piece(piece)


@SETTINGS
@given(edges(convex=False, g2=True), st.floats(0.01, 30.0), st.floats(0.05, 1.0))
def test_thm44(edge, b20, h):
    try:
        piece = build(Family.G2_NONCONVEX_D4, edge, b20, h * float(np.hypot(*edge.chord)))
    except DegenerateEdge:
        assume(False)
    check_piece(piece)


@SETTINGS
@given(edges(convex=True), st.floats(0.0, 1.0), st.floats(0.02, 0.5))
def test_thm51(edge, x, w):
    size = w * float(np.hypot(*edge.chord))
    check_piece(build(Family.G1_CONVEX_D3, edge, value_in(Family.G1_CONVEX_D3, edge, size, x), size))


@SETTINGS
@given(edges(convex=False), st.floats(0.0, 1.0), st.floats(0.02, 0.5))
def test_thm52(edge, x, w):
    size = w * float(np.hypot(*edge.chord))
    check_piece(build(Family.G1_NONCONVEX_D3, edge, value_in(Family.G1_NONCONVEX_D3, edge, size, x), size))
