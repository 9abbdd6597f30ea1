"""Production glyph names: the names a built font carries, valid PostScript names whatever the source uses.

A UFO may name glyphs as it likes ("a b", "é", "a-cy"); the CFF charset and the TrueType post table want
PostScript names (Adobe Glyph List specification: A-Z a-z 0-9 "." "_", not starting with a digit, at most 63
characters), and some systems and PDF tools refuse others. The source's own map (the UFO lib key
``public.postscriptNames``) wins where it gives a valid name; a valid name stays as it is; any other glyph
becomes uniXXXX / uXXXXX from its first code point, else its name cleaned of what PostScript forbids. Names
are kept unique. Features and kerning are compiled with the source names and the finished font renamed, so the
feature file never needs to know.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Mapping
from io import BytesIO

from fontTools.ttLib import TTFont

from core.model import Glyph

POSTSCRIPT_NAMES_KEY = "public.postscriptNames"
MAX_LENGTH = 63
_VALID = re.compile(r"(?:\.notdef|[A-Za-z_.][A-Za-z0-9_.]{0,62})\Z")
_FORBIDDEN = re.compile(r"[^A-Za-z0-9_.]")


def is_postscript_name(name: str) -> bool:
    return bool(_VALID.match(name))


def _unicode_name(glyph: Glyph) -> str | None:
    codes = [u for u in glyph.unicodes if 0 <= u <= 0x10FFFF]
    if not codes:
        return None
    return f"uni{codes[0]:04X}" if codes[0] <= 0xFFFF else f"u{codes[0]:05X}"


def _cleaned(name: str) -> str:
    """The name in ASCII (accents dropped: "é" -> "e"), other forbidden characters as "_"."""
    ascii_name = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode()
    text = _FORBIDDEN.sub("_", ascii_name) or "_"
    if text[0].isdigit():
        text = "_" + text
    return text[:MAX_LENGTH]


def production_names(
    glyphs: Mapping[str, Glyph], order: list[str], lib: Mapping[str, object], warn
) -> dict[str, str]:
    """Source name -> production name for every glyph whose name must change (empty when none does)."""
    given = lib.get(POSTSCRIPT_NAMES_KEY)
    given = given if isinstance(given, Mapping) else {}
    wanted: dict[str, str] = {}
    for name in order:
        choice = given.get(name)
        if isinstance(choice, str) and is_postscript_name(choice):
            wanted[name] = choice
        elif isinstance(choice, str):
            warn(f"glyph {name!r}: {POSTSCRIPT_NAMES_KEY} gives {choice!r}, not a PostScript name; ignored")
    taken = {wanted.get(n, n) for n in order if is_postscript_name(wanted.get(n, n))}
    renames: dict[str, str] = {}
    for name in order:
        target = wanted.get(name, name)
        if not is_postscript_name(target):
            base = _unicode_name(glyphs[name]) or _cleaned(name)
            target, k = base, 1
            while target in taken:
                suffix = f".{k}"
                target, k = base[: MAX_LENGTH - len(suffix)] + suffix, k + 1
            taken.add(target)
        if target != name:
            renames[name] = target
    if len({renames.get(n, n) for n in order}) < len(order):
        warn(f"{POSTSCRIPT_NAMES_KEY} maps two glyphs to one name; source names kept where they are valid")
        return production_names(glyphs, order, {}, warn)
    forced = {k: v for k, v in renames.items() if k not in wanted}
    if forced:
        shown = ", ".join(f"{k!r} -> {v!r}" for k, v in list(forced.items())[:5])
        more = " ..." if len(forced) > 5 else ""
        warn(f"{len(forced)} glyph names are not PostScript names; written as {shown}{more}")
    return renames


def renamed(tt_font: TTFont, renames: Mapping[str, str]) -> TTFont:
    """The compiled font with its glyphs renamed. Binary tables refer to glyphs by index, so only the glyph
    order, the post table's names and the CFF charset change; the font is compiled once and reloaded so that
    every other table is kept as compiled."""
    buffer = BytesIO()
    tt_font.save(buffer)
    buffer.seek(0)
    out = TTFont(buffer)
    order = [renames.get(n, n) for n in out.getGlyphOrder()]
    if "CFF " in out:
        top = out["CFF "].cff.topDictIndex[0]
        top.charset = order
        char_strings = top.CharStrings
        char_strings.charStrings = {renames.get(n, n): v for n, v in char_strings.charStrings.items()}
    if "post" in out:
        out["post"]  # decompiled now, so that it is compiled again from the new glyph order
    out.setGlyphOrder(order)
    return out
