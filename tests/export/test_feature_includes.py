"""Relative include() paths in features.fea resolve beside the UFO (the UFO rule), whatever the working
directory: through ``convert``, ``build`` and ``build_font``."""

import pytest
from fontTools.ttLib import TTFont

from core.cli import main
from core.errors import GlyphsmithError
from core.io import features_folder
from core.io.export import build_font
from core.io.ufo import write_font


@pytest.fixture
def project(font, tmp_path, monkeypatch):
    """sources/Test.ufo whose features include ../sources/liga.fea; the tests run from another folder."""
    src = tmp_path / "sources"
    src.mkdir()
    (src / "liga.fea").write_text("feature liga {\n    sub f i by f_i;\n} liga;\n")
    font.features = "include(liga.fea);\n"
    write_font(font, src / "Test.ufo")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    return src / "Test.ufo"


@pytest.mark.parametrize("command", ["convert", "build"])
def test_commands_resolve_includes_beside_the_ufo(project, tmp_path, command):
    out = tmp_path / f"{command}.otf"
    assert main([command, str(project), "-o", str(out)]) == 0
    assert ligatures(out) == {("f", "i"): "f_i"}


def test_without_the_folder_a_relative_include_fails_clearly_and_writes_nothing(project, font, tmp_path):
    font.features = "include(liga.fea);\n"
    with pytest.raises(GlyphsmithError, match="features"):
        build_font(font, tmp_path / "x.otf")
    assert not (tmp_path / "x.otf").exists()
    build_font(font, tmp_path / "y.otf", include_dir=features_folder(project))
    assert ligatures(tmp_path / "y.otf") == {("f", "i"): "f_i"}


def ligatures(path) -> dict[tuple[str, ...], str]:
    """Every ligature substitution in the font's GSUB: components -> ligature glyph."""
    found = {}
    for lookup in TTFont(path)["GSUB"].table.LookupList.Lookup:
        for sub in lookup.SubTable:
            for first, ligs in sub.ligatures.items():
                found.update({(first, *lig.Component): lig.LigGlyph for lig in ligs})
    return found


def test_only_ufo_sources_have_a_features_folder(tmp_path):
    assert features_folder(tmp_path / "a" / "B.ufo") == (tmp_path / "a").resolve()
    assert features_folder(tmp_path / "B.otf") is None and features_folder(None) is None
