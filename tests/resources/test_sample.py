import importlib.util
from pathlib import Path

from fontTools.pens.areaPen import AreaPen
from fontTools.pens.boundsPen import ControlBoundsPen

from core.io.ufo import read_font, write_font
from core.model import Glyph
from core.model.pens import draw_glyph

SAMPLE = Path(__file__).parents[2] / "resources" / "Sample.ufo"


def load_maker():
    spec = importlib.util.spec_from_file_location("make_sample", SAMPLE.with_name("make_sample.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_committed_sample_is_what_the_script_draws():
    assert read_font(SAMPLE) == load_maker().build()


def test_sample_has_the_promised_glyphs_with_unicodes():
    font = read_font(SAMPLE)
    wanted = [
        "A",
        "B",
        "C",
        "D",
        "E",
        "H",
        "I",
        "L",
        "O",
        "S",
        "a",
        "e",
        "n",
        "o",
        "zero",
        "one",
        "period",
        "space",
    ]
    assert set(wanted) <= set(font.glyphs) and len(font.glyphs) >= 12
    assert all(font.glyphs[n].unicodes for n in wanted)


def contour_area(contour) -> float:
    pen = AreaPen()
    draw_glyph(Glyph("x", contours=[contour]), pen)
    return pen.value


def bounds(contour) -> tuple[float, float, float, float]:
    pen = ControlBoundsPen(None)
    draw_glyph(Glyph("x", contours=[contour]), pen)
    return pen.bounds


def inside(a, b) -> bool:
    return b[0] <= a[0] and b[1] <= a[1] and a[2] <= b[2] and a[3] <= b[3] and a != b


def test_outer_contours_run_counter_clockwise_and_counters_clockwise():
    for glyph in read_font(SAMPLE).glyphs.values():
        boxes = [bounds(c) for c in glyph.contours]
        for contour, box in zip(glyph.contours, boxes, strict=True):
            is_counter = any(inside(box, other) for other in boxes)
            assert (contour_area(contour) < 0) == is_counter, glyph.name


def test_outlines_sit_within_the_advance_and_the_vertical_metrics():
    font = read_font(SAMPLE)
    for glyph in font.glyphs.values():
        for contour in glyph.contours:
            xmin, ymin, xmax, ymax = bounds(contour)
            assert xmin >= 0 and xmax <= glyph.width, glyph.name
            assert font.info.descender <= ymin and ymax <= font.info.ascender, glyph.name


def test_sample_round_trips(tmp_path):
    first = read_font(SAMPLE)
    write_font(first, tmp_path / "again.ufo")
    assert read_font(tmp_path / "again.ufo") == first
    again = {
        p.relative_to(tmp_path / "again.ufo"): p.read_bytes() for p in (tmp_path / "again.ufo").rglob("*.*")
    }
    original = {p.relative_to(SAMPLE): p.read_bytes() for p in SAMPLE.rglob("*.*")}
    assert again == original
