"""``glyphsmith convert INPUT -o OUTPUT``: formats by extension (.ufo/.otf/.ttf/.woff/.woff2 in; .ufo, or
.otf/.ttf/.woff2 built with the defaults of ``glyphsmith build``, out)."""

from __future__ import annotations

import argparse
import sys

from core.io import check_writable, features_folder, open_font, save_font

HELP = "convert a font: .ufo, .otf, .ttf, .woff or .woff2 in; .ufo, .otf, .ttf or .woff2 out"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("input", help="the font to read (.ufo, .otf, .ttf, .woff, .woff2)")
    parser.add_argument("-o", "--output", required=True, help="the font to write (.ufo, .otf, .ttf, .woff2)")


def run(args: argparse.Namespace) -> int:
    check_writable(args.output)
    warnings: list[str] = []
    font = open_font(args.input, warnings)
    for message in warnings:
        print(f"warning: {message}", file=sys.stderr)
    built: list[str] = []
    save_font(font, args.output, built, include_dir=features_folder(args.input))
    for message in built:
        print(f"warning: {message}", file=sys.stderr)
    print(f"{args.output}: {len(font.glyphs)} glyphs")
    return 0
