"""The font window: the glyph grid, the File/Edit/Glyph menus, and the document's life cycle
(new, open, import, save, save as, recent files, the unsaved-changes prompt)."""

from __future__ import annotations

from pathlib import Path

from PyQt6.QtCore import Qt, pyqtSignal
from PyQt6.QtGui import QAction, QCloseEvent, QKeySequence
from PyQt6.QtWidgets import QApplication, QFileDialog, QInputDialog, QLabel, QMainWindow, QMessageBox

from app.autosave import Autosaver
from app.background import IMAGE_FILTER
from app.commands import AddGlyphs, DeleteGlyphs, EditFontInfo, RenameGlyph, SetUnicodes
from app.dialogs.batch_import import import_images
from app.dialogs.export import ExportDialog
from app.dialogs.font_info import FontInfoDialog
from app.document import FontDocument, new_font
from app.preview import PreviewPanel
from app.recent import add_recent_file, clear_recent_files, recent_files
from app.shortcuts import set_shortcut
from app.windows.glyph_grid import GlyphGrid
from app.windows.glyph_window import GlyphWindow
from core.commands.info import layers_summary
from core.errors import GlyphsmithError
from core.io import open_font
from core.io.ufo import write_font
from core.model import Glyph

FONT_FILTER = "Fonts (*.ufo *.otf *.ttf);;UFO (*.ufo);;OpenType (*.otf *.ttf)"
BINARY_FILTER = "OpenType (*.otf *.ttf)"

# Open font windows; a window leaves this set when it closes.
WINDOWS: set[FontWindow] = set()


def load_document(path: Path) -> FontDocument:
    """Open a font as a document. A UFO is saved back in place; an OTF/TTF is imported, so saving it asks
    for a UFO path. What the reader noticed (outlines changed by another editor, data it could not keep)
    is kept in ``doc.warnings`` for the window to show."""
    warnings: list[str] = []
    font = open_font(path, warnings)
    is_ufo = path.suffix.lower() == ".ufo"
    doc = FontDocument(font, path if is_ufo else None)
    if not is_ufo:
        doc.imported_from = path
    doc.warnings = warnings
    return doc


class FontWindow(QMainWindow):
    """One window per open font. Emits glyphOpened(name) when a glyph window is shown for it."""

    glyphOpened = pyqtSignal(str)

    def __init__(self, doc: FontDocument, parent=None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.grid = GlyphGrid(doc, doc.outlines, self)
        self.preview = PreviewPanel(doc, self)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.preview)
        self.setCentralWidget(self.grid)
        self.glyph_windows: dict[int, GlyphWindow] = {}
        self.grid.glyphActivated.connect(self.open_glyph)
        self.resize(760, 560)
        self.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        WINDOWS.add(self)
        self.autosaver = Autosaver(doc)
        self._build_actions()
        doc.setParent(self)
        doc.undo_stack.cleanChanged.connect(self._clean_changed)
        doc.pathChanged.connect(self._update_title)
        doc.glyphListChanged.connect(self._close_removed_glyph_windows)
        self._update_title()
        self.setWindowModified(doc.modified)
        # Other layers are kept on saving but not shown or edited anywhere else: name them here.
        self.layers_label = QLabel(f"Layers: {layers_summary(doc.font)}" if doc.font.layers else "")
        self.layers_label.setToolTip(
            "Only the default layer is edited and exported; the others are saved as they were read."
        )
        self.statusBar().addPermanentWidget(self.layers_label)
        for warning in doc.warnings:
            self.statusBar().showMessage(warning)

    # -- actions -------------------------------------------------------------------------------------
    def _action(self, menu, text: str, slot, shortcut=None) -> QAction:
        action = QAction(text, self)
        set_shortcut(action, shortcut)
        action.triggered.connect(lambda _checked=False: slot())
        menu.addAction(action)
        return action

    def _build_actions(self) -> None:
        file = self.menuBar().addMenu("&File")
        self._action(file, "&New Font", self.new_window, QKeySequence.StandardKey.New)
        self._action(file, "&Open…", self.open_dialog, QKeySequence.StandardKey.Open)
        self.recent_menu = file.addMenu("Open &Recent")
        self.recent_menu.aboutToShow.connect(self._fill_recent_menu)
        self._action(file, "&Import OpenType…", self.import_dialog, "Ctrl+Shift+I")
        self._action(file, "Import &Images…", self.import_images_dialog, "Ctrl+Alt+Shift+I")
        file.addSeparator()
        self._action(file, "&Save", self.save, QKeySequence.StandardKey.Save)
        self._action(file, "Save &As…", self.save_as, QKeySequence.StandardKey.SaveAs)
        self._action(file, "&Export…", self.export_dialog, "Ctrl+E")
        file.addSeparator()
        self._action(file, "&Close", self.close, QKeySequence.StandardKey.Close)
        self._action(file, "&Quit", QApplication.closeAllWindows, "Ctrl+Q")
        edit = self.menuBar().addMenu("&Edit")
        stack = self.doc.undo_stack
        self.undo_action = stack.createUndoAction(self, "&Undo")
        self.undo_action.setShortcuts(QKeySequence.StandardKey.Undo)
        self.redo_action = stack.createRedoAction(self, "&Redo")
        self.redo_action.setShortcuts(QKeySequence.StandardKey.Redo)
        edit.addActions([self.undo_action, self.redo_action])
        glyph = self.menuBar().addMenu("&Glyph")
        self._action(edit, "&Font Info…", self.font_info_dialog, "Ctrl+Alt+I")
        self._action(glyph, "&Add Glyphs…", self.add_glyphs_dialog, "Ctrl+Shift+N")
        self._action(glyph, "&Rename Glyph…", self.rename_glyph_dialog, "F2")
        self._action(glyph, "Set &Unicode…", self.unicode_dialog, "Ctrl+U")
        self._action(glyph, "&Delete Glyphs", self.delete_selected_glyphs, QKeySequence.StandardKey.Delete)

    def _clean_changed(self, clean: bool) -> None:
        self.setWindowModified(not clean)

    def _update_title(self) -> None:
        self.setWindowTitle(f"{self.doc.display_name}[*] — Glyphsmith")

    # -- files -------------------------------------------------------------------------------------
    def new_window(self) -> FontWindow:
        window = FontWindow(FontDocument(new_font()))
        window.show()
        return window

    def open_path(self, path: Path) -> FontWindow | None:
        """Open a font in a new window; a file that cannot be read is reported, nothing else changes."""
        try:
            doc = load_document(Path(path))
        except GlyphsmithError as exc:
            QMessageBox.critical(self, "Open Font", str(exc))
            return None
        add_recent_file(doc.path or doc.imported_from)
        window = FontWindow(doc)
        window.show()
        return window

    def open_dialog(self) -> None:
        name, _ = QFileDialog.getOpenFileName(self, "Open Font", "", FONT_FILTER)
        if name:
            self.open_path(Path(name))

    def import_dialog(self) -> None:
        name, _ = QFileDialog.getOpenFileName(self, "Import OpenType Font", "", BINARY_FILTER)
        if name:
            self.open_path(Path(name))

    def import_images_dialog(self) -> None:
        names, _ = QFileDialog.getOpenFileNames(self, "Import Images", "", IMAGE_FILTER)
        if names:
            imported, failures = import_images(self, self.doc, [Path(n) for n in names])
            message = f"Imported {len(imported)} of {len(names)} images."
            if failures:
                QMessageBox.warning(self, "Import Images", message + "\n" + "\n".join(failures))
            self.statusBar().showMessage(message)

    def _fill_recent_menu(self) -> None:
        self.recent_menu.clear()
        for path in recent_files():
            action = self.recent_menu.addAction(str(path))
            action.triggered.connect(lambda _checked=False, p=path: self.open_path(p))
        self.recent_menu.addSeparator()
        self.recent_menu.addAction("Clear Menu", clear_recent_files)

    def save(self) -> bool:
        if self.doc.path is None:
            return self.save_as()
        return self.save_to(self.doc.path)

    def save_as(self) -> bool:
        suggested = self.doc.imported_from.with_suffix(".ufo") if self.doc.imported_from else "Untitled.ufo"
        name, _ = QFileDialog.getSaveFileName(self, "Save Font As", str(suggested), "UFO (*.ufo)")
        if not name:
            return False
        path = Path(name)
        return self.save_to(path if path.suffix.lower() == ".ufo" else path.with_suffix(".ufo"))

    def save_to(self, path: Path) -> bool:
        """Write the font as a UFO (atomically, by core.io.ufo); on failure the old file is intact."""
        try:
            write_font(self.doc.font, path)
        except (GlyphsmithError, OSError) as exc:
            QMessageBox.critical(self, "Save Font", f"Could not save {path}: {exc}")
            return False
        self.doc.saved_as(path)
        add_recent_file(path)
        return True

    def export_dialog(self) -> None:
        ExportDialog(self.doc, self).exec()

    def font_info_dialog(self) -> None:
        dialog = FontInfoDialog(self.doc.font.info, self)
        if dialog.exec() == FontInfoDialog.DialogCode.Accepted:
            info = dialog.info()
            if info != self.doc.font.info:
                self.doc.undo_stack.push(EditFontInfo(self.doc, info))

    # -- glyphs --------------------------------------------------------------------------------------
    def open_glyph(self, name: str) -> GlyphWindow:
        """Show the glyph's editing window (one per glyph, raised if already open)."""
        glyph = self.doc.font.glyphs[name]
        window = self.glyph_windows.get(id(glyph))
        if window is None:
            window = GlyphWindow(self.doc, glyph, self)
            self.glyph_windows[id(glyph)] = window
        window.show()
        window.raise_()
        window.activateWindow()
        self.glyphOpened.emit(name)
        return window

    def _close_removed_glyph_windows(self) -> None:
        alive = {id(g) for g in self.doc.font.glyphs.values()}
        for key in [k for k in self.glyph_windows if k not in alive]:
            self.glyph_windows.pop(key).close()

    def add_glyphs(self, names: list[str]) -> list[str]:
        """Add empty glyphs for the names not in the font yet (a one-character name gets its unicode)."""
        fresh = [n for n in dict.fromkeys(names) if n and n not in self.doc.font.glyphs]
        if fresh:
            glyphs = [Glyph(n, [ord(n)] if len(n) == 1 else [], 500.0) for n in fresh]
            self.doc.undo_stack.push(AddGlyphs(self.doc, glyphs))
        return fresh

    def add_glyphs_dialog(self) -> None:
        text, ok = QInputDialog.getText(self, "Add Glyphs", "Glyph names (separated by spaces):")
        if ok:
            self.add_glyphs(text.split())

    def rename_glyph(self, old: str, new: str) -> None:
        if new and new != old:
            if new in self.doc.font.glyphs:
                QMessageBox.warning(self, "Rename Glyph", f"A glyph named {new!r} already exists.")
                return
            self.doc.undo_stack.push(RenameGlyph(self.doc, old, new))
            self.grid.select_name(new)

    def rename_glyph_dialog(self) -> None:
        names = self.grid.selected_names()
        if len(names) == 1:
            new, ok = QInputDialog.getText(self, "Rename Glyph", f"New name for {names[0]}:", text=names[0])
            if ok:
                self.rename_glyph(names[0], new.strip())

    def set_unicodes(self, name: str, text: str) -> bool:
        """Set a glyph's code points from hex text ("0041", "U+0041 00C0"); False if the text is not valid."""
        try:
            codes = [int(part.upper().removeprefix("U+"), 16) for part in text.replace(",", " ").split()]
        except ValueError:
            return False
        if any(not 0 <= code <= 0x10FFFF for code in codes):
            return False
        if codes != self.doc.font.glyphs[name].unicodes:
            self.doc.undo_stack.push(SetUnicodes(self.doc, name, codes))
        return True

    def unicode_dialog(self) -> None:
        names = self.grid.selected_names()
        if len(names) != 1:
            return
        current = " ".join(f"{c:04X}" for c in self.doc.font.glyphs[names[0]].unicodes)
        text, ok = QInputDialog.getText(
            self, "Set Unicode", f"Code points of {names[0]} (hex):", text=current
        )
        if ok and not self.set_unicodes(names[0], text):
            QMessageBox.warning(self, "Set Unicode", f"{text!r} is not a list of hexadecimal code points.")

    def delete_selected_glyphs(self) -> None:
        names = self.grid.selected_names()
        if names:
            self.doc.undo_stack.push(DeleteGlyphs(self.doc, names))

    # -- closing -------------------------------------------------------------------------------------
    def closeEvent(self, event: QCloseEvent) -> None:
        if self.maybe_save():
            for window in list(self.glyph_windows.values()):
                window.close()
            self.autosaver.discard()
            WINDOWS.discard(self)
            event.accept()
        else:
            event.ignore()

    def maybe_save(self) -> bool:
        """Ask what to do with unsaved changes; False means the user cancelled."""
        if not self.doc.modified:
            return True
        answer = QMessageBox.warning(
            self,
            "Glyphsmith",
            f"Do you want to save the changes to {self.doc.display_name}?",
            QMessageBox.StandardButton.Save
            | QMessageBox.StandardButton.Discard
            | QMessageBox.StandardButton.Cancel,
            QMessageBox.StandardButton.Save,
        )
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard
