"""Import of binary fonts (OpenType CFF/CFF2 and TrueType, bare or in WOFF/WOFF2) into the model, for editing.

Names, metrics and PostScript hints come from name/head/hhea/OS/2/post/CFF into FontInfo (the UFO
attributes ufo2ft would write them back from); cmap gives unicodes, hmtx/vmtx the advances, outlines come
through the model's pens (TrueType quadratics stay quadratics, composite glyphs stay components). Kerning
is read as shapers do: the GPOS 'kern' feature's pair adjustments when there is one, else the legacy 'kern'
table. What is not imported (other layout features, hinting programs) is reported as a warning.
"""

from __future__ import annotations

import os
import re
from collections import defaultdict
from pathlib import Path
from typing import Any

from fontTools.pens.boundsPen import ControlBoundsPen
from fontTools.ttLib import TTFont, TTLibError

from core.errors import GlyphsmithError, deliver_warnings, one_line
from core.model import Font, FontInfo, Glyph
from core.model.pens import ModelPen

# name ID -> fontinfo attribute (1, 2, 16, 17 become FontInfo's family and style names)
NAME_ATTRIBUTES = {
    0: "copyright",
    3: "openTypeNameUniqueID",
    5: "openTypeNameVersion",
    6: "postscriptFontName",
    7: "trademark",
    8: "openTypeNameManufacturer",
    9: "openTypeNameDesigner",
    10: "openTypeNameDescription",
    11: "openTypeNameManufacturerURL",
    12: "openTypeNameDesignerURL",
    13: "openTypeNameLicense",
    14: "openTypeNameLicenseURL",
    18: "openTypeNameCompatibleFullName",
    19: "openTypeNameSampleText",
    21: "openTypeNameWWSFamilyName",
    22: "openTypeNameWWSSubfamilyName",
}

# CFF Private dict entry -> fontinfo attribute
PRIVATE_ATTRIBUTES = {
    "BlueValues": "postscriptBlueValues",
    "OtherBlues": "postscriptOtherBlues",
    "FamilyBlues": "postscriptFamilyBlues",
    "FamilyOtherBlues": "postscriptFamilyOtherBlues",
    "StemSnapH": "postscriptStemSnapH",
    "StemSnapV": "postscriptStemSnapV",
    "BlueFuzz": "postscriptBlueFuzz",
    "BlueShift": "postscriptBlueShift",
    "BlueScale": "postscriptBlueScale",
}

STYLE_MAP_STYLES = {"regular", "italic", "bold", "bold italic"}
# fsSelection bits a UFO may state; bits 0, 5 and 6 follow from styleMapStyleName.
OS2_SELECTION_BITS = (1, 2, 3, 4, 7, 8, 9)

REQUIRED_TABLES = ("head", "hhea", "hmtx", "maxp", "name", "post", "cmap")

# Tables whose content the model has no place for; their presence is reported.
NOT_IMPORTED = {
    "GSUB": "glyph substitutions (GSUB)",
    "fpgm": "TrueType hinting programs",
    "MATH": "the MATH table",
    "fvar": "variation axes (only the default instance is imported)",
}


def import_font(path: str | os.PathLike, warnings: list[str] | None = None) -> Font:
    """Read an OTF or TTF file into the model. Raises GlyphsmithError naming the file for unreadable input.

    What could not be imported is appended to ``warnings`` when given, else issued as GlyphsmithWarning.
    """
    path = Path(path)
    if not path.is_file():
        raise GlyphsmithError(f"{path}: no such file" if not path.exists() else f"{path}: not a file")
    try:
        tt = TTFont(path, lazy=True)
    except (TTLibError, OSError, ValueError, AssertionError) as exc:
        raise GlyphsmithError(f"{path}: not an OpenType or TrueType font: {one_line(exc)}") from exc
    messages: list[str] = []
    with tt:
        _decompile_all(tt, path)
        missing = [tag for tag in REQUIRED_TABLES if tag not in tt]
        if missing:
            raise GlyphsmithError(f"{path}: not a complete font: no {', '.join(map(repr, missing))} table")
        if "glyf" not in tt and "CFF " not in tt and "CFF2" not in tt:
            raise GlyphsmithError(f"{path}: the font has no outlines (no glyf, CFF or CFF2 table)")
        font = Font(glyph_order=list(tt.getGlyphOrder()))
        _add_glyphs(tt, font, path)
        font.info = _info(tt)
        font.kerning = _kerning(tt, messages)
        messages += [f"not imported: {what}" for tag, what in NOT_IMPORTED.items() if tag in tt]
        other_gpos = _gpos_features(tt) - {"kern"}
        if other_gpos:
            messages.append(
                f"not imported: GPOS features other than kerning ({', '.join(sorted(other_gpos))})"
            )
    deliver_warnings([f"{path}: {m}" for m in messages], warnings)
    return font


def _decompile_all(tt: TTFont, path: Path) -> None:
    """Decode every table now, so that a corrupt one is reported by its tag."""
    for tag in tt.keys():  # noqa: SIM118 (TTFont is not iterable)
        try:
            tt[tag]
        except Exception as exc:  # fontTools' table decoders raise any exception type on corrupt data
            raise GlyphsmithError(f"{path}: corrupt {tag.strip()!r} table: {one_line(exc)}") from exc


def _info(tt: TTFont) -> FontInfo:
    name, head, hhea, post = tt["name"], tt["head"], tt["hhea"], tt["post"]
    os2 = tt.get("OS/2")
    info = FontInfo()
    family, style = name.getDebugName(1), name.getDebugName(2)
    info.family_name = name.getDebugName(16) or family or info.family_name
    info.style_name = name.getDebugName(17) or style or info.style_name
    info.version_major, info.version_minor = _version(name.getDebugName(5), head.fontRevision)
    info.units_per_em = head.unitsPerEm
    extra = info.extra
    for name_id, attr in NAME_ATTRIBUTES.items():
        value = name.getDebugName(name_id)
        if value:
            extra[attr] = value
    if family:
        extra["styleMapFamilyName"] = family
    if style and style.lower() in STYLE_MAP_STYLES:
        extra["styleMapStyleName"] = style.lower()
    extra["openTypeHheaAscender"], extra["openTypeHheaDescender"] = hhea.ascent, hhea.descent
    extra["openTypeHheaLineGap"] = hhea.lineGap
    extra["italicAngle"] = post.italicAngle
    extra["postscriptUnderlinePosition"] = post.underlinePosition
    extra["postscriptUnderlineThickness"] = post.underlineThickness
    extra["postscriptIsFixedPitch"] = bool(post.isFixedPitch)
    info.ascender, info.descender = hhea.ascent, hhea.descent
    if os2 is not None:
        _os2_info(os2, info)
    info.x_height = _height(tt, os2, "sxHeight", "x", info.x_height)
    info.cap_height = _height(tt, os2, "sCapHeight", "H", info.cap_height)
    if "gasp" in tt:
        extra["openTypeGaspRangeRecords"] = [
            {"rangeMaxPPEM": ppem, "rangeGaspBehavior": _bits(flags, range(4))}
            for ppem, flags in sorted(tt["gasp"].gaspRange.items())
        ]
    cff = tt["CFF "].cff if "CFF " in tt else None
    if cff is not None:
        private = cff[cff.fontNames[0]].Private
        for key, attr in PRIVATE_ATTRIBUTES.items():
            value = getattr(private, key, None)
            if value is not None:
                extra[attr] = value
        if getattr(private, "ForceBold", None) is not None:
            extra["postscriptForceBold"] = bool(private.ForceBold)
    return info


def _os2_info(os2: Any, info: FontInfo) -> None:
    extra = info.extra
    info.ascender, info.descender = os2.sTypoAscender, os2.sTypoDescender
    extra.update(
        openTypeOS2WeightClass=os2.usWeightClass,
        openTypeOS2WidthClass=os2.usWidthClass,
        openTypeOS2Type=_bits(os2.fsType, range(16)),
        openTypeOS2Selection=_bits(os2.fsSelection, OS2_SELECTION_BITS),
        openTypeOS2VendorID=os2.achVendID.strip("\0 ")[:4],
        openTypeOS2Panose=list(os2.panose.__dict__.values()),
        openTypeOS2FamilyClass=[os2.sFamilyClass >> 8, os2.sFamilyClass & 0xFF],
        openTypeOS2UnicodeRanges=sorted(os2.getUnicodeRanges()),
        openTypeOS2TypoAscender=os2.sTypoAscender,
        openTypeOS2TypoDescender=os2.sTypoDescender,
        openTypeOS2TypoLineGap=os2.sTypoLineGap,
        openTypeOS2WinAscent=os2.usWinAscent,
        openTypeOS2WinDescent=os2.usWinDescent,
        openTypeOS2SubscriptXSize=os2.ySubscriptXSize,
        openTypeOS2SubscriptYSize=os2.ySubscriptYSize,
        openTypeOS2SubscriptXOffset=os2.ySubscriptXOffset,
        openTypeOS2SubscriptYOffset=os2.ySubscriptYOffset,
        openTypeOS2SuperscriptXSize=os2.ySuperscriptXSize,
        openTypeOS2SuperscriptYSize=os2.ySuperscriptYSize,
        openTypeOS2SuperscriptXOffset=os2.ySuperscriptXOffset,
        openTypeOS2SuperscriptYOffset=os2.ySuperscriptYOffset,
        openTypeOS2StrikeoutSize=os2.yStrikeoutSize,
        openTypeOS2StrikeoutPosition=os2.yStrikeoutPosition,
    )
    if os2.version >= 1:
        ranges = (os2.ulCodePageRange1, os2.ulCodePageRange2)
        extra["openTypeOS2CodePageRanges"] = [b for b in range(64) if ranges[b // 32] >> (b % 32) & 1]
    if not 1 <= os2.usWidthClass <= 9:
        del extra["openTypeOS2WidthClass"]


def _height(tt: TTFont, os2: Any, field: str, glyph_char: str, default: float) -> float:
    """OS/2's x height or cap height when the table has it (version 2 on), else the top of x or H."""
    if os2 is not None and os2.version >= 2 and getattr(os2, field):
        return getattr(os2, field)
    glyph_name = tt.getBestCmap().get(ord(glyph_char))
    if glyph_name is None:
        return default
    pen = ControlBoundsPen(tt.getGlyphSet())
    tt.getGlyphSet()[glyph_name].draw(pen)
    return pen.bounds[3] if pen.bounds else default


def _bits(value: int, allowed: Any) -> list[int]:
    return [b for b in allowed if value >> b & 1]


def _version(name_version: str | None, font_revision: float) -> tuple[int, int]:
    """Major and minor version from the name table's "Version 2.37" (minor 370, as ufo2ft reads it back),
    else from head.fontRevision."""
    match = re.search(r"(\d+)\.(\d+)", name_version or "")
    if match:
        return int(match.group(1)), round(float("0." + match.group(2)) * 1000)
    return int(font_revision), round((font_revision % 1) * 1000)


def _add_glyphs(tt: TTFont, font: Font, path: Path) -> None:
    unicodes: dict[str, list[int]] = defaultdict(list)
    for code, glyph_name in sorted(tt.getBestCmap().items()):
        unicodes[glyph_name].append(code)
    glyph_set = tt.getGlyphSet()
    vmtx = tt["vmtx"].metrics if "vmtx" in tt else {}
    for glyph_name in font.glyph_order:
        pen = ModelPen()
        try:
            glyph_set[glyph_name].draw(pen)
        except Exception as exc:  # a corrupt glyf entry or charstring surfaces only when drawn
            raise GlyphsmithError(f"{path}: glyph {glyph_name!r} is corrupt: {one_line(exc)}") from exc
        font.glyphs[glyph_name] = Glyph(
            glyph_name,
            unicodes=unicodes.get(glyph_name, []),
            width=tt["hmtx"][glyph_name][0],
            contours=pen.contours,
            components=pen.components,
            height=vmtx[glyph_name][0] if glyph_name in vmtx else 0.0,
        )


def _kerning(tt: TTFont, messages: list[str]) -> dict[tuple[str, str], float]:
    """Glyph-pair kerning as a shaper applies it: GPOS 'kern' lookups if any (within a lookup the first
    subtable covering a pair wins; lookups add up), else the legacy 'kern' table's format 0 pairs."""
    lookups = _gpos_kern_lookups(tt)
    if lookups is None:
        if "kern" not in tt:
            return {}
        kerning: dict[tuple[str, str], float] = {}
        for table in tt["kern"].kernTables:
            if getattr(table, "format", None) == 0 and getattr(table, "coverage", 1) & 1:
                for pair, value in table.kernTable.items():
                    kerning.setdefault(pair, value)
        return kerning
    total: dict[tuple[str, str], float] = defaultdict(int)
    skipped = False
    for lookup in lookups:
        seen: dict[tuple[str, str], float] = {}
        for subtable in lookup.SubTable:
            if lookup.LookupType == 9:
                subtable = subtable.ExtSubTable
            skipped |= _pair_values(subtable, seen)
        for pair, value in seen.items():
            total[pair] += value
    if skipped:
        messages.append("not imported: GPOS pair adjustments other than horizontal advance")
    return {pair: value for pair, value in total.items() if value}


def _gpos_features(tt: TTFont) -> set[str]:
    if "GPOS" not in tt or not tt["GPOS"].table.FeatureList:
        return set()
    return {record.FeatureTag for record in tt["GPOS"].table.FeatureList.FeatureRecord}


def _gpos_kern_lookups(tt: TTFont) -> list[Any] | None:
    if "GPOS" not in tt or not tt["GPOS"].table.FeatureList:
        return None
    table = tt["GPOS"].table
    indices = sorted(
        {
            i
            for record in table.FeatureList.FeatureRecord
            if record.FeatureTag == "kern"
            for i in record.Feature.LookupListIndex
        }
    )
    if not indices:
        return None
    lookups = [table.LookupList.Lookup[i] for i in indices]
    return [
        lk
        for lk in lookups
        if lk.LookupType == 2 or (lk.LookupType == 9 and lk.SubTable[0].ExtensionLookupType == 2)
    ]


def _pair_values(subtable: Any, seen: dict[tuple[str, str], float]) -> bool:
    """Add the subtable's first-glyph advance adjustments to ``seen`` (earlier entries win); True if it had
    adjustments other than that advance, which are not imported."""
    other = bool((subtable.ValueFormat1 & ~4) or subtable.ValueFormat2)
    if subtable.Format == 1:
        for first, pair_set in zip(subtable.Coverage.glyphs, subtable.PairSet, strict=True):
            for record in pair_set.PairValueRecord:
                value = getattr(record.Value1, "XAdvance", 0) if record.Value1 else 0
                seen.setdefault((first, record.SecondGlyph), value)
        return other
    classes1 = defaultdict(list)
    class_def1 = subtable.ClassDef1.classDefs
    for glyph in subtable.Coverage.glyphs:
        classes1[class_def1.get(glyph, 0)].append(glyph)
    classes2 = defaultdict(list)
    for glyph, cls in subtable.ClassDef2.classDefs.items():
        classes2[cls].append(glyph)  # class 0 ("every other glyph") is left out: it is not enumerable here
    for c1, record in enumerate(subtable.Class1Record):
        for c2, record2 in enumerate(record.Class2Record):
            value = getattr(record2.Value1, "XAdvance", 0) if record2.Value1 else 0
            if not value or c2 == 0:
                continue
            for first in classes1.get(c1, []):
                for second in classes2.get(c2, []):
                    seen.setdefault((first, second), value)
    return other
