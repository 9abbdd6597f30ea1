"""Fonts built from real fonts and the sample font: OTS-clean, rendered by FreeType, and by code point within
the stated error of their source outlines; round trips through UFO and through a rebuilt TTF.

DejaVu Sans (TrueType, 6253 glyphs) and TeX Gyre Heros (CFF, 1090 glyphs) are built whole, once per
format, and validated whole; outline deviations are measured on their Latin code points (U+0020-U+017F,
composites included), the round trips on Heros' Latin glyphs.
"""

import math
from pathlib import Path

import pytest
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont

from core.io import open_font
from core.io.export import build_font
from core.io.export.check import check_font
from core.io.export.fidelity import font_deviation, outline_distance
from core.io.export.outlines import remove_overlaps, split_contours
from core.io.ufo import read_font, write_font

ROOT = Path(__file__).resolve().parents[2]
DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
HEROS = Path("/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyreheros-regular.otf")
SAMPLE = ROOT / "resources" / "Sample.ufo"
MEASURED = range(0x20, 0x180)
# The deviation is measured to polylines through the built outline (1/4 of the sample spacing apart),
# which can lie this much (per 1000 em) farther from a point than the curve itself.
SLACK = 0.05


def draw_contours(contours, pen):
    for ops in contours:
        for op, args in ops:
            getattr(pen, op)(*args)


def per_1000(font, units):
    return units * font.info.units_per_em / 1000


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    """source name -> (model, {format: report}), each font imported and built once."""
    out = tmp_path_factory.mktemp("real")
    result = {}
    for label, path in [("dejavu", DEJAVU), ("heros", HEROS), ("sample", SAMPLE)]:
        model = open_font(path, [])
        reports = {fmt: build_font(model, out / f"{label}.{fmt}") for fmt in ("otf", "ttf")}
        result[label] = model, reports
    return result


def latin(model):
    """The model's glyphs for MEASURED code points (and .notdef, and the components they use)."""
    keep = {n for n, g in model.glyphs.items() if n == ".notdef" or set(g.unicodes) & set(MEASURED)}
    keep |= {c.base for n in keep for c in model.glyphs[n].components}
    copy = model.copy()
    copy.glyphs = {n: g for n, g in copy.glyphs.items() if n in keep}
    copy.glyph_order = [n for n in copy.glyph_order if n in keep]
    copy.kerning = {pair: v for pair, v in copy.kerning.items() if set(pair) <= keep}
    copy.groups = {}
    for glyph in copy.glyphs.values():
        glyph.components = [c for c in glyph.components if c.base in keep]
    return copy


def restricted(model, code_points):
    """The model with code points outside ``code_points`` hidden, so only those are measured."""
    copy = model.copy()
    for glyph in copy.glyphs.values():
        glyph.unicodes = [u for u in glyph.unicodes if u in code_points]
    return copy


@pytest.mark.parametrize("label", ["dejavu", "heros", "sample"])
@pytest.mark.parametrize("fmt", ["otf", "ttf"])
def test_built_fonts_are_valid_and_within_the_stated_error(builds, validate_font, label, fmt):
    model, reports = builds[label]
    report = reports[fmt]
    tt = validate_font(report.path)
    assert len(tt.getGlyphOrder()) == report.glyph_count >= len(model.glyphs)
    assert report.error_bound <= per_1000(model, 1.0 if fmt == "otf" else 2.0)
    deviation = font_deviation(restricted(model, MEASURED), tt)
    assert len(deviation) > (300 if label != "sample" else 15)
    worst = max(deviation, key=deviation.get)
    assert deviation[worst] <= report.error_bound + per_1000(model, SLACK), (
        f"U+{worst:04X}: {deviation[worst]}"
    )
    built = latin(open_font(report.path, []))
    turned = [
        p
        for p in check_font(built, truetype=fmt == "ttf")
        if "direction" in p.message or "same way" in p.message
    ]
    assert turned == []


def test_dejavu_rebuilt_keeps_glyphs_cmap_metrics_and_outlines(builds):
    source, rebuilt = TTFont(DEJAVU), TTFont(builds["dejavu"][1]["ttf"].path)
    assert rebuilt.getGlyphOrder() == source.getGlyphOrder()
    assert rebuilt.getBestCmap() == source.getBestCmap()
    assert {n: m[0] for n, m in rebuilt["hmtx"].metrics.items()} == {
        n: m[0] for n, m in source["hmtx"].metrics.items()
    }
    # Side bearings follow the points; they move only where overlap removal changed them (split curves,
    # dropped spikes): under 1% of the glyphs.
    glyf = rebuilt["glyf"]
    for name, (_, lsb) in rebuilt["hmtx"].metrics.items():
        assert lsb == getattr(glyf[name], "xMin", 0)
    moved = [n for n, m in rebuilt["hmtx"].metrics.items() if m[1] != source["hmtx"][n][1]]
    assert len(moved) < len(source.getGlyphOrder()) / 100
    for table, fields in [
        ("hhea", ("ascent", "descent", "lineGap")),
        ("OS/2", ("sTypoAscender", "sTypoDescender", "sTypoLineGap", "usWinAscent", "usWinDescent")),
        ("OS/2", ("usWeightClass", "fsSelection")),
        ("head", ("unitsPerEm",)),
    ]:
        assert [getattr(rebuilt[table], f) for f in fields] == [getattr(source[table], f) for f in fields]
    src_set, new_set = source.getGlyphSet(), rebuilt.getGlyphSet()
    worst = 0.0
    for u, name in source.getBestCmap().items():
        if u not in MEASURED:
            continue
        a, b = DecomposingRecordingPen(src_set), DecomposingRecordingPen(new_set)
        src_set[name].draw(a)
        new_set[name].draw(b)
        # Touching components (cedillas, ogoneks) are merged in the rebuild: compare the filled areas' edges.
        union = remove_overlaps(split_contours(a.value), clockwise=True)
        worst = max(
            worst, outline_distance(lambda pen, c=union: draw_contours(c, pen), b.replay, spacing=2.0)
        )
    # Quadratics pass through; only points where components were joined are rounded.
    assert worst <= math.sqrt(2) / 2 + per_1000(builds["dejavu"][0], SLACK)


def test_ufo_to_otf_to_import_round_trip(builds, tmp_path):
    model = latin(builds["heros"][0])
    write_font(model, tmp_path / "Heros.ufo")
    from_ufo = read_font(tmp_path / "Heros.ufo")
    report = build_font(from_ufo, tmp_path / "Heros.otf")
    imported = open_font(report.path, [])
    assert imported.glyph_order == [".notdef", *[n for n in from_ufo.glyph_order if n != ".notdef"]]
    assert {n: g.width for n, g in imported.glyphs.items()} == {
        n: g.width for n, g in from_ufo.glyphs.items()
    }
    assert {n: g.unicodes for n, g in imported.glyphs.items()} == {
        n: g.unicodes for n, g in from_ufo.glyphs.items()
    }
    deviation = font_deviation(from_ufo, TTFont(report.path))
    assert max(deviation.values()) <= report.error_bound
    again = font_deviation(imported, TTFont(build_font(imported, tmp_path / "again.otf").path))
    assert max(again.values()) == 0  # integer coordinates in, the same out
