"""Rational cubic fits: one Sarfraz segment where cubics need two or more, drawn as core.splines draws it."""

import plistlib
import shutil

import cv2
import numpy as np
import pytest
from fontTools.pens.recordingPen import RecordingPen

from core.capture.bezier_fit import distances_to_polyline
from core.capture.binarize import binarize
from core.capture.load import load_image
from core.capture.options import CaptureOptions
from core.capture.trace import GRADED_TOLERANCE, boundaries_of, trace_contours, trace_image
from core.cli import main
from core.geometry import Bezier
from core.io.ufo import read_font, write_font
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import draw_glyph
from core.splines import build_contour


def _oval(rx: float, ry: float, v: float, reverse: bool = False, handle: float = 0.6) -> Contour:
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


def _render(contours: list[Contour], size: int = 160, ss: int = 16) -> np.ndarray:
    """Anti-aliased render (ss x ss coverage) of contours drawn by the spline engine, black on white."""
    polys = [np.vstack([c.flatten(0.01) for c in build_contour(k)]) for k in contours]
    img = np.zeros((size * ss, size * ss), np.uint8)
    cv2.fillPoly(img, [np.round(p * ss * 16).astype(np.int32) for p in polys], 255, cv2.LINE_8, shift=4)
    cov = img.reshape(size, ss, size, ss).mean(axis=(1, 3)) / 255.0
    return np.rint(255 * (1 - cov)).astype(np.uint8)


def _drawn(contour: Contour) -> np.ndarray:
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
    return _render([_oval(50.0, 40.0, 6.0), _oval(36.0, 26.0, 6.0, reverse=True)])


def test_a_span_two_cubics_need_is_one_rational_cubic_within_tolerance(ring):
    quarters = build_contour(_oval(50.0, 40.0, 6.0))  # the outer one's quarters need two cubics each
    assert all(len(q.to_cubics(GRADED_TOLERANCE)[0]) >= 2 for q in quarters)
    cubic_only, _ = trace_contours(ring, CaptureOptions())
    assert all(len(c.segments) >= 8 for c in cubic_only)
    traced, _ = trace_contours(ring, CaptureOptions(rational=True))
    points = [b.points for b in boundaries_of(binarize(load_image(ring)))]
    for contour in traced:
        assert [s.kind for s in contour.segments] == [SegmentKind.RATIONAL_CUBIC] * 4
        for s in contour.segments:
            assert set(s.params) == {"v", "w"} and 0.3 <= s.params["v"] <= 30 and 0.3 <= s.params["w"] <= 30
        # drawn as the spline engine draws it, the segment passes within the tolerance of its boundary
        drawn = _drawn(contour)
        own = min(points, key=lambda p: distances_to_polyline(drawn, p).mean())
        assert distances_to_polyline(drawn, own).max() <= GRADED_TOLERANCE + 0.01


def test_rational_cubics_keep_g1_and_the_extrema(ring):
    traced, _ = trace_contours(ring, CaptureOptions(rational=True))
    for contour in traced:
        n = len(contour.nodes)
        for i, s in enumerate(contour.segments):
            a, b = contour.nodes[i].pos, contour.nodes[(i + 1) % n].pos
            h0, h1 = np.subtract(s.handles[0], a), np.subtract(b, s.handles[1])
            # nodes at extrema: one handle horizontal, the other vertical, both pointing along the travel
            assert min(abs(h0[0]), abs(h0[1])) < 1e-9 and min(abs(h1[0]), abs(h1[1])) < 1e-9
            assert contour.nodes[i].type == NodeType.SMOOTH


def test_traced_rational_glif_round_trips_and_draws_within_tolerance(tmp_path, ring, write_png):
    image = write_png("ring.png", ring)
    out = tmp_path / "out"
    args = ["trace", str(image), "--format", "glif", "--out-dir", str(out), "--em-px", "1000"]
    assert main(args) == 0  # rational fits are on for GLIF output
    ufo = tmp_path / "Copy.ufo"
    write_font(Font(), ufo)
    shutil.copy(out / "ring.glif", ufo / "glyphs" / "ring.glif")
    with open(ufo / "glyphs" / "contents.plist", "wb") as f:
        plistlib.dump({"ring": "ring.glif"}, f)
    warnings: list[str] = []
    read = read_font(ufo, warnings).glyphs["ring"]
    assert warnings == []
    expected = trace_image(image, CaptureOptions(rational=True, em_px=1000.0), name="ring")
    for got, want in zip(read.contours, expected.contours, strict=True):
        assert [s.kind for s in got.segments] == [SegmentKind.RATIONAL_CUBIC] * 4
        got_params = [(s.params["v"], s.params["w"]) for s in got.segments]
        want_params = [(s.params["v"], s.params["w"]) for s in want.segments]
        np.testing.assert_allclose(got_params, want_params, rtol=1e-9)
        # the file draws what the trace made (which test 1 measured against the boundary)
        assert distances_to_polyline(_drawn(got), _drawn(want)).max() < 1e-6
