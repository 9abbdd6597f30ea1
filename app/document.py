"""One open font: the model, where it lives on disk, and its undo stack.

Every edit goes through the undo stack as a QUndoCommand (app.commands); the document emits a signal
naming what changed so that the font grid, glyph windows and previews redraw only what they must.
"""

from __future__ import annotations

from functools import cached_property
from pathlib import Path

from fontTools.agl import UV2AGL
from PyQt6.QtCore import QObject, pyqtSignal
from PyQt6.QtGui import QUndoStack

from core.model import Font, Glyph


def new_font() -> Font:
    """A new font with empty glyphs for printable ASCII, as a designer expects to start from."""
    font = Font()
    for code in range(0x20, 0x7F):
        width = 250.0 if code == 0x20 else 500.0
        font.add_glyph(Glyph(UV2AGL[code], [code], width))
    return font


class FontDocument(QObject):
    """The font being edited. Windows observe it; commands change it."""

    glyphChanged = pyqtSignal(str)  # the outline or metrics of one glyph changed
    glyphListChanged = pyqtSignal()  # glyphs were added, removed, renamed or reordered
    infoChanged = pyqtSignal()  # font info (names, vertical metrics) changed
    pathChanged = pyqtSignal()  # saved under a new path

    def __init__(self, font: Font, path: Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.font = font
        self.path = path
        self.imported_from: Path | None = None  # the binary font this document was imported from
        self.warnings: list[str] = []  # what the reader noticed when opening (shown once)
        self.undo_stack = QUndoStack(self)

    def saved_as(self, path: Path) -> None:
        """Record a successful save: the document now lives at ``path`` and has no unsaved changes."""
        moved = path != self.path
        self.path = path
        self.undo_stack.setClean()
        if moved:
            self.pathChanged.emit()

    @cached_property
    def outlines(self):
        """The document's glyph outlines as QPainterPaths (app.outline.OutlineCache), shared by its views."""
        from app.outline import OutlineCache

        return OutlineCache(self)

    @cached_property
    def shaper(self):
        """Shapes preview text in this font (app.preview.Shaper), shared by its previews."""
        from app.preview import Shaper

        return Shaper(self)

    @property
    def modified(self) -> bool:
        return not self.undo_stack.isClean()

    @property
    def display_name(self) -> str:
        if self.path is not None:
            return self.path.name
        return f"{self.imported_from.name} (imported)" if self.imported_from else "Untitled"

    def glyph_names(self) -> list[str]:
        return [g.name for g in self.font.ordered_glyphs()]
