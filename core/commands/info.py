"""``glyphsmith info FONT``: names, metrics and outline statistics of a font (.ufo, .otf, .ttf)."""

from __future__ import annotations

import argparse
import sys
from collections import Counter

from core.io import open_font
from core.model import Font, NodeType, SegmentKind

HELP = "show a font's names, metrics and contour/segment statistics"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("font", help="the font to describe (.ufo, .otf, .ttf, .woff, .woff2)")


def describe(font: Font) -> list[tuple[str, str]]:
    """Label/value lines: what a designer checks first about a font."""
    info = font.info
    contours = [c for g in font.glyphs.values() for c in g.contours]
    segments = Counter(s.kind for c in contours for s in c.segments)
    nodes = Counter(n.type for c in contours for n in c.nodes)
    return [
        ("family", info.family_name),
        ("style", info.style_name),
        ("version", f"{info.version_major}.{info.version_minor:03d}"),
        ("glyphs", str(len(font.glyphs))),
        ("units per em", _num(info.units_per_em)),
        ("ascender", _num(info.ascender)),
        ("descender", _num(info.descender)),
        ("x height", _num(info.x_height)),
        ("cap height", _num(info.cap_height)),
        ("contours", f"{len(contours)} ({sum(not c.closed for c in contours)} open)"),
        ("components", str(sum(len(g.components) for g in font.glyphs.values()))),
        ("segments", f"{sum(segments.values())}: " + ", ".join(f"{segments[k]} {k}" for k in SegmentKind)),
        ("nodes", f"{sum(nodes.values())}: " + ", ".join(f"{nodes[t]} {t}" for t in NodeType)),
        ("kerning pairs", str(len(font.kerning))),
        ("layers", layers_summary(font)),
    ]


def layers_summary(font: Font) -> str:
    """The default layer (the one edited and exported) and the others with their glyph counts."""
    counts = [(layer.name, len(layer.glyphs)) for layer in font.layers]
    others = "".join(f", {name} ({n} glyph{'' if n == 1 else 's'}, kept)" for name, n in counts)
    return f"{font.default_layer.name} (edited){others}"


def _num(value: float) -> str:
    return f"{value:g}"


def run(args: argparse.Namespace) -> int:
    warnings: list[str] = []
    font = open_font(args.font, warnings)
    for message in warnings:
        print(f"warning: {message}", file=sys.stderr)
    lines = describe(font)
    width = max(len(label) for label, _ in lines)
    for label, value in lines:
        print(f"{label + ':':<{width + 1}} {value}")
    return 0
