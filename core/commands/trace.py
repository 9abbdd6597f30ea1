"""``glyphsmith trace IMAGE...``: trace bitmaps into outlines, as SVG or GLIF files or into a UFO.

One process traces the whole batch. SVG output stays in the image's pixel frame (the trace benchmark reads
it); GLIF and UFO output are in font units. A file that fails is reported and the batch goes on; the exit
status is 1 if any failed. Files are written to a temporary sibling and moved into place.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from core.capture.options import FITTERS
from core.errors import GlyphsmithError

HELP = "trace bitmap images (PNG, JPEG, BMP, TIFF, WebP) into glyph outlines"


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
    parser.add_argument("--threshold", choices=("auto", "otsu", "adaptive"), default="auto")
    parser.add_argument("--em-px", type=float, help="pixels per em (default: the ink box sets the size)")
    parser.add_argument("--baseline-px", type=float, help="image row of the baseline (with --em-px)")


def write_atomic(path: Path, data: str) -> None:
    """Write text to a temporary sibling and move it over ``path``: never a half-written file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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
    kw["rational"] = args.rational if args.rational is not None else bool(args.format == "glif" or args.font)
    if args.em_px is not None:
        kw["em_px"] = args.em_px
    if args.baseline_px is not None:
        kw["baseline_px"] = args.baseline_px
    return CaptureOptions(**kw)


def run(args) -> int:
    from core.capture.svg import contours_to_svg
    from core.capture.trace import trace_contours, trace_image

    options = _options(args)
    out_dir = Path(args.out_dir)
    traced = []
    failed = 0
    progress = _Progress(len(args.images))
    for k, image in enumerate(args.images, 1):
        path = Path(image)
        try:
            if args.format == "svg" and not args.font:
                contours, size = trace_contours(path, options)
                if not contours:
                    raise GlyphsmithError("no ink found")
                write_atomic(out_dir / f"{path.stem}.svg", contours_to_svg(contours, size))
            else:
                from core.capture.names import glyph_identity
                from core.io.ufo import glyph_to_glif  # ufoLib2 only when GLIF or UFO is asked for

                name, code = glyph_identity(path.stem)
                glyph = trace_image(path, options, name=name)
                if not glyph.contours:
                    raise GlyphsmithError("no ink found")
                if code is not None:
                    glyph.unicodes = [code]
                if args.font:
                    traced.append(glyph)
                else:
                    write_atomic(out_dir / f"{path.stem}.glif", glyph_to_glif(glyph))
        except (GlyphsmithError, ValueError, OSError) as exc:
            failed += 1
            if progress.on:
                sys.stderr.write("\n")
            message = str(exc) if str(exc).startswith(path.name) else f"{path.name}: {exc}"
            print(f"glyphsmith trace: {message}", file=sys.stderr)
        progress.update(k, path.name)
    progress.close()
    if args.font and traced:
        from core.capture.ufo_insert import insert_glyphs

        insert_glyphs(Path(args.font), traced)
    return 1 if failed else 0
