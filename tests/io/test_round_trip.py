"""Open, save, open gives an identical model and identical files, for UFOs converted from real fonts."""

from pathlib import Path

import pytest

from core.io.binary import import_font
from core.io.ufo import read_font, write_font
from core.model import Font

# DejaVu Sans has 6253 glyphs; the first ones in glyph order (Latin, Greek, Cyrillic, with their component
# bases) keep the test fast while covering quadratic contours, composites and stray single points.
DEJAVU_GLYPHS = 800


def tree(path: Path) -> dict[str, bytes]:
    return {str(p.relative_to(path)): p.read_bytes() for p in sorted(path.rglob("*")) if p.is_file()}


def subset(font: Font, count: int) -> Font:
    keep = list(font.glyph_order[:count])
    for name in list(keep):
        keep += [c.base for c in font.glyphs[name].components if c.base not in keep]
    font.glyphs = {name: font.glyphs[name] for name in keep}
    font.glyph_order = keep
    font.kerning = {pair: v for pair, v in font.kerning.items() if set(pair) <= set(keep)}
    return font


@pytest.fixture(params=["dejavu", "texgyre_cff"])
def converted(request, tmp_path) -> Path:
    """A UFO converted from the real font, as ``glyphsmith convert`` writes it."""
    font = import_font(request.getfixturevalue(request.param), [])
    if request.param == "dejavu":
        font = subset(font, DEJAVU_GLYPHS)
    write_font(font, tmp_path / "converted.ufo")
    return tmp_path / "converted.ufo"


def test_converted_font_round_trips_identically(converted, tmp_path):
    first = read_font(converted)
    assert len(first.glyphs) >= 800 and first.kerning
    write_font(first, tmp_path / "saved.ufo")
    second = read_font(tmp_path / "saved.ufo")
    assert second == first
    assert tree(tmp_path / "saved.ufo") == tree(converted)


def test_import_then_ufo_keeps_the_imported_model(texgyre_cff, tmp_path):
    imported = import_font(texgyre_cff, [])
    write_font(imported, tmp_path / "heros.ufo")
    assert read_font(tmp_path / "heros.ufo") == imported
