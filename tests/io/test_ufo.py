import os
from pathlib import Path

import pytest
import ufoLib2
from fontTools.ufoLib import glifLib

from core.errors import GlyphsmithError
from core.io import ufo
from core.io.ufo import LIB_KEY, POINTS_KEY, read_font, write_font
from core.model import Contour, Glyph, Node, NodeType, Segment, SegmentKind


def tree(path: Path) -> dict[str, bytes]:
    return {str(p.relative_to(path)): p.read_bytes() for p in sorted(path.rglob("*")) if p.is_file()}


def test_everything_in_the_ufo_reaches_the_model(rich_ufo):
    font = read_font(rich_ufo)
    info = font.info
    assert (info.family_name, info.style_name, info.units_per_em, info.cap_height) == (
        "Rich",
        "Bold",
        2048,
        1400,
    )
    assert info.extra["openTypeOS2WeightClass"] == 700
    assert info.extra["guidelines"][0] == {"x": 10, "name": "stem", "identifier": "fg1"}
    assert info.extra["openTypeNameRecords"][0]["string"] == "Designer"
    assert info.extra["openTypeGaspRangeRecords"] == [{"rangeMaxPPEM": 8, "rangeGaspBehavior": [0, 1]}]
    assert info.extra["woffMetadataVendor"] == {"name": "V", "url": "https://example.org"}
    assert font.glyph_order == ["space", "a", "aacute", "o", "a.alt", "notdrawn"]
    assert font.kerning == {("a", "o"): -40, ("public.kern1.round", "a"): 12.5}
    assert font.groups["vowels"] == ["a", "o"]
    assert "sub a o by aacute" in font.features
    assert font.lib["com.example.setting"] == {"depth": 3, "names": ["x", "y"]}
    assert font.lib["public.skipExportGlyphs"] == ["a.alt"] and "public.glyphOrder" not in font.lib
    assert font.images["sketch.png"].startswith(b"\x89PNG")
    assert font.data == {"com.example/notes.txt": b"hello", "com.example/deep/blob.bin": bytes(range(256))}

    a = font.glyphs["a"]
    assert (a.unicodes, a.width, a.note) == ([0x61, 0x251], 1100, "needs work")
    assert a.lib["com.example.flag"] is True and a.lib["public.markColor"] == "1,0,0,1"
    closed, open_, _starts_off_curve = a.contours
    assert [s.kind for s in closed.segments] == ["line", "cubic", "quadratic", "line"]
    assert closed.nodes[2].type == NodeType.SMOOTH
    assert not open_.closed and open_.nodes[0].pos == (100.5, 800.25)
    assert (a.anchors[0].name, a.anchors[0].x, a.anchors[0].y, a.anchors[0].color) == (
        "top",
        550,
        1400,
        "0,0,1,1",
    )
    assert [(g.x, g.y, g.angle) for g in a.guidelines] == [(None, 250, None), (120, None, None), (10, 20, 45)]
    assert (a.guidelines[0].name, a.guidelines[0].color) == ("bar", "1,0,0,1")
    assert a.image.file_name == "sketch.png" and a.image.transform == (2, 0, 0, 2, 10, 20)
    assert a.image.color == "1,0,0,0.5"
    assert [c.base for c in font.glyphs["aacute"].components] == ["a", "o"]
    assert font.glyphs["aacute"].components[1].transform == (0.5, 0, 0, 0.5, 300, 1200)
    (o,) = font.glyphs["o"].contours
    assert o.segments[0].kind == SegmentKind.QUADRATIC and len(o.segments[0].handles) == 4


def test_open_save_open_is_identical(rich_ufo, tmp_path):
    first = read_font(rich_ufo)
    write_font(first, tmp_path / "one.ufo")
    second = read_font(tmp_path / "one.ufo")
    assert second == first
    write_font(second, tmp_path / "two.ufo")
    assert tree(tmp_path / "two.ufo") == tree(tmp_path / "one.ufo")


def test_saved_ufo_reads_the_same_in_ufolib2(rich_ufo, tmp_path):
    write_font(read_font(rich_ufo), tmp_path / "out.ufo")
    before, after = ufoLib2.Font.open(rich_ufo), ufoLib2.Font.open(tmp_path / "out.ufo")
    for glyph in before:
        name = glyph.name
        assert [[(p.x, p.y, p.segmentType) for p in c] for c in after[name]] == [
            [(p.x, p.y, p.segmentType) for p in c] for c in before[name]
        ]
    assert after.info.guidelines == before.info.guidelines
    assert after.images["sketch.png"] == before.images["sketch.png"]


def designed_glyph() -> Glyph:
    contour = Contour(
        [Node(0, 0), Node(400, 0, NodeType.G2), Node(400, 400)],
        [
            Segment(),
            Segment(SegmentKind.CUBIC, [(500, 100), (500, 300)], {"tension": 0.8}),
            Segment(),
        ],
        params={"continuity": "c2"},
    )
    return Glyph("d", width=600, contours=[contour])


def test_design_data_beyond_ufo_survives_in_the_glyph_lib(rich_ufo, tmp_path):
    font = read_font(rich_ufo)
    font.add_glyph(designed_glyph())
    write_font(font, tmp_path / "d.ufo")
    assert LIB_KEY in ufoLib2.Font.open(tmp_path / "d.ufo")["d"].lib
    warnings: list[str] = []
    again = read_font(tmp_path / "d.ufo", warnings)
    assert again.glyphs["d"] == designed_glyph() and warnings == []
    assert LIB_KEY not in again.glyphs["d"].lib


def test_points_moved_by_another_editor_win_with_a_warning(tmp_path):
    font = read_font_with(designed_glyph(), tmp_path)
    other = ufoLib2.Font.open(tmp_path / "d.ufo")
    other["d"].contours[0].points[0].x = -50
    other.save()
    warnings: list[str] = []
    glyph = read_font(tmp_path / "d.ufo", warnings).glyphs["d"]
    assert len(warnings) == 1 and "'d'" in warnings[0] and "changed by another editor" in warnings[0]
    assert glyph.contours[0].nodes[0].x == -50
    assert glyph.contours[0].nodes[1].type == NodeType.SMOOTH  # g2 lived in the lib; the file says smooth
    assert font.glyphs["d"].contours[0].params == {"continuity": "c2"}


def test_unchanged_points_are_recognised_without_drawing_the_lib_data_again(tmp_path, monkeypatch):
    read_font_with(designed_glyph(), tmp_path)

    def never(_contour):
        raise AssertionError("lib data re-drawn although the points carry their fingerprint")

    monkeypatch.setattr("core.io.ufo.contour_points", never)
    warnings: list[str] = []
    assert read_font(tmp_path / "d.ufo", warnings).glyphs["d"] == designed_glyph() and warnings == []


def test_lib_data_without_a_fingerprint_is_checked_by_drawing_it(tmp_path):
    read_font_with(designed_glyph(), tmp_path)
    other = ufoLib2.Font.open(tmp_path / "d.ufo")
    del other["d"].lib[POINTS_KEY]
    other.save()
    warnings: list[str] = []
    assert read_font(tmp_path / "d.ufo", warnings).glyphs["d"] == designed_glyph() and warnings == []


def test_unreadable_lib_data_falls_back_to_the_points(tmp_path):
    read_font_with(designed_glyph(), tmp_path)
    other = ufoLib2.Font.open(tmp_path / "d.ufo")
    other["d"].lib[LIB_KEY] = [{"nodes": "nonsense"}]
    other.save()
    warnings: list[str] = []
    glyph = read_font(tmp_path / "d.ufo", warnings).glyphs["d"]
    assert "unreadable" in warnings[0] and len(glyph.contours[0].nodes) == 3


def read_font_with(glyph: Glyph, tmp_path: Path):
    from core.model import Font

    font = Font()
    font.add_glyph(glyph)
    write_font(font, tmp_path / "d.ufo")
    return read_font(tmp_path / "d.ufo")


def test_save_interrupted_mid_write_leaves_previous_ufo_and_no_litter(rich_ufo, tmp_path, monkeypatch):
    target = tmp_path / "Rich.ufo"
    before = tree(target)
    font = read_font(target)
    font.glyphs["a"].width = 1
    written = []
    real = glifLib.GlyphSet.writeGlyph

    def failing(self, name, *args, **kwargs):
        if len(written) == 2:
            raise OSError("No space left on device")
        written.append(name)
        return real(self, name, *args, **kwargs)

    monkeypatch.setattr(glifLib.GlyphSet, "writeGlyph", failing)
    with pytest.raises(GlyphsmithError, match="No space left on device"):
        write_font(font, target)
    assert written and tree(target) == before
    assert sorted(os.listdir(tmp_path)) == ["Rich.ufo"]


def test_save_failing_at_the_swap_restores_the_previous_ufo(rich_ufo, tmp_path, monkeypatch):
    target = tmp_path / "Rich.ufo"
    before = tree(target)
    font = read_font(target)
    real, calls = os.rename, []

    def rename(src, dst):
        calls.append(src)
        if len(calls) == 2:  # the previous UFO has been moved away; moving the new one in fails
            raise OSError("device busy")
        return real(src, dst)

    monkeypatch.setattr(ufo.os, "rename", rename)
    with pytest.raises(GlyphsmithError, match="device busy"):
        write_font(font, target)
    assert tree(target) == before
    assert sorted(os.listdir(tmp_path)) == ["Rich.ufo"]


def test_save_replaces_the_previous_ufo(rich_ufo):
    font = read_font(rich_ufo)
    del font.glyphs["space"]
    write_font(font, rich_ufo)
    assert "space" not in read_font(rich_ufo).glyphs
    assert sorted(os.listdir(rich_ufo.parent)) == ["Rich.ufo"]


def test_missing_ufo(tmp_path):
    with pytest.raises(GlyphsmithError, match=r"nope.ufo: no such file"):
        read_font(tmp_path / "nope.ufo")


def test_file_that_is_not_a_ufo(tmp_path):
    (tmp_path / "x.ufo").write_text("hello")
    with pytest.raises(GlyphsmithError, match=r"x.ufo: not a UFO"):
        read_font(tmp_path / "x.ufo")


def test_broken_glif_names_the_file(rich_ufo):
    (rich_ufo / "glyphs" / "a.glif").write_text("<glyph name='a' format='2'><outline><contour>")
    with pytest.raises(GlyphsmithError, match=r"Rich.ufo: not a readable UFO: .*") as err:
        read_font(rich_ufo)
    assert "\n" not in str(err.value)


def test_broken_plist_names_the_file(rich_ufo):
    (rich_ufo / "fontinfo.plist").write_text("<plist><dict><key>unitsPerEm</key>")
    with pytest.raises(GlyphsmithError, match=r"Rich.ufo: not a readable UFO"):
        read_font(rich_ufo)


def test_saving_into_a_missing_folder(tmp_path):
    with pytest.raises(GlyphsmithError, match="does not exist"):
        write_font(read_font_with(designed_glyph(), tmp_path), tmp_path / "no" / "x.ufo")


def spline_glyph() -> Glyph:
    contour = Contour(
        [Node(0, 0), Node(100, 100, NodeType.SMOOTH), Node(200, 0), Node(100, -50)],
        [
            Segment(SegmentKind.CONIC, [(0, 100)], {"weight": 0.5**0.5}),
            Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 2.0, "w": 4.0}),
            Segment(),
            Segment(SegmentKind.RATIONAL_CUBIC),
        ],
        params={"continuity": "c1", "tangents": "catmull_rom"},
    )
    return Glyph("s", width=300, contours=[contour])


def test_conic_and_rational_cubic_round_trip_while_others_see_cubics(tmp_path):
    read_font_with(spline_glyph(), tmp_path)
    other = ufoLib2.Font.open(tmp_path / "d.ufo")["s"]
    assert {p.segmentType for p in other.contours[0]} <= {"line", "curve", None}
    assert len(other.contours[0]) > 4
    warnings: list[str] = []
    assert read_font(tmp_path / "d.ufo", warnings).glyphs["s"] == spline_glyph() and warnings == []


def test_edited_spline_glyph_falls_back_to_its_cubics(tmp_path):
    read_font_with(spline_glyph(), tmp_path)
    other = ufoLib2.Font.open(tmp_path / "d.ufo")
    other["s"].contours[0].points[1].y += 3
    other.save()
    warnings: list[str] = []
    glyph = read_font(tmp_path / "d.ufo", warnings).glyphs["s"]
    assert "changed by another editor" in warnings[0]
    assert {s.kind for s in glyph.contours[0].segments} == {SegmentKind.CUBIC, SegmentKind.LINE}


PLIST = '<?xml version="1.0" encoding="UTF-8"?>\n<plist version="1.0">{}</plist>\n'

UFO2_GLIF = """<?xml version="1.0" encoding="UTF-8"?>
<glyph name="a" format="1">
  <advance width="500"/>
  <unicode hex="0061"/>
  <outline>
    <contour><point x="250" y="700" type="move" name="top"/></contour>
    <contour>
      <point x="0" y="0" type="line"/><point x="500" y="0" type="line"/><point x="250" y="600" type="line"/>
    </contour>
  </outline>
</glyph>
"""


def test_ufo2_opens_through_ufolib_conversion(tmp_path):
    """UFO 2: format 1 glyphs whose single named points are anchors, kerning groups named @MMK_."""
    ufo2 = tmp_path / "old.ufo"
    (ufo2 / "glyphs").mkdir(parents=True)
    (ufo2 / "metainfo.plist").write_text(
        PLIST.format(
            "<dict><key>creator</key><string>x</string><key>formatVersion</key><integer>2</integer></dict>"
        )
    )
    (ufo2 / "fontinfo.plist").write_text(
        PLIST.format("<dict><key>familyName</key><string>Old</string></dict>")
    )
    (ufo2 / "groups.plist").write_text(
        PLIST.format("<dict><key>@MMK_L_a</key><array><string>a</string></array></dict>")
    )
    (ufo2 / "kerning.plist").write_text(
        PLIST.format("<dict><key>@MMK_L_a</key><dict><key>a</key><integer>-5</integer></dict></dict>")
    )
    (ufo2 / "glyphs" / "contents.plist").write_text(
        PLIST.format("<dict><key>a</key><string>a.glif</string></dict>")
    )
    (ufo2 / "glyphs" / "a.glif").write_text(UFO2_GLIF)
    font = read_font(ufo2)
    a = font.glyphs["a"]
    assert font.info.family_name == "Old" and a.width == 500 and a.unicodes == [0x61]
    assert [(x.name, x.x, x.y) for x in a.anchors] == [("top", 250, 700)] and len(a.contours) == 1
    assert font.groups["public.kern1.a"] == ["a"] and font.kerning == {("public.kern1.a", "a"): -5}


def test_background_image_opacity_is_kept(rich_ufo, tmp_path):
    font = read_font(rich_ufo)
    font.glyphs["a"].image.opacity = 0.4
    write_font(font, tmp_path / "o.ufo")
    again = read_font(tmp_path / "o.ufo")
    assert again.glyphs["a"].image.opacity == 0.4 and again.glyphs["a"].lib == font.glyphs["a"].lib
