"""Speed of font I/O: reading the bundled sample, importing DejaVu Sans (TTF, 6253 glyphs) and TeX Gyre
Heros (CFF), and writing and reading the whole of DejaVu Sans as a UFO. Prints median seconds of 3 runs.
Fonts that are not installed are skipped with a note.
"""

import statistics
import sys
import tempfile
import time
from pathlib import Path

from core.io.binary import import_font
from core.io.ufo import read_font, write_font

ROOT = Path(__file__).parents[1]
DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
HEROS = Path("/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyreheros-regular.otf")
RUNS = 3


def median_seconds(action) -> tuple[float, object]:
    times, result = [], None
    for _ in range(RUNS):
        start = time.perf_counter()
        result = action()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def report(label: str, seconds: float, glyphs: int) -> None:
    print(f"{label:<42} {seconds:7.3f} s  ({glyphs} glyphs, {1000 * seconds / max(glyphs, 1):.2f} ms/glyph)")


def main() -> int:
    seconds, font = median_seconds(lambda: read_font(ROOT / "resources" / "Sample.ufo"))
    report("read resources/Sample.ufo", seconds, len(font.glyphs))
    for path in (HEROS, DEJAVU):
        if not path.exists():
            print(f"{path}: not installed, skipped")
            continue
        seconds, font = median_seconds(lambda path=path: import_font(path, []))
        report(f"import {path.name}", seconds, len(font.glyphs))
    if DEJAVU.exists():
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "DejaVuSans.ufo"
            seconds, _ = median_seconds(lambda: write_font(font, out))
            report("write DejaVuSans.ufo (atomic)", seconds, len(font.glyphs))
            seconds, again = median_seconds(lambda: read_font(out))
            report("read DejaVuSans.ufo", seconds, len(again.glyphs))
            print(f"round trip identical: {again == font}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
