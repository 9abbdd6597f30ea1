"""Bad input: the build succeeds with warnings naming the glyphs, or fails clearly; never a partial file."""

import math

import pytest
from fontTools.ttLib import TTFont

from core.errors import GlyphsmithError
from core.io.export import build_font
from core.model import Component, Contour, Glyph, Node, Segment


def test_degenerate_contour_is_dropped_with_a_warning_naming_the_glyph(font, tmp_path, validate_font):
    flat = Contour([Node(0, 0), Node(100, 0), Node(200, 0)], [Segment(), Segment(), Segment()])
    dot = Contour([Node(5, 5)], [Segment()])
    font.glyphs["H"].contours += [flat, dot]
    report = build_font(font, tmp_path / "d.otf")
    assert sum("'H'" in w and "degenerate" in w for w in report.warnings) == 1
    assert sum("'H'" in w and "lone point at (5, 5)" in w for w in report.warnings) == 1
    tt = validate_font(report.path)
    assert tt["CFF "].cff.topDictIndex[0].CharStrings["H"] is not None


def test_open_contour_is_closed_with_a_warning(font, tmp_path, validate_font):
    stroke = Contour([Node(0, 0), Node(100, 0), Node(100, 100)], [Segment(), Segment()], closed=False)
    font.add_glyph(Glyph("L", [0x4C], 300, [stroke]))
    report = build_font(font, tmp_path / "o.ttf")
    assert any("'L'" in w and "open contour" in w for w in report.warnings)
    assert len(validate_font(report.path)["glyf"]["L"].endPtsOfContours) == 1


def test_duplicate_code_point_goes_to_the_first_glyph_and_names_both(font, tmp_path, validate_font):
    font.add_glyph(Glyph("H.alt", [0x48], 600, [font.glyphs["H"].contours[0].copy()]))
    report = build_font(font, tmp_path / "u.otf")
    assert any("'H'" in w and "'H.alt'" in w and "U+0048" in w for w in report.warnings)
    assert validate_font(report.path).getBestCmap()[0x48] == "H"


def test_missing_font_info_is_derived_with_warnings(font, tmp_path, validate_font):
    font.info.family_name = ""
    font.info.ascender = math.nan
    font.info.x_height = None
    report = build_font(font, tmp_path / "i.ttf")
    assert any("family name" in w for w in report.warnings)
    assert any("ascender" in w for w in report.warnings) and any("x_height" in w for w in report.warnings)
    tt = validate_font(report.path)
    assert tt["name"].getDebugName(1) == "Untitled"
    assert tt["OS/2"].sTypoAscender == 800 and tt["OS/2"].sxHeight == 500


def test_bad_components_are_dropped_with_warnings(font, tmp_path, validate_font):
    font.add_glyph(Glyph("X", [0x58], 500, components=[Component("nowhere"), Component("Y")]))
    font.add_glyph(Glyph("Y", [0x59], 500, [font.glyphs["V"].contours[0].copy()], [Component("X")]))
    report = build_font(font, tmp_path / "c.ttf")
    assert any("'X'" in w and "'nowhere'" in w for w in report.warnings)
    assert any("refers back" in w for w in report.warnings)
    validate_font(report.path)


def test_impossible_units_per_em_fails_clearly_and_writes_nothing(font, tmp_path):
    font.info.units_per_em = 0
    with pytest.raises(GlyphsmithError, match="units per em"):
        build_font(font, tmp_path / "e.otf")
    assert list(tmp_path.iterdir()) == []


def test_broken_features_fail_clearly_and_keep_the_old_file(font, tmp_path):
    target = tmp_path / "f.otf"
    build_font(font, target)
    before = target.read_bytes()
    font.features = "feature liga { sub f i by nosuchglyph; } liga;"
    with pytest.raises(GlyphsmithError, match="features"):
        build_font(font, target)
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["f.otf"]


@pytest.mark.parametrize("fmt", ["otf", "woff2"])
def test_a_failure_while_writing_leaves_no_partial_file(font, tmp_path, monkeypatch, fmt):
    target = tmp_path / f"w.{fmt}"
    build_font(font, target)
    before = target.read_bytes()
    real_save = TTFont.save

    def save_then_fail(self, file, *args, **kwargs):
        real_save(self, file, *args, **kwargs)
        with open(file, "r+b") as fh:
            fh.truncate(100)
        raise OSError("disk full")

    monkeypatch.setattr(TTFont, "save", save_then_fail)
    with pytest.raises(OSError, match="disk full"):
        build_font(font, target)
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == [target.name]


def test_a_missing_output_folder_fails_clearly(font, tmp_path):
    with pytest.raises(GlyphsmithError, match="folder does not exist"):
        build_font(font, tmp_path / "missing-folder" / "x.otf")


def test_coordinates_beyond_16_bits_fail_clearly_naming_the_glyph(font, tmp_path, shapes):
    font.add_glyph(Glyph("huge", [0x42], 500, [shapes.rect(0, 0, 40000, 100)]))
    for fmt in ("otf", "ttf"):
        with pytest.raises(GlyphsmithError, match="glyph 'huge': point \\(40000, "):
            build_font(font, tmp_path / f"h.{fmt}")
    assert list(tmp_path.iterdir()) == []


def test_an_empty_font_builds_with_notdef_and_space(tmp_path, validate_font):
    from core.model import Font

    tt = validate_font(build_font(Font(), tmp_path / "empty.otf").path)
    assert tt.getGlyphOrder() == [".notdef", "space"]
