"""The two-scale chord-angle detector on sub-pixel boundaries: polygon corners found once, none on a disc."""

import cv2
import numpy as np

from core.capture.binarize import binarize
from core.capture.boundary import trace_boundaries
from core.capture.corners import detect_corners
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
