"""Open, save, open gives an identical model and identical files, for UFOs converted from real fonts."""

from pathlib import Path

import pytest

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


@pytest.mark.parametrize("which", ["dejavu_font", "heros_font"])
def test_converted_font_round_trips_identically(which, request, tmp_path):
    imported = request.getfixturevalue(which)
    if which == "dejavu_font":
        imported = subset(imported.copy(), DEJAVU_GLYPHS)
    converted = tmp_path / "converted.ufo"
    write_font(imported, converted)  # what ``glyphsmith convert`` writes
    first = read_font(converted)
    assert first == imported  # the UFO keeps everything the import produced
    assert len(first.glyphs) >= 800 and first.kerning
    write_font(first, tmp_path / "saved.ufo")
    assert read_font(tmp_path / "saved.ufo") == first
    assert tree(tmp_path / "saved.ufo") == tree(converted)
