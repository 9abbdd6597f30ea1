"""Shapes with known answers: a disc is one circle, a square four lines, counters keep their direction."""

import cv2
import numpy as np

from core.capture.boundary import polygon_area
from core.capture.options import CaptureOptions
from core.capture.trace import trace_contours, trace_image
from core.model import SegmentKind


def _area_font(contour) -> float:
    pts = np.array([n.pos for n in contour.nodes])
    return polygon_area(pts)


def test_disc_is_one_circle_of_the_right_radius(disc):
    for antialias in (False, True):
        contours, _ = trace_contours(disc(40.0, antialias=antialias))
        assert len(contours) == 1
        c = contours[0]
        assert len(c.segments) <= 4
        assert all(s.kind == SegmentKind.CONIC for s in c.segments)
        radii = [np.hypot(n.x - 80.3, n.y - 79.6) for n in c.nodes]
        assert max(abs(r - 40.0) for r in radii) < 0.05


def test_square_is_four_lines_and_four_corners():
    img = np.full((100, 100), 255, np.uint8)
    img[20:70, 25:75] = 0
    (c,), _ = trace_contours(img)
    assert [s.kind for s in c.segments] == [SegmentKind.LINE] * 4
    assert sorted((round(n.x, 3), round(n.y, 3)) for n in c.nodes) == [(25, 20), (25, 70), (75, 20), (75, 70)]
    assert all(n.type == "corner" for n in c.nodes)


def test_rotated_square_keeps_its_corners():
    img = np.full((120, 120), 255, np.uint8)
    box = cv2.boxPoints(((60.0, 60.0), (60.0, 60.0), 20.0))
    cv2.fillPoly(img, [np.round(box * 16).astype(np.int32)], 0, cv2.LINE_8, shift=4)
    (c,), _ = trace_contours(img)
    assert len(c.nodes) == 4
    for corner in box:
        assert min(np.hypot(n.x - corner[0] - 0.5, n.y - corner[1] - 0.5) for n in c.nodes) < 1.0


def test_counters_are_kept_and_run_against_the_outer_contour():
    img = np.full((120, 200), 255, np.uint8)
    cv2.putText(img, "B8", (10, 100), cv2.FONT_HERSHEY_SIMPLEX, 3.2, 0, 12, cv2.LINE_AA)
    glyph = trace_image(img, CaptureOptions())
    areas = sorted(_area_font(c) for c in glyph.contours)
    # two outer contours (counter-clockwise in y-up font space: positive) and four counters (negative)
    assert sum(a > 0 for a in areas) == 2
    assert sum(a < 0 for a in areas) == 4
