"""Corner detectors on one interface: known corners found, none on smooth curves, closed contours wrap."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.capture.corners import BOOK_DETECTORS, detect_corners
from core.capture.polygon.chaincode import shape

from .conftest import isosceles, raster_polygon, sampled_polygon

METHODS = sorted(BOOK_DETECTORS)
# RJ73 and RW75 have no threshold (Sarfraz §11.3.1): every local maximum of the k-cosine is a corner, so
# the staircase of a digitized slanted edge gives false corners. They are held to axis-aligned shapes.
AXIS_ALIGNED_ONLY = {name: {"square", "marching-squares square"} for name in ("rj73", "rw75")}
NO_THRESHOLD = sorted(AXIS_ALIGNED_ONLY)


def corner_points(boundary, method, **params):
    found = detect_corners(boundary, method, **params)
    assert np.all(np.diff(found.indices) > 0)
    assert len(found.strengths) == len(found.indices)
    return boundary[found.indices]


def assert_matches(found, truth, tolerance=1.5):
    assert len(found) == len(truth), f"found {found.tolist()}, expected {truth.tolist()}"
    dist = np.hypot(*(found[:, None, :] - truth[None, :, :]).transpose(2, 0, 1))
    assert np.all(dist.min(axis=0) <= tolerance), f"found {found.tolist()}, expected {truth.tolist()}"


@pytest.mark.parametrize("method", METHODS)
def test_polygon_corners_found_exactly_once(method, shapes):
    names = AXIS_ALIGNED_ONLY.get(method, shapes.keys())
    for name in names:
        boundary, truth = shapes[name]
        try:
            assert_matches(corner_points(boundary, method), truth)
        except AssertionError as exc:
            raise AssertionError(f"{method} on {name}: {exc}") from None


@pytest.mark.parametrize("method", sorted(set(METHODS) - set(NO_THRESHOLD)))
def test_circle_has_no_corners(method, disc):
    assert len(detect_corners(disc, method)) == 0


@pytest.mark.parametrize("method", NO_THRESHOLD)
def test_k_cosine_responses_on_a_circle_are_nearly_straight(method, disc):
    found = detect_corners(disc, method)
    assert np.all(found.strengths < -0.9)


def test_rj73_finds_a_triangle_whose_edges_are_digital_lines(shapes):
    boundary, truth = shapes["triangle"]
    assert_matches(corner_points(boundary, "rj73"), truth)


@pytest.mark.parametrize("method", METHODS)
@settings(max_examples=8, derandomize=True, deadline=None)
@given(shift=st.integers(0, 479))
def test_closed_contour_wraps_around(method, shift):
    boundary = raster_polygon([(50, 50), (170, 50), (170, 170), (50, 170)])
    expected = set(detect_corners(boundary, method).indices)
    rolled = detect_corners(np.roll(boundary, -shift, axis=0), method)
    assert set((rolled.indices + shift) % len(boundary)) == expected


@pytest.mark.parametrize("method", METHODS)
def test_open_curve_ends_are_not_corners(method):
    boundary = raster_polygon([(50, 50), (170, 50), (170, 170), (50, 170)])
    start = int(np.flatnonzero((boundary == (50, 50)).all(axis=1))[0])
    arc = np.roll(boundary, -start - 30, axis=0)[:230]
    params = {"S": 1000} if method == "bt87" else {}  # BT87 caps its arms at 5% of N: 12 points here
    found = arc[detect_corners(arc, method, closed=False, **params).indices]
    inner = [p for p in [(50, 170), (170, 170), (170, 50)] if (arc == p).all(axis=1).any()]
    assert_matches(found, np.array(inner, float))


def test_sam06_threshold_and_range():
    boundary = raster_polygon([(50, 50), (170, 50), (170, 170), (50, 170)])
    # the corner's largest chord distance is 7*7/sqrt(98) = 4.95 px at L = 14
    assert np.allclose(detect_corners(boundary, "sam06").strengths, 49 / np.sqrt(98))
    assert len(detect_corners(boundary, "sam06", D=5.0)) == 0
    notch = raster_polygon([(50, 50), (170, 50), (170, 170), (116, 170), (110, 164), (104, 170), (50, 170)])
    assert len(detect_corners(notch, "sam06", R=4)) > len(detect_corners(notch, "sam06"))


# Regression pins on the Teh-Chin test shapes (Sarfraz Fig 12.2) at the book's default parameters.
PINNED = {
    ("sam06", "chromosome"): [24, 53],
    ("sam06", "semicircle"): [7, 32, 70, 89],
    ("ms06", "chromosome"): [6, 22, 39],
    ("ms06", "semicircle"): [13, 32, 36, 45, 52, 57, 68, 72, 95],
    ("cs99", "chromosome"): [24, 38, 53],
    ("cs99", "semicircle"): [8, 32, 49, 70, 90],
    ("rj73", "chromosome"): [0, 2, 6, 10, 16, 19, 24, 28, 31, 38, 42, 53, 56],
    # FD77 and BT87 find nothing on these small shapes at S = 1500: arms of 60-102 point curves are short
    ("fd77", "chromosome"): [],
    ("bt87", "semicircle"): [],
}


@pytest.mark.parametrize(("method", "name"), sorted(PINNED))
def test_teh_chin_shapes_pinned(method, name):
    assert detect_corners(shape(name), method).indices.tolist() == PINNED[method, name]


@pytest.mark.parametrize(
    ("points", "kwargs", "message"),
    [
        (np.zeros((5, 3)), {}, "shape"),
        (np.array([[0, 0], [np.nan, 1], [2, 2]]), {}, "NaN"),
        (np.zeros((5, 2)), {"method": "harris"}, "unknown corner detector"),
        (np.zeros((5, 2)), {"method": "sam06", "K": 3}, "no parameter K"),
    ],
)
def test_bad_input_is_a_clear_error(points, kwargs, message):
    with pytest.raises(ValueError, match=message):
        detect_corners(points, **kwargs)


@pytest.mark.parametrize("method", METHODS)
def test_tiny_and_degenerate_boundaries_give_valid_corners(method):
    assert len(detect_corners(np.zeros((2, 2)), method)) == 0
    for points in (np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float), np.zeros((40, 2))):
        for closed in (True, False):
            found = detect_corners(points, method, closed=closed)
            assert np.all((found.indices >= 0) & (found.indices < len(points)))
            assert np.all(np.isfinite(found.strengths))


@pytest.mark.parametrize("method", METHODS)
def test_corners_do_not_depend_on_position_or_direction(method, shapes):
    for name, (boundary, _) in shapes.items():
        found = detect_corners(boundary, method).indices
        moved = detect_corners(boundary + np.array([37.0, -211.0]), method).indices
        assert moved.tolist() == found.tolist(), name
        # reversed travel: the same corners, except that a tie between two equal points may go either way
        back = len(boundary) - 1 - detect_corners(boundary[::-1], method).indices
        assert len(back) == len(found), name
        gaps = np.abs(np.sort(back) - found)
        assert np.all(np.minimum(gaps, len(boundary) - gaps) <= 1), name


# The widest apex the book's defaults accept: SAM06's D and MS06's rectangles near 135 degrees, CS99 its
# alpha_max = 150 (bench/README.md, "Widest corner each detector sees").
WIDEST = {"sam06": 135, "ms06": 135, "cs99": 150}


@pytest.mark.parametrize("method", sorted(WIDEST))
def test_corners_up_to_the_widest_angle_the_defaults_accept(method):
    for theta in (30, 60, 90, 120, 135, 150, 160):
        if WIDEST[method] < theta < 160:
            continue  # between the limit and 160 a detector may go either way (MS06 does on sub-pixel points)
        vertices = isosceles(theta)
        for boundary in (raster_polygon(vertices), sampled_polygon(vertices)):
            found = corner_points(boundary, method)
            expected = vertices if theta <= WIDEST[method] else vertices[1:]
            assert_matches(found, expected, tolerance=2.0)
