"""Glyph name and code point from an image's file name: ``A.png``, ``uni0041.png``, ``U+0041.png``."""

from __future__ import annotations

import re

from fontTools import agl

_CODE = re.compile(r"^(?:uni([0-9A-Fa-f]{4,6})|[Uu]\+([0-9A-Fa-f]{4,6})|u([0-9A-Fa-f]{5,6}))$")


def glyph_identity(stem: str) -> tuple[str, int | None]:
    """(glyph name, unicode or None) for a file stem."""
    m = _CODE.match(stem)
    if m:
        cp = int(next(g for g in m.groups() if g), 16)
        if cp <= 0x10FFFF:
            return agl.UV2AGL.get(cp, f"uni{cp:04X}" if cp <= 0xFFFF else f"u{cp:05X}"), cp
    if len(stem) == 1:
        cp = ord(stem)
        return agl.UV2AGL.get(cp, f"uni{cp:04X}"), cp
    if stem in agl.AGL2UV:
        return stem, agl.AGL2UV[stem]
    return stem, None
