"""For any glyph of overlapping rectangles and ellipses, drawn either way round, the built OTF and TTF are
valid, fill what the model fills (outline within the stated error) and run the format's direction."""

import pathops
import pytest
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.recordingPen import RecordingPen
from fontTools.ttLib import TTFont
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from core.io.export import build_font
from core.io.export.fidelity import font_deviation
from core.model import Font, Glyph

coordinate = st.integers(0, 900)
shape = st.tuples(
    st.sampled_from(["rect", "bowl"]), coordinate, coordinate, coordinate, coordinate, st.booleans()
)


@settings(
    max_examples=8,
    derandomize=True,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(st.lists(shape, min_size=1, max_size=4))
@example([("rect", 0, 0, 0, 0, False), ("bowl", 0, 0, 0, 0, True)])  # a hole touching its square
def test_any_overlapping_shapes_build_right(tmp_path, shapes, validate_font, parts):
    contours = []
    for kind, a, b, c, d, reverse in parts:
        x0, x1, y0, y1 = min(a, c), max(a, c) + 20, min(b, d), max(b, d) + 20
        if kind == "rect":
            contour = shapes.rect(x0, y0, x1, y1)
        else:
            contour = shapes.bowl((x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2)
        contours.append(contour.reversed() if reverse else contour)
    font = Font()
    font.add_glyph(Glyph("X", [0x58], 1000, contours))
    for fmt in ("otf", "ttf"):
        report = build_font(font, tmp_path / f"X.{fmt}")
        tt = validate_font(report.path)
        assert font_deviation(font, tt)[0x58] <= report.error_bound + 0.05
        # Oriented right and without overlaps, every filled region winds once the format's way: the contours'
        # signed areas add up to the filled area (counter-clockwise positive), with the format's sign.
        rec = RecordingPen()
        TTFont(report.path).getGlyphSet()["X"].draw(rec)
        area = AreaPen()
        rec.replay(area)
        path = pathops.Path()
        rec.replay(path.getPen())
        filled = abs(pathops.simplify(path, fix_winding=True).area)
        assert area.value == pytest.approx(filled if fmt == "otf" else -filled, abs=1e-6)
