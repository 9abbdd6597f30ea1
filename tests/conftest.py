"""Shared by all tests: offscreen Qt, and ``rich_ufo``, a UFO written by ufoLib2 directly that uses every part
of the format Glyphsmith promises to keep, with ``ufo_fields`` to compare two UFOs as ufoLib2 sees them."""

import os
import struct
import zlib

import pytest
import ufoLib2
import ufoLib2.objects as ufo
from fontTools.misc.transform import Transform
from fontTools.ufoLib import fontInfoAttributesVersion3

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def tiny_png(grey: int = 0) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(bytes([0, grey])))
        + chunk(b"IEND", b"")
    )


def draw(glyph: ufo.Glyph, points, identifier=None) -> None:
    """One contour of (pt, segment type, smooth, name, identifier) points."""
    pen = glyph.getPointPen()
    pen.beginPath(identifier=identifier)
    for pt, kind, smooth, name, ident in points:
        pen.addPoint(pt, kind, smooth, name=name, identifier=ident)
    pen.endPath()


INFO = {
    "familyName": "Rich",
    "styleName": "Bold",
    "unitsPerEm": 2048,
    "ascender": 1600,
    "descender": -448,
    "xHeight": 1000,
    "capHeight": 1400,
    "versionMajor": 2,
    "versionMinor": 7,
    "copyright": "nobody",
    "trademark": "none",
    "year": 2026,
    "italicAngle": -12.5,
    "note": "font note",
    "styleMapFamilyName": "Rich",
    "styleMapStyleName": "bold",
    "guidelines": [{"x": 10, "name": "stem", "identifier": "fg1"}, {"x": 0, "y": 5, "angle": 30}],
    "openTypeHeadCreated": "2020/01/02 03:04:05",
    "openTypeHeadFlags": [0, 1],
    "openTypeHeadLowestRecPPEM": 9,
    "openTypeHheaAscender": 1900,
    "openTypeHheaDescender": -500,
    "openTypeHheaLineGap": 0,
    "openTypeHheaCaretSlopeRise": 1,
    "openTypeHheaCaretSlopeRun": 0,
    "openTypeHheaCaretOffset": 0,
    "openTypeNameDesigner": "Designer",
    "openTypeNameDesignerURL": "https://example.org/d",
    "openTypeNameManufacturer": "Maker",
    "openTypeNameLicense": "OFL",
    "openTypeNameVersion": "Version 2.007",
    "openTypeNameUniqueID": "Rich-Bold-2.007",
    "openTypeNamePreferredFamilyName": "Rich Family",
    "openTypeNamePreferredSubfamilyName": "Bold",
    "openTypeNameSampleText": "Hamburgefonstiv",
    "openTypeNameWWSFamilyName": "Rich WWS",
    "openTypeNameRecords": [
        {"nameID": 9, "platformID": 3, "encodingID": 1, "languageID": 0x409, "string": "Designer"}
    ],
    "openTypeGaspRangeRecords": [{"rangeMaxPPEM": 8, "rangeGaspBehavior": [0, 1]}],
    "openTypeOS2WeightClass": 700,
    "openTypeOS2WidthClass": 5,
    "openTypeOS2Selection": [7, 8],
    "openTypeOS2VendorID": "GSMT",
    "openTypeOS2Panose": [2, 11, 6, 3, 3, 8, 4, 2, 2, 4],
    "openTypeOS2FamilyClass": [8, 1],
    "openTypeOS2UnicodeRanges": [0, 1, 2],
    "openTypeOS2CodePageRanges": [0, 1],
    "openTypeOS2TypoAscender": 1600,
    "openTypeOS2TypoDescender": -448,
    "openTypeOS2TypoLineGap": 200,
    "openTypeOS2WinAscent": 1900,
    "openTypeOS2WinDescent": 500,
    "openTypeOS2Type": [2],
    "openTypeOS2SubscriptXSize": 1300,
    "openTypeOS2SubscriptYSize": 1200,
    "openTypeOS2SubscriptXOffset": 0,
    "openTypeOS2SubscriptYOffset": 150,
    "openTypeOS2SuperscriptXSize": 1300,
    "openTypeOS2SuperscriptYSize": 1200,
    "openTypeOS2SuperscriptXOffset": 0,
    "openTypeOS2SuperscriptYOffset": 700,
    "openTypeOS2StrikeoutSize": 100,
    "openTypeOS2StrikeoutPosition": 600,
    "openTypeVheaVertTypoAscender": 1024,
    "openTypeVheaVertTypoDescender": -1024,
    "openTypeVheaVertTypoLineGap": 0,
    "postscriptFontName": "Rich-Bold",
    "postscriptFullName": "Rich Bold",
    "postscriptWeightName": "Bold",
    "postscriptUniqueID": 4000000,
    "postscriptSlantAngle": -12.5,
    "postscriptUnderlineThickness": 100,
    "postscriptUnderlinePosition": -150,
    "postscriptIsFixedPitch": False,
    "postscriptBlueValues": [-20, 0, 1000, 1020],
    "postscriptOtherBlues": [-470, -448],
    "postscriptFamilyBlues": [-20, 0],
    "postscriptFamilyOtherBlues": [-470, -448],
    "postscriptStemSnapH": [180, 190],
    "postscriptStemSnapV": [200, 210],
    "postscriptBlueFuzz": 1,
    "postscriptBlueShift": 7,
    "postscriptBlueScale": 0.039625,
    "postscriptForceBold": True,
    "postscriptDefaultWidthX": 500,
    "postscriptNominalWidthX": 600,
    "postscriptWindowsCharacterSet": 1,
    "postscriptDefaultCharacter": "space",
    "macintoshFONDName": "Rich",
    "woffMajorVersion": 1,
    "woffMinorVersion": 2,
    "woffMetadataVendor": {"name": "V", "url": "https://example.org"},
    "woffMetadataUniqueID": {"id": "org.example.rich"},
}


def build_rich_ufo() -> ufoLib2.Font:
    default = ufo.Layer("foreground", color="0,0.5,1,1", lib={"com.example.layer": "fg"}, default=True)
    font = ufoLib2.Font(layers=ufo.LayerSet.from_iterable([default]))
    for attr, value in INFO.items():
        setattr(font.info, attr, value)

    a = font.newGlyph("a")
    a.unicodes = [0x61, 0x251]
    a.width, a.height = 1100, 2048
    draw(
        a,
        [
            ((0, 0), "line", False, "start", "p0"),
            ((500, 0), "line", False, None, "p1"),
            ((700, 0), None, False, None, "h1"),
            ((700, 300), None, False, "tail", None),
            ((500, 300), "curve", True, None, "p2"),
            ((300, 500), None, False, None, None),
            ((0, 300), "qcurve", False, None, "p3"),
        ],
        identifier="c0",
    )
    draw(a, [((100.5, 800.25), "move", False, None, "q0"), ((200, 900), "line", False, None, None)])
    # a closed contour whose point list starts with the off-curve points of its last segment
    draw(
        a,
        [
            ((800, 100), None, False, None, "s0"),
            ((900, 100), None, False, None, None),
            ((900, 200), "curve", True, None, "s2"),
            ((800, 300), "line", False, None, None),
        ],
        identifier="c2",
    )
    a.appendAnchor({"name": "top", "x": 550, "y": 1400, "color": "0,0,1,1", "identifier": "a0"})
    a.appendAnchor({"name": "_bottom", "x": 550, "y": 0})
    a.appendGuideline({"y": 250, "name": "bar", "color": "1,0,0,1", "identifier": "g0"})
    a.appendGuideline({"x": 120})
    a.appendGuideline({"x": 10, "y": 20, "angle": 45})
    a.image = ufo.Image("sketch.png", Transform(2, 0, 0, 2, 10, 20), "1,0,0,0.5")
    a.note = "needs work"
    a.lib["com.example.flag"] = True
    a.lib["public.markColor"] = "1,0,0,1"
    a.lib["public.objectLibs"] = {"p1": {"com.example.pointFlag": 1}, "g0": {"com.example.locked": True}}

    o = font.newGlyph("o")
    o.unicodes = [0x6F]
    o.width = 1000
    draw(o, [((x, y), None, False, None, None) for x, y in [(100, 500), (500, 900), (900, 500), (500, 100)]])
    o.lib["public.markColor"] = "0,1,0,0.5"

    aacute = font.newGlyph("aacute")
    aacute.unicodes = [0xE1]
    aacute.width = 1100
    aacute.components.append(ufo.Component("a", identifier="k0"))
    aacute.components.append(ufo.Component("o", Transform(0.5, 0, 0, 0.5, 300, 1200)))
    font.newGlyph("space").width = 500
    font.newGlyph("a.alt").width = 1100

    background = font.newLayer("public.background", color="1,0.75,0,0.7")
    background.lib["com.example.background"] = [1, 2]
    sketch = background.newGlyph("a")
    sketch.width = 1100
    draw(
        sketch,
        [
            ((10, 10), "line", False, None, "b0"),
            ((20, 20), "line", False, None, None),
            ((5, 30), "line", False, None, None),
        ],
    )
    sketch.appendAnchor({"name": "top", "x": 500, "y": 1300})
    sketch.lib["com.example.bg"] = "kept"
    only_here = font.newLayer("sketches").newGlyph("b")  # a glyph the default layer does not have
    only_here.width = 600
    draw(only_here, [((0, 0), "move", False, None, None)])

    font.glyphOrder = ["space", "a", "aacute", "o", "a.alt", "notdrawn"]
    font.kerning.update({("a", "o"): -40, ("public.kern1.round", "a"): 12.5})
    font.groups.update({"public.kern1.round": ["o"], "vowels": ["a", "o"]})
    font.features.text = "languagesystem DFLT dflt;\nfeature liga { sub a o by aacute; } liga;\n"
    font.lib["com.example.setting"] = {"depth": 3, "names": ["x", "y"]}
    font.lib["public.skipExportGlyphs"] = ["a.alt"]
    font.lib["public.postscriptNames"] = {"a.alt": "uni0061.alt"}
    font.images["sketch.png"] = tiny_png()
    font.images["other.png"] = tiny_png(200)
    font.data["com.example/notes.txt"] = b"hello"
    font.data["com.example/deep/blob.bin"] = bytes(range(256))
    return font


@pytest.fixture
def rich_ufo(tmp_path):
    path = tmp_path / "Rich.ufo"
    build_rich_ufo().save(path)
    return path


def glyph_fields(glyph: ufo.Glyph) -> dict:
    """Everything a .glif says, as ufoLib2 reads it, in plain values."""
    image = glyph.image
    return {
        "unicodes": list(glyph.unicodes),
        "width": glyph.width,
        "height": glyph.height,
        "note": glyph.note,
        "lib": dict(glyph.lib),
        "image": (image.fileName, tuple(image.transformation), image.color),
        "anchors": [(a.name, a.x, a.y, a.color, a.identifier) for a in glyph.anchors],
        "guidelines": [(g.x, g.y, g.angle, g.name, g.color, g.identifier) for g in glyph.guidelines],
        "components": [(c.baseGlyph, tuple(c.transformation), c.identifier) for c in glyph.components],
        "contours": [
            (c.identifier, [(p.x, p.y, p.segmentType, p.smooth, p.name, p.identifier) for p in c])
            for c in glyph.contours
        ],
    }


def ufo_fields(path) -> dict:
    """A UFO as ufoLib2 sees it, section by section: {section: plain data}."""
    font = ufoLib2.Font.open(path)
    out = {f"info.{attr}": getattr(font.info, attr) for attr in sorted(fontInfoAttributesVersion3)}
    out["info.guidelines"] = [dict(g) for g in font.info.guidelines or []]
    out["lib"] = dict(font.lib)
    out["groups"] = dict(font.groups)
    out["kerning"] = dict(font.kerning)
    out["features"] = font.features.text
    out["images"] = {name: bytes(font.images[name]) for name in font.images}
    out["data"] = {name: bytes(font.data[name]) for name in font.data}
    out["layers"] = [
        (layer.name, layer.color, dict(layer.lib), layer is font.layers.defaultLayer) for layer in font.layers
    ]
    for layer in font.layers:
        for glyph in layer:
            out[f"{layer.name}/{glyph.name}"] = glyph_fields(glyph)
    return out


@pytest.fixture(name="ufo_fields")
def ufo_fields_fixture():
    return ufo_fields
