"""Trace speed at 150 ppem: ms per glyph, and where the time goes.

Glyphs A-Z a-z 0-9 of DejaVu Sans and DejaVu Serif Italic rendered by FreeType (binary, unhinted, 8 px margin,
as the trace benchmark renders them), per font and pooled over both (124 glyphs). In one process: the mean
and median over glyphs of the whole pipeline and of each stage (load from an array, binarize, boundary,
corners, fit + structure, SVG text), in CPU time of this process (the machine may be shared), and the per-file
I/O a batch adds (reading and decoding the PNG, writing the SVG through a temporary sibling). Then the
command's start-up, paid once per command (the interpreter, numpy, OpenCV, glyphsmith's modules, then the
whole command: ``glyphsmith trace`` on one blank image), and the batch as the trace benchmark runs it, one
``glyphsmith trace`` command per font for its 62 PNGs, with ``--jobs 1`` and with the default worker count:
wall and CPU (user + system of the command and its workers) ms per glyph, fastest of three runs, and the same
workers pinned to one CPU. Last, the batch's CPU taken apart: pipeline + per-file I/O + start-up + the rest,
then what the workers add: taking turns on one CPU (forking, copy-on-write page copies, caches refilled at
each switch) and running at once (sharing the machine). The workers lower the wall time, not the CPU.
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
from core.capture.load import load_image, read_image_file
from core.capture.options import DEFAULT_OPTIONS
from core.capture.structure import clean_pieces, pieces_to_contour
from core.capture.svg import contours_to_svg
from core.capture.trace import boundaries_of, detect_all, fit, settings_for
from core.commands.trace import write_atomic

FONTS = [("DejaVu Sans", "DejaVuSans.ttf"), ("DejaVu Serif Italic", "DejaVuSerif-Italic.ttf")]
FONT_DIRS = ["/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu", "/usr/local/share/fonts"]
PPEM = 150
# what ``glyphsmith trace`` imports before it traces (app.main, the subcommand, then its pipeline)
MODULES = "app.main, core.commands.trace, core.capture.trace, core.capture.svg"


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


def trace_timed(image: np.ndarray, times: dict[str, list[float]]) -> str:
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
    svg = contours_to_svg(contours, (image.shape[1], image.shape[0]))
    marks.append(time.process_time())
    for name, a, b in zip(STAGES, marks[:-1], marks[1:], strict=True):
        times[name].append(1000 * (b - a))
    times["total"].append(1000 * (marks[-1] - marks[0]))
    times["wall"].append(1000 * (time.perf_counter() - wall))
    return svg


STAGES = ["load", "binarize", "boundary", "corners", "fit", "svg"]


def timed_run(
    command: list[str], env=None, cpu: int | None = None, check: bool = True
) -> tuple[float, float]:
    """Wall and CPU (user + system of the command and everything it waited for) seconds of one run; with
    ``cpu``, the command and its workers all run on that one CPU."""
    pin = None if cpu is None else (lambda: os.sched_setaffinity(0, {cpu}))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = time.perf_counter()
    subprocess.run(
        command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, preexec_fn=pin, check=check
    )
    wall = time.perf_counter() - wall
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def fastest(command: list[str], repeat: int, **run) -> tuple[float, float]:
    """The least wall and the least CPU seconds over ``repeat`` runs (others' load only adds)."""
    runs = [timed_run(command, **run) for _ in range(repeat)]
    return min(w for w, _ in runs), min(c for _, c in runs)


class Font:
    """One font's figures, in ms per glyph unless named otherwise."""

    def __init__(self, label: str, images: list[np.ndarray]) -> None:
        self.label, self.images = label, images
        self.times: dict[str, list[float]] = {k: [] for k in [*STAGES, "total", "wall"]}
        self.svgs = [trace_timed(img, {k: [] for k in self.times}) for img in images]  # warm-up pass
        for img in images:
            trace_timed(img, self.times)
        self.io: dict[str, list[float]] = {"read PNG": [], "write SVG": []}
        self.batch: dict[str, tuple[float, float]] = {}

    def measure_io(self, paths: list[str], out: str) -> None:
        """CPU of what a batch does per file beyond the pipeline: read + decode the PNG, write the SVG."""
        for path, svg in zip(paths, self.svgs, strict=True):
            t = time.process_time()
            read_image_file(path, 100_000_000)
            self.io["read PNG"].append(1000 * (time.process_time() - t))
            t = time.process_time()
            write_atomic(Path(out) / f"{Path(path).stem}.svg", svg)
            self.io["write SVG"].append(1000 * (time.process_time() - t))


def print_stages(fonts: list[Font]) -> None:
    print("in one process, CPU ms/glyph: mean / median over glyphs (share of the pipeline's time)")
    print(f"  {'':10s}" + "".join(f"{f.label:>26s}" for f in fonts) + f"{'pooled':>26s}")
    for name in [*STAGES, "total", *fonts[0].io]:
        groups = [[f] for f in fonts] + [fonts]
        cells = []
        for group in groups:
            values = sum((f.times[name] if name in f.times else f.io[name] for f in group), [])
            total = sum((f.times["total"] for f in group), [])
            share = f"({100 * sum(values) / sum(total):4.1f}%)" if name in STAGES else ""
            cells.append(f"{np.mean(values):6.2f} / {np.median(values):5.2f} {share:>7s}")
        print(f"  {'pipeline' if name == 'total' else name:10s}" + "".join(f"{c:>26s}" for c in cells))


def stale_bytecode() -> list[Path]:
    """The project's sources whose bytecode is missing or older than they are: with PYTHONDONTWRITEBYTECODE
    set (as here) every start-up would compile them again, as an installed copy never does."""
    tag = sys.implementation.cache_tag
    root = Path(__file__).resolve().parent.parent
    sources = [*(root / "core").rglob("*.py"), *(root / "app").rglob("*.py")]
    stale = []
    for py in sources:
        pyc = py.parent / "__pycache__" / f"{py.stem}.{tag}.pyc"
        if not pyc.exists() or pyc.stat().st_mtime < py.stat().st_mtime:
            stale.append(py)
    return stale


def start_up(tmp: str, repeat: int = 7) -> float:
    """The command's start-up, CPU ms, by what it loads; returns the whole command's."""
    import cv2

    blank = os.path.join(tmp, "blank.png")
    cv2.imwrite(blank, np.full((40, 40), 255, np.uint8))
    glyphsmith = str(Path(sys.executable).with_name("glyphsmith"))
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}  # as the command sets it
    quick = "import gc, os; gc.disable(); {}; os._exit(0)"  # as the command imports and exits
    steps = [
        ("interpreter", [sys.executable, "-c", "pass"]),
        ("+ numpy", [sys.executable, "-c", quick.format("import numpy")]),
        ("+ OpenCV", [sys.executable, "-c", quick.format("import numpy, cv2")]),
        ("+ glyphsmith's modules", [sys.executable, "-c", quick.format(f"import numpy, cv2, {MODULES}")]),
        ("+ the command (argparse, one blank image)", [glyphsmith, "trace", blank, "--out-dir", tmp]),
    ]
    print(f"start-up, once per command (fastest of {repeat} runs, CPU ms; one blank image for the command):")
    previous = 0.0
    for label, command in steps:
        cpu = 1000 * fastest(command, repeat, env=env, check=False)[1]  # the blank image: exit status 1
        print(f"  {label:44s} {cpu:6.1f}  ({cpu - previous:+6.1f})")
        previous = cpu
    return previous


def batches(fonts: list[Font], tmp: str, repeat: int = 3) -> None:
    """The CLI batch per font: wall and CPU ms per glyph with one process and with the default workers."""
    import cv2

    glyphsmith = str(Path(sys.executable).with_name("glyphsmith"))
    for k, font in enumerate(fonts):
        folder = os.path.join(tmp, f"font{k}")
        os.makedirs(folder)
        paths = [os.path.join(folder, f"g{j:02d}.png") for j in range(len(font.images))]
        for path, img in zip(paths, font.images, strict=True):
            cv2.imwrite(path, img)
        font.measure_io(paths, os.path.join(tmp, f"io{k}"))
        out = os.path.join(tmp, f"out{k}")
        trace = [glyphsmith, "trace", *paths, "--out-dir", out, "--format", "svg"]
        font.batch["--jobs 1"] = fastest([*trace, "--jobs", "1"], repeat)
        font.batch["default"] = fastest(trace, repeat)
        if hasattr(os, "sched_setaffinity"):  # the same workers taking turns on one CPU: no contention
            jobs = ["--jobs", str(len(os.sched_getaffinity(0)))]
            font.batch["one CPU"] = fastest([*trace, *jobs], repeat, cpu=min(os.sched_getaffinity(0)))
    modes = {"--jobs 1": "--jobs 1", "default": f"default (--jobs {os.cpu_count()} here)"}
    if "one CPU" in fonts[0].batch:
        modes["one CPU"] = "the same workers on one CPU"
    print(f"glyphsmith trace, one command per font (fastest of {repeat} runs), wall / CPU ms/glyph:")
    print(f"  {'':30s}" + "".join(f"{label:>22s}" for label, _ in groups(fonts)))
    for mode, label in modes.items():
        wall = per_glyph_of(fonts, lambda f, m=mode: 1000 * f.batch[m][0])
        cpu = per_glyph_of(fonts, lambda f, m=mode: 1000 * f.batch[m][1])
        cells = [f"{w:6.2f} / {c:6.2f}" for w, c in zip(wall, cpu, strict=True)]
        print(f"  {label:30s}" + "".join(f"{c:>22s}" for c in cells))


def groups(fonts: list[Font]) -> list[tuple[str, list[Font]]]:
    return [(f.label, [f]) for f in fonts] + [("pooled", fonts)]


def per_glyph_of(fonts: list[Font], value) -> list[float]:
    """A per-font amount (ms) per glyph: for each font, then pooled over all of them."""
    return [sum(value(f) for f in group) / sum(len(f.images) for f in group) for _, group in groups(fonts)]


def breakdown(fonts: list[Font], startup_ms: float) -> None:
    """The batch's CPU per glyph, taken apart: what the parts leave is the batch loop and cache effects."""

    def cpu(mode: str):
        return lambda f: 1000 * f.batch[mode][1]

    def pipeline(f: Font) -> float:
        return sum(f.times["total"])

    def io(f: Font) -> float:
        return sum(sum(v) for v in f.io.values())

    rows = [
        ("pipeline, in one process", pipeline),
        ("per-file I/O (read PNG, write SVG)", io),
        ("start-up (once per command)", lambda f: startup_ms),
        ("the rest (batch loop, caches)", lambda f: cpu("--jobs 1")(f) - pipeline(f) - io(f) - startup_ms),
        ("= batch --jobs 1", cpu("--jobs 1")),
    ]
    if "one CPU" in fonts[0].batch:
        rows.append(("+ workers taking turns on one CPU", lambda f: cpu("one CPU")(f) - cpu("--jobs 1")(f)))
        rows.append(("+ workers running at once", lambda f: cpu("default")(f) - cpu("one CPU")(f)))
    else:
        rows.append(("+ workers", lambda f: cpu("default")(f) - cpu("--jobs 1")(f)))
    rows.append(("= batch, default workers", cpu("default")))
    print("where a batch's CPU goes, ms/glyph:")
    print(f"  {'':38s}" + "".join(f"{label:>22s}" for label, _ in groups(fonts)))
    for label, value in rows:
        print(f"  {label:38s}" + "".join(f"{v:22.2f}" for v in per_glyph_of(fonts, value)))


def main() -> int:
    stale = stale_bytecode()
    if stale:
        import py_compile

        for py in stale:
            py_compile.compile(str(py))
        print(f"(compiled the bytecode of {len(stale)} changed sources first, as make bench does)")
    fonts = [Font(label, render_glyphs(PPEM, file)) for label, file in FONTS]
    n = sum(len(f.images) for f in fonts)
    names = " and ".join(f.label for f in fonts)
    print(f"trace speed at {PPEM} ppem, A-Za-z0-9 of {names} ({n} glyphs), binary render")
    with tempfile.TemporaryDirectory() as tmp:
        batches(fonts, tmp)
        print_stages(fonts)
        startup_ms = start_up(tmp)
    breakdown(fonts, startup_ms)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"  (load average {load:.2f} on {os.cpu_count()} CPUs during the runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
