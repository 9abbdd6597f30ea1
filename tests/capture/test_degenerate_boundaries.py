"""Boundaries too short or too broken for a corner's arms (core.capture.fit, its C loops in _corner.c)
still give an outline through their corners, never a crash."""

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
def test_a_square_stays_four_lines_through_its_corners(points, corners):
    pieces = fit_boundary(points, np.array(corners), SETTINGS)
    assert [p.kind for p in pieces] == ["line"] * 4
    assert np.array_equal([p.start for p in pieces], _square()[[0, 9, 18, 27]])
