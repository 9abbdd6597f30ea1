"""The curve protocol on the (2,2) pieces (Thms 4.3, 4.4), which have no rational form: derivatives,
curvature, split, bounds, extrema, nearest, the subdivision display and conversion to cubics and
quadratics with the error they report."""

import numpy as np
import pytest

from core.aspline.cell import EdgeData
from core.aspline.chain import polyline_distance
from core.aspline.curve import ImplicitArc, curve_of
from core.aspline.families import Family, build
from core.geometry import Bezier

GENERIC_T0 = np.array([np.cos(0.9), np.sin(0.9)])
GENERIC_T1 = np.array([np.cos(-0.5), np.sin(-0.5)])


def convex(b20: float) -> ImplicitArc:
    edge = EdgeData.make((0, 0), GENERIC_T0, (30, 5), GENERIC_T1, -0.04, -0.07)
    return curve_of(build(Family.G2_CONVEX_D4, edge, b20))


def nonconvex(b20: float) -> ImplicitArc:
    t1 = np.array([np.cos(0.3), np.sin(0.3)])
    edge = EdgeData.make((0, 0), GENERIC_T0, (30, 5), t1, -0.08, 0.05)
    return curve_of(build(Family.G2_NONCONVEX_D4, edge, b20, 6.0))


ARCS = [convex(-2.0), convex(0.0), convex(1.0), convex(25.0), nonconvex(0.2), nonconvex(3.0)]
IDS = ["4.3 b20=-2", "4.3 b20=0", "4.3 b20=1", "4.3 b20=25", "4.4 b20=0.2", "4.4 b20=3"]
T = np.linspace(0.02, 0.98, 49)


def distance_to(arc, points):
    """Distances of points from the arc, against a reference polyline of 20001 arc points."""
    return polyline_distance(points, arc.point(np.linspace(0, 1, 20001)))


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_derivatives_match_finite_differences(arc):
    h = 1e-6
    d1 = (arc.point(T + h) - arc.point(T - h)) / (2 * h)
    np.testing.assert_allclose(arc.derivative(T), d1, rtol=1e-5, atol=1e-5)
    d2 = (arc.derivative(T + h) - arc.derivative(T - h)) / (2 * h)
    np.testing.assert_allclose(arc.derivative(T, 2), d2, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_curvature_matches_the_parametric_formula(arc):
    d1, d2 = arc.derivative(T), arc.derivative(T, 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    np.testing.assert_allclose(arc.curvature(T), kappa, rtol=1e-7, atol=1e-12)


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_split_halves_are_the_same_curve(arc):
    left, right = arc.split(0.3)
    np.testing.assert_allclose(left.end, arc.point(0.3), atol=1e-12)
    np.testing.assert_allclose(right.start, arc.point(0.3), atol=1e-12)
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(left.point(s), arc.point(0.3 * s), atol=1e-10)
    np.testing.assert_allclose(right.point(s), arc.point(0.3 + 0.7 * s), atol=1e-10)


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_bounds_and_extrema(arc):
    pts = arc.point(np.linspace(0, 1, 4001))
    x0, y0, x1, y1 = arc.bounds()
    np.testing.assert_allclose([x0, y0], pts.min(axis=0), atol=1e-6)
    np.testing.assert_allclose([x1, y1], pts.max(axis=0), atol=1e-6)
    for t in arc.extrema():
        assert np.abs(arc.derivative(t)).min() < 1e-6 * np.abs(arc.derivative(t)).max()


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_nearest_finds_points_on_the_arc(arc):
    normal = np.array([0.0, 1.0])
    for t in (0.1, 0.5, 0.8):
        p = arc.point(t)
        d = arc.derivative(t)
        normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        s, dist = arc.nearest(p + 0.25 * normal)
        assert s == pytest.approx(t, abs=1e-4)
        assert dist == pytest.approx(0.25, abs=1e-6)


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
@pytest.mark.parametrize("tol", [0.5, 0.05])
def test_flatten_by_subdivision_is_within_tolerance(arc, tol):
    poly = arc.flatten(tol)
    np.testing.assert_allclose(poly[0], arc.start)
    np.testing.assert_allclose(poly[-1], arc.end)
    probes = np.vstack([poly, 0.5 * (poly[1:] + poly[:-1])])
    assert distance_to(arc, probes).max() <= tol * 1.01


@pytest.mark.parametrize("arc", ARCS, ids=IDS)
def test_to_cubics_and_quadratics_report_their_error(arc):
    for convert, size in ((arc.to_cubics, 4), (arc.to_quadratics, 3)):
        pieces, achieved = convert(0.02)
        assert achieved <= 0.02
        assert all(p.shape == (size, 2) for p in pieces)
        np.testing.assert_allclose(pieces[0][0], arc.start, atol=1e-9)
        np.testing.assert_allclose(pieces[-1][-1], arc.end, atol=1e-9)
        samples = np.vstack([Bezier(p).point(np.linspace(0, 1, 9)) for p in pieces])
        assert distance_to(arc, samples).max() <= achieved + 1e-6
