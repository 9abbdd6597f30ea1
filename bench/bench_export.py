"""Export speed and fidelity: OTF + TTF of a 250-glyph UFO converted from TeX Gyre Heros, ours vs fontmake.

Both builds run as a fresh process reading the UFO and writing both formats (``fontmake -u FONT.ufo -o otf
ttf``), so interpreter start-up and UFO reading count on both sides; the median of several runs is printed
with the ratio (target: ours <= fontmake). For each build the largest outline deviation from the source,
by code point (``core.io.export.fidelity``), is printed too.
"""

from __future__ import annotations

import glob
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fontTools import subset
from fontTools.ttLib import TTFont

from core.io import open_font, save_font
from core.io.export.fidelity import font_deviation

GLYPHS = 250
RUNS = 5
FONTMAKE_RUNS = 3
CANDIDATES = [
    "/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyreheros-regular.otf",
    "/usr/share/fonts/opentype/texgyre/texgyreheros-regular.otf",
]

OURS = """
import sys
from core.io import open_font
from core.io.export import build_font
font = open_font(sys.argv[1])
build_font(font, sys.argv[2] + "/ours.otf")
build_font(font, sys.argv[2] + "/ours.ttf")
"""


def source_font() -> Path:
    found = [p for p in CANDIDATES if Path(p).exists()] or glob.glob("/usr/share/**/texgyreheros-regular.otf")
    if not found:
        sys.exit("texgyreheros-regular.otf not found: install fonts-texgyre (make deps)")
    return Path(found[0])


def make_ufo(tmp: Path) -> Path:
    """The first GLYPHS glyphs of the CFF font (with .notdef), imported into the model and saved as UFO."""
    tt = TTFont(source_font())
    names = tt.getGlyphOrder()[:GLYPHS]
    options = subset.Options()
    options.glyph_names = True
    options.notdef_outline = True
    options.layout_features = ["kern"]
    subsetter = subset.Subsetter(options)
    subsetter.populate(glyphs=names)
    subsetter.subset(tt)
    tt.save(tmp / "Heros.otf")
    ufo = tmp / "Heros.ufo"
    save_font(open_font(tmp / "Heros.otf", []), ufo)
    return ufo


def timed(cmd: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def worst(model, path: Path) -> str:
    """The largest deviation, and the glyphs beyond the TrueType tolerance (2 units per 1000 em)."""
    deviation = font_deviation(model, TTFont(path))
    limit = 2 * model.info.units_per_em / 1000
    far = sorted((d, u) for u, d in deviation.items() if d > limit)
    tail = ", ".join(f"U+{u:04X} {d:.1f}" for d, u in far[-3:])
    summary = f"max {max(deviation.values()):.2f} units, {len(far)} glyphs beyond {limit:g}"
    return summary + (f" ({tail})" if far else "")


def main() -> None:
    fontmake = shutil.which("fontmake", path=str(Path(sys.executable).parent))
    if fontmake is None:
        sys.exit("fontmake is not installed: pip install -e '.[bench]'")
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        ufo = make_ufo(tmp)
        model = open_font(ufo, [])
        print(f"source: {len(model.glyphs)} glyphs from {source_font().name}")
        ours = timed([sys.executable, "-c", OURS, str(ufo), str(tmp)], RUNS)
        out = tmp / "fontmake"
        theirs = timed(
            [fontmake, "-u", str(ufo), "-o", "otf", "ttf", "--output-dir", str(out)], FONTMAKE_RUNS
        )
        print(f"glyphsmith build otf+ttf: median {ours:.2f} s ({RUNS} runs)")
        print(f"fontmake -o otf ttf:      median {theirs:.2f} s ({FONTMAKE_RUNS} runs)")
        print(f"ratio ours/fontmake: {ours / theirs:.2f} (target <= 1)")
        for label, path in [
            ("ours otf", tmp / "ours.otf"),
            ("ours ttf", tmp / "ours.ttf"),
            ("fontmake otf", next(out.glob("*.otf"))),
            ("fontmake ttf", next(out.glob("*.ttf"))),
        ]:
            print(f"{label:13} deviation from the UFO: {worst(model, path)}")


if __name__ == "__main__":
    main()
