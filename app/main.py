"""The ``glyphsmith`` command: headless subcommands go to core.cli, anything else opens the editor."""

from __future__ import annotations

import argparse
import atexit
import os
import sys

import core
from core import cli


def main(argv: list[str] | None = None) -> int:
    """The program (``argv`` None: the command line) or, for tests, one call of it."""
    program = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in cli.SUBCOMMANDS:
        code = cli.main(argv)
        if program:
            _end_process(code)
        return code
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


def _end_process(code: int) -> None:
    """End a headless command's process without the interpreter's teardown, when nothing waits for it.

    Freeing numpy's, OpenCV's and the pipeline's modules object by object costs a ``glyphsmith trace`` ~20 ms
    after its last file is written and closed. Only the standard streams may still hold output: they are
    flushed (a failure is exit status 120, as Python's own exit gives). Anything registered to run at exit
    (logging, temporary folders) or a thread still alive means the ordinary exit."""
    pending = getattr(atexit, "_ncallbacks", lambda: 1)()
    threads = sys.modules.get("threading")
    if pending or (threads is not None and threads.active_count() > 1):
        return
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            code = 120
    os._exit(code)
