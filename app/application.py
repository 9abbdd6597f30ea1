"""Start the editor: one QApplication, a font window for the font given (the bundled sample font
by default, a new font when there is none), and the offer to recover work after a crash."""

from __future__ import annotations

import sys
from pathlib import Path

from PyQt6.QtWidgets import QApplication, QMessageBox, QWidget

from app.autosave import load_recovery, pending_recoveries, remove_recovery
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


def offer_recovery(parent: QWidget | None) -> list[FontWindow]:
    """If an earlier session left unsaved work in the recovery folder, offer it back; recovered fonts open
    as unsaved documents (their recovery files are replaced by the new windows' own)."""
    notes = pending_recoveries()
    if not notes:
        return []
    answer = QMessageBox.question(
        parent,
        "Recover Unsaved Work",
        f"Glyphsmith did not close properly last time. Recover {len(notes)} font"
        f"{'s' if len(notes) != 1 else ''} with unsaved changes?",
        QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.Discard,
        QMessageBox.StandardButton.Yes,
    )
    windows = []
    for note in notes:
        if answer == QMessageBox.StandardButton.Yes:
            try:
                recovered = load_recovery(note)
            except (GlyphsmithError, OSError, ValueError, KeyError) as exc:
                QMessageBox.warning(parent, "Recover Unsaved Work", f"Could not recover {note.stem}: {exc}")
                continue
            is_ufo = recovered.source is not None and recovered.source.suffix.lower() == ".ufo"
            doc = FontDocument(recovered.font, recovered.source if is_ufo else None)
            doc.imported_from = None if is_ufo else recovered.source
            doc.undo_stack.resetClean()  # unsaved until the user saves
            window = FontWindow(doc)
            window.show()
            window.autosaver.save_now()
            windows.append(window)
        remove_recovery(note)
    return windows


def run(path: str | None = None) -> int:
    app = application()
    try:
        window = first_window(path)
    except GlyphsmithError as exc:
        print(f"glyphsmith: {exc}", file=sys.stderr)
        return 2
    window.show()
    offer_recovery(window)
    return app.exec()
