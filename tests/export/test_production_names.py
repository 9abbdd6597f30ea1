"""Built fonts carry PostScript glyph names whatever the source calls its glyphs; features, kerning and the
character map follow the renamed glyphs, and public.postscriptNames is honoured."""

import pytest
import uharfbuzz as hb

from core.io.export import build_font
from core.io.export.names import is_postscript_name
from core.model import Glyph


def shaped_with_advances(path, text, features=None) -> tuple[list[str], list[int]]:
    font = hb.Font(hb.Face(hb.Blob.from_file_path(str(path))))
    buf = hb.Buffer()
    buf.add_str(text)
    buf.guess_segment_properties()
    hb.shape(font, buf, features or {})
    names = [font.glyph_to_string(info.codepoint) for info in buf.glyph_infos]
    return names, [pos.x_advance for pos in buf.glyph_positions]


def shaped(path, text, features=None) -> list[str]:
    return shaped_with_advances(path, text, features)[0]


@pytest.fixture
def odd_names(font, shapes):
    """Glyphs named as a UFO may name them but PostScript may not, used by a feature and by kerning."""
    for name, codes in [("a b", [0x430]), ("é", []), ("e", [0x65]), ("9lives", []), ("x" * 70, [])]:
        font.add_glyph(Glyph(name, codes, 500.0, [shapes.rect(0, 0, 400, 500)]))
    font.add_glyph(Glyph("H-alt", [], 600.0, [shapes.rect(0, 0, 500, 700)]))  # FEA allows "-"; PostScript no
    font.features += "feature ss01 { sub H by H-alt; } ss01;\n"
    font.kerning[("H-alt", "e")] = -50
    return font


@pytest.mark.parametrize("fmt", ["otf", "ttf"])
def test_invalid_names_become_postscript_names_and_the_font_still_works(
    odd_names, tmp_path, validate_font, fmt
):
    report = build_font(odd_names, tmp_path / f"n.{fmt}")
    tt = validate_font(report.path)
    order = tt.getGlyphOrder()
    assert all(is_postscript_name(n) for n in order) and len(set(order)) == len(order)
    assert tt.getBestCmap()[0x430] == "uni0430" and tt.getBestCmap()[0x65] == "e"
    assert "e.1" in order and "_9lives" in order and "x" * 63 in order  # "é" beside "e"; digit; length
    assert shaped(report.path, "fi") == ["f_i"] and shaped(report.path, "H", {"ss01": True}) == ["H_alt"]
    assert shaped_with_advances(report.path, "He", {"ss01": True}) == (["H_alt", "e"], [600 - 50, 500])
    assert any("not PostScript names" in w for w in report.warnings)


def test_source_postscript_names_are_used(font, tmp_path):
    font.lib["public.postscriptNames"] = {"f_i": "fi", "Aacute": "Aacute"}
    report = build_font(font, tmp_path / "p.otf")
    assert shaped(report.path, "fi") == ["fi"]
    assert not any("PostScript" in w for w in report.warnings)


def test_valid_names_are_left_alone(font, tmp_path):
    report = build_font(font, tmp_path / "v.ttf")
    from fontTools.ttLib import TTFont

    assert TTFont(report.path).getGlyphOrder()[1:] == [g.name for g in font.ordered_glyphs()] + ["space"]
