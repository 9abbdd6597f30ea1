"""Rational cubic fits: one Sarfraz segment where cubics need two or more, drawn as core.splines draws it."""

import plistlib
import shutil

import numpy as np

from core.capture.bezier_fit import distances_to_polyline, fit_cubic
from core.capture.binarize import binarize
from core.capture.load import load_image
from core.capture.options import CaptureOptions
from core.capture.rational_fit import SHAPE_RANGE, fit_rational
from core.capture.trace import GRADED_TOLERANCE, boundaries_of, trace_contours, trace_image
from core.cli import main
from core.io.ufo import read_font, write_font
from core.model import Font, NodeType, SegmentKind
from core.splines import build_contour


def test_a_span_two_cubics_need_is_one_rational_cubic_within_tolerance(ring, oval, drawn):
    quarters = build_contour(oval(50.0, 40.0, 6.0))  # the outer one's quarters need two cubics each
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
        outline = drawn(contour)
        own = min(points, key=lambda p: distances_to_polyline(outline, p).mean())
        assert distances_to_polyline(outline, own).max() <= GRADED_TOLERANCE + 0.01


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


def test_traced_rational_glif_round_trips_and_draws_within_tolerance(tmp_path, ring, write_png, drawn):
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
        assert distances_to_polyline(drawn(got), drawn(want)).max() < 1e-6


def _degenerate_spans():
    """Spans no boundary should give but a caller can: (name, points, p0, p3, d0, d3)."""
    line = np.column_stack([np.linspace(1.0, 9.0, 12), np.zeros(12)])
    holed = line + [0.0, 1.0]
    holed[4, 1] = np.nan
    spiked = holed.copy()
    spiked[4, 1] = np.inf
    right, up = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    origin, end = np.zeros(2), np.array([10.0, 0.0])
    return [
        ("coincident", np.zeros((12, 2)), origin, origin, right, up),
        ("coincident, free ends", np.zeros((12, 2)), origin, origin, None, None),
        ("collinear", line, origin, end, right, right),
        ("a NaN point", holed, origin, end, right, up),
        ("a NaN point, free ends", holed, origin, end, None, None),
        ("an infinite point", spiked, origin, end, None, None),
        ("a NaN tangent", line, origin, end, np.array([np.nan, 0.0]), up),
        ("zero tangents", line + [0.0, 1.0], origin, end, np.zeros(2), np.zeros(2)),
        ("coordinates near overflow", line * 1e300, origin, end * 1e300, None, None),
    ]


def test_degenerate_or_non_finite_spans_give_no_fit_or_a_finite_one():
    for name, points, p0, p3, d0, d3 in _degenerate_spans():
        with np.errstate(all="ignore"):
            start = fit_cubic(points, p0, p3, d0, d3, 4, 0.5)
        got = fit_rational(points, start, d0, d3, 8, 0.5)  # no exception, no crash
        if got is not None:  # a fit the caller may use: finite, in the editable range
            assert np.isfinite(got.control).all(), name
            assert SHAPE_RANGE[0] <= got.v <= SHAPE_RANGE[1] and SHAPE_RANGE[0] <= got.w <= SHAPE_RANGE[1], (
                name
            )
            assert got.error >= 0.0, name
