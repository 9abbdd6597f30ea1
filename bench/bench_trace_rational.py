"""Segments saved by rational cubic fits: `glyphsmith trace --format glif` with and without --rational.

DejaVu Sans and DejaVu Serif Italic, A-Z a-z 0-9 at 150 ppem, binary and anti-aliased renders (as
bench_trace_speed renders them). The .glif files are read back into the model (core.io.ufo) and their
segments counted by kind: the outline the editor gets. Both runs fit at the same tolerance (the default
for the image), so the saving is what one rational segment does where cubics need two or more.
Prints segments per glyph, the saving, the share of rational segments and wall ms per glyph.
"""

from __future__ import annotations

import collections
import plistlib
import shutil
import sys
import tempfile
import time
from pathlib import Path

import cv2
from bench_trace_speed import render_glyphs  # the script folder is on sys.path

from core.cli import main as cli
from core.io.ufo import read_font, write_font
from core.model import Font, SegmentKind

PPEM = 150
FONTS = ("DejaVuSans.ttf", "DejaVuSerif-Italic.ttf")


def traced_segments(pngs: list[Path], work: Path, rational: bool) -> tuple[collections.Counter, float]:
    """Segments by kind of the traced glyphs read back from their .glif files, and wall ms per glyph."""
    out = work / ("rational" if rational else "cubic")
    flag = "--rational" if rational else "--no-rational"
    start = time.perf_counter()
    if cli(["trace", *map(str, pngs), "--format", "glif", "--out-dir", str(out), flag]) != 0:
        sys.exit("trace failed")
    ms = 1000 * (time.perf_counter() - start) / len(pngs)
    ufo = work / f"{out.name}.ufo"
    write_font(Font(), ufo)
    names = {}
    for glif in out.glob("*.glif"):
        shutil.copy(glif, ufo / "glyphs" / glif.name)
        names[glif.stem] = glif.name
    with open(ufo / "glyphs" / "contents.plist", "wb") as f:
        plistlib.dump(names, f)
    kinds = collections.Counter(
        s.kind for g in read_font(ufo).glyphs.values() for c in g.contours for s in c.segments
    )
    return kinds, ms


def main() -> int:
    print(f"rational cubic fits, `trace --format glif`, A-Za-z0-9 at {PPEM} ppem, segments per glyph")
    print("| font | render | cubic only | with rational | saved | rational share | ms/glyph cubic, rat. |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for font in FONTS:
        for aa in (False, True):
            with tempfile.TemporaryDirectory() as tmp:
                work = Path(tmp)
                pngs = []
                for k, img in enumerate(render_glyphs(PPEM, font, aa)):
                    pngs.append(work / f"g{k:02d}.png")
                    cv2.imwrite(str(pngs[-1]), img)
                cubic, ms_c = traced_segments(pngs, work, False)
                rational, ms_r = traced_segments(pngs, work, True)
            n_c, n_r = sum(cubic.values()) / len(pngs), sum(rational.values()) / len(pngs)
            share = rational[SegmentKind.RATIONAL_CUBIC] / max(sum(rational.values()), 1)
            print(
                f"| {Path(font).stem} | {'aa' if aa else 'binary'} | {n_c:.1f} | {n_r:.1f} | "
                f"{100 * (1 - n_r / n_c):.0f}% | {100 * share:.0f}% | {ms_c:.1f}, {ms_r:.1f} |"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
