"""Farin's worked examples (digest 04 D§14, test IDs T1-T40) for the curve primitives."""

import numpy as np
import pytest

from core.geometry import Bezier, RationalBezier

T1 = [(0, 0), (0, 2), (8, 2), (4, 0)]
SQ = np.sqrt(0.5)
QUARTER = RationalBezier([(1, 0), (1, 1), (0, 1)], [1, SQ, 1])


def test_t1_de_casteljau_point():
    assert np.allclose(Bezier(T1).point(0.5), (3.5, 1.5))


def test_t2_derivative():
    assert np.allclose(Bezier(T1).derivative(0.5), (9, 0))


def test_t3_split():
    left, right = Bezier(T1).split(0.5)
    assert np.allclose(left.points, [(0, 0), (0, 1), (2, 1.5), (3.5, 1.5)])
    assert np.allclose(right.points, [(3.5, 1.5), (5, 1.5), (6, 1), (4, 0)])


def test_t5_cusp_has_zero_speed():
    c = Bezier([(1, 0), (-1, 1), (1, 1), (-1, 0)])
    assert np.allclose(c.derivative(0.5), 0, atol=1e-12)
    assert np.allclose(c.point(0.5), (0, 0.75))
    assert np.isfinite(c.curvature(0.5))


def test_t6_degree_elevation():
    assert np.allclose(Bezier(T1).elevate().points, [(0, 0), (0, 1.5), (4, 2), (7, 1.5), (4, 0)])


def test_t8_signed_end_curvature():
    assert np.allclose(Bezier(T1).curvature(np.array([0.0, 1.0])), [-4 / 3, -0.119257], atol=1e-6)


def test_t9_quarter_circle():
    t = np.linspace(0, 1, 101)
    assert np.allclose(np.hypot(*QUARTER.point(t).T), 1, atol=1e-14)
    assert np.allclose(QUARTER.point(0.5), (SQ, SQ))
    assert np.allclose(QUARTER.derivative(0.0), (0, np.sqrt(2)))
    assert np.allclose(QUARTER.curvature(t), 1, atol=1e-12)


def test_t13_rational_cubic():
    c = RationalBezier([(0, 0), (1, 2), (3, 3), (4, 0)], [1, 2, 0.5, 3])
    assert np.allclose(c.derivative(0.0), (6, 12))
    assert np.allclose(c.derivative(1.0), (0.5, -1.5))
    assert c.curvature(0.0) == pytest.approx(-0.0223607, abs=1e-7)
    assert c.curvature(0.4) == pytest.approx(-0.762546, abs=1e-6)
    left, right = c.split(0.4)
    assert np.allclose(left.weights, (1, 1.4, 1.4, 1.416))
    assert np.allclose(right.weights, (1.416, 1.44, 1.5, 3))


def test_t26_rational_elevation_and_halving():
    cubic = QUARTER.elevate()
    a = 2 - np.sqrt(2)
    assert np.allclose(cubic.points, [(1, 0), (1, a), (a, 1), (0, 1)])
    assert np.allclose(cubic.weights, (1, 0.804738, 0.804738, 1), atol=1e-6)
    half, _ = QUARTER.split(0.5)
    assert half.standard_form().weights[1] == pytest.approx(np.cos(np.pi / 8), abs=1e-12)
