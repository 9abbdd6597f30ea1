"""TrueType lone points (one-point contours, hinting anchors; DejaVu Sans has 14) through the spline engine
and the pens: one zero-length line, drawn back exactly as the binary has it."""

from pathlib import Path

import numpy as np
import pytest
from fontTools.pens.recordingPen import RecordingPen, RecordingPointPen
from fontTools.ttLib import TTFont

from core.geometry import Line
from core.io.binary import import_font
from core.model.pens import draw_glyph, draw_points
from core.splines import SplineContour, build_contour

DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")


@pytest.fixture(scope="module")
def dejavu():
    if not DEJAVU.exists():
        pytest.skip(f"{DEJAVU} missing (Debian package fonts-dejavu-core)")
    return import_font(DEJAVU, []), TTFont(DEJAVU).getGlyphSet()


def lone_points(font):
    return [(name, c) for name, g in font.glyphs.items() for c in g.contours if c.is_lone_point]


def points_of(pen: RecordingPointPen) -> list:
    return [(op, args[:2]) for op, args, _kw in pen.value]


def test_every_lone_point_builds_as_a_zero_length_line(dejavu):
    font, _ = dejavu
    found = lone_points(font)
    assert len(found) == 14 and {"u", "dotlessi"} <= {name for name, _ in found}
    t = np.linspace(0.0, 1.0, 9)
    for _name, contour in found:
        (curve,) = build_contour(contour)
        p = contour.nodes[0].pos
        assert isinstance(curve, Line) and tuple(curve.start) == p and tuple(curve.end) == p
        assert np.array_equal(curve.curvature(t), np.zeros_like(t))
        assert curve.nearest((p[0] + 3.0, p[1] + 4.0))[1] == pytest.approx(5.0)
        assert np.array_equal(curve.flatten(0.1), [p, p])
        cubics, error = curve.to_cubics(0.1)
        assert error == 0 and len(cubics) == 1 and np.allclose(cubics[0], [p] * 4, rtol=0, atol=1e-9)


def test_a_moved_lone_point_refits_its_line(dejavu):
    font, _ = dejavu
    contour = font.glyphs["dotlessi"].contours[1].copy()
    spline = SplineContour(contour)
    contour.nodes[0].x += 10
    assert spline.update([0]) == [0]
    assert tuple(spline.curves[0].start) == tuple(spline.curves[0].end) == contour.nodes[0].pos


@pytest.mark.parametrize("name", ["u", "dotlessi", "uni2244"])
def test_glyphs_with_lone_points_draw_back_as_the_binary_has_them(dejavu, name):
    font, glyph_set = dejavu
    glyph = font.glyphs[name]
    assert any(c.is_lone_point for c in glyph.contours)
    for contour in glyph.contours:
        build_contour(contour)
    expected, drawn = RecordingPen(), RecordingPen()
    glyph_set[name].draw(expected)
    draw_glyph(glyph, drawn)
    assert drawn.value == expected.value
    expected_points, drawn_points = RecordingPointPen(), RecordingPointPen()
    glyph_set[name].drawPoints(expected_points)
    draw_points(glyph, drawn_points)
    assert points_of(drawn_points) == points_of(expected_points)  # smooth flags: guessed on import
