"""build_font: valid OTF/TTF/WOFF2 whose outlines, tables and layout say what the model says."""

import math

import pytest
import uharfbuzz as hb
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.recordingPen import DecomposingRecordingPen

from core.io.export import build_font
from core.io.export.fidelity import font_deviation


def contours(tt, name):
    """The glyph's contours (decomposed) as lists of pen commands."""
    glyph_set = tt.getGlyphSet()
    rec = DecomposingRecordingPen(glyph_set)
    glyph_set[name].draw(rec)
    out = []
    for op, args in rec.value:
        if op == "moveTo":
            out.append([])
        out[-1].append((op, args))
    return out


def signed_area(ops):
    pen = AreaPen()
    for op, args in ops:
        getattr(pen, op)(*args)
    return pen.value


def shape(path, text):
    blob = hb.Blob.from_file_path(str(path))
    hb_font = hb.Font(hb.Face(blob))
    buf = hb.Buffer()
    buf.add_str(text)
    buf.guess_segment_properties()
    hb.shape(hb_font, buf, {"kern": True, "liga": True})
    names = [hb_font.glyph_to_string(i.codepoint) for i in buf.glyph_infos]
    return names, [p.x_advance for p in buf.glyph_positions]


@pytest.mark.parametrize("fmt", ["otf", "ttf", "woff2"])
def test_every_format_is_valid_and_keeps_the_outlines(font, tmp_path, validate_font, fmt):
    report = build_font(font, tmp_path / f"Test.{fmt}")
    tt = validate_font(report.path)
    assert ("CFF " in tt) == (fmt == "otf") and ("glyf" in tt) == (fmt != "otf")
    assert tt.flavor == ("woff2" if fmt == "woff2" else None)
    deviation = font_deviation(font, tt)
    assert set(deviation) == {u for g in font.glyphs.values() for u in g.unicodes}
    limit = 1.0 if fmt == "otf" else 2.0
    assert report.error_bound <= limit
    assert max(deviation.values()) <= report.error_bound


def test_cff_outer_contours_run_counter_clockwise_truetype_clockwise(font, tmp_path):
    for fmt, outer_sign in [("otf", 1), ("ttf", -1)]:
        tt = build_font(font, tmp_path / f"T.{fmt}").path
        from fontTools.ttLib import TTFont

        o = contours(TTFont(tt), "O")
        areas = sorted((signed_area(c) for c in o), key=abs, reverse=True)
        assert len(areas) == 2
        assert math.copysign(1, areas[0]) == outer_sign  # the bowl
        assert math.copysign(1, areas[1]) == -outer_sign  # its counter


def test_overlaps_are_removed_unless_kept(font, tmp_path):
    from fontTools.ttLib import TTFont

    union = 2 * 80 * 700 + (470 - 130) * 80
    for fmt in ("otf", "ttf"):
        merged = contours(TTFont(build_font(font, tmp_path / f"m.{fmt}").path), "H")
        assert len(merged) == 1
        assert abs(signed_area(merged[0])) == pytest.approx(union)
        kept = contours(TTFont(build_font(font, tmp_path / f"k.{fmt}", keep_overlaps=True).path), "H")
        assert len(kept) == 3
        assert len({math.copysign(1, signed_area(c)) for c in kept}) == 1


def test_tables_come_from_the_model(font, tmp_path):
    from fontTools.ttLib import TTFont

    font.info.ascender, font.info.descender, font.info.x_height, font.info.cap_height = 760, -240, 480, 690
    for fmt in ("otf", "ttf"):
        tt = TTFont(build_font(font, tmp_path / f"t.{fmt}").path)
        cmap = tt.getBestCmap()
        assert cmap == {**{u: g.name for g in font.glyphs.values() for u in g.unicodes}, 0x20: "space"}
        assert {n: tt["hmtx"][n][0] for n in font.glyphs} == {n: g.width for n, g in font.glyphs.items()}
        name = tt["name"]
        assert name.getDebugName(1) == "Test Sans" and name.getDebugName(2) == "Regular"
        assert name.getDebugName(4) == "Test Sans Regular" and name.getDebugName(6) == "TestSans-Regular"
        os2, hhea = tt["OS/2"], tt["hhea"]
        assert (os2.sTypoAscender, os2.sTypoDescender, hhea.ascent, hhea.descent) == (760, -240, 760, -240)
        assert (os2.sxHeight, os2.sCapHeight) == (480, 690)
        assert os2.usWinAscent >= 850  # the acute reaches 850
        assert tt.getGlyphOrder() == [".notdef", *font.glyph_order, "space"]
        if fmt == "ttf":
            assert tt["post"].formatType == 2.0
        else:
            assert tt["CFF "].cff.topDictIndex[0].charset == tt.getGlyphOrder()


def test_kerning_and_features_apply_when_shaped(font, tmp_path):
    for fmt in ("otf", "ttf"):
        path = build_font(font, tmp_path / f"s.{fmt}").path
        assert shape(path, "AV") == (["A", "V"], [600 - 120, 600])  # the glyph pair beats the class pair
        assert shape(path, "\u00c1V") == (["Aacute", "V"], [600 - 80, 600])
        assert shape(path, "fi")[0] == ["f_i"]


def test_notdef_and_space_are_generated_when_missing(font, tmp_path):
    from fontTools.ttLib import TTFont

    report = build_font(font, tmp_path / "n.otf")
    tt = TTFont(report.path)
    assert tt.getGlyphOrder()[0] == ".notdef" and len(contours(tt, ".notdef")) == 2
    assert tt.getBestCmap()[0x20] == "space" and tt["hmtx"]["space"][0] == 250
    assert any(".notdef" in w for w in report.warnings) and any("space" in w for w in report.warnings)


def test_truetype_keeps_disjoint_components_as_references(font, tmp_path):
    from fontTools.ttLib import TTFont

    tt = TTFont(build_font(font, tmp_path / "c.ttf").path)
    assert [c.glyphName for c in tt["glyf"]["Aacute"].components] == ["A", "acute"]
    otf = TTFont(build_font(font, tmp_path / "c.otf").path)
    assert len(contours(otf, "Aacute")) == 2


def test_max_error_bounds_the_quadratic_conversion(font, tmp_path):
    from fontTools.ttLib import TTFont

    fine = build_font(font, tmp_path / "fine.ttf", max_error=0.05)
    coarse = build_font(font, tmp_path / "coarse.ttf", max_error=5.0)
    fine_dev = font_deviation(font, TTFont(fine.path))[0x4F]
    coarse_dev = font_deviation(font, TTFont(coarse.path))[0x4F]
    assert fine_dev <= fine.error_bound and coarse_dev <= coarse.error_bound
    points = [len(TTFont(r.path)["glyf"]["O"].coordinates) for r in (fine, coarse)]
    assert points[0] > points[1]
