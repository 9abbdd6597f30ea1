"""Boundaries with known corners: rasterized polygons (integer chains) and sampled ones (sub-pixel)."""

import cv2
import numpy as np
import pytest


def _raster(draw, size=300) -> np.ndarray:
    img = np.zeros((size, size), np.uint8)
    draw(img)
    contours, _ = cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    return contours[0][:, 0, :].astype(float)


def raster_polygon(vertices) -> np.ndarray:
    """8-connected boundary of a filled polygon, as cv2.findContours(CHAIN_APPROX_NONE) returns it."""
    pts = np.round(np.asarray(vertices)).astype(np.int32)
    return _raster(lambda img: cv2.fillPoly(img, [pts], 255))


def raster_disc(centre, radius) -> np.ndarray:
    return _raster(lambda img: cv2.circle(img, centre, radius, 255, -1))


def sampled_polygon(vertices, spacing=1.0) -> np.ndarray:
    """Points every ~spacing along the polygon's edges, starting at its first vertex (sub-pixel floats)."""
    v = np.asarray(vertices, float)
    out = []
    for a, b in zip(v, np.roll(v, -1, axis=0), strict=True):
        n = int(np.ceil(np.hypot(*(b - a)) / spacing))
        out.append(a + (np.arange(n) / n)[:, None] * (b - a))
    return np.vstack(out)


def isosceles(theta: float, side: float = 120.0, apex=(150.0, 40.0)) -> np.ndarray:
    """Vertices of a triangle with apex angle theta (degrees) at the first vertex."""
    h = np.radians(theta) / 2
    a = np.asarray(apex)
    right, left = a + side * np.array([np.sin(h), np.cos(h)]), a + side * np.array([-np.sin(h), np.cos(h)])
    return np.array([a, right, left])


def rotated_square(angle_deg, centre=(110.3, 109.6), half_diagonal=75.0) -> np.ndarray:
    a = np.radians(angle_deg + np.array([0, 90, 180, 270]))
    return np.column_stack([centre[0] + half_diagonal * np.cos(a), centre[1] + half_diagonal * np.sin(a)])


def chamfered_square(lo=50.0, hi=170.0) -> np.ndarray:
    """A pixel square's boundary as marching squares gives it: edge midpoints, corners cut by half a pixel."""
    h = 0.5
    corners = [
        (lo, lo + h),
        (lo + h, lo),
        (hi - h, lo),
        (hi, lo + h),
        (hi, hi - h),
        (hi - h, hi),
        (lo + h, hi),
    ]
    return sampled_polygon([*corners, (lo, hi - h)])


@pytest.fixture
def shapes():
    """Named boundaries with their true corner positions."""
    square = [(50, 50), (170, 50), (170, 170), (50, 170)]
    triangle = [(30, 190), (190, 190), (110, 40)]
    tilted = rotated_square(20)
    return {
        "square": (raster_polygon(square), np.array(square, float)),
        "triangle": (raster_polygon(triangle), np.array(triangle, float)),
        "tilted square": (raster_polygon(tilted), tilted),
        "sub-pixel tilted square": (sampled_polygon(rotated_square(33)), rotated_square(33)),
        "marching-squares square": (
            chamfered_square(),
            np.array([(50, 50), (170, 50), (170, 170), (50, 170)], float),
        ),
    }


@pytest.fixture
def disc():
    return raster_disc((110, 110), 70)
