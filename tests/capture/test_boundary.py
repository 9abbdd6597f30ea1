"""Stage 3, marching squares (core/capture/_boundary.c): loops round the ink, holes flagged and oriented,
diagonal ink joined as 8-connected, odd fields handled without a crash."""

import numpy as np
import pytest

from core.capture.boundary import notches, trace_boundaries


def _field(ink: np.ndarray) -> np.ndarray:
    return np.where(ink, 0.5, -0.5).astype(np.float32)


def test_one_ink_pixel_is_one_outer_loop_round_its_centre():
    ink = np.zeros((5, 5), bool)
    ink[2, 2] = True
    (loop,) = trace_boundaries(_field(ink))
    assert not loop.hole and loop.area > 0  # counter-clockwise in font orientation
    np.testing.assert_allclose(
        sorted(map(tuple, loop.points)), [(2.0, 2.5), (2.5, 2.0), (2.5, 3.0), (3.0, 2.5)]
    )


def test_a_ring_has_an_outer_loop_and_a_hole_and_the_outer_comes_first():
    ink = np.zeros((9, 9), bool)
    ink[1:8, 1:8] = True
    ink[3:6, 3:6] = False
    outer, hole = trace_boundaries(_field(ink))
    assert not outer.hole and hole.hole
    assert outer.area > 0 > hole.area
    assert abs(outer.area) > abs(hole.area)


def test_diagonal_ink_pixels_join_as_8_connected_ink_does():
    ink = np.zeros((6, 6), bool)
    ink[2, 2] = ink[3, 3] = True
    assert len(trace_boundaries(_field(ink))) == 1


def test_gray_levels_place_a_crossing_between_pixel_centres():
    field = np.full((3, 4), -0.5, np.float32)
    field[:, :2] = 0.5
    field[:, 1] = 0.25  # ink, a quarter above the level: linear interpolation puts the edge 1/3 of the way on
    xs = {round(float(x), 6) for x, y in trace_boundaries(field)[0].points if 0.5 < y < 2.5}
    assert round(1.5 + 0.25 / 0.75, 6) in xs


@pytest.mark.parametrize("value", [np.nan, -1.0, 1.0])
def test_nan_or_uniform_fields_give_no_crash(value):
    loops = trace_boundaries(np.full((4, 4), value, np.float32))
    assert all(len(b.points) >= 3 for b in loops)
    assert trace_boundaries(np.zeros((0, 0), np.float32)) == []


def test_a_one_pixel_notch_is_found_and_a_clean_staircase_has_none():
    ink = np.zeros((12, 12), bool)
    ink[2:10, 2:10] = True
    (square,) = trace_boundaries(_field(ink))
    assert len(notches(square.points)) == 0
    ink[2, 5] = False  # a notch one pixel wide in the top edge
    (notched,) = trace_boundaries(_field(ink))
    found = notched.points[notches(notched.points)]
    assert len(found) and np.all(np.abs(found[:, 0] - 5.5) <= 1.0)
    assert len(notches(np.array([[0.0, 0.0], [np.nan, 1.0], [2.0, 0.0]]))) >= 0  # broken points: no crash
