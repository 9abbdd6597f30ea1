"""Insert traced glyphs into a UFO (created if missing), replacing same-named glyphs; saved atomically."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import ufoLib2

from core.capture.glif import draw_points
from core.errors import GlyphsmithError
from core.model import Glyph


def insert_glyphs(path: Path, glyphs: list[Glyph]) -> None:
    try:
        font = ufoLib2.Font.open(path) if path.exists() else ufoLib2.Font()
    except Exception as exc:  # ufoLib raises many kinds for a broken UFO
        raise GlyphsmithError(f"{path.name}: cannot open as a UFO ({exc})") from None
    for g in glyphs:
        if g.name in font:
            del font[g.name]
        target = font.newGlyph(g.name)
        target.width = g.width
        target.unicodes = list(g.unicodes)
        draw_points(g, target.getPointPen())
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent if str(path.parent) else "."))
    try:
        out = tmp / path.name
        font.save(out)
        if path.exists():
            old = tmp / (path.name + ".old")
            os.replace(path, old)
            os.replace(out, path)
        else:
            os.replace(out, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
