import importlib.util
from pathlib import Path

import pytest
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


@pytest.fixture(scope="module")
def sample():
    return read_font(SAMPLE)


def test_committed_sample_is_what_the_script_draws(sample):
    assert sample == load_maker().build()


def test_sample_has_the_promised_glyphs_with_unicodes(sample):
    font = sample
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


def test_outer_contours_run_counter_clockwise_and_counters_clockwise(sample):
    for glyph in sample.glyphs.values():
        boxes = [bounds(c) for c in glyph.contours]
        for contour, box in zip(glyph.contours, boxes, strict=True):
            is_counter = any(inside(box, other) for other in boxes)
            assert (contour_area(contour) < 0) == is_counter, glyph.name


def test_outlines_sit_within_the_advance_and_the_vertical_metrics(sample):
    font = sample
    for glyph in font.glyphs.values():
        for contour in glyph.contours:
            xmin, ymin, xmax, ymax = bounds(contour)
            assert xmin >= 0 and xmax <= glyph.width, glyph.name
            assert font.info.descender <= ymin and ymax <= font.info.ascender, glyph.name


def test_sample_round_trips(sample, tmp_path):
    first = sample
    write_font(first, tmp_path / "again.ufo")
    assert read_font(tmp_path / "again.ufo") == first
    again = {
        p.relative_to(tmp_path / "again.ufo"): p.read_bytes() for p in (tmp_path / "again.ufo").rglob("*.*")
    }
    original = {p.relative_to(SAMPLE): p.read_bytes() for p in SAMPLE.rglob("*.*")}
    assert again == original


def test_sample_shows_every_segment_kind_the_editor_draws(sample):
    kinds = {s.kind for g in sample.glyphs.values() for c in g.contours for s in c.segments}
    assert {"line", "cubic", "conic", "rational_cubic"} <= kinds
    assert any(c.params.get("continuity") == "c2" for c in sample.glyphs["a"].contours)
