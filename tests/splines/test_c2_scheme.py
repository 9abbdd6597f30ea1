import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from core.model import Contour, Node, NodeType, Segment, SegmentKind
from core.splines import build_contour
from core.splines.banded import solve_cyclic


def spline(points, closed=True, params=None, shape=None, types=None, **contour_params):
    n = len(points)
    types = types or [NodeType.SMOOTH] * n
    if not closed:
        types = [NodeType.CORNER] + list(types[1:-1]) + [NodeType.CORNER]
    shape = shape or [(3.0, 3.0)] * (n if closed else n - 1)
    segs = [Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": v, "w": w}) for v, w in shape]
    nodes = [Node(float(x), float(y), t) for (x, y), t in zip(points, types, strict=True)]
    return Contour(nodes, segs, closed, {"continuity": "c2", **contour_params})


def blob(n, seed=1):
    rng = np.random.default_rng(seed)
    a = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(200, 400, n)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def knots(points, closed):
    p = np.vstack([points, points[:1]]) if closed else points
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))]), p


@pytest.mark.parametrize("knot_rule", ["chord", "uniform"])
def test_default_parameters_give_the_periodic_cubic_spline(knot_rule):
    """v = w = 3 everywhere is the C2 cubic spline (Remark 3.10): equal to scipy's periodic CubicSpline."""
    pts = blob(12)
    curves = build_contour(spline(pts, knots=knot_rule))
    t, closed_pts = knots(pts, True)
    if knot_rule == "uniform":
        t = np.arange(len(closed_pts), dtype=float)
    ref = CubicSpline(t, closed_pts, bc_type="periodic")
    theta = np.linspace(0, 1, 9)
    for i, c in enumerate(curves):
        assert np.allclose(c.point(theta), ref(t[i] + theta * (t[i + 1] - t[i])), atol=1e-9)


def test_natural_ends_give_the_natural_cubic_spline():
    pts = blob(9, seed=4)
    curves = build_contour(spline(pts, closed=False, ends="natural"))
    t, _ = knots(pts, False)
    ref = CubicSpline(t, pts, bc_type="natural")
    theta = np.linspace(0, 1, 9)
    for i, c in enumerate(curves):
        assert np.allclose(c.point(theta), ref(t[i] + theta * (t[i + 1] - t[i])), atol=1e-9)


@settings(max_examples=15, derandomize=True, deadline=None)
@given(st.integers(3, 14), st.integers(0, 10_000), st.booleans())
def test_shape_parameters_keep_second_derivatives_continuous(n, seed, closed):
    """T-3.1: random knots and v, w in (2.2, 8): corrected (3.27) leaves no p'' jump at interior knots."""
    rng = np.random.default_rng(seed)
    pts = blob(n, seed)
    m = n if closed else n - 1
    shape = [tuple(x) for x in rng.uniform(2.2, 8.0, (m, 2))]
    contour = spline(pts, closed, shape=shape)
    curves = build_contour(contour)
    t, p = knots(pts, closed)
    h = np.diff(t)
    for k in range(n) if closed else range(1, n - 1):
        left = curves[k - 1].derivative(1.0, order=2) / h[k - 1] ** 2
        right = curves[k].derivative(0.0, order=2) / h[k] ** 2
        assert np.allclose(left, right, atol=1e-9 * (1 + np.abs(left).max()))


def tangents_of(curves, pts, closed):
    t, _ = knots(pts, closed)
    h = np.diff(t)
    return np.array([c.derivative(0.0) / hi for c, hi in zip(curves, h, strict=False)])


def test_global_tension_tends_to_the_chord_weighted_tangents():
    """T-3.2: r_i = 1e7 everywhere: D_i -> (h_i Delta_{i-1} + h_{i-1} Delta_i)/(h_i + h_{i-1}) (3.18)."""
    pts = blob(10, seed=7)
    curves = build_contour(spline(pts, shape=[(1e7, 1e7)] * 10))
    d = tangents_of(curves, pts, True)
    t, p = knots(pts, True)
    h = np.diff(t)
    delta = np.diff(p, axis=0) / h[:, None]
    hm = np.roll(h, 1)
    expected = (h[:, None] * np.roll(delta, 1, axis=0) + hm[:, None] * delta) / (h + hm)[:, None]
    assert np.allclose(d, expected, atol=1e-6)


def test_global_bias_limit():
    """T-3.3: v = 2.5 w, w = 1e7: D_i -> (b h_i Delta_{i-1} + h_{i-1} Delta_i)/(h_i + b h_{i-1}), (3.30)."""
    pts = blob(10, seed=8)
    b = 2.5
    curves = build_contour(spline(pts, shape=[(b * 1e7, 1e7)] * 10))
    d = tangents_of(curves, pts, True)
    t, p = knots(pts, True)
    h = np.diff(t)
    delta = np.diff(p, axis=0) / h[:, None]
    hm = np.roll(h, 1)
    expected = (b * h[:, None] * np.roll(delta, 1, axis=0) + hm[:, None] * delta) / (h + b * hm)[:, None]
    assert np.allclose(d, expected, atol=1e-5)


def test_a_local_parameter_change_decays_like_the_cubic_spline():
    """T-3.5: r = 3, one r_k -> 200: the tangent change falls by about 2 - sqrt(3) = 0.27 per knot."""
    a = np.linspace(0, 2 * np.pi, 30, endpoint=False)
    pts = np.column_stack([300 * np.cos(a), 200 * np.sin(a)])
    base = tangents_of(build_contour(spline(pts, knots="uniform")), pts, True)
    shape = [(3.0, 3.0)] * 30
    shape[10] = (200.0, 200.0)
    bumped = tangents_of(build_contour(spline(pts, shape=shape, knots="uniform")), pts, True)
    change = np.hypot(*(bumped - base).T)
    ratios = change[12:17] / change[11:16]
    assert np.all((ratios > 0.2) & (ratios < 0.35))


def test_interval_bias_limits():
    """T-3.4: w_k = 1e8, v_k = 2 w_k, others 3: D_k -> Delta_k / 2 and D_{k+1} -> 2 Delta_k (3.33)."""
    pts = blob(9, seed=3)
    k = 4
    shape = [(3.0, 3.0)] * 9
    shape[k] = (2e8, 1e8)
    curves = build_contour(spline(pts, shape=shape))
    d = tangents_of(curves, pts, True)
    t, p = knots(pts, True)
    delta_k = (p[k + 1] - p[k]) / (t[k + 1] - t[k])
    assert np.allclose(d[k], delta_k / 2, atol=1e-5)
    assert np.allclose(d[k + 1], 2 * delta_k, atol=1e-5)


def test_cyclic_solve_matches_a_dense_solve():
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 7, 40):
        lower, upper = rng.uniform(0.5, 1, n), rng.uniform(0.5, 1, n)
        diag = lower + upper + rng.uniform(0.5, 2, n)
        rhs = rng.normal(size=(n, 2))
        a = np.zeros((n, n))
        for i in range(n):
            a[i, i] += diag[i]
            a[i, (i - 1) % n] += lower[i]
            a[i, (i + 1) % n] += upper[i]
        assert np.allclose(solve_cyclic(lower, diag, upper, rhs), np.linalg.solve(a, rhs))


def test_c2_needs_parameters_above_two():
    with pytest.raises(ValueError, match="v, w > 2"):
        build_contour(spline(blob(5), shape=[(3.0, 3.0)] * 4 + [(1.5, 3.0)]))
