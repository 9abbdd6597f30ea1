"""Fonts and validators shared by the export tests.

``validate_font`` is the acceptance gate of every font a test builds: the OpenType Sanitizer (the
opentype-sanitizer wheel's ots-sanitize) accepts it, FreeType loads it and renders every glyph, and every
glyph with an outline puts ink on the bitmap.
"""

import ctypes
import io
from types import SimpleNamespace

import freetype
import ots
import pytest
from fontTools.ttLib import TTFont

from core.model import Component, Contour, Font, FontInfo, Glyph, Node, Segment, SegmentKind


def rect(x0, y0, x1, y1) -> Contour:
    """A counter-clockwise rectangle (PostScript outer direction)."""
    nodes = [Node(x0, y0), Node(x1, y0), Node(x1, y1), Node(x0, y1)]
    return Contour(nodes, [Segment() for _ in nodes])


def bowl(cx, cy, rx, ry) -> Contour:
    """A counter-clockwise ellipse from four cubic quarter arcs (kappa 0.5523)."""
    k = 0.5523
    pts = [(cx + rx, cy), (cx, cy + ry), (cx - rx, cy), (cx, cy - ry)]
    handles = [
        [(cx + rx, cy + k * ry), (cx + k * rx, cy + ry)],
        [(cx - k * rx, cy + ry), (cx - rx, cy + k * ry)],
        [(cx - rx, cy - k * ry), (cx - k * rx, cy - ry)],
        [(cx + k * rx, cy - ry), (cx + rx, cy - k * ry)],
    ]
    return Contour([Node(*p) for p in pts], [Segment(SegmentKind.CUBIC, h) for h in handles])


def small_font() -> Font:
    """Lines, cubics, a quadratic spline, a counter, overlapping contours, components, kerning, features."""
    font = Font(FontInfo(family_name="Test Sans", style_name="Regular"))
    font.add_glyph(
        Glyph("H", [0x48], 600, [rect(50, 0, 130, 700), rect(470, 0, 550, 700), rect(100, 320, 500, 400)])
    )
    font.add_glyph(Glyph("O", [0x4F], 700, [bowl(350, 350, 300, 360), bowl(350, 350, 200, 270).reversed()]))
    tri = Contour(
        [Node(40, 0), Node(560, 0), Node(300, 700)],
        [Segment(), Segment(SegmentKind.QUADRATIC, [(520, 300), (400, 650)]), Segment()],
    )
    font.add_glyph(Glyph("A", [0x41], 600, [tri]))
    font.add_glyph(Glyph("V", [0x56], 600, [rect(0, 0, 600, 700)]))
    font.add_glyph(Glyph("acute", [0xB4], 300, [rect(100, 750, 200, 850)]))
    font.add_glyph(
        Glyph("Aacute", [0xC1], 600, components=[Component("A"), Component("acute", (1, 0, 0, 1, 150, 0))])
    )
    font.add_glyph(Glyph("f", [0x66], 300, [rect(50, 0, 250, 700)]))
    font.add_glyph(Glyph("i", [0x69], 300, [rect(100, 0, 200, 500)]))
    font.add_glyph(Glyph("f_i", [], 600, [rect(50, 0, 550, 700)]))
    font.groups = {"public.kern1.A": ["A", "Aacute"], "public.kern2.V": ["V"]}
    font.kerning = {("public.kern1.A", "public.kern2.V"): -80, ("A", "V"): -120}
    font.features = "feature liga {\n    sub f i by f_i;\n} liga;\n"
    return font


@pytest.fixture
def font():
    return small_font()


def _sfnt_bytes(path) -> bytes:
    """The font as an sfnt (WOFF2 decompressed), for FreeType builds without brotli."""
    tt = TTFont(path)
    tt.flavor = None
    buf = io.BytesIO()
    tt.save(buf)
    return buf.getvalue()


def _ink(bitmap) -> bool:
    """Whether a rendered FreeType bitmap has any non-zero pixel (read in one piece through ctypes)."""
    size = bitmap.rows * abs(bitmap.pitch)
    return size > 0 and any(ctypes.string_at(bitmap._FT_Bitmap.buffer, size))


def validate(path) -> TTFont:
    """Assert OTS accepts the font and FreeType renders every glyph, putting ink on the bitmap of each glyph
    with contours; return the font opened by fontTools."""
    result = ots.sanitize(str(path), "/dev/null", capture_output=True)
    assert result.returncode == 0, result.stderr.decode() + result.stdout.decode()
    tt = TTFont(path)
    face = freetype.Face(io.BytesIO(_sfnt_bytes(path)))
    face.set_pixel_sizes(0, 64)
    order = tt.getGlyphOrder()
    assert face.num_glyphs == len(order)
    for gid, name in enumerate(order):
        face.load_glyph(gid, freetype.FT_LOAD_NO_HINTING)
        has_outline = face.glyph.outline.n_contours > 0
        face.glyph.render(freetype.FT_RENDER_MODE_NORMAL)
        assert _ink(face.glyph.bitmap) or not has_outline, f"glyph {name!r} rendered no ink"
    return tt


@pytest.fixture
def validate_font():
    return validate


@pytest.fixture
def shapes():
    """The contour builders, for tests that make their own glyphs."""
    return SimpleNamespace(rect=rect, bowl=bowl)
