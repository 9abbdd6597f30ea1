"""Editor speed, offscreen (issue 6, must-show 7). Prints medians.

1. Dragging a node of a 300-node glyph: one mouse move on the canvas with the select tool (the tool moves
   the node, the scheme refits the changed segments, they are drawn again, the path is rebuilt, the
   inspector follows) plus a synchronous repaint of the canvas. Target <= 8 ms per move; printed as
   wall-clock and CPU time, which differ when other processes compete for the cores. Measured for a
   contour of rational cubics under the C1 scheme, the same under C2, and a mixed contour (lines,
   cubics, conics).
2. Opening a 500-glyph UFO and showing the font grid: read the UFO (core.io), build the window, paint the
   visible cells. Target <= 2 s. Printed in all and split into reading and showing.
"""

from __future__ import annotations

import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from PyQt6.QtCore import QPoint, Qt  # noqa: E402
from PyQt6.QtTest import QTest  # noqa: E402

from app.application import SAMPLE_FONT, application  # noqa: E402
from app.document import FontDocument  # noqa: E402
from app.windows.font_window import FontWindow, load_document  # noqa: E402
from app.windows.glyph_window import GlyphWindow  # noqa: E402
from core.io.ufo import read_font, write_font  # noqa: E402
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind  # noqa: E402

NODES = 300
MOVES = 200
OPEN_RUNS = 3
GLYPHS = 500


def big_glyph(kind: str) -> Glyph:
    """A wavy ring of NODES nodes (radius 300 about (500, 350))."""
    nodes, segments = [], []
    for k in range(NODES):
        a = 2 * math.pi * k / NODES
        r = 300 + 12 * math.sin(9 * a)
        nodes.append(Node(500 + r * math.cos(a), 350 + r * math.sin(a), NodeType.SMOOTH))
    for k in range(NODES):
        if kind == "mixed":
            choice = k % 3
            if choice == 0:
                segments.append(Segment(SegmentKind.LINE))
                nodes[k].type = nodes[(k + 1) % NODES].type = NodeType.CORNER
            elif choice == 1:
                p, q = nodes[k], nodes[(k + 1) % NODES]
                mid = ((p.x + q.x) / 2 * 1.01 - 5, (p.y + q.y) / 2 * 1.01 - 3.5)
                segments.append(Segment(SegmentKind.CONIC, [mid], {"weight": 0.8}))
            else:
                p, q = nodes[k], nodes[(k + 1) % NODES]
                h0 = (p.x + (q.x - p.x) / 3, p.y + (q.y - p.y) / 3)
                h1 = (p.x + 2 * (q.x - p.x) / 3, p.y + 2 * (q.y - p.y) / 3)
                segments.append(Segment(SegmentKind.CUBIC, [h0, h1]))
        else:
            segments.append(Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 3.5, "w": 3.5}))
    params = {"continuity": kind} if kind in ("c1", "c2") else {}
    return Glyph("big", [], 1000.0, [Contour(nodes, segments, True, params)])


def drag_bench(kind: str) -> tuple[float, float, float]:
    """Median ms per mouse move (event + repaint) in wall-clock and in CPU time (the difference is time
    spent waiting for a core on a busy machine), and the median number of segments refitted."""
    font = Font()
    font.add_glyph(big_glyph(kind))
    doc = FontDocument(font)
    window = GlyphWindow(doc, font.glyphs["big"])
    window.resize(1000, 800)
    window.show()
    QTest.qWaitForWindowExposed(window)
    canvas = window.canvas
    canvas.snap_to_grid = False
    node = font.glyphs["big"].contours[0].nodes[NODES // 4]
    start = canvas.to_screen(node.x, node.y).toPoint()
    refitted = []
    real_update = canvas.scene.update
    canvas.scene.update = lambda changed: refitted.append(real_update(changed)) or refitted[-1]
    QTest.mousePress(canvas, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    times, cpu = [], []
    for i in range(MOVES):
        pos = start + QPoint(round(20 * math.cos(i / 7)), round(20 * math.sin(i / 5)))
        t0, c0 = time.perf_counter(), time.process_time()
        QTest.mouseMove(canvas, pos)
        canvas.repaint()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    QTest.mouseRelease(canvas, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    window.close()
    return statistics.median(times) * 1e3, statistics.median(cpu) * 1e3, statistics.median(refitted)


def make_font_ufo(folder: Path) -> Path:
    """A 500-glyph UFO made of the sample font's glyphs under new names (lines, cubics, conics, rational
    cubics), as a designer's font in progress would be."""
    sample = read_font(SAMPLE_FONT)
    drawn = [g for g in sample.ordered_glyphs() if g.contours]
    font = Font(info=sample.info)
    for k in range(GLYPHS):
        glyph = drawn[k % len(drawn)].copy()
        glyph.name = f"g{k:03d}"
        glyph.unicodes = [0xE000 + k]
        glyph.components = []
        font.add_glyph(glyph)
    path = folder / "Big.ufo"
    write_font(font, path)
    return path


def open_bench(path: Path) -> tuple[float, ...]:
    """Median seconds: in all, reading the UFO (core.io), building the window and painting the grid;
    and the CPU seconds in all."""
    totals, reads, shows, cpu = [], [], [], []
    for _ in range(OPEN_RUNS):
        c0 = time.process_time()
        t0 = time.perf_counter()
        doc = load_document(path)
        t1 = time.perf_counter()
        window = FontWindow(doc)
        window.resize(1200, 900)
        window.show()
        QTest.qWaitForWindowExposed(window)
        window.grid.viewport().repaint()
        t2 = time.perf_counter()
        totals.append(t2 - t0)
        cpu.append(time.process_time() - c0)
        reads.append(t1 - t0)
        shows.append(t2 - t1)
        window.close()
    return tuple(statistics.median(v) for v in (totals, reads, shows, cpu))


def main() -> int:
    app = application()  # noqa: F841 (kept alive for the whole run)
    for kind, label in (("c1", "rational cubic, C1"), ("c2", "rational cubic, C2"), ("mixed", "mixed")):
        ms, cpu, refits = drag_bench(kind)
        print(
            f"drag a node of a {NODES}-node glyph ({label}): median {ms:.2f} ms per move, {cpu:.2f} ms CPU "
            f"(refit + repaint; {refits:g} segments refitted), target <= 8 ms"
        )
    with tempfile.TemporaryDirectory() as folder:
        path = make_font_ufo(Path(folder))
        total, read, show, cpu = open_bench(path)
    print(
        f"open a {GLYPHS}-glyph UFO and show the grid: median {total:.2f} s, {cpu:.2f} s CPU (reading the "
        f"UFO {read:.2f} s, window and grid {show:.2f} s), target <= 2 s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
