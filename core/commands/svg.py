"""``glyphsmith svg FONT (--glyph NAME | --text TEXT) -o OUT.svg``: a preview for the web (core.io.svg)."""

from __future__ import annotations

import argparse
import sys

from core.errors import GlyphsmithError
from core.io import open_font
from core.io.svg import glyph_svg, text_svg, write_svg

HELP = "write one glyph, or a text set in the font (HarfBuzz), as SVG"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("font", help="the font (.ufo, .otf, .ttf)")
    what = parser.add_mutually_exclusive_group(required=True)
    what.add_argument("--glyph", metavar="NAME", help="the glyph to draw")
    what.add_argument("--text", help="the text to set (\\n starts a new line)")
    parser.add_argument("-o", "--output", required=True, help="the SVG file to write")
    parser.add_argument(
        "--size", type=float, default=None, metavar="PX", help="pixels per em (default: none)"
    )


def run(args: argparse.Namespace) -> int:
    warnings: list[str] = []
    font = open_font(args.font, warnings)
    for warning in warnings:
        print(f"warning: {warning}", file=sys.stderr)
    if args.glyph is not None:
        if args.glyph not in font.glyphs:
            raise GlyphsmithError(f"{args.font}: no glyph named {args.glyph!r}")
        svg = glyph_svg(font, args.glyph, args.size)
    else:
        svg = text_svg(font, args.text.replace("\\n", "\n"), args.size)
    write_svg(svg, args.output)
    print(f"wrote {args.output}")
    return 0
