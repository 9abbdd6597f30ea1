"""The ``glyphsmith`` command: headless subcommands go to core.cli, anything else opens the editor."""

import os
import signal
import sys


def _interrupted_while_starting(signum, frame) -> None:
    """Ctrl-C before the command has started: one line and status 130, as core.cli gives later, not a
    traceback through the imports."""
    os.write(2, b"glyphsmith: interrupted\n")
    os._exit(130)


_sigint = signal.signal(signal.SIGINT, _interrupted_while_starting)

import argparse  # noqa: E402
import atexit  # noqa: E402

import core  # noqa: E402
from core import cli  # noqa: E402

signal.signal(signal.SIGINT, _sigint)  # from here core.cli (or Qt) handles Ctrl-C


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
