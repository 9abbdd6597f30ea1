"""Build OTF (CFF), TTF (glyf) and WOFF2 fonts from the model with fontTools' FontBuilder.

FontBuilder rather than ufo2ft: the model is not a UFO object, every step that matters for fidelity
(curve conversion with a stated error, overlap removal, orientation, rounding) is done here in one pass per
glyph where its error is known, and there is no UFO round trip or filter machinery to pay for (the bench
compares against fontmake, which is ufo2ft). WOFF2 wraps the TrueType build (its glyf transform compresses
best); brotli comes with ``fonttools[woff]``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from fontTools.fontBuilder import FontBuilder
from fontTools.misc.roundTools import otRound
from fontTools.pens.boundsPen import BoundsPen
from fontTools.pens.t2CharStringPen import T2CharStringPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont

from core.errors import GlyphsmithError
from core.io.atomic_file import atomic_path
from core.io.export import names, tables
from core.io.export.features import compile_features
from core.io.export.outlines import ROUNDING_ERROR, ModelGlyphSet, Outline, glyph_outline
from core.model import Contour, Font, Glyph, Node, Segment
from core.model.pens import CUBIC_MAX_ERROR

FORMATS = ("otf", "ttf", "woff2")
# Font lib key listing glyphs the binary font leaves out (UFO 3 public lib key, as ufo2ft honours it).
SKIP_EXPORT_KEY = "public.skipExportGlyphs"
# Default cu2qu error for TrueType outlines, in font units per 1000 units per em.
DEFAULT_MAX_ERROR = 1.0


@dataclass(slots=True)
class BuildReport:
    """What a build wrote and how far its outlines may lie from the model's, in font units.

    ``max_error`` is the curve-approximation bound (conics and rational cubics to cubics, and for TrueType
    cubics to quadratics), ``rounding_error`` the bound from integer coordinates.
    """

    path: Path | None
    format: str
    glyph_count: int
    max_error: float
    rounding_error: float
    warnings: list[str] = field(default_factory=list)

    @property
    def error_bound(self) -> float:
        """Largest distance of any exported outline point from the model outline."""
        return self.max_error + self.rounding_error


def format_for(path: str | os.PathLike) -> str:
    ext = Path(path).suffix.lower().lstrip(".")
    if ext not in FORMATS:
        raise GlyphsmithError(f"{path}: unknown font format {ext!r} (use .otf, .ttf or .woff2)")
    return ext


def _rect(x0: float, y0: float, x1: float, y1: float) -> Contour:
    nodes = [Node(x0, y0), Node(x1, y0), Node(x1, y1), Node(x0, y1)]
    return Contour(nodes, [Segment() for _ in nodes])


def notdef_glyph(m: tables.Metrics) -> Glyph:
    """The conventional empty box: an outer rectangle with a counter, half an em wide."""
    u = m.units_per_em / 1000
    outer = _rect(50 * u, 0, 450 * u, m.ascender)
    inner = _rect(100 * u, 50 * u, 400 * u, m.ascender - 50 * u).reversed()
    return Glyph(".notdef", width=round(500 * u), contours=[outer, inner])


def with_required_glyphs(font: Font, m: tables.Metrics, warn) -> tuple[dict[str, Glyph], list[str]]:
    """The font's glyphs with ``.notdef`` first and a ``space`` for U+0020, generated when missing."""
    glyphs = dict(font.glyphs)
    order = [g.name for g in font.ordered_glyphs()]
    if ".notdef" not in glyphs:
        warn("glyph '.notdef' missing; generated")
        glyphs[".notdef"] = notdef_glyph(m)
    order = [".notdef"] + [n for n in order if n != ".notdef"]
    if not any(0x20 in g.unicodes for g in glyphs.values()):
        if "space" in glyphs:
            warn("glyph 'space' has no code point; mapped to U+0020")
            space = glyphs["space"].copy()
            space.unicodes.append(0x20)
        else:
            warn("glyph 'space' missing; generated")
            space = Glyph("space", unicodes=[0x20], width=round(m.units_per_em / 4))
            order.append("space")
        glyphs["space"] = space
    return glyphs, order


def skipped_glyphs(font: Font, glyphs: Mapping[str, Glyph]) -> set[str]:
    """The glyphs that ``public.skipExportGlyphs`` keeps out of the binary font (never ``.notdef``)."""
    listed = font.lib.get(SKIP_EXPORT_KEY, [])
    if not isinstance(listed, list | tuple):
        return set()
    return {name for name in listed if name in glyphs and name != ".notdef"}


def valid_components(glyphs: Mapping[str, Glyph], warn) -> dict[str, Glyph]:
    """The glyphs with components naming missing glyphs, or closing a reference cycle, removed.

    ``warn(glyph_name, message)`` hears of each one removed.
    """
    out = dict(glyphs)
    state: dict[str, int] = {}  # 1 = on the current path, 2 = done

    def visit(name: str) -> None:
        state[name] = 1
        glyph = out[name]
        keep = []
        for comp in glyph.components:
            if comp.base not in out:
                warn(name, f"component {comp.base!r} does not exist; dropped")
            elif state.get(comp.base) == 1:
                warn(name, f"component {comp.base!r} refers back to {name!r}; dropped")
            else:
                if comp.base not in state:
                    visit(comp.base)
                keep.append(comp)
        if len(keep) != len(glyph.components):
            glyph = glyph.copy()
            glyph.components = keep
            out[name] = glyph
        state[name] = 2

    for name in list(out):
        if name not in state:
            visit(name)
    return out


def character_map(glyphs: Mapping[str, Glyph], order: list[str], warn) -> dict[int, str]:
    """Code point -> glyph name; a code point claimed twice goes to the first glyph in glyph order."""
    cmap: dict[int, str] = {}
    for name in order:
        for u in glyphs[name].unicodes:
            if not 0 <= u <= 0x10FFFF or 0xD800 <= u <= 0xDFFF:
                warn(f"glyph {name!r}: U+{u:04X} is not a Unicode scalar value; not mapped")
            elif u in cmap:
                warn(f"glyphs {cmap[u]!r} and {name!r} both claim U+{u:04X}; mapped to {cmap[u]!r}")
            else:
                cmap[u] = name
    return cmap


def _advance(glyph: Glyph, warn) -> int:
    width = glyph.width
    if not isinstance(width, int | float) or width != width or width < 0 or width > 65535:
        warn(f"glyph {glyph.name!r}: advance width {width!r} out of range; using 0")
        return 0
    return otRound(width)


def _rounded(outline: Outline) -> Outline:
    def point(p):
        return (otRound(p[0]), otRound(p[1]))

    contours = [[(op, tuple(point(p) for p in args)) for op, args in ops] for ops in outline.contours]
    components = [(b, (*t[:4], otRound(t[4]), otRound(t[5]))) for b, t in outline.components]
    return Outline(contours, components)


def _check_range(name: str, outline: Outline) -> None:
    """Fail clearly when a glyph reaches beyond what the tables can store (signed 16-bit font units)."""
    for ops in outline.contours:
        for _, args in ops:
            for x, y in args:
                if not (-32768 <= x <= 32767 and -32768 <= y <= 32767):
                    raise GlyphsmithError(
                        f"glyph {name!r}: point ({x}, {y}) is beyond the +-32767 font units a font can store"
                    )


def _setup_glyf(fb: FontBuilder, outlines: dict[str, Outline]) -> dict[str, tuple]:
    """The glyf table (TTGlyphPen); returns each glyph's bounds (composites included)."""
    glyf = {}
    for name, outline in outlines.items():
        pen = TTGlyphPen(outlines)
        outline.draw(pen)
        glyf[name] = pen.glyph()
    fb.setupGlyf(glyf)
    return {
        n: (g.xMin, g.yMin, g.xMax, g.yMax) for n, g in fb.font["glyf"].glyphs.items() if hasattr(g, "xMin")
    }


def _setup_cff(fb, outlines, advances, ps_name, top, private) -> dict[str, tuple]:
    """The CFF table (T2CharStringPen, no subroutines); returns each glyph's exact bounds."""
    charstrings, bounds = {}, {}
    for name, outline in outlines.items():
        pen = T2CharStringPen(advances[name], None)
        outline.draw(pen)
        charstrings[name] = pen.getCharString()
        bounds_pen = BoundsPen(None)
        outline.draw(bounds_pen)
        if bounds_pen.bounds is not None:
            bounds[name] = bounds_pen.bounds
    fb.setupCFF(ps_name, top, charstrings, private)
    return bounds


def _set_cff_extents(fb: FontBuilder, bounds: dict[str, tuple], advances: dict[str, int]) -> None:
    """head, CFF FontBBox and hhea extents from the bounds already measured, so that saving does not run
    every charstring again to find them (fontTools' recalcBBoxes does, twice)."""
    font = fb.font
    font.recalcBBoxes = False
    boxes = list(bounds.values()) or [(0, 0, 0, 0)]
    box = [otRound(v) for v in (min(b[0] for b in boxes), min(b[1] for b in boxes))] + [
        otRound(v) for v in (max(b[2] for b in boxes), max(b[3] for b in boxes))
    ]
    font["head"].xMin, font["head"].yMin, font["head"].xMax, font["head"].yMax = box
    font["CFF "].cff.topDictIndex[0].FontBBox = box
    hhea = font["hhea"]
    hhea.advanceWidthMax = max(advances.values())
    inked = [(advances[n], otRound(b[0]), otRound(b[2])) for n, b in bounds.items()] or [(0, 0, 0)]
    hhea.minLeftSideBearing = min(x0 for _, x0, _ in inked)
    hhea.minRightSideBearing = min(adv - x1 for adv, _, x1 in inked)
    hhea.xMaxExtent = max(x1 for _, _, x1 in inked)


def build_font(
    font: Font,
    path: str | os.PathLike,
    format: str | None = None,
    keep_overlaps: bool = False,
    max_error: float | None = None,
    include_dir: str | os.PathLike | None = None,
) -> BuildReport:
    """Write ``font`` as an OTF, TTF or WOFF2 at ``path`` (format from the extension unless given).

    See ``compile_font`` for the options. The file is written to a temp sibling and moved into place, so
    a failed build leaves no file behind (and an older file at ``path`` untouched).
    """
    fmt = (format or format_for(path)).lower()
    if not Path(path).parent.is_dir():
        raise GlyphsmithError(f"{path}: the folder does not exist")
    tt_font, report = compile_font(
        font, fmt, keep_overlaps=keep_overlaps, max_error=max_error, include_dir=include_dir
    )
    with atomic_path(path) as tmp:
        tt_font.save(tmp)
    report.path = Path(path)
    return report


def compile_font(
    font: Font,
    format: str = "otf",
    keep_overlaps: bool = False,
    max_error: float | None = None,
    include_dir: str | os.PathLike | None = None,
) -> tuple[TTFont, BuildReport]:
    """The font as a fontTools TTFont in memory (``format`` otf, ttf or woff2) and its build report.

    ``max_error`` bounds the cubic-to-quadratic conversion of TrueType outlines (fontTools cu2qu) in font
    units; default ``DEFAULT_MAX_ERROR`` per 1000 em, scaled to the font's units per em. Conics and rational
    cubics reach the pens as cubics within ``CUBIC_MAX_ERROR`` (core.model.pens). Rounding to integer
    coordinates adds at most sqrt(2)/2; the report's ``error_bound`` is the sum. ``include_dir`` is where
    relative ``include()`` paths of the features resolve (``core.io.features_folder`` of the source).
    Problems in the data (degenerate contours, duplicate code points, missing info) become warnings naming
    the glyph. Only the default layer (``font.glyphs``) is built; glyphs listed in the font lib's
    ``public.skipExportGlyphs`` are left out, drawn into the glyphs that use them as components.
    """
    fmt = format.lower()
    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {FORMATS}, not {format!r}")
    warnings: list[str] = []
    warn = warnings.append
    m = tables.checked_metrics(font.info, warn)
    if max_error is None:
        max_error = DEFAULT_MAX_ERROR * m.units_per_em / 1000
    elif not max_error > 0:
        raise ValueError(f"max_error must be positive, not {max_error!r}")
    truetype = fmt != "otf"
    family = tables.family_name(font.info, warn)

    glyphs, order = with_required_glyphs(font, m, warn)
    glyphs = valid_components(glyphs, lambda name, message: warn(f"glyph {name!r}: {message}"))
    skipped = skipped_glyphs(font, glyphs)
    order = [name for name in order if name not in skipped]
    cmap = character_map(glyphs, order, warn)

    fb = FontBuilder(m.units_per_em, isTTF=truetype)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap(cmap)
    advances = {name: _advance(glyphs[name], warn) for name in order}
    glyph_set = ModelGlyphSet(glyphs)  # skipped glyphs too: components based on them are drawn in
    options = {
        "truetype": truetype,
        "max_error": max_error,
        "keep_overlaps": keep_overlaps,
        "warn": warn,
        "decompose": skipped,
    }
    outlines = {name: _rounded(glyph_outline(glyphs[name], glyph_set, **options)) for name in order}
    for name, outline in outlines.items():
        _check_range(name, outline)
    if truetype:
        bounds = _setup_glyf(fb, outlines)
    else:
        ps_name = tables.postscript_name(font.info, family)
        top = tables.cff_top_dict(font.info, family, m)
        bounds = _setup_cff(fb, outlines, advances, ps_name, top, tables.cff_private_dict(font.info))
    fb.setupHorizontalMetrics({n: (advances[n], otRound(bounds[n][0]) if n in bounds else 0) for n in order})
    fb.setupHorizontalHeader(**tables.hhea_values(font.info, m))
    if not truetype:
        _set_cff_extents(fb, bounds, advances)
    fb.setupNameTable(tables.name_strings(font.info, family))
    y_min = min((b[1] for b in bounds.values()), default=0)
    y_max = max((b[3] for b in bounds.values()), default=0)
    fb.setupOS2(**tables.os2_values(font.info, family, m, y_min, y_max))
    fb.setupPost(keepGlyphNames=truetype, **tables.post_values(font.info, m))
    fb.updateHead(fontRevision=tables.font_revision(font.info), macStyle=tables.mac_style(font.info, family))
    compile_features(fb.font, font.features, font.kerning, font.groups, warn, include_dir)
    tt_font = fb.font
    renames = names.production_names(glyphs, order, font.lib, warn)
    if renames:
        tt_font = names.renamed(tt_font, renames)
    if fmt == "woff2":
        tt_font.flavor = "woff2"
    approximation = CUBIC_MAX_ERROR + (max_error if truetype else 0.0)
    return tt_font, BuildReport(None, fmt, len(order), approximation, ROUNDING_ERROR, warnings)
