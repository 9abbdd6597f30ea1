"""The ``glyphsmith`` command: headless subcommands go to core.cli, anything else opens the editor."""

from __future__ import annotations

import argparse
import sys

import core
from core import cli


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in cli.SUBCOMMANDS:
        return cli.main(argv)
    parser = argparse.ArgumentParser(
        prog="glyphsmith",
        description="Design font outlines. Subcommands: "
        + ", ".join(cli.SUBCOMMANDS)
        + " (see SUBCOMMAND --help).",
    )
    parser.add_argument("font", nargs="?", help="a font to open (.ufo, .otf, .ttf)")
    parser.add_argument("--version", action="version", version=f"glyphsmith {core.__version__}")
    args = parser.parse_args(argv)
    from app.application import run

    return run(args.font)
