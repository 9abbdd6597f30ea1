"""glyphsmith check: each outline problem is found, named and located; errors decide the exit code."""

import pytest

from core import cli
from core.io.export.check import ERROR, WARNING, check_font
from core.io.ufo import write_font
from core.model import Contour, Font, Glyph, Node, Segment, SegmentKind


def problems_of(shapes_font, *contours, name="G", unicodes=(0x47,), width=600):
    font = shapes_font
    font.add_glyph(Glyph(name, list(unicodes), width, list(contours)))
    return [(p.severity, p.message) for p in check_font(font) if p.glyph == name]


def poly(*pts, closed=True):
    n = len(pts) if closed else len(pts) - 1
    return Contour([Node(*p) for p in pts], [Segment() for _ in range(n)], closed)


@pytest.fixture
def empty():
    return Font()


def test_clean_glyphs_have_no_problems(empty, shapes):
    outer, counter = shapes.bowl(300, 350, 250, 350), shapes.bowl(300, 350, 150, 250).reversed()
    assert problems_of(empty, outer, counter, shapes.rect(600, 0, 700, 100)) == []


def test_open_contour_is_an_error(empty):
    found = problems_of(empty, poly((0, 0), (100, 0), (100, 100), closed=False))
    assert (ERROR, "open contour 0 starting at (0, 0)") in found


def test_counter_running_with_its_outer_contour_is_an_error(empty, shapes):
    found = problems_of(empty, shapes.rect(0, 0, 500, 500), shapes.rect(100, 100, 400, 400))
    assert [s for s, m in found if "runs the same way" in m] == [ERROR]


def test_reversed_glyph_is_a_direction_warning(empty, shapes):
    found = problems_of(empty, shapes.rect(0, 0, 500, 500).reversed())
    assert found == [(WARNING, "wrong direction for PostScript outlines: contour 0 at (0, 0)")]
    truetype = [p for p in check_font(empty, truetype=True) if p.glyph == "G"]
    assert truetype == []


def test_self_intersection_is_an_error_located_at_the_crossing(empty):
    bow_tie = poly((0, 0), (400, 400), (400, 0), (0, 400))
    found = problems_of(empty, bow_tie)
    assert (ERROR, "contour 0 intersects itself near (200, 200)") in found


def test_missing_extremum_is_a_warning(empty):
    arch = Contour(
        [Node(0, 0), Node(400, 0)], [Segment(SegmentKind.CUBIC, [(0, 300), (400, 300)]), Segment()]
    )
    found = problems_of(empty, arch)
    assert any(s == WARNING and "missing point at extremum (200, 225)" in m for s, m in found)


def test_craft_warnings(empty, shapes):
    found = problems_of(
        empty,
        poly((0, 0), (300, 4), (300, 300), (0, 300)),  # nearly horizontal bottom
        poly((400, 0), (401, 0), (500, 0), (500, 300), (400, 300)),  # tiny first segment
        poly((600, 0), (700, 0), (700, 0), (700, 300), (600, 300)),  # duplicate point
    )
    messages = [m for s, m in found if s == WARNING]
    assert any(m.startswith("nearly horizontal line") for m in messages)
    assert any(m.startswith("tiny segment (1 units) contour 1") for m in messages)
    assert any(m.startswith("duplicate point contour 2") for m in messages)


def test_far_outside_the_em_and_missing_code_point_are_warnings(empty, shapes):
    found = problems_of(empty, shapes.rect(0, 3000, 100, 3100), name="lost", unicodes=())
    assert [m.split(":")[0] for s, m in found] == [
        "far outside the em box",
        "no code point (and not used as a component)",
    ]


def test_cli_exit_codes_and_report(tmp_path, capsys, shapes):
    font = Font()
    font.add_glyph(Glyph("A", [0x41], 500, [shapes.rect(0, 0, 400, 400).reversed()]))
    write_font(font, tmp_path / "warn.ufo")
    assert cli.main(["check", str(tmp_path / "warn.ufo")]) == 0
    out = capsys.readouterr().out
    assert "0 errors, 1 warnings in 1 of 1 glyphs" in out and "A: warning: wrong direction" in out
    font.add_glyph(Glyph("B", [0x42], 500, [poly((0, 0), (10, 0), (10, 10), closed=False)]))
    write_font(font, tmp_path / "err.ufo")
    assert cli.main(["check", str(tmp_path / "err.ufo")]) == 1
    assert "B: error: open contour 0" in capsys.readouterr().out


def test_cli_build_writes_a_valid_font(tmp_path, capsys, font, validate_font):
    write_font(font, tmp_path / "T.ufo")
    for ext in ("otf", "ttf", "woff2"):
        out = tmp_path / f"T.{ext}"
        assert cli.main(["build", str(tmp_path / "T.ufo"), "-o", str(out), "--max-error", "0.5"]) == 0
        assert f"wrote {out}: 11 glyphs" in capsys.readouterr().out
        validate_font(out)
    assert cli.main(["build", str(tmp_path / "T.ufo"), "-o", str(tmp_path / "T.pdf")]) == 2
    assert "unknown font format" in capsys.readouterr().err


def test_cli_checks_binary_fonts_with_their_convention(tmp_path, capsys, font):
    from core.io.export import build_font

    for ext in ("otf", "ttf"):
        path = build_font(font, tmp_path / f"T.{ext}").path
        assert cli.main(["check", str(path)]) == 0
        out = capsys.readouterr().out
        assert "0 errors" in out and "wrong direction" not in out


def test_convert_writes_binary_fonts_through_build_font(tmp_path, capsys, font, validate_font):
    write_font(font, tmp_path / "T.ufo")
    assert cli.main(["convert", str(tmp_path / "T.ufo"), "-o", str(tmp_path / "T.ttf")]) == 0
    assert "warning: glyph '.notdef' missing; generated" in capsys.readouterr().err
    assert "glyf" in validate_font(tmp_path / "T.ttf")


def test_problems_name_the_model_segment_even_after_a_conic_drawn_as_several_cubics(empty):
    """A half-circle conic reaches the pen as several cubics; the tiny line after it is still segment 1."""
    dome = Contour(
        [Node(0, 0), Node(400, 0), Node(401, 0)],
        [Segment(SegmentKind.CONIC, [(200, 400)], {"weight": 0.3}), Segment(), Segment()],
    )
    found = [m for s, m in problems_of(empty, dome) if m.startswith("tiny segment")]
    assert found == ["tiny segment (1 units) contour 0, segment 1 at (400, 0)"]
