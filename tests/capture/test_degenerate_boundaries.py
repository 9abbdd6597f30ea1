"""Boundaries too short or too broken for a corner's arms or a circle (core.capture.fit and its C loops)
still give an outline, never a crash or a hang."""

import numpy as np
import pytest

from core.capture.fit import FitSettings, fit_boundary

SETTINGS = FitSettings(0.5, 2.0, 2, 3, conics=True, axis_tolerance=0.5, hold_corners=True)


def _square() -> np.ndarray:
    """Points 1 px apart round a 9 x 9 px square, corners at 0, 9, 18, 27."""
    edge = np.arange(0.5, 9.0, 1.0)
    top = np.column_stack([edge, np.full(9, 0.5)])
    right = np.column_stack([np.full(9, 9.5), edge])
    return np.vstack([top, right, 10.0 - top, 10.0 - right])


@pytest.mark.parametrize(
    "points, corners",
    [
        (_square(), [0, 9, 18, 27]),
        (_square()[[0, 9, 18, 27]], [0, 1, 2, 3]),  # no point between corners: the arms are empty
        (np.where(np.arange(36)[:, None] == 4, np.nan, _square()), [0, 9, 18, 27]),  # a corrupt point
    ],
    ids=["square", "corners only", "a NaN point"],
)
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_a_square_stays_four_lines_through_its_corners(points, corners):
    pieces = fit_boundary(points, np.array(corners), SETTINGS)
    assert [p.kind for p in pieces] == ["line"] * 4
    assert np.array_equal([p.start for p in pieces], _square()[[0, 9, 18, 27]])


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # numpy's, on the corrupt point
@pytest.mark.parametrize("bad", [None, np.inf, np.nan], ids=["clean", "inf", "NaN"])
def test_a_circle_with_a_corrupt_point_is_no_circle(bad):
    """A disc's boundary becomes four circular arcs; with a point that is not finite it is fitted as any
    other loop (LAPACK's least squares hung on it, or failed)."""
    t = np.linspace(0.0, 2.0 * np.pi, 60, endpoint=False)
    points = np.column_stack([30.0 + 12.0 * np.cos(t), 30.0 + 12.0 * np.sin(t)])
    if bad is not None:
        points[7] = bad
    kinds = [p.kind for p in fit_boundary(points, np.array([], int), SETTINGS)]
    assert (kinds == ["conic"] * 4) == (bad is None)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_a_loop_of_no_length_is_lines_between_its_corners():
    """Every point at one place (a speck the tracer kept): no room for an arm, lines between the corners."""
    pieces = fit_boundary(np.full((10, 2), 3.5), np.array([0, 4]), SETTINGS)
    assert [p.kind for p in pieces] == ["line", "line"]
    assert all(np.array_equal(p.start, [3.5, 3.5]) for p in pieces)
