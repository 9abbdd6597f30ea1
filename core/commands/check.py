"""``glyphsmith check FONT``: report outline problems; exit 1 when there are errors, 0 on warnings only."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from core.io import open_font
from core.io.export.check import ERROR, check_font

HELP = "check a font's outlines (open contours, direction, self-intersections, extrema, ...)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("font", help="the font to check (.ufo, .otf, .ttf)")


def run(args: argparse.Namespace) -> int:
    warnings: list[str] = []
    font = open_font(args.font, warnings)
    for warning in warnings:
        print(f"warning: {warning}", file=sys.stderr)
    truetype = Path(args.font).suffix.lower() == ".ttf"
    problems = check_font(font, truetype=truetype)
    errors = sum(p.severity == ERROR for p in problems)
    glyphs = len({p.glyph for p in problems})
    warnings = len(problems) - errors
    print(f"{args.font}: {errors} errors, {warnings} warnings in {glyphs} of {len(font.glyphs)} glyphs")
    for problem in problems:
        print(f"  {problem}")
    return 1 if errors else 0
