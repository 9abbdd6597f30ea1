"""``glyphsmith build FONT -o OUT.otf|.ttf|.woff2``: compile a font with core.io.export.build_font."""

from __future__ import annotations

import argparse
import sys

from core.io import features_folder, open_font
from core.io.export import DEFAULT_MAX_ERROR, build_font, format_for

HELP = "build an OTF (CFF), TTF or WOFF2 font from a UFO, OTF or TTF"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("font", help="the source font (.ufo, .otf, .ttf)")
    parser.add_argument("-o", "--output", required=True, help="the font to write (.otf, .ttf or .woff2)")
    parser.add_argument(
        "--keep-overlaps", action="store_true", help="keep overlapping contours (default: remove them)"
    )
    parser.add_argument(
        "--max-error",
        type=float,
        default=None,
        metavar="UNITS",
        help=f"largest cubic-to-quadratic error for TrueType outlines, in font units "
        f"(default {DEFAULT_MAX_ERROR:g} per 1000 units per em)",
    )


def run(args: argparse.Namespace) -> int:
    fmt = format_for(args.output)
    warnings: list[str] = []
    font = open_font(args.font, warnings)
    for warning in warnings:
        print(f"warning: {warning}", file=sys.stderr)
    report = build_font(
        font,
        args.output,
        fmt,
        keep_overlaps=args.keep_overlaps,
        max_error=args.max_error,
        include_dir=features_folder(args.font),
    )
    for warning in report.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    print(
        f"wrote {report.path}: {report.glyph_count} glyphs, outlines within {report.error_bound:.2f} units "
        f"of the source ({report.max_error:.2f} curve conversion + {report.rounding_error:.2f} rounding)"
    )
    return 0
