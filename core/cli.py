"""Headless subcommands of the ``glyphsmith`` command."""

from __future__ import annotations

import argparse
import sys

from core.errors import GlyphsmithError

SUBCOMMANDS: dict[str, str] = {}


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="glyphsmith")
    parser.add_subparsers(dest="command", required=True)
    return parser


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except GlyphsmithError as exc:
        print(f"glyphsmith: {exc}", file=sys.stderr)
        return 2
