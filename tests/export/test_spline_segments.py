"""Conic and rational cubic segments reach OTF and TTF within the build's stated error of the exact curves."""

import numpy as np
import pytest
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont

from core.io.export import build_font
from core.io.export.fidelity import outline_distance
from core.model import Contour, Font, Glyph, Node, Segment, SegmentKind
from core.splines import build_contour


def spline_glyph() -> Glyph:
    """A closed contour with a conic (weight 0.5), a scheme-tangent rational cubic, a hand-tangent one."""
    contour = Contour(
        [Node(100, 100), Node(600, 100), Node(600, 600), Node(100, 600)],
        [
            Segment(SegmentKind.CONIC, [(350, -100)], {"weight": 0.5}),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 1.5, "w": 2.0}),
            Segment(SegmentKind.RATIONAL_CUBIC, [(500, 800), (200, 800)], {"v": 3.0, "w": 1.0}),
            Segment(),
        ],
    )
    return Glyph("S", [0x53], 700, [contour])


def exact_drawing(glyph):
    """The exact curves of the model (core.splines), as a polyline 0.05 units fine."""
    curves = build_contour(glyph.contours[0])

    def draw(pen):
        pts = np.concatenate([c.point(np.linspace(0, 1, 4000)) for c in curves])
        pen.moveTo(tuple(pts[0]))
        for p in pts[1:]:
            pen.lineTo(tuple(p))
        pen.closePath()

    return draw


@pytest.mark.parametrize("fmt", ["otf", "ttf"])
def test_spline_segments_within_stated_error(tmp_path, validate_font, fmt):
    font = Font()
    font.add_glyph(spline_glyph())
    report = build_font(font, tmp_path / f"s.{fmt}")
    tt = validate_font(report.path)
    glyph_set = TTFont(report.path).getGlyphSet()
    rec = DecomposingRecordingPen(glyph_set)
    glyph_set["S"].draw(rec)
    distance = outline_distance(exact_drawing(font.glyphs["S"]), rec.replay, spacing=0.25)
    assert distance <= report.error_bound
    assert report.error_bound <= (1.0 if fmt == "otf" else 2.0)
    assert tt.getBestCmap()[0x53] == "S"
