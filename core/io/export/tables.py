"""Font-wide tables from the font info: name, OS/2, hhea, head, post and the CFF dictionaries.

Values come from ``FontInfo`` (names, version, units per em, ascender, descender, x-height, cap height);
UFO fontinfo.plist attributes kept in ``info.extra`` (``openTypeOS2TypoLineGap``, ``italicAngle``,
``postscriptBlueValues``, ...) override the derived defaults, with the same meaning as in the UFO 3
specification, so a font imported from a binary keeps its metrics on a rebuild.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

from fontTools.ttLib.tables.O_S_2f_2 import Panose

from core.errors import GlyphsmithError
from core.model import FontInfo

_RIBBI = {
    "regular": (False, False),
    "italic": (False, True),
    "bold": (True, False),
    "bold italic": (True, True),
}
_PANOSE_FIELDS = (
    "bFamilyType",
    "bSerifStyle",
    "bWeight",
    "bProportion",
    "bContrast",
    "bStrokeVariation",
    "bArmStyle",
    "bLetterForm",
    "bMidline",
    "bXHeight",
)
_WEIGHTS = [
    ("thin", 100),
    ("extralight", 200),
    ("ultralight", 200),
    ("light", 300),
    ("medium", 500),
    ("semibold", 600),
    ("demibold", 600),
    ("extrabold", 800),
    ("ultrabold", 800),
    ("bold", 700),
    ("black", 900),
    ("heavy", 900),
]


def _finite(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


@dataclass(slots=True)
class Metrics:
    """The vertical metrics every table agrees on, in font units."""

    units_per_em: int
    ascender: int
    descender: int
    x_height: int
    cap_height: int
    line_gap: int


def checked_metrics(info: FontInfo, warn: Callable[[str], None]) -> Metrics:
    """The info's vertical metrics, with a warning for each one missing or not finite (then derived)."""
    upem = info.units_per_em
    if not _finite(upem) or not 16 <= upem <= 16384 or upem != int(upem):
        raise GlyphsmithError(f"units per em must be an integer from 16 to 16384, not {upem!r}")
    upem = int(upem)
    defaults = {
        "ascender": 0.8 * upem,
        "descender": -0.2 * upem,
        "x_height": 0.5 * upem,
        "cap_height": 0.7 * upem,
    }
    values = {}
    for attr, default in defaults.items():
        value = getattr(info, attr)
        if not _finite(value):
            warn(f"font info: {attr} missing ({value!r}); using {round(default)}")
            value = default
        values[attr] = round(value)
    if values["descender"] > 0:
        warn(f"font info: descender {values['descender']} is above the baseline; using its negative")
        values["descender"] = -values["descender"]
    gap = info.extra.get("openTypeOS2TypoLineGap")
    if not _finite(gap):
        gap = max(0, round(1.2 * upem) - (values["ascender"] - values["descender"]))
    return Metrics(upem, line_gap=round(gap), **values)


def style_link(info: FontInfo, family: str) -> tuple[str, str]:
    """The legacy (nameID 1, nameID 2) pair: RIBBI styles link inside the family, others get their own.

    "Light Italic" of "Sans" becomes ("Sans Light", "Italic"); styleMapFamilyName/styleMapStyleName win.
    """
    style = info.style_name or "Regular"
    mapped = info.extra.get("styleMapStyleName")
    if mapped and mapped.lower() in _RIBBI:
        return info.extra.get("styleMapFamilyName") or family, mapped.title()
    if style.lower() in _RIBBI:
        return family, style.title()
    words = style.split()
    italic = [w for w in words if w.lower() in ("italic", "oblique")]
    rest = [w for w in words if w not in italic]
    return " ".join([family, *rest]), "Italic" if italic else "Regular"


def _style_flags(info: FontInfo, family: str) -> tuple[bool, bool]:
    """(bold, italic) of the legacy style, for fsSelection and macStyle."""
    return _RIBBI[style_link(info, family)[1].lower()]


def weight_class(info: FontInfo) -> int:
    value = info.extra.get("openTypeOS2WeightClass")
    if _finite(value):
        return int(value)
    style = (info.style_name or "").lower().replace(" ", "").replace("-", "")
    return next((w for key, w in _WEIGHTS if key in style), 400)


def family_name(info: FontInfo, warn: Callable[[str], None]) -> str:
    name = (info.family_name or "").strip()
    if not name:
        warn("font info: family name missing; using 'Untitled'")
        name = "Untitled"
    return name


def postscript_name(info: FontInfo, family: str) -> str:
    """postscriptFontName if set, else Family-Style with the characters PostScript forbids removed."""
    name = info.extra.get("postscriptFontName")
    if not name:
        name = f"{family}-{info.style_name or 'Regular'}"
    name = re.sub(r"[^!-~]|[\[\](){}<>/%]", "", name)
    return name[:63] or "Untitled-Regular"


def version_string(info: FontInfo) -> str:
    return info.extra.get("openTypeNameVersion") or f"Version {info.version_major}.{info.version_minor:03d}"


def font_revision(info: FontInfo) -> float:
    return info.version_major + info.version_minor / 1000


def name_strings(info: FontInfo, family: str) -> dict:
    """The name table records (FontBuilder keys); non-RIBBI styles get typographic names 16/17."""
    x = info.extra
    style = info.style_name or "Regular"
    ps = postscript_name(info, family)
    legacy_family, legacy_style = style_link(info, family)
    names = {
        "familyName": legacy_family,
        "styleName": legacy_style,
        "uniqueFontIdentifier": x.get("openTypeNameUniqueID")
        or f"{font_revision(info):.3f};{x.get('openTypeOS2VendorID', 'NONE')};{ps}",
        "fullName": x.get("postscriptFullName") or f"{family} {style}",
        "version": version_string(info),
        "psName": ps,
    }
    if (legacy_family, legacy_style) != (family, style):
        names["typographicFamily"] = x.get("openTypeNamePreferredFamilyName") or family
        names["typographicSubfamily"] = x.get("openTypeNamePreferredSubfamilyName") or style
    optional = {
        "copyright": "copyright",
        "trademark": "trademark",
        "manufacturer": "openTypeNameManufacturer",
        "designer": "openTypeNameDesigner",
        "description": "openTypeNameDescription",
        "vendorURL": "openTypeNameManufacturerURL",
        "designerURL": "openTypeNameDesignerURL",
        "licenseDescription": "openTypeNameLicense",
        "licenseInfoURL": "openTypeNameLicenseURL",
        "sampleText": "openTypeNameSampleText",
    }
    for key, attr in optional.items():
        if x.get(attr):
            names[key] = str(x[attr])
    return names


def _extra_int(info: FontInfo, key: str, default: float) -> int:
    value = info.extra.get(key)
    return round(value) if _finite(value) else round(default)


def hhea_values(info: FontInfo, m: Metrics) -> dict:
    return {
        "ascent": _extra_int(info, "openTypeHheaAscender", m.ascender),
        "descent": _extra_int(info, "openTypeHheaDescender", m.descender),
        "lineGap": _extra_int(info, "openTypeHheaLineGap", m.line_gap),
        "caretSlopeRise": _extra_int(info, "openTypeHheaCaretSlopeRise", 1),
        "caretSlopeRun": _extra_int(info, "openTypeHheaCaretSlopeRun", 0),
    }


def mac_style(info: FontInfo, family: str) -> int:
    bold, italic = _style_flags(info, family)
    return int(bold) | int(italic) << 1


def os2_values(info: FontInfo, family: str, m: Metrics, y_min: float, y_max: float) -> dict:
    """OS/2 version 4 fields; win ascent/descent cover the font's bounding box so nothing is clipped."""
    bold, italic = _style_flags(info, family)
    # UFO openTypeOS2Selection states bits 1-4 and 7-9; without it, USE_TYPO_METRICS (7) is set, since the
    # typo metrics above are the ones meant for line spacing.
    stated = info.extra.get("openTypeOS2Selection")
    extra_bits = sum(1 << b for b in stated if b not in (0, 5, 6)) if stated is not None else 1 << 7
    selection = int(italic) | int(bold) << 5 | int(not (bold or italic)) << 6 | extra_bits
    fs_type = sum(1 << bit for bit in info.extra.get("openTypeOS2Type", []))
    upem = m.units_per_em
    thickness = _extra_int(info, "postscriptUnderlineThickness", 0.05 * upem)
    vendor = str(info.extra.get("openTypeOS2VendorID", "NONE"))[:4].ljust(4)
    values = {
        "version": 4,
        "usWeightClass": weight_class(info),
        "usWidthClass": _extra_int(info, "openTypeOS2WidthClass", 5),
        "fsType": fs_type,
        "fsSelection": selection,
        "achVendID": vendor,
        "sTypoAscender": _extra_int(info, "openTypeOS2TypoAscender", m.ascender),
        "sTypoDescender": _extra_int(info, "openTypeOS2TypoDescender", m.descender),
        "sTypoLineGap": m.line_gap,
        "usWinAscent": _extra_int(info, "openTypeOS2WinAscent", max(m.ascender, y_max)),
        "usWinDescent": _extra_int(info, "openTypeOS2WinDescent", max(-m.descender, -y_min)),
        "sxHeight": m.x_height,
        "sCapHeight": m.cap_height,
        "usDefaultChar": 0,
        "usBreakChar": 32,
        "usMaxContext": 0,
        "ySubscriptXSize": _extra_int(info, "openTypeOS2SubscriptXSize", 0.65 * upem),
        "ySubscriptYSize": _extra_int(info, "openTypeOS2SubscriptYSize", 0.6 * upem),
        "ySubscriptXOffset": _extra_int(info, "openTypeOS2SubscriptXOffset", 0),
        "ySubscriptYOffset": _extra_int(info, "openTypeOS2SubscriptYOffset", 0.075 * upem),
        "ySuperscriptXSize": _extra_int(info, "openTypeOS2SuperscriptXSize", 0.65 * upem),
        "ySuperscriptYSize": _extra_int(info, "openTypeOS2SuperscriptYSize", 0.6 * upem),
        "ySuperscriptXOffset": _extra_int(info, "openTypeOS2SuperscriptXOffset", 0),
        "ySuperscriptYOffset": _extra_int(info, "openTypeOS2SuperscriptYOffset", 0.35 * upem),
        "yStrikeoutSize": _extra_int(info, "openTypeOS2StrikeoutSize", thickness),
        "yStrikeoutPosition": _extra_int(info, "openTypeOS2StrikeoutPosition", (m.x_height + thickness) / 2),
    }
    panose = info.extra.get("openTypeOS2Panose")
    if isinstance(panose, list | tuple) and len(panose) == 10:
        values["panose"] = Panose()
        for attr, v in zip(_PANOSE_FIELDS, panose, strict=True):
            setattr(values["panose"], attr, int(v))
    family_class = info.extra.get("openTypeOS2FamilyClass")
    if isinstance(family_class, list | tuple) and len(family_class) == 2:
        values["sFamilyClass"] = int(family_class[0]) << 8 | int(family_class[1])
    return values


def post_values(info: FontInfo, m: Metrics) -> dict:
    upem = m.units_per_em
    angle = info.extra.get("italicAngle")
    return {
        "italicAngle": float(angle) if _finite(angle) else 0.0,
        "underlinePosition": _extra_int(info, "postscriptUnderlinePosition", -0.075 * upem),
        "underlineThickness": _extra_int(info, "postscriptUnderlineThickness", 0.05 * upem),
        "isFixedPitch": int(bool(info.extra.get("postscriptIsFixedPitch", False))),
    }


def cff_top_dict(info: FontInfo, family: str, m: Metrics) -> dict:
    post = post_values(info, m)
    top = {
        "FullName": info.extra.get("postscriptFullName") or f"{family} {info.style_name or 'Regular'}",
        "FamilyName": family,
        "Weight": info.extra.get("postscriptWeightName") or (info.style_name or "Regular"),
        "version": f"{info.version_major}.{info.version_minor:03d}",
        "ItalicAngle": post["italicAngle"],
        "UnderlinePosition": post["underlinePosition"],
        "UnderlineThickness": post["underlineThickness"],
        "isFixedPitch": post["isFixedPitch"],
    }
    notice = info.extra.get("trademark") or info.extra.get("copyright")
    if notice:
        top["Notice"] = str(notice)
    return top


def cff_private_dict(info: FontInfo) -> dict:
    """Hinting zones and stems from the postscript* attributes (none derived: an unhinted font is valid)."""
    x = info.extra
    private = {}
    for key, attr in [
        ("BlueValues", "postscriptBlueValues"),
        ("OtherBlues", "postscriptOtherBlues"),
        ("FamilyBlues", "postscriptFamilyBlues"),
        ("FamilyOtherBlues", "postscriptFamilyOtherBlues"),
        ("StemSnapH", "postscriptStemSnapH"),
        ("StemSnapV", "postscriptStemSnapV"),
    ]:
        values = x.get(attr)
        if values and all(_finite(v) for v in values):
            private[key] = [round(v) for v in values]
    if "StemSnapH" in private:
        private["StdHW"] = private["StemSnapH"][0]
    if "StemSnapV" in private:
        private["StdVW"] = private["StemSnapV"][0]
    for key, attr in [("BlueFuzz", "postscriptBlueFuzz"), ("BlueShift", "postscriptBlueShift")]:
        if _finite(x.get(attr)):
            private[key] = round(x[attr])
    if _finite(x.get("postscriptBlueScale")):
        private["BlueScale"] = float(x["postscriptBlueScale"])
    return private
