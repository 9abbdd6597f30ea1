"""Trace fidelity with each corner detector: the shared trace benchmark, one tracer per detector.

Runs ../shared/bench/trace_bench.py (see its README; $TRACE_BENCH overrides the path) on DejaVu Sans at
150 ppem, binary renders, 28 glyphs chosen for their mix of corners and curves (all 62 alphanumerics and
8 tracers take longer than the 2 minutes a bench may), with `glyphsmith trace --corners METHOD` for the
capture pipeline's own detector (twoscale) and every detector of core.capture.corners at the book's
default parameters ($GLYPHSMITH overrides the command), and prints the benchmark's pooled table, one row
per detector. Skipped, with a note, when the benchmark or the tracer is missing.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

from core.capture.corners import BOOK_DETECTORS

ROOT = Path(__file__).resolve().parent.parent
CHARS = "ABEGHKMORSVWaefgkmnorsxy2358"


def trace_bench() -> Path | None:
    candidates = [os.environ.get("TRACE_BENCH", "")]
    candidates += [up / "shared/bench/trace_bench.py" for up in (ROOT.parent, ROOT.parent.parent)]
    return next((Path(c) for c in candidates if c and Path(c).is_file()), None)


def glyphsmith() -> str:
    return os.environ.get("GLYPHSMITH") or shlex.quote(str(Path(sys.executable).parent / "glyphsmith"))


def pooled_table(markdown: str) -> str:
    """The benchmark's "Per tracer, all fonts / sizes pooled" table."""
    lines = markdown.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Per tracer, all fonts"))
    table = []
    for line in lines[start + 1 :]:
        if table and not line.startswith("|"):
            break
        if line.startswith("|"):
            table.append(line)
    return "\n".join(table)


def main() -> int:
    print(f"### Trace fidelity per corner detector (DejaVu Sans, 150 ppem, binary, {CHARS})\n")
    bench = trace_bench()
    try:
        import core.capture.trace  # noqa: F401
    except ImportError:
        bench = None
    if bench is None:
        print("skipped: the trace benchmark or core.capture.trace is not available\n")
        return 0
    command = f"{glyphsmith()} trace {{inputs}} --out-dir {{outdir}} --format svg"
    tracers = [f"twoscale={command}"] + [f"{m}={command} --corners {m}" for m in BOOK_DETECTORS]
    args = [sys.executable, str(bench), "--font", "DejaVuSans.ttf", "--ppem", "150", "--chars", CHARS]
    for tracer in tracers:
        args += ["--tracer", tracer]
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        print(f"trace benchmark failed ({done.returncode}):\n\n```\n{done.stderr[-2000:]}\n```\n")
        return 1
    print(pooled_table(done.stdout))
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
