"""Lone points (TrueType hinting anchors) at export: dropped from both formats with the glyph named, and the
rest of the glyph kept; the fonts stay OTS-clean."""

from pathlib import Path

import pytest
from fontTools.pens.recordingPen import DecomposingRecordingPen

from core.io.binary import import_font
from core.io.export import build_font
from core.model import Font

DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
NAMES = ["u", "dotlessi"]


@pytest.fixture(scope="module")
def dejavu_subset():
    if not DEJAVU.exists():
        pytest.skip(f"{DEJAVU} missing (Debian package fonts-dejavu-core)")
    full = import_font(DEJAVU, [])
    font = Font(info=full.info)
    for name in NAMES:
        font.add_glyph(full.glyphs[name])
    return font


@pytest.mark.parametrize("fmt", ["ttf", "otf"])
def test_lone_points_are_dropped_naming_the_glyph(dejavu_subset, tmp_path, validate_font, fmt):
    report = build_font(dejavu_subset, tmp_path / f"lone.{fmt}")
    tt = validate_font(report.path)
    for name in NAMES:
        (warning,) = [w for w in report.warnings if f"glyph {name!r}" in w]
        point = dejavu_subset.glyphs[name].contours[1].nodes[0].pos
        assert "lone point" in warning and f"({point[0]}, {point[1]})" in warning
        rec = DecomposingRecordingPen(tt.getGlyphSet())
        tt.getGlyphSet()[name].draw(rec)
        ops = [op for op, _ in rec.value]
        assert ops.count("moveTo") == 1 and ops.count("closePath") == 1 and len(ops) > 3
