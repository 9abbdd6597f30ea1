"""Autosave to a recovery file, and the offer to recover after a crash.

While a document has unsaved changes, its font is written every ``INTERVAL_MS`` as a UFO (atomically, by
core.io.ufo) into the recovery folder (the application data folder's ``recovery``), with a small JSON
note of where it came from. Saving or closing the document deletes its recovery files, so whatever is
left there at start-up was left by a session that ended without closing: the application offers it back.
"""

from __future__ import annotations

import json
import shutil
import uuid
from dataclasses import dataclass
from pathlib import Path

from PyQt6.QtCore import QObject, QStandardPaths, QTimer

from app.document import FontDocument
from core.errors import GlyphsmithError
from core.io.ufo import read_font, write_font
from core.model import Font

INTERVAL_MS = 30_000


def recovery_dir() -> Path:
    base = Path(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation))
    return base / "recovery"


@dataclass
class Recovered:
    font: Font
    source: Path | None  # the file the work came from, if any
    name: str


class Autosaver(QObject):
    """Writes one document's recovery file while it has unsaved changes."""

    def __init__(self, doc: FontDocument, interval_ms: int = INTERVAL_MS) -> None:
        super().__init__(doc)
        self.doc = doc
        stem = uuid.uuid4().hex
        self.ufo = recovery_dir() / f"{stem}.ufo"
        self.note = recovery_dir() / f"{stem}.json"
        self._saved_index: int | None = None
        self.timer = QTimer(self)
        self.timer.setInterval(interval_ms)
        self.timer.timeout.connect(self.save_now)
        self.timer.start()
        doc.undo_stack.cleanChanged.connect(self._clean_changed)

    def save_now(self) -> bool:
        """Write the recovery file if there are changes since the last one. False if writing failed."""
        stack = self.doc.undo_stack
        if not self.doc.modified or stack.index() == self._saved_index:
            return True
        try:
            self.ufo.parent.mkdir(parents=True, exist_ok=True)
            write_font(self.doc.font, self.ufo)
            source = str(self.doc.path or self.doc.imported_from or "")
            self.note.write_text(json.dumps({"source": source, "name": self.doc.display_name}))
        except (GlyphsmithError, OSError):
            return False
        self._saved_index = stack.index()
        return True

    def _clean_changed(self, clean: bool) -> None:
        if clean:
            self.discard()

    def discard(self) -> None:
        """Remove the recovery files (the work is saved, or the user chose to drop it)."""
        shutil.rmtree(self.ufo, ignore_errors=True)
        self.note.unlink(missing_ok=True)
        self._saved_index = None


def pending_recoveries() -> list[Path]:
    """Recovery notes left by sessions that did not close their documents."""
    folder = recovery_dir()
    return sorted(folder.glob("*.json")) if folder.is_dir() else []


def load_recovery(note: Path) -> Recovered:
    data = json.loads(note.read_text())
    source = Path(data["source"]) if data.get("source") else None
    return Recovered(read_font(note.with_suffix(".ufo")), source, data.get("name", "Recovered"))


def remove_recovery(note: Path) -> None:
    shutil.rmtree(note.with_suffix(".ufo"), ignore_errors=True)
    note.unlink(missing_ok=True)
