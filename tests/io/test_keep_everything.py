"""Opening and saving a UFO loses nothing another editor put there: layers, identifiers, point names, starting
points, guidelines, anchors, components, libs, images, data, info. Compared field by field as ufoLib2 reads
the files (``ufo_fields``), so what is checked is what other tools see."""

import ufoLib2
from fontTools.pens.boundsPen import BoundsPen
from fontTools.ttLib import TTFont

from core.cli import main as cli_main
from core.io.export.build import build_font
from core.io.ufo import LIB_KEY, POINTS_KEY, read_font, write_font
from core.model import Contour, Font, Glyph, Layer, Node, NodeType, Segment, SegmentKind


def differences(before: dict, after: dict) -> dict:
    """{section: (before, after)} for every section of ``ufo_fields`` that differs."""
    return {
        k: (before.get(k), after.get(k))
        for k in before.keys() | after.keys()
        if before.get(k) != after.get(k)
    }


def test_open_then_save_keeps_every_field_ufolib2_reads(rich_ufo, tmp_path, ufo_fields):
    warnings: list[str] = []
    write_font(read_font(rich_ufo, warnings), tmp_path / "saved.ufo")
    assert warnings == []
    assert differences(ufo_fields(rich_ufo), ufo_fields(tmp_path / "saved.ufo")) == {}


def test_convert_ufo_to_ufo_keeps_every_field(rich_ufo, tmp_path, ufo_fields, capsys):
    assert cli_main(["convert", str(rich_ufo), "-o", str(tmp_path / "out.ufo")]) == 0
    assert "warning" not in capsys.readouterr().err
    assert differences(ufo_fields(rich_ufo), ufo_fields(tmp_path / "out.ufo")) == {}


def test_info_names_the_layers(rich_ufo, capsys):
    assert cli_main(["info", str(rich_ufo)]) == 0
    line = next(s for s in capsys.readouterr().out.splitlines() if s.startswith("layers:"))
    expected = "foreground (edited), public.background (1 glyph, kept), sketches (1 glyph, kept)"
    assert line.split(":", 1)[1].strip() == expected


def test_layers_reach_the_model_apart_from_the_edited_glyphs(rich_ufo):
    font = read_font(rich_ufo)
    assert (font.default_layer.name, font.default_layer.color) == ("foreground", "0,0.5,1,1")
    assert font.default_layer.lib == {"com.example.layer": "fg"}
    assert [(layer.name, layer.color, sorted(layer.glyphs)) for layer in font.layers] == [
        ("public.background", "1,0.75,0,0.7", ["a"]),
        ("sketches", None, ["b"]),
    ]
    background = font.layers[0].glyphs["a"]
    assert [n.pos for n in background.contours[0].nodes] == [(10, 10), (20, 20), (5, 30)]
    assert background.contours[0].nodes[0].identifier == "b0" and background.lib == {"com.example.bg": "kept"}
    assert "b" not in font.glyphs and len(font.glyphs["a"].contours) == 3


def test_identifiers_and_point_names_reach_the_model(rich_ufo):
    a = read_font(rich_ufo).glyphs["a"]
    closed, open_, off_start = a.contours
    assert closed.identifier == "c0" and open_.identifier is None
    assert [(n.identifier, n.name) for n in closed.nodes] == [
        ("p0", "start"),
        ("p1", None),
        ("p2", None),
        ("p3", None),
    ]
    assert closed.segments[1].point_labels == (("h1", None), (None, "tail"))
    assert closed.segments[2].point_labels == () and closed.segments[0].point_labels == ()
    assert off_start.leading_offcurves == 2
    assert off_start.segments[-1].point_labels == (("s0", None), (None, None))
    assert [x.identifier for x in a.anchors] == ["a0", None]
    assert a.guidelines[0].identifier == "g0"
    aacute = read_font(rich_ufo).glyphs["aacute"]
    assert [c.identifier for c in aacute.components] == ["k0", None]


def spline_glyph() -> Glyph:
    contour = Contour(
        [Node(0, 0), Node(100, 100, NodeType.SMOOTH), Node(200, 0)],
        [
            Segment(SegmentKind.CONIC, [(0, 100)], {"weight": 0.5**0.5}),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 2.0, "w": 4.0}),
            Segment(),
        ],
        params={"continuity": "c1"},
    )
    return Glyph("s", width=300, contours=[contour])


def test_identifiers_added_by_another_editor_to_our_curves_survive_with_the_curves(tmp_path, ufo_fields):
    font = Font()
    font.add_glyph(spline_glyph())
    write_font(font, tmp_path / "s.ufo")
    other = ufoLib2.Font.open(tmp_path / "s.ufo")  # another editor gives every point an identifier
    for k, point in enumerate(other["s"].contours[0]):
        point.identifier = f"id{k}"
    other["s"].contours[0].identifier = "contour"
    other.newLayer("public.background").newGlyph("s").width = 300
    other.save()
    warnings: list[str] = []
    again = read_font(tmp_path / "s.ufo", warnings)
    assert warnings == []
    glyph = again.glyphs["s"]
    assert [s.kind for s in glyph.contours[0].segments] == [
        SegmentKind.CONIC,
        SegmentKind.RATIONAL_CUBIC,
        "line",
    ]
    assert glyph.contours[0].nodes[1].identifier is not None
    write_font(again, tmp_path / "saved.ufo")
    assert differences(ufo_fields(tmp_path / "s.ufo"), ufo_fields(tmp_path / "saved.ufo")) == {}
    saved = ufoLib2.Font.open(tmp_path / "saved.ufo")["s"]
    assert LIB_KEY in saved.lib and POINTS_KEY in saved.lib


def test_edits_keep_what_they_do_not_touch(rich_ufo, tmp_path, ufo_fields):
    font = read_font(rich_ufo)
    contour = font.glyphs["a"].contours[0]
    contour.nodes[2].x += 40  # a node moved: its identifier stays with it
    contour.segments[1].handles[0] = (720.0, 10.0)  # a handle moved
    contour.segments[2] = Segment(SegmentKind.LINE)  # a quadratic made a line: its off-curve point goes
    font.glyphs["o"].width = 990
    write_font(font, tmp_path / "edited.ufo")
    before, after = ufo_fields(rich_ufo), ufo_fields(tmp_path / "edited.ufo")
    assert differences(before, after).keys() == {"foreground/a", "foreground/o"}
    a_before, a_after = before["foreground/a"], after["foreground/a"]
    assert differences(a_before, a_after).keys() == {"contours"}
    (ident, points), *others = a_after["contours"]
    assert others == a_before["contours"][1:] and ident == "c0"
    assert points == [
        (0, 0, "line", False, "start", "p0"),
        (500, 0, "line", False, None, "p1"),
        (720, 10, None, False, None, "h1"),
        (700, 300, None, False, "tail", None),
        (540, 300, "curve", True, None, "p2"),
        (0, 300, "line", False, None, "p3"),
    ]
    assert differences(before["foreground/o"], after["foreground/o"]).keys() == {"width"}


def test_copied_node_identifiers_are_written_once(rich_ufo, tmp_path):
    """Breaking a contour makes its node both ends; a .glif may use an identifier only once."""
    font = read_font(rich_ufo)
    contour = font.glyphs["a"].contours[0]
    contour.nodes.append(contour.nodes[0].copy())
    contour.segments.append(Segment())
    contour.closed = False
    write_font(font, tmp_path / "broken.ufo")
    points = list(ufoLib2.Font.open(tmp_path / "broken.ufo")["a"].contours[0])
    assert [p.identifier for p in points].count("p0") == 1


def test_export_builds_the_default_layer_only(rich_ufo, tmp_path):
    build_font(read_font(rich_ufo), tmp_path / "Rich.otf", "otf")
    built = TTFont(tmp_path / "Rich.otf")
    assert "b" not in built.getGlyphOrder()  # only the "sketches" layer has it
    pen = BoundsPen(built.getGlyphSet())
    built.getGlyphSet()["a"].draw(pen)
    assert pen.bounds[::2] == (
        0,
        900,
    )  # x from 0 to 900: the default layer's "a", not the background's (10..20, 10..30)


def test_export_leaves_out_skip_export_glyphs_and_draws_them_into_their_users(rich_ufo, tmp_path):
    font = read_font(rich_ufo)
    font.lib["public.skipExportGlyphs"] = ["a.alt", "o"]
    font.features = ""  # its liga names "o", which the font no longer has
    report = build_font(font, tmp_path / "Rich.ttf", "ttf")
    built = TTFont(tmp_path / "Rich.ttf")
    assert {"a.alt", "o"}.isdisjoint(built.getGlyphOrder()) and 0x6F not in built.getBestCmap()
    aacute = built["glyf"]["aacute"]
    assert not aacute.isComposite() and aacute.numberOfContours >= 3  # "a" with "o" drawn in, not referenced
    assert report.glyph_count == len(built.getGlyphOrder())


def test_the_default_layer_keeps_its_place_among_the_layers(tmp_path):
    background = ufoLib2.objects.Layer("public.background")
    source = ufoLib2.Font(
        layers=ufoLib2.objects.LayerSet.from_iterable([background, ufoLib2.objects.Layer()])
    )
    source.newGlyph("a")
    source.save(tmp_path / "bg-first.ufo")
    write_font(read_font(tmp_path / "bg-first.ufo"), tmp_path / "saved.ufo")
    assert ufoLib2.Font.open(tmp_path / "saved.ufo").layers.layerOrder == [
        "public.background",
        "public.default",
    ]


def test_saving_over_a_ufo_keeps_files_that_are_not_part_of_the_format(rich_ufo):
    """A README or a version-control folder in the UFO, a JPEG in images/ (UFO readers see PNGs only)."""
    (rich_ufo / "README.txt").write_text("notes")
    (rich_ufo / ".git").mkdir()
    (rich_ufo / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
    (rich_ufo / "images" / "photo.jpg").write_bytes(b"\xff\xd8\xff\xe0")
    (rich_ufo / "data" / ".hidden").write_bytes(b"x")
    font = read_font(rich_ufo)
    del font.images["other.png"]  # a PNG the font no longer has is gone after saving
    write_font(font, rich_ufo)
    assert (rich_ufo / "README.txt").read_text() == "notes"
    assert (rich_ufo / ".git" / "HEAD").read_text() == "ref: refs/heads/main\n"
    assert (rich_ufo / "images" / "photo.jpg").read_bytes() == b"\xff\xd8\xff\xe0"
    assert (rich_ufo / "data" / ".hidden").read_bytes() == b"x"
    assert not (rich_ufo / "images" / "other.png").exists() and (rich_ufo / "images" / "sketch.png").exists()


def test_a_changed_outline_in_another_layer_is_reported_with_its_layer(tmp_path):
    font = Font()
    font.add_glyph(spline_glyph())
    font.layers.append(Layer("public.background", glyphs={"s": spline_glyph()}))
    write_font(font, tmp_path / "s.ufo")
    other = ufoLib2.Font.open(tmp_path / "s.ufo")
    other.layers["public.background"]["s"].contours[0].points[0].x = -5
    other.save()
    warnings: list[str] = []
    again = read_font(tmp_path / "s.ufo", warnings)
    assert len(warnings) == 1 and "layer 'public.background', glyph 's': outline was changed" in warnings[0]
    assert again.glyphs["s"] == spline_glyph()


def test_font_info_the_ufo_did_not_set_is_not_added_unless_changed(tmp_path, ufo_fields):
    source = ufoLib2.Font()
    source.info.familyName = "Sparse"
    source.newGlyph("a")
    source.glyphOrder = ["a"]
    source.save(tmp_path / "sparse.ufo")
    font = read_font(tmp_path / "sparse.ufo")
    assert (font.info.units_per_em, font.info.x_height) == (1000, 500)  # the defaults, to edit and export
    write_font(font, tmp_path / "saved.ufo")
    assert differences(ufo_fields(tmp_path / "sparse.ufo"), ufo_fields(tmp_path / "saved.ufo")) == {}
    font.info.x_height = 480
    write_font(font, tmp_path / "edited.ufo")
    edited = ufoLib2.Font.open(tmp_path / "edited.ufo").info
    assert (edited.xHeight, edited.capHeight, edited.familyName) == (480, None, "Sparse")
