import cv2
import numpy as np
import pytest
from fontTools.pens.recordingPen import RecordingPen

from core.geometry import Bezier
from core.model import Contour, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import draw_glyph
from core.splines import build_contour


def disc_image(radius: float, size: int = 160, centre=(80.3, 79.6), antialias: bool = False) -> np.ndarray:
    """Black disc on white, rasterised by pixel-centre sampling (or 8x8 supersampled coverage)."""
    ss = 8 if antialias else 1
    ys, xs = np.mgrid[0 : size * ss, 0 : size * ss]
    inside = ((xs + 0.5) / ss - centre[0]) ** 2 + ((ys + 0.5) / ss - centre[1]) ** 2 <= radius**2
    cov = inside.reshape(size, ss, size, ss).mean(axis=(1, 3))
    return np.rint(255 * (1 - cov)).astype(np.uint8)


@pytest.fixture
def disc():
    return disc_image


@pytest.fixture
def write_png(tmp_path):
    def _write(name: str, image: np.ndarray):
        path = tmp_path / name
        cv2.imwrite(str(path), image)
        return path

    return _write


def oval_contour(rx: float, ry: float, v: float, reverse: bool = False, handle: float = 0.6) -> Contour:
    """Four Sarfraz rational cubics between the x/y extrema of an oval about (80, 80) (y down)."""
    ext = [(80.0, 80.0 + ry), (80.0 + rx, 80.0), (80.0, 80.0 - ry), (80.0 - rx, 80.0)]
    if reverse:
        ext = ext[::-1]
    segments = []
    for k in range(4):
        p0, p1 = np.array(ext[k]), np.array(ext[(k + 1) % 4])
        d = p1 - p0
        # leave p0 along the axis it is an extremum of, arrive at p1 along the other one
        t0, t1 = (np.array([d[0], 0.0]), np.array([0.0, d[1]]))[:: 1 if ext[k][0] == 80.0 else -1]
        handles = [tuple(p0 + handle * t0), tuple(p1 - handle * t1)]
        segments.append(Segment(SegmentKind.RATIONAL_CUBIC, handles, {"v": v, "w": v}))
    return Contour([Node(x, y, NodeType.SMOOTH) for x, y in ext], segments, closed=True)


def render_contours(contours: list[Contour], size: int = 160, ss: int = 16) -> np.ndarray:
    """Anti-aliased render (ss x ss coverage) of contours drawn by the spline engine, black on white."""
    polys = [np.vstack([c.flatten(0.01) for c in build_contour(k)]) for k in contours]
    img = np.zeros((size * ss, size * ss), np.uint8)
    cv2.fillPoly(img, [np.round(p * ss * 16).astype(np.int32) for p in polys], 255, cv2.LINE_8, shift=4)
    cov = img.reshape(size, ss, size, ss).mean(axis=(1, 3)) / 255.0
    return np.rint(255 * (1 - cov)).astype(np.uint8)


def drawn_outline(contour: Contour) -> np.ndarray:
    """The contour as core.model.pens draws it (cubics), densely sampled as one closed polyline."""
    pen = RecordingPen()
    draw_glyph(Glyph("t", contours=[contour]), pen)
    pts, last = [], None
    for op, args in pen.value:
        if op == "moveTo":
            last = np.array(args[0], float)
        elif op == "lineTo":
            pts.append(np.linspace(last, args[0], 8))
            last = np.array(args[0], float)
        elif op == "curveTo":
            pts.append(Bezier(np.vstack([last, np.array(args, float)])).point(np.linspace(0.0, 1.0, 64)))
            last = np.array(args[-1], float)
    poly = np.vstack(pts)
    return np.vstack([poly, poly[:1]])


@pytest.fixture(scope="module")
def ring():
    """A ring whose quarters are rational cubics with v = w = 6: each needs two cubics at the tolerance."""
    return render_contours([oval_contour(50.0, 40.0, 6.0), oval_contour(36.0, 26.0, 6.0, reverse=True)])


@pytest.fixture
def oval():
    return oval_contour


@pytest.fixture
def drawn():
    return drawn_outline
