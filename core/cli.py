"""Headless subcommands of the ``glyphsmith`` command.

Each subcommand lives in its own module under ``core.commands`` with ``HELP`` (one line),
``add_arguments(parser)`` and ``run(args) -> int``; it is imported only when used, so the
command starts fast. User errors (GlyphsmithError, missing files) print one line and exit 2.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from core.errors import GlyphsmithError
from core.startup import imports_uncollected

# name -> module; add one line per subcommand.
SUBCOMMANDS: dict[str, str] = {
    "convert": "core.commands.convert",
    "info": "core.commands.info",
    "build": "core.commands.build",
    "check": "core.commands.check",
    "svg": "core.commands.svg",
    "trace": "core.commands.trace",
}


def main(argv: list[str]) -> int:
    try:
        return _dispatch(argv)
    except KeyboardInterrupt:  # Ctrl-C: one line and the shell's status for SIGINT, no traceback
        print(f"glyphsmith {argv[0] if argv else ''}: interrupted".replace(" :", ":"), file=sys.stderr)
        return 130


def _dispatch(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="glyphsmith")
    sub = parser.add_subparsers(dest="command", required=True)
    name = argv[0] if argv else ""
    for cmd, module_name in SUBCOMMANDS.items():
        if cmd == name:
            with imports_uncollected():
                module = importlib.import_module(module_name)
            p = sub.add_parser(cmd, help=module.HELP, description=module.HELP)
            module.add_arguments(p)
            p.set_defaults(func=module.run)
        elif name not in SUBCOMMANDS:  # only a wrong name needs the others, to list them (each is ~0.4 ms)
            sub.add_parser(cmd)
    args = parser.parse_args(argv)
    try:
        code = args.func(args)
        sys.stdout.flush()
        return code
    except GlyphsmithError as exc:
        print(f"glyphsmith {name}: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (`glyphsmith check FONT | head`): stop quietly, as Unix tools do.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
