"""The two-scale chord-angle detector on sub-pixel boundaries: polygon corners found once, none on a disc;
degenerate boundaries (repeated points, a flat sliver, too few points) handled."""

import cv2
import numpy as np
import pytest

from core.capture.binarize import binarize
from core.capture.boundary import trace_boundaries
from core.capture.corners import detect_corners
from core.capture.corners.twoscale import twoscale
from core.capture.load import load_image


def _boundary(image: np.ndarray) -> np.ndarray:
    return trace_boundaries(binarize(load_image(image)).field)[0].points


def test_triangle_corners_are_found_once(disc):
    img = np.full((140, 140), 255, np.uint8)
    tri = np.array([[20.0, 120.0], [120.0, 110.0], [60.0, 15.0]])
    cv2.fillPoly(img, [np.round(tri * 16).astype(np.int32)], 0, cv2.LINE_8, shift=4)
    pts = _boundary(img)
    found = pts[detect_corners(pts, "twoscale", scale=4.0, tolerance=0.6).indices]
    assert len(found) == 3
    for corner in tri + 0.5:
        assert np.hypot(*(found - corner).T).min() < 1.5


def test_disc_has_no_corners(disc):
    for antialias in (False, True):
        pts = _boundary(disc(30.0, antialias=antialias))
        assert len(detect_corners(pts, "twoscale", scale=4.0, tolerance=0.6)) == 0


def _square(side: float = 40.0, per_side: int = 40) -> np.ndarray:
    corners = np.array([[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]])
    steps = np.arange(per_side)[:, None] / per_side
    ends = zip(corners, np.roll(corners, -1, 0), strict=True)
    return np.concatenate([a + (b - a) * steps for a, b in ends])


def test_repeated_points_change_no_corner():
    """Zero-length edges (each point twice) leave the corners where they were."""
    square = _square()
    once = square[detect_corners(square, "twoscale", tolerance=0.6).indices]
    twice = np.repeat(square, 2, axis=0)
    again = twice[detect_corners(twice, "twoscale", tolerance=0.6).indices]
    assert len(once) == 4
    assert np.array_equal(once, again)


def test_flat_boundary_turns_at_its_ends():
    """A boundary flattened to a segment (there and back) turns 180 degrees at its two ends."""
    x = np.r_[np.arange(0.0, 40.0, 0.5), np.arange(40.0, 0.0, -0.5)]
    flat = np.column_stack([x, np.zeros_like(x)])
    found = flat[detect_corners(flat, "twoscale", tolerance=0.6).indices]
    assert len(found) == 2
    assert np.allclose(sorted(found[:, 0]), [0.0, 40.0], atol=1.0)


def test_degenerate_boundaries_have_no_corners():
    """Too few points, one point over and over, or bare vertices repeated (nothing along the edges to fit
    an arc or arms to): no corners, no error; NaN is refused."""
    vertices = _square(per_side=1)
    for points in (vertices, np.zeros((50, 2)), np.repeat(vertices, 6, axis=0)):
        assert len(detect_corners(points, "twoscale", tolerance=0.6)) == 0
    with pytest.raises(ValueError, match="NaN"):
        twoscale(np.full((10, 2), np.nan), tolerance=0.6)
