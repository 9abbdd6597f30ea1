"""Take the README's screenshots of the editor, offscreen: ``python -m app.screenshot [FOLDER]``.

Opens the bundled sample font, shows the font window with its grid and preview, and a glyph window on
"n" (rational cubic and line segments, shape-parameter knobs, a selected segment in the inspector,
curvature comb on), and saves them as ``font-window.png`` and ``glyph-window.png`` in FOLDER (default:
docs/ in the repository).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent.parent / "docs"


def take_screenshots(folder: Path) -> list[Path]:
    from PyQt6.QtTest import QTest

    from app.application import SAMPLE_FONT, application
    from app.windows.font_window import FontWindow, load_document

    app = application()
    window = FontWindow(load_document(SAMPLE_FONT))
    window.resize(900, 640)
    window.show()
    QTest.qWaitForWindowExposed(window)
    glyph_window = window.open_glyph("n")
    glyph_window.resize(1100, 760)
    QTest.qWaitForWindowExposed(glyph_window)
    canvas = glyph_window.canvas
    canvas.fit()
    contour = next(ci for ci, c in enumerate(canvas.glyph.contours) if any(s.params for s in c.segments))
    segment = next(si for si, s in enumerate(canvas.glyph.contours[contour].segments) if s.params)
    n = len(canvas.glyph.contours[contour].nodes)
    canvas.selection.nodes = {(contour, segment), (contour, (segment + 1) % n)}
    canvas.show_comb = True
    canvas.selectionChanged.emit()
    app.processEvents()
    folder.mkdir(parents=True, exist_ok=True)
    shots = [(window, folder / "font-window.png"), (glyph_window, folder / "glyph-window.png")]
    for widget, path in shots:
        if not widget.grab().save(str(path)):
            raise OSError(f"could not write {path}")
    window.doc.undo_stack.setClean()
    window.close()
    return [path for _widget, path in shots]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    for path in take_screenshots(Path(argv[0]) if argv else DOCS):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
