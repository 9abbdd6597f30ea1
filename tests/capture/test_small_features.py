"""Small features at small sizes: serifs, the notch where a bowl meets a stem, round counters."""

from dataclasses import replace

import cv2
import numpy as np

from core.capture.binarize import binarize
from core.capture.boundary import polygon_area
from core.capture.fit import corner_meets, place_corner
from core.capture.load import load_image
from core.capture.options import CaptureOptions
from core.capture.trace import boundaries_of, detect, settings_for, trace_contours
from core.splines import build_contour


def _sampled(poly, size=(40, 48)) -> np.ndarray:
    """A polygon rasterised by pixel-centre sampling (ink black on white)."""
    w, h = size
    poly = np.asarray(poly, np.float32)
    ink = [[cv2.pointPolygonTest(poly, (x + 0.5, y + 0.5), False) >= 0 for x in range(w)] for y in range(h)]
    return np.where(np.array(ink), 0, 255).astype(np.uint8)


def _distance_to_trace(point, contours) -> float:
    pts = np.vstack([c.flatten(0.01) for k in contours for c in build_contour(k)])
    return float(np.min(np.hypot(*(pts - point).T)))


def test_corners_of_a_serif_flag_two_pixels_tall_are_kept():
    worst = []
    for dx in (0.0, 0.3, 0.6):
        for dy in (0.0, 0.25, 0.5):
            for slant in (0.0, 0.2):
                top, bottom, x0 = 8.6 + dy, 40.3 + dy, 14.2 + dx
                run = slant * (bottom - top)
                poly = [
                    (x0 + 4.1, top),
                    (x0 + 4.1 - run, bottom),
                    (x0 - run, bottom),
                    (x0 - 2.4 * slant, top + 2.4),
                    (x0 - 4.6 - 2.4 * slant, top + 2.4),
                    (x0 - 4.1, top),
                ]
                contours, _ = trace_contours(_sampled(poly))
                worst.append(max(_distance_to_trace(p, contours) for p in poly))
    # binary pixels place an edge within half a pixel; the flag's corners must not be cut off or rounded away
    assert np.mean(worst) < 0.9
    assert max(worst) < 1.5


def test_a_round_counter_runs_against_its_outer_contour():
    ys, xs = np.mgrid[0:120, 0:120] + 0.5
    r = np.hypot(xs - 60.3, ys - 59.6)
    img = np.where((r <= 40) & (r >= 18), 0, 255).astype(np.uint8)
    outer, hole = trace_contours(img)[0]
    signs = [np.sign(polygon_area(np.array([n.pos for n in c.nodes]))) for c in (outer, hole)]
    assert signs[0] == -signs[1]  # nonzero filling leaves the counter empty


def test_the_inner_tip_of_a_v_is_found_from_its_straight_arms():
    misses = []
    for dx in (0.0, 0.35, 0.7):
        for dy in (0.0, 0.4):
            for half in (0.28, 0.36):
                # a V of two strokes 4.5 px wide: its inner notch is a sharp tip the pixel centres do not
                # reach, where only the arms' long runs of pixel steps tell where they meet
                x, y, h = 20.0 + dx, 30.0 + dy, 22.0
                poly = [
                    (x - h * half - 3.2, y - h),
                    (x - h * half + 1.3, y - h),
                    (x, y),
                    (x + h * half - 1.3, y - h),
                    (x + h * half + 3.2, y - h),
                    (x + 1.2, y + 6.0),
                    (x - 1.2, y + 6.0),
                ]
                contours, _ = trace_contours(_sampled(poly))
                misses.append(_distance_to_trace(np.array([x, y]), contours))
    assert np.mean(misses) < 1.0


def _centres_inside(contours, shape) -> np.ndarray:
    """Pixel centres inside the traced outline (contours XOR-ed: counters run inside outer contours)."""
    h, w = shape
    inside = np.zeros(shape, bool)
    for k in contours:
        poly = np.vstack([c.flatten(0.01)[:-1] for c in build_contour(k)]).astype(np.float32)
        inside ^= np.array(
            [[cv2.pointPolygonTest(poly, (x + 0.5, y + 0.5), False) > 0 for x in range(w)] for y in range(h)]
        )
    return inside


def test_pixel_centres_beside_a_corner_stay_on_their_side():
    """A stem and a bowl meet in a notch narrower than a pixel: the corner placed where the edges meet must
    not swallow the notch's last paper centre (or cut off an ink centre) next to it."""
    ys, xs = np.mgrid[0:48, 0:40] + 0.5
    wrong = 0
    for stem in (3.3, 3.7, 4.1):
        for cx in (19.2, 19.6, 20.1):
            for top in (8.6, 9.3):
                r = np.hypot(xs - cx, (ys - 18.3) * 1.1)
                ink = ((r <= 9.4) & (r >= 5.6)) | ((xs >= 8) & (xs <= 8 + stem) & (ys >= top) & (ys <= 44))
                contours, _ = trace_contours(np.where(ink, 0, 255).astype(np.uint8))
                corners = np.array([n.pos for c in contours for n in c.nodes if n.type == "corner"])
                gap = np.hypot(xs[..., None] - corners[:, 0], ys[..., None] - corners[:, 1])
                near = gap.min(axis=-1) < 1.5
                wrong += int(((_centres_inside(contours, ink.shape) != ink) & near).sum())
    assert wrong <= 4  # over the 18 shapes (18 before corners were held to the pixels)


def test_corners_an_image_rounded_are_restored_from_their_straight_edges():
    """A blurred scan rounds every corner off by a pixel or more: there the straight edges, not the pixels
    beside the corner, say where it is (pixel centres are held only where sampling alone cut the corner)."""
    for angle in (0.0, 12.0, 27.0):
        box = cv2.boxPoints(((80.3, 79.6), (70.0, 50.0), angle))
        fine = np.zeros((1280, 1280), np.uint8)
        cv2.fillPoly(fine, [np.round(box * 8 * 16).astype(np.int32)], 255, cv2.LINE_8, shift=4)
        coverage = fine.reshape(160, 8, 160, 8).mean(axis=(1, 3)).astype(np.float32) / 255.0
        ink = cv2.GaussianBlur(coverage, (0, 0), 1.5) >= 0.5
        (contour,), _ = trace_contours(np.where(ink, 0, 255).astype(np.uint8))
        corners = np.array([n.pos for n in contour.nodes if n.type == "corner"])
        assert len(corners) == 4
        assert max(float(np.hypot(*(corners - p).T).min()) for p in box) < 0.8


def test_the_tip_of_a_paper_wedge_narrower_than_a_pixel_is_reached():
    """A stem and a diagonal meeting at 16 deg (the inner V of a serif M at 48 ppem): near its tip the wedge
    is narrower than a pixel and holds no pixel centre, so the pixels fill it in; the corner follows its
    arms to the tip instead of stopping at the mouth the pixels show (2.8 px short)."""
    ys, xs = np.mgrid[0:50, 0:50] + 0.5
    tip = np.array([20.8, 22.3])
    inside = (ys < tip[1]) & (xs > tip[0]) & (xs - tip[0] < (tip[1] - ys) * np.tan(np.radians(16.0)))
    ink = (xs >= 8) & (xs <= 40) & (ys >= 10) & (ys <= 40) & ~inside
    contours, _ = trace_contours(np.where(ink, 0, 255).astype(np.uint8))
    assert _distance_to_trace(tip, contours) < 0.5


def test_a_corner_moved_further_than_the_grid_cuts_keeps_the_pixel_centres_on_their_sides():
    """Even where the image's corners are not held to the pixels (it rounded them itself), a meet of the
    arms further off than the grid can cut a corner (a concave corner's reach into a wedge) stops short of
    putting a pixel centre on the wrong side: here meets pushed 2.8 px out from a square's corners."""
    img = np.full((40, 40), 255, np.uint8)
    img[10:30, 10:30] = 0
    (b,) = boundaries_of(binarize(load_image(img)))
    settings = replace(settings_for([b], False, CaptureOptions()), hold_corners=False)
    meets = corner_meets(b.points, detect(b.points, settings, CaptureOptions()), settings)
    assert len(meets) == 4
    for m in meets.values():
        far = replace(m, meet=m.meet + 2.0 * np.sign(m.meet - 20.0))
        placed = place_corner(b.points, far, settings)
        assert np.hypot(*(placed - np.round(m.meet))) < 0.8
