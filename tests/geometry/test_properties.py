"""Properties of every curve kind on random curves (hypothesis): evaluation, derivatives, bounds, flatten,
and the export conversions' error reports."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from core.geometry import Bezier, RationalBezier, bernstein, curves_to_quadratics

FEW = settings(max_examples=25, derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow])

coord = st.floats(-1000, 1000, allow_nan=False, allow_infinity=False)
point = st.tuples(coord, coord)


@st.composite
def beziers(draw, min_degree=1, max_degree=5):
    n = draw(st.integers(min_degree, max_degree))
    return Bezier(draw(st.lists(point, min_size=n + 1, max_size=n + 1)))


@st.composite
def rationals(draw, min_degree=2, max_degree=4):
    n = draw(st.integers(min_degree, max_degree))
    pts = draw(st.lists(point, min_size=n + 1, max_size=n + 1))
    weights = draw(st.lists(st.floats(0.2, 5.0), min_size=n + 1, max_size=n + 1))
    return RationalBezier(pts, weights)


curves = st.one_of(beziers(), rationals())


def arc(centre, radius, start, sweep):
    """Circular arc as a conic: apex on the bisector at radius / cos(sweep/2), weight cos(sweep/2)."""
    cx, cy = centre
    half = sweep / 2
    mid = start + half
    ends = [(cx + radius * np.cos(a), cy + radius * np.sin(a)) for a in (start, start + sweep)]
    apex = (cx + radius / np.cos(half) * np.cos(mid), cy + radius / np.cos(half) * np.sin(mid))
    return RationalBezier([ends[0], apex, ends[1]], [1, np.cos(half), 1])


def circle(radius, centre=(0.0, 0.0)):
    return [arc(centre, radius, k * np.pi / 2, np.pi / 2) for k in range(4)]


def polyline_distance(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance of each point to a polyline (exact, brute force over its segments)."""
    a, b = poly[:-1], poly[1:]
    ab = b - a
    best = np.full(len(points), np.inf)
    for lo in range(0, len(a), 256):
        sa, sab = a[lo : lo + 256], ab[lo : lo + 256]
        rel = points[:, None, :] - sa[None]
        den = np.maximum((sab * sab).sum(axis=1), 1e-300)
        u = np.clip((rel * sab[None]).sum(axis=2) / den, 0, 1)
        d = np.hypot(*(rel - u[..., None] * sab[None]).transpose(2, 0, 1))
        best = np.minimum(best, d.min(axis=1))
    return best


def _to_pieces(points: np.ndarray, pieces: np.ndarray) -> np.ndarray:
    """Distance of each point to a chain of polynomial pieces (P, d+1, 2).

    The nearest dense sample of any piece bounds the distance; every piece whose control box lies
    within that bound is searched with its own foot_points."""
    grid = np.linspace(0, 1, 65)
    (on,) = bernstein.polynomial(pieces, np.broadcast_to(grid, (len(pieces), 65)).copy(), 0)
    bound, _ = cKDTree(on.reshape(-1, 2)).query(points)
    lo, hi = pieces.min(axis=1), pieces.max(axis=1)
    gap = np.maximum(np.maximum(lo[None] - points[:, None], points[:, None] - hi[None]), 0)
    near = np.hypot(gap[..., 0], gap[..., 1]) <= bound[:, None]
    best = bound.copy()
    for i, piece in enumerate(pieces):
        mine = np.flatnonzero(near[:, i])
        if len(mine):
            best[mine] = np.minimum(best[mine], Bezier(piece).foot_points(points[mine], 200)[1])
    return best


def dense_error(curve, pieces, samples=1500) -> float:
    """Symmetric Hausdorff distance between a curve and a chain of polynomial pieces, densely sampled."""
    pieces = np.asarray(pieces)
    to_pieces = _to_pieces(curve.point(np.linspace(0, 1, samples)), pieces)
    u = np.linspace(0, 1, max(20, samples // len(pieces)))
    (on_pieces,) = bernstein.polynomial(pieces, np.broadcast_to(u, (len(pieces), len(u))).copy(), 0)
    to_curve = curve.foot_points(on_pieces.reshape(-1, 2), 1000)[1]
    return float(max(to_pieces.max(), to_curve.max()))


def size(curve):
    """Magnitude that rounding errors scale with."""
    return max(float(np.abs(curve.points).max()), 1.0)


@FEW
@given(curves, st.floats(0.01, 0.99))
def test_split_pieces_trace_the_curve(curve, t):
    left, right = curve.split(t)
    u = np.linspace(0, 1, 33)
    assert np.allclose(left.point(u), curve.point(u * t), atol=1e-9 * size(curve))
    assert np.allclose(right.point(u), curve.point(t + u * (1 - t)), atol=1e-9 * size(curve))
    assert type(left) is type(curve)


@FEW
@given(curves, st.floats(0.05, 0.95))
def test_derivatives_match_finite_differences(curve, t):
    h = 1e-5
    fd1 = (curve.point(t + h) - curve.point(t - h)) / (2 * h)
    fd2 = (curve.derivative(t + h) - curve.derivative(t - h)) / (2 * h)
    scale1 = np.abs(curve.derivative(np.linspace(0, 1, 9))).max() + size(curve)
    scale2 = np.abs(curve.derivative(np.linspace(0, 1, 9), 2)).max() + size(curve)
    assert np.allclose(curve.derivative(t), fd1, atol=1e-6 * scale1)
    assert np.allclose(curve.derivative(t, 2), fd2, atol=1e-6 * scale2)


@FEW
@given(
    st.tuples(st.floats(-500, 500), st.floats(-500, 500)),
    st.floats(0.01, 2000),
    st.floats(0, 2 * np.pi),
    st.floats(0.05, 2.5),
)
def test_circle_curvature_is_inverse_radius(centre, radius, start, sweep):
    c = arc(centre, radius, start, sweep)
    t = np.linspace(0, 1, 41)
    assert np.allclose(np.hypot(*(c.point(t) - centre).T), radius, rtol=1e-12)
    assert np.allclose(c.curvature(t), 1 / radius, rtol=1e-9)
    assert np.allclose(c.reversed().curvature(t), -1 / radius, rtol=1e-9)


@FEW
@given(curves)
def test_bounds_contain_dense_samples_and_are_tight(curve):
    xmin, ymin, xmax, ymax = curve.bounds()
    pts = curve.point(np.linspace(0, 1, 20001))
    slack = 1e-9 * size(curve)
    assert np.all(pts >= (xmin - slack, ymin - slack)) and np.all(pts <= (xmax + slack, ymax + slack))
    # tight: the dense samples come within their spacing's sagitta of every side
    gap = 1e-5 * size(curve)
    assert pts[:, 0].min() - xmin <= gap and xmax - pts[:, 0].max() <= gap
    assert pts[:, 1].min() - ymin <= gap and ymax - pts[:, 1].max() <= gap


@FEW
@given(curves)
def test_extrema_are_stationary(curve):
    t = curve.extrema()
    assert np.all((t > 0) & (t < 1))
    if len(t):
        d = curve.derivative(t)
        speed = np.abs(curve.derivative(np.linspace(0, 1, 17))).max()
        assert np.all(np.abs(d).min(axis=1) <= 1e-7 * speed)


@FEW
@given(curves, st.floats(0.0, 1.0))
def test_nearest_finds_the_curve_point(curve, t):
    p = curve.point(t) + np.array([0.3, -0.2])
    t_near, d = curve.nearest(p)
    dense = np.hypot(*(curve.point(np.linspace(0, 1, 20001)) - p).T).min()
    assert d <= dense + 1e-9 * size(curve)
    assert abs(np.hypot(*(curve.point(t_near) - p)) - d) <= 1e-9 * size(curve)


@FEW
@given(curves, st.floats(0.01, 5.0))
def test_flatten_is_within_tolerance(curve, tol):
    poly = curve.flatten(tol)
    assert np.allclose(poly[0], curve.start) and np.allclose(poly[-1], curve.end)
    dense = curve.point(np.linspace(0, 1, 4001))
    assert polyline_distance(dense, poly).max() <= tol
    # and the polyline stays near the curve: its chord midpoints too
    mids = (poly[1:] + poly[:-1]) / 2
    assert curve.foot_points(mids, 2000)[1].max() <= tol


def _chain_ok(curve, pieces):
    assert np.allclose(pieces[0][0], curve.start) and np.allclose(pieces[-1][-1], curve.end)
    for a, b in zip(pieces[:-1], pieces[1:], strict=True):
        assert np.allclose(a[-1], b[0])


@pytest.mark.parametrize("method, size_", [("to_cubics", 4), ("to_quadratics", 3)])
@FEW
@given(curve=curves, tol=st.floats(0.03, 2.0))
def test_conversion_meets_and_reports_its_error(method, size_, curve, tol):
    pieces, err = getattr(curve, method)(tol)
    assert all(p.shape == (size_, 2) for p in pieces)
    _chain_ok(curve, pieces)
    assert err <= tol
    assert dense_error(curve, pieces) <= err * 1.02 + 1e-7 * size(curve)


@FEW
@given(
    st.lists(st.tuples(st.floats(0, 1000), st.floats(0, 1000)), min_size=4, max_size=4), st.floats(0.05, 2)
)
def test_cubic_to_quadratics_never_needs_more_than_cu2qu(points, tol):
    from fontTools.cu2qu import curve_to_quadratic

    cubic = Bezier(points)
    [(pieces, err)] = curves_to_quadratics([cubic], tol)
    assert len(pieces) <= len(curve_to_quadratic(points, tol)) - 2
    assert err <= tol
