import pytest
from fontTools.pens.recordingPen import DecomposingRecordingPen, RecordingPen
from fontTools.ttLib import TTFont

from core.errors import GlyphsmithError
from core.io import open_font
from core.model.pens import draw_glyph


def recorded(glyph) -> list:
    pen = RecordingPen()
    draw_glyph(glyph, pen)
    return pen.value


@pytest.mark.parametrize("which", ["dejavu", "texgyre_cff"])
def test_every_outline_is_drawn_exactly_as_in_the_binary(which, request):
    path = request.getfixturevalue(which)
    font = request.getfixturevalue({"dejavu": "dejavu_font", "texgyre_cff": "heros_font"}[which])
    tt = TTFont(path)
    glyph_set = tt.getGlyphSet()
    for name in tt.getGlyphOrder():
        pen = RecordingPen()
        glyph_set[name].draw(pen)
        assert recorded(font.glyphs[name]) == pen.value, name


def test_truetype_glyphs_keep_quadratics_components_unicodes_and_widths(dejavu_font):
    o = dejavu_font.glyphs["o"]
    assert {s.kind for c in o.contours for s in c.segments} == {"quadratic"}
    assert o.unicodes == [0x6F] and o.width == 1253
    assert [c.base for c in dejavu_font.glyphs["Aacute"].components] == ["A", "Acute"]
    assert dejavu_font.glyph_order[:3] == [".notdef", ".null", "nonmarkingreturn"]


def test_truetype_info_comes_from_the_name_os2_and_head_tables(dejavu_font):
    info = dejavu_font.info
    assert (info.family_name, info.style_name, info.units_per_em) == ("DejaVu Sans", "Book", 2048)
    assert (info.version_major, info.version_minor) == (2, 370)
    assert (info.ascender, info.descender) == (1556, -492)
    assert info.extra["postscriptFontName"] == "DejaVuSans"
    assert info.extra["openTypeOS2WeightClass"] == 400


def test_truetype_kerning_matches_the_fonts_kern_pairs(dejavu, dejavu_font):
    kern = TTFont(dejavu)["kern"].kernTables[0].kernTable
    assert dejavu_font.kerning == {pair: value for pair, value in kern.items() if value}


def test_cff_font_imports_cubics_hints_and_pair_kerning(texgyre_cff, heros_font):
    assert heros_font.info.family_name == "TeX Gyre Heros"
    assert heros_font.info.extra["postscriptBlueValues"][:2] == [-23, 0]
    assert {s.kind for c in heros_font.glyphs["o"].contours for s in c.segments} == {"cubic"}
    assert heros_font.kerning[("A", "V")] < 0
    assert len(heros_font.kerning) > 1000


def test_smooth_nodes_are_recognised_in_imported_outlines(heros_font):
    nodes = [n for c in heros_font.glyphs["o"].contours for n in c.nodes]
    assert sum(n.type == "smooth" for n in nodes) >= 6


def test_what_is_not_imported_is_reported(dejavu_import):
    _, warnings = dejavu_import
    assert any("GSUB" in w for w in warnings)
    assert any("GPOS features other than kerning (mark, mkmk)" in w for w in warnings)


def test_missing_font(tmp_path):
    with pytest.raises(GlyphsmithError, match="nope.ttf: no such file"):
        open_font(tmp_path / "nope.ttf")


def test_file_that_is_not_a_font(tmp_path):
    (tmp_path / "fake.otf").write_text("just some text, long enough to have a header")
    with pytest.raises(GlyphsmithError, match="fake.otf: not an OpenType or TrueType font"):
        open_font(tmp_path / "fake.otf")


def test_truncated_font(dejavu, tmp_path):
    (tmp_path / "cut.ttf").write_bytes(dejavu.read_bytes()[:5000])
    with pytest.raises(GlyphsmithError, match="cut.ttf: ") as err:
        open_font(tmp_path / "cut.ttf")
    assert "\n" not in str(err.value)


def test_corrupt_table_is_named(texgyre_cff, tmp_path):
    data = bytearray(texgyre_cff.read_bytes())
    entry = TTFont(texgyre_cff).reader.tables["cmap"]
    data[entry.offset : entry.offset + entry.length] = b"\xff" * entry.length
    (tmp_path / "bad.otf").write_bytes(bytes(data))
    with pytest.raises(GlyphsmithError, match=r"bad.otf: corrupt 'cmap' table"):
        open_font(tmp_path / "bad.otf")


def test_unknown_extension(tmp_path):
    (tmp_path / "font.woff3").write_bytes(b"x")
    with pytest.raises(GlyphsmithError, match="unknown font format '.woff3'"):
        open_font(tmp_path / "font.woff3")


def test_decomposed_composites_match_too(dejavu, dejavu_font):
    """Components refer to the right base glyphs with the right offsets."""
    tt = TTFont(dejavu)
    glyph_set = tt.getGlyphSet()
    for name in ["Aacute", "eacute", "ntilde", "Ccedilla"]:
        expected = DecomposingRecordingPen(glyph_set)
        glyph_set[name].draw(expected)
        ours = DecomposingRecordingPen(glyph_set)
        draw_glyph(dejavu_font.glyphs[name], ours)
        assert ours.value == expected.value, name


def test_woff2_imports_like_the_font_inside(texgyre_cff, heros_font, tmp_path):
    tt = TTFont(texgyre_cff)
    tt.flavor = "woff2"
    tt.save(tmp_path / "heros.woff2")
    assert open_font(tmp_path / "heros.woff2", []) == heros_font
