import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from core.geometry import Bezier, RationalBezier
from core.splines.rational_cubic import hermite_controls, second_derivatives

coord = st.floats(-100, 100)
vec = st.tuples(coord, coord).map(np.array)
param = st.floats(0.5, 20)


def segment(f0, f1, d0, d1, h, v, w):
    pts, wts = hermite_controls(f0[None], f1[None], d0[None], d1[None], [h], [v], [w])
    return RationalBezier(pts[0], wts[0])


@settings(max_examples=30, derandomize=True, deadline=None)
@given(vec, vec, vec, vec, st.floats(0.1, 10), param, param)
def test_segment_interpolates_ends_with_the_given_derivatives(f0, f1, d0, d1, h, v, w):
    """T-2.1: Sarfraz (3.1) as a rational Bézier with weights (1, v/3, w/3, 1) and (3.4) points."""
    c = segment(f0, f1, d0, d1, h, v, w)
    assert np.allclose(c.point(0.0), f0, atol=1e-9) and np.allclose(c.point(1.0), f1, atol=1e-9)
    # the curve's parameter is local (theta in [0, 1]); d/dt = (d/dtheta) / h
    assert np.allclose(c.derivative(0.0) / h, d0, atol=1e-8)
    assert np.allclose(c.derivative(1.0) / h, d1, atol=1e-8)


@settings(max_examples=30, derandomize=True, deadline=None)
@given(vec, vec, vec, vec, st.floats(0.1, 10))
def test_default_parameters_give_the_cubic_hermite_segment(f0, f1, d0, d1, h):
    """T-2.2: v = w = 3 is the cubic Hermite segment (1.23)."""
    c = segment(f0, f1, d0, d1, h, 3.0, 3.0)
    cubic = Bezier([f0, f0 + h * d0 / 3, f1 - h * d1 / 3, f1])
    t = np.linspace(0, 1, 11)
    assert np.allclose(c.point(t), cubic.point(t), atol=1e-10)


@settings(max_examples=30, derandomize=True, deadline=None)
@given(vec, vec, vec, vec, st.floats(0.1, 10), param, param)
def test_corrected_second_derivatives_match_the_curve(f0, f1, d0, d1, h, v, w):
    """T-2.3: corrected (3.26), divided by h (the book multiplies)."""
    c = segment(f0, f1, d0, d1, h, v, w)
    start, end = second_derivatives(f0, f1, d0, d1, h, v, w)
    scale = 1 + np.abs(start).max() + np.abs(end).max()
    assert np.allclose(c.derivative(0.0, order=2) / h**2, start, atol=1e-8 * scale)
    assert np.allclose(c.derivative(1.0, order=2) / h**2, end, atol=1e-8 * scale)


def test_growing_parameters_pull_the_segment_to_its_chord():
    """(3.12): as v, w grow the segment converges to its chord, monotonically."""
    f0, f1 = np.array([0.0, 0.0]), np.array([100.0, 0.0])
    d0, d1 = np.array([0.0, 150.0]), np.array([0.0, -150.0])
    t = np.linspace(0, 1, 201)
    deviations = [np.abs(segment(f0, f1, d0, d1, 1.0, r, r).point(t)[:, 1]).max() for r in (3, 30, 3e3, 3e7)]
    assert all(a > b for a, b in zip(deviations, deviations[1:], strict=False))
    assert deviations[-1] < 1e-4
