"""SVG export: the path data is the glyph's outline; text is set with the font's kerning and ligatures."""

import xml.etree.ElementTree as ET

from fontTools.pens.recordingPen import DecomposingRecordingPen, RecordingPen
from fontTools.svgLib.path import parse_path

from core.io.export.fidelity import outline_distance
from core.io.export.outlines import ModelGlyphSet
from core.io.svg import glyph_svg, text_svg, write_svg

NS = {"svg": "http://www.w3.org/2000/svg"}


def model_drawing(font, name):
    rec = DecomposingRecordingPen(ModelGlyphSet(font.glyphs))
    ModelGlyphSet(font.glyphs)[name].draw(rec)
    return rec.replay


def path_drawing(d):
    rec = RecordingPen()
    parse_path(d, rec)
    return rec.replay


def test_glyph_svg_path_is_the_outline(font, tmp_path):
    for name in ("O", "A", "Aacute"):
        root = ET.fromstring(glyph_svg(font, name, size=100))
        assert root.get("viewBox") == f"0 -800 {font.glyphs[name].width:g} 1000"
        assert root.get("width") == f"{font.glyphs[name].width / 10:g}" and root.get("height") == "100"
        assert root.find("svg:g", NS).get("transform") == "scale(1 -1)"
        d = root.find("svg:g/svg:path", NS).get("d")
        assert outline_distance(model_drawing(font, name), path_drawing(d)) <= 0.01
    write_svg(glyph_svg(font, "O"), tmp_path / "O.svg")
    assert ET.parse(tmp_path / "O.svg").getroot().tag == "{http://www.w3.org/2000/svg}svg"


def test_text_svg_applies_kerning_and_ligatures(font):
    root = ET.fromstring(text_svg(font, "AVfi\nH"))
    paths = {"#" + p.get("id"): p.get("d") for p in root.iterfind("svg:g/svg:defs/svg:path", NS)}
    uses = [(u.get("href"), float(u.get("x")), float(u.get("y"))) for u in root.iterfind("svg:g/svg:use", NS)]
    assert [(x, y) for _, x, y in uses] == [(0, 0), (480, 0), (1080, 0), (0, -1200)]
    assert root.get("viewBox") == "0 -800 1680 2200"
    names = ["A", "V", "f_i", "H"]
    for (href, _, _), name in zip(uses, names, strict=True):
        assert outline_distance(model_drawing(font, name), path_drawing(paths[href])) <= 0.01


def test_missing_characters_show_the_notdef_box(font):
    root = ET.fromstring(text_svg(font, "\u4e00"))
    (path,) = root.iterfind("svg:g/svg:defs/svg:path", NS)
    assert path.get("d").count("Z") == 2  # the generated .notdef: a box and its counter


def test_cli_writes_glyph_and_text_svgs(font, tmp_path, capsys):
    from core import cli
    from core.io.ufo import write_font

    write_font(font, tmp_path / "T.ufo")
    ufo = str(tmp_path / "T.ufo")
    assert cli.main(["svg", ufo, "--glyph", "O", "-o", str(tmp_path / "O.svg"), "--size", "50"]) == 0
    assert ET.parse(tmp_path / "O.svg").getroot().get("height") == "50"
    assert cli.main(["svg", ufo, "--text", "AV\\nH", "-o", str(tmp_path / "t.svg")]) == 0
    assert len(list(ET.parse(tmp_path / "t.svg").getroot().iterfind("svg:g/svg:use", NS))) == 3
    assert cli.main(["svg", ufo, "--glyph", "nothere", "-o", str(tmp_path / "x.svg")]) == 2
    assert "no glyph named 'nothere'" in capsys.readouterr().err
    assert not (tmp_path / "x.svg").exists()
