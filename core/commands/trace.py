"""``glyphsmith trace IMAGE...``: trace bitmaps into outlines, as SVG or GLIF files or into a UFO.

One command traces the whole batch: a large batch is shared among worker processes forked once the pipeline
is imported (``--jobs``, core.parallel), and the main process writes the results in input order. SVG output
stays in the image's pixel frame (the trace benchmark reads it); GLIF and UFO output are in font units. A file
that fails is reported and the batch goes on; the exit status is 1 if any failed, 130 on Ctrl-C. Files are
written to a temporary sibling and moved into place, so an interrupted batch leaves no half-written file.

Rational cubic fits (``--rational``) are on by default for GLIF and ``--font`` output: the editor keeps each
segment's tension (v, w) and the outline has a fifth fewer segments at the same tolerance (bench/README.md).
SVG has no rational form; its writer draws each rational segment as cubics, so they are off for SVG unless
asked for. ``--g2`` makes smooth joins curvature-continuous where that costs little (core.capture.g2).
"""

from __future__ import annotations

import argparse
import os
import sys
from functools import partial
from pathlib import Path

# The pipeline's matrix products are tiny (a few rows by tens of points): OpenBLAS's threads only spin beside
# them (2.5 CPU ms per glyph and 60 ms of start-up at 150 ppem), and a batch runs in parallel processes
# instead. OpenBLAS reads this when numpy loads, so it is set before the pipeline is imported; a value the
# user set is kept.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from core.capture.options import FITTERS  # noqa: E402
from core.errors import GlyphsmithError  # noqa: E402
from core.io.atomic_file import write_text  # noqa: E402
from core.parallel import interrupts_held, ordered_map  # noqa: E402
from core.startup import imports_uncollected  # noqa: E402

HELP = "trace bitmap images (PNG, JPEG, BMP, TIFF, WebP) into glyph outlines"
MIN_PARALLEL = 8  # images: below this a pool's start-up costs more than it saves


def add_arguments(parser) -> None:
    parser.add_argument("images", nargs="+", metavar="IMAGE", help="image files to trace")
    parser.add_argument("--out-dir", default=".", help="where SVG/GLIF files go (default: .)")
    parser.add_argument(
        "--format", choices=("svg", "glif"), default="svg", help="output format (default svg)"
    )
    parser.add_argument(
        "--font", metavar="FONT.ufo", help="insert the traced glyphs into this UFO (created if missing)"
    )
    parser.add_argument(
        "--tolerance", type=float, help="max fitting error in pixels (default: from the image)"
    )
    parser.add_argument("--corners", default=None, help="corner detector (default: twoscale)")
    parser.add_argument(
        "--fitter",
        choices=FITTERS,
        default="default",
        help="curve fitter: lines/cubics/conics (default) or A-splines with G1 or G2 joins",
    )
    parser.add_argument(
        "--rational",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="Sarfraz rational cubics where one replaces two or more cubics (default: on for GLIF and "
        "--font, where the editor keeps their tension; off for SVG, which has no rational form)",
    )
    parser.add_argument(
        "--g2",
        action="store_true",
        help="curvature-continuous (G2) smooth joins: nodes slide along their handle lines (marked g2)",
    )
    parser.add_argument("--threshold", choices=("auto", "otsu", "adaptive"), default="auto")
    parser.add_argument("--em-px", type=float, help="pixels per em (default: the ink box sets the size)")
    parser.add_argument("--baseline-px", type=float, help="image row of the baseline (with --em-px)")
    parser.add_argument(
        "--jobs",
        type=int,
        metavar="N",
        help=f"worker processes (default: the CPU count for {MIN_PARALLEL} or more images, else 1)",
    )


def write_atomic(path: Path, data: str) -> None:
    """Write text through a temporary sibling (``core.io.atomic_file``): never a half-written file, and no
    temporary left behind by a Ctrl-C (held off from creating the temporary until it is moved)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with interrupts_held():
        write_text(path, data)


class _Progress:
    """A one-line progress bar on a terminal; silent otherwise."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.on = sys.stderr.isatty() and total > 1

    def update(self, done: int, name: str) -> None:
        if self.on:
            width = 30
            filled = width * done // self.total
            sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{self.total} {name[:30]:30}")
            sys.stderr.flush()

    def close(self) -> None:
        if self.on:
            sys.stderr.write("\n")


def _options(args):
    from core.capture.options import CaptureOptions

    kw = {"threshold": args.threshold}
    if args.tolerance is not None:
        if not args.tolerance > 0:
            raise GlyphsmithError("--tolerance must be a positive number of pixels")
        kw["tolerance"] = args.tolerance
    if args.corners:
        kw["corner_method"] = args.corners
    kw["fitter"] = args.fitter
    kw["continuity"] = "g2" if args.g2 else "g1"
    kw["rational"] = args.rational if args.rational is not None else bool(args.format == "glif" or args.font)
    if args.em_px is not None:
        kw["em_px"] = args.em_px
    if args.baseline_px is not None:
        kw["baseline_px"] = args.baseline_px
    return CaptureOptions(**kw)


def job_count(requested: int | None, images: int) -> int:
    """Worker processes for a batch: as asked (at most one per image), else the CPUs this process may use
    when the batch is large enough to pay for the pool."""
    if requested is not None:
        if requested < 1:
            raise GlyphsmithError("--jobs must be at least 1")
        return max(1, min(requested, images))
    if images < MIN_PARALLEL:
        return 1
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    return max(1, min(cpus, images))


def trace_file(image: str, options, fmt: str, for_font: bool):
    """Trace one file: (glyph, glif text or SVG text, error message); exactly one of the last two is set
    unless the glyph goes into a font."""
    from core.capture.svg import contours_to_svg
    from core.capture.trace import trace_contours, trace_image

    path = Path(image)
    try:
        if fmt == "svg" and not for_font:
            contours, size = trace_contours(path, options)
            if not contours:
                raise GlyphsmithError("no ink found")
            return None, contours_to_svg(contours, size), None
        from core.capture.names import glyph_identity
        from core.io.ufo import glyph_to_glif  # ufoLib2 only when GLIF or UFO is asked for

        name, code = glyph_identity(path.stem)
        glyph = trace_image(path, options, name=name)
        if not glyph.contours:
            raise GlyphsmithError("no ink found")
        if code is not None:
            glyph.unicodes = [code]
        return (glyph, None, None) if for_font else (None, glyph_to_glif(glyph), None)
    except (GlyphsmithError, ValueError, OSError) as exc:
        message = str(exc) if str(exc).startswith(path.name) else f"{path.name}: {exc}"
        return None, None, message


def _lost(image: str):
    return None, None, f"{Path(image).name}: the worker process tracing it died"


def run(args) -> int:
    # a Ctrl-C stops the command cleanly once the imports are done
    with interrupts_held(), imports_uncollected():
        import core.capture.svg
        import core.capture.trace  # noqa: F401  (imported before the workers fork, so they need not)

        if args.format == "glif" or args.font:
            import core.capture.names
            import core.io.ufo  # noqa: F401

    options = _options(args)
    out_dir = Path(args.out_dir)
    work = partial(trace_file, options=options, fmt=args.format, for_font=bool(args.font))
    jobs = job_count(args.jobs, len(args.images))
    # OpenCV's own threads cost more than they save on glyph-sized images (connected components: 0.25 against
    # 0.3-0.45 ms per glyph at 150 ppem), and a batch with workers already keeps every CPU busy
    import cv2

    cv2.setNumThreads(1)
    results = ordered_map(work, args.images, jobs, lost=_lost)
    traced = []
    failed = 0
    progress = _Progress(len(args.images))
    try:
        for k, (image, (glyph, text, error)) in enumerate(zip(args.images, results, strict=True), 1):
            path = Path(image)
            if error is None and glyph is None:
                try:
                    write_atomic(out_dir / f"{path.stem}.{args.format}", text)
                except OSError as exc:
                    error = f"{path.name}: {exc}"
            if error is not None:
                failed += 1
                if progress.on:
                    sys.stderr.write("\n")
                print(f"glyphsmith trace: {error}", file=sys.stderr)
            elif glyph is not None:
                traced.append(glyph)
            progress.update(k, path.name)
    finally:
        results.close()  # stops the workers, also on Ctrl-C (core.cli reports that, exit status 130)
        progress.close()
    if args.font and traced:
        from core.capture.ufo_insert import insert_glyphs

        insert_glyphs(Path(args.font), traced)
    return 1 if failed else 0
