"""Start the editor: one QApplication, a font window for the font given (the bundled sample font
by default, a new font when there is none), and the offer to recover work after a crash."""

from __future__ import annotations

import sys
from pathlib import Path

from PyQt6.QtWidgets import QApplication

from app.document import FontDocument, new_font
from app.windows.font_window import FontWindow, load_document
from core.errors import GlyphsmithError

SAMPLE_FONT = Path(__file__).resolve().parent.parent / "resources" / "Sample.ufo"


def application() -> QApplication:
    """The QApplication, created once with the names QSettings uses."""
    app = QApplication.instance()
    if app is None:
        app = QApplication(sys.argv[:1])
    app.setOrganizationName("Glyphsmith")
    app.setApplicationName("Glyphsmith")
    app.setApplicationDisplayName("Glyphsmith")
    return app


def first_window(path: str | Path | None) -> FontWindow:
    """The window shown at start: the given font, else the sample font, else a new font."""
    if path is None and SAMPLE_FONT.exists():
        path = SAMPLE_FONT
    doc = load_document(Path(path)) if path is not None else FontDocument(new_font())
    return FontWindow(doc)


def run(path: str | None = None) -> int:
    app = application()
    try:
        window = first_window(path)
    except GlyphsmithError as exc:
        print(f"glyphsmith: {exc}", file=sys.stderr)
        return 2
    window.show()
    return app.exec()
