"""Fonts for the I/O tests: a UFO that uses every part of the format Glyphsmith promises to keep (written by
ufoLib2 directly), and the real fonts of the round-trip tests (Debian fonts-dejavu-core, fonts-texgyre)."""

import struct
import zlib
from pathlib import Path

import pytest
import ufoLib2
import ufoLib2.objects as ufo
from fontTools.misc.transform import Transform


def tiny_png() -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(b"\0\0"))
        + chunk(b"IEND", b"")
    )


@pytest.fixture
def rich_ufo(tmp_path):
    font = ufoLib2.Font()
    info = font.info
    info.familyName, info.styleName, info.unitsPerEm = "Rich", "Bold", 2048
    info.ascender, info.descender, info.xHeight, info.capHeight = 1600, -448, 1000, 1400
    info.copyright = "nobody"
    info.openTypeOS2WeightClass = 700
    info.openTypeOS2Panose = [2, 11, 6, 3, 3, 8, 4, 2, 2, 4]
    info.guidelines = [{"x": 10, "name": "stem"}, {"x": 0, "y": 5, "angle": 30}]
    info.openTypeNameRecords = [
        {"nameID": 9, "platformID": 3, "encodingID": 1, "languageID": 0x409, "string": "Designer"}
    ]
    info.openTypeGaspRangeRecords = [{"rangeMaxPPEM": 8, "rangeGaspBehavior": [0, 1]}]
    info.woffMetadataVendor = {"name": "V", "url": "https://example.org"}

    a = font.newGlyph("a")
    a.unicodes = [0x61]
    a.width = 1100
    pen = a.getPointPen()
    pen.beginPath()
    for pt, kind, smooth in [
        ((0, 0), "line", False),
        ((500, 0), "line", False),
        ((700, 0), None, False),
        ((700, 300), None, False),
        ((500, 300), "curve", True),
        ((300, 500), None, False),
        ((0, 300), "qcurve", False),
    ]:
        pen.addPoint(pt, kind, smooth)
    pen.endPath()
    pen.beginPath()
    pen.addPoint((100.5, 800.25), "move")
    pen.addPoint((200, 900), "line")
    pen.endPath()
    a.appendAnchor({"name": "top", "x": 550, "y": 1400, "color": "0,0,1,1"})
    a.appendGuideline({"y": 250, "name": "bar", "color": "1,0,0,1"})
    a.image = ufo.Image("sketch.png", Transform(2, 0, 0, 2, 10, 20), "1,0,0,0.5")
    a.note = "needs work"
    a.lib["com.example.flag"] = True

    o = font.newGlyph("o")
    o.unicodes = [0x6F]
    o.width = 1000
    pen = o.getPointPen()
    pen.beginPath()
    for pt in [(100, 500), (500, 900), (900, 500), (500, 100)]:
        pen.addPoint(pt, None)
    pen.endPath()

    aacute = font.newGlyph("aacute")
    aacute.width = 1100
    aacute.components.append(ufo.Component("a"))
    aacute.components.append(ufo.Component("o", Transform(0.5, 0, 0, 0.5, 300, 1200)))
    font.newGlyph("space").width = 500

    font.glyphOrder = ["space", "a", "aacute", "o"]
    font.kerning.update({("a", "o"): -40, ("public.kern1.round", "a"): 12.5})
    font.groups.update({"public.kern1.round": ["o"], "vowels": ["a", "o"]})
    font.features.text = "feature liga { sub a o by aacute; } liga;\n"
    font.lib["com.example.setting"] = {"depth": 3, "names": ["x", "y"]}
    font.images["sketch.png"] = tiny_png()
    font.data["com.example/notes.txt"] = b"hello"
    path = tmp_path / "Rich.ufo"
    font.save(path)
    return path


DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
TEXGYRE_DIRS = [
    Path("/usr/share/texmf/fonts/opentype/public/tex-gyre"),
    Path("/usr/share/fonts/opentype/texgyre"),
]


@pytest.fixture(scope="session")
def dejavu() -> Path:
    if not DEJAVU.exists():
        pytest.skip(f"{DEJAVU} missing (Debian package fonts-dejavu-core)")
    return DEJAVU


@pytest.fixture(scope="session")
def texgyre_cff() -> Path:
    for folder in TEXGYRE_DIRS:
        if (folder / "texgyreheros-regular.otf").exists():
            return folder / "texgyreheros-regular.otf"
    pytest.skip("texgyreheros-regular.otf missing (Debian package fonts-texgyre)")


@pytest.fixture(scope="session")
def dejavu_import(dejavu):
    """DejaVu Sans imported once for the session, with the import's warnings; tests that change the font
    work on a copy."""
    from core.io.binary import import_font

    warnings: list[str] = []
    return import_font(dejavu, warnings), warnings


@pytest.fixture(scope="session")
def dejavu_font(dejavu_import):
    return dejavu_import[0]


@pytest.fixture(scope="session")
def heros_font(texgyre_cff):
    from core.io.binary import import_font

    return import_font(texgyre_cff, [])
