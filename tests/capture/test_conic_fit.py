"""Conic arcs between two tangent nodes (core.capture.conic_fit): the apex where the tangents meet, the weight
of the arc the points lie on."""

import numpy as np

from core.capture.conic_fit import SQRT_HALF, fit_conic_weight


def _quarter(r: float = 40.0, n: int = 30) -> np.ndarray:
    a = np.linspace(0.0, np.pi / 2, n + 2)[1:-1]
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def test_a_quarter_circle_between_its_tangents_is_a_circular_arc():
    # from (40, 0) travelling +y to (0, 40) arriving travelling -x: the apex is the corner (40, 40)
    apex, deviation, w = fit_conic_weight(_quarter(), (40.0, 0.0), (0.0, 40.0), (0.0, 1.0), (-1.0, 0.0), 0.1)
    np.testing.assert_allclose(apex, (40.0, 40.0), atol=1e-9)
    assert abs(w - SQRT_HALF) < 0.01
    assert deviation < 0.05


def test_an_ellipse_quarter_is_fitted_too_and_tangents_that_do_not_meet_ahead_give_none():
    pts = _quarter() * np.array([1.0, 0.5])  # a quarter ellipse: still a conic
    fit = fit_conic_weight(pts, (40.0, 0.0), (0.0, 20.0), (0.0, 1.0), (-1.0, 0.0), 0.1)
    assert fit is not None and fit[1] < 0.05
    # the end tangent reversed: the tangent lines meet behind the end, no arc of this shape
    assert fit_conic_weight(pts, (40.0, 0.0), (0.0, 20.0), (0.0, 1.0), (1.0, 0.0), 0.1) is None
    # points far off any conic between these tangents
    zigzag = np.column_stack([np.linspace(35, 5, 20), np.tile([2.0, 30.0], 10)])
    assert fit_conic_weight(zigzag, (40.0, 0.0), (0.0, 40.0), (0.0, 1.0), (-1.0, 0.0), 0.1) is None
