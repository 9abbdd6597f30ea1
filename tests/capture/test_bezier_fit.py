"""The cubic fitter (Sarfraz §13.5-13.6, core/capture/_bezier.c): it recovers a cubic its points lie on, and
degenerate spans give a usable curve rather than a crash."""

import numpy as np
import pytest

from core.capture.bezier_fit import bernstein, distances_to_curve, fit_cubic

CUBIC = np.array([[0.0, 0.0], [10.0, 30.0], [40.0, 35.0], [50.0, 0.0]])


def _unit(v):
    return v / np.hypot(*v)


def _samples(n=40):
    return bernstein(np.linspace(0.0, 1.0, n + 2)[1:-1]) @ CUBIC


@pytest.mark.parametrize("fixed", [(True, True), (True, False), (False, True), (False, False)])
def test_points_on_a_cubic_give_that_cubic_back(fixed):
    d0 = _unit(CUBIC[1] - CUBIC[0]) if fixed[0] else None
    d3 = _unit(CUBIC[3] - CUBIC[2]) if fixed[1] else None
    fit = fit_cubic(_samples(), CUBIC[0], CUBIC[3], d0, d3, rounds=30)
    assert fit.error < 0.1  # on a curve 50 px wide; Newton from chord-length parameters converges slowly
    assert distances_to_curve(fit.control, _samples(200), 400).max() < 0.1  # the same curve
    assert np.all(np.diff(fit.t) >= 0) and fit.t[0] >= 0 and fit.t[-1] <= 1


def test_the_reported_error_bounds_every_points_distance():
    rng = np.random.default_rng(1)
    pts = _samples(60) + rng.uniform(-0.2, 0.2, (60, 2))
    axes = np.tile([0.0, 1.0], (len(pts), 1))  # offsets judged along y: never smaller than the distance
    for ax in (None, axes):
        fit = fit_cubic(pts, CUBIC[0], CUBIC[3], rounds=8, tolerance=0.6, axes=ax)
        assert ax is not None or fit.error <= 0.6
        assert distances_to_curve(fit.control, pts, 400).max() <= fit.error + 1e-6


def test_no_points_give_handles_a_third_of_the_chord_along_the_tangents():
    fit = fit_cubic(np.zeros((0, 2)), (0, 0), (30, 0), (0.0, 1.0), (0.0, -1.0))
    np.testing.assert_allclose(fit.control, [[0, 0], [0, 10], [30, 10], [30, 0]])
    assert fit.error == 0.0 and len(fit.t) == 0


@pytest.mark.parametrize("d0", [None, (1.0, 0.0)])
def test_degenerate_spans_give_a_finite_curve(d0):
    same = np.tile([5.0, 5.0], (6, 1))  # every point on one spot: the normal equations are singular
    fit = fit_cubic(same, (5, 5), (5, 5), d0, None)
    assert np.all(np.isfinite(fit.control))
    nan = _samples(10)
    nan[3] = np.nan  # a broken point: a result, not a crash
    fit_cubic(nan, CUBIC[0], CUBIC[3], None, None)
