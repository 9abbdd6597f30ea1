"""Trace speed at 150 ppem: ms per glyph, and where the time goes.

Glyphs A-Z a-z 0-9 of DejaVu Sans rendered by FreeType (binary, unhinted, 8 px margin, as the trace
benchmark renders them). In one process: the median over glyphs of the whole pipeline and of each stage
(load from an array, binarize, boundary, corners, fit + structure, SVG text), in CPU time of this process
(the machine may be shared; wall time is printed beside it). Then the batch as the trace benchmark runs it,
one ``glyphsmith trace`` command for the 62 PNGs, with ``--jobs 1`` and with the default worker count: wall
and CPU (user + system of the command and its workers) ms per glyph, fastest of three runs, beside the
start-up (interpreter and imports) that each command pays once. The workers lower the wall time, not the CPU.
"""

from __future__ import annotations

import os
import resource
import string
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# single-threaded OpenBLAS, as glyphsmith trace runs the pipeline (core.commands.trace)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from core.capture.binarize import binarize
from core.capture.load import load_image
from core.capture.options import DEFAULT_OPTIONS
from core.capture.structure import clean_pieces, pieces_to_contour
from core.capture.svg import contours_to_svg
from core.capture.trace import boundaries_of, detect_all, fit, settings_for

FONT_DIRS = ["/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu", "/usr/local/share/fonts"]
PPEM = 150


def render_glyphs(ppem: int, font: str = "DejaVuSans.ttf", aa: bool = False) -> list[np.ndarray]:
    """A-Z a-z 0-9 of a DejaVu font, unhinted, black on white with an 8 px margin: binary (FreeType's
    mono render) or, with ``aa``, 8-bit anti-aliased coverage."""
    import freetype

    path = next((Path(d) / font for d in FONT_DIRS if (Path(d) / font).exists()), None)
    if path is None:
        sys.exit(f"{font} not found (Debian: fonts-dejavu-core)")
    face = freetype.Face(str(path))
    face.set_pixel_sizes(0, ppem)
    target = freetype.FT_LOAD_TARGET_NORMAL if aa else freetype.FT_LOAD_TARGET_MONO
    images = []
    for ch in string.ascii_uppercase + string.ascii_lowercase + string.digits:
        face.load_char(ch, freetype.FT_LOAD_NO_HINTING | freetype.FT_LOAD_RENDER | target)
        bm = face.glyph.bitmap
        rows = np.array(bm.buffer, np.uint8).reshape(bm.rows, bm.pitch)
        bits = rows[:, : bm.width] if aa else np.unpackbits(rows, axis=1)[:, : bm.width] * np.uint8(255)
        img = np.full((bm.rows + 16, bm.width + 16), 255, np.uint8)
        img[8:-8, 8:-8] = 255 - bits
        images.append(img)
    return images


def trace_timed(image: np.ndarray, times: dict[str, list[float]]) -> None:
    wall = time.perf_counter()
    marks = [time.process_time()]
    dark = load_image(image)
    marks.append(time.process_time())
    binary = binarize(dark)
    marks.append(time.process_time())
    boundaries = boundaries_of(binary)
    marks.append(time.process_time())
    found: dict[int, np.ndarray] = {}
    settings = settings_for(boundaries, binary.graded, DEFAULT_OPTIONS, found)
    corners, settings, meets = detect_all(boundaries, settings, DEFAULT_OPTIONS, found)
    marks.append(time.process_time())
    contours = [
        pieces_to_contour(clean_pieces(fit(b.points, c, settings, DEFAULT_OPTIONS, m)))
        for b, c, m in zip(boundaries, corners, meets, strict=True)
    ]
    marks.append(time.process_time())
    contours_to_svg(contours, (image.shape[1], image.shape[0]))
    marks.append(time.process_time())
    for name, a, b in zip(STAGES, marks[:-1], marks[1:], strict=True):
        times[name].append(1000 * (b - a))
    times["total"].append(1000 * (marks[-1] - marks[0]))
    times["wall"].append(1000 * (time.perf_counter() - wall))


STAGES = ["load", "binarize", "boundary", "corners", "fit", "svg"]


def timed_run(command: list[str]) -> tuple[float, float]:
    """Wall and CPU (user + system of the command and everything it waited for) seconds of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - wall
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def batch_figures(images: list[np.ndarray], repeat: int = 3) -> None:
    """The CLI batch: wall and CPU ms per glyph with one process and with the default workers."""
    import cv2

    glyphsmith = Path(sys.executable).with_name("glyphsmith")
    start = [sys.executable, "-c", "import core.commands.trace, core.capture.trace, core.capture.svg"]
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for k, img in enumerate(images):
            paths.append(os.path.join(tmp, f"g{k:02d}.png"))
            cv2.imwrite(paths[-1], img)
        trace = [str(glyphsmith), "trace", *paths, "--out-dir", os.path.join(tmp, "out"), "--format", "svg"]
        rows = [("start-up (interpreter + imports, once per command)", start, 1)]
        rows += [("batch, --jobs 1", [*trace, "--jobs", "1"], len(images))]
        rows += [(f"batch, default (--jobs {os.cpu_count()} here)", trace, len(images))]
        print(f"glyphsmith trace on the {len(images)} PNGs, fastest of {repeat} runs (wall / CPU):")
        for label, command, per in rows:
            runs = [timed_run(command) for _ in range(repeat)]
            wall, cpu = min(runs)
            unit = "ms/glyph" if per > 1 else "ms"
            print(f"  {label:52s} {1000 * wall / per:6.2f} / {1000 * cpu / per:6.2f} {unit}")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"  (load average {load:.2f} on {os.cpu_count()} CPUs during the runs)")
    if sys.flags.dont_write_bytecode and not any(Path("core/capture/__pycache__").glob("trace.*.pyc")):
        print("  (no bytecode for core/ and PYTHONDONTWRITEBYTECODE set: each start-up compiles it;")
        print("   make bench writes it first)")


def main() -> int:
    images = render_glyphs(PPEM)
    times: dict[str, list[float]] = {k: [] for k in [*STAGES, "total", "wall"]}
    for img in images:  # warm-up pass, then the measured one
        trace_timed(img, {k: [] for k in times})
    for img in images:
        trace_timed(img, times)
    print(f"trace speed, DejaVu Sans A-Za-z0-9 at {PPEM} ppem, {len(images)} glyphs, binary render")
    total, wall = np.median(times["total"]), np.median(times["wall"])
    print(
        f"  in one process: median {total:.2f} CPU ms/glyph (mean {np.mean(times['total']):.2f}; "
        f"wall median {wall:.2f} ms)"
    )
    for name in STAGES:
        share = 100 * sum(times[name]) / sum(times["total"])
        print(f"  {name:9s} median {np.median(times[name]):7.2f} ms   {share:5.1f}% of the time")
    batch_figures(images)
    return 0


if __name__ == "__main__":
    sys.exit(main())
