"""Files from the font window: open, save, save as (UFO), import OTF/TTF, recent files, the
unsaved-changes prompt, autosave and recovery, font info, export."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtWidgets import QApplication, QFileDialog, QMessageBox

from app import application as app_module
from app.autosave import pending_recoveries
from app.document import FontDocument
from app.windows import font_window as fw
from app.windows.font_window import FontWindow
from core.io.export import build_font
from core.io.ufo import read_font, write_font

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier
ALT = Qt.KeyboardModifier.AltModifier


def on_next_modal(action) -> None:
    """Run ``action(dialog)`` on the next modal dialog once it is up (modal dialogs block the test)."""

    def attempt() -> None:
        dialog = QApplication.activeModalWidget()
        if dialog is None:
            QTimer.singleShot(10, attempt)
        else:
            action(dialog)

    QTimer.singleShot(0, attempt)


def press(box_button):
    return lambda box: box.button(box_button).click()


@pytest.fixture
def saved_font(tmp_path, every_kind):
    path = tmp_path / "Test.ufo"
    write_font(every_kind, path)
    return path


@pytest.fixture
def windows(qtbot):
    """Font windows the test opens; closed afterwards without prompts."""
    before = set(fw.WINDOWS)
    yield
    for window in set(fw.WINDOWS) - before:
        window.doc.undo_stack.setClean()
        window.close()


def show(qtbot, doc: FontDocument) -> FontWindow:
    window = FontWindow(doc)
    window.show()
    qtbot.waitExposed(window)
    window.activateWindow()
    qtbot.waitUntil(lambda: QApplication.activeWindow() is window)
    return window


def new_windows(before: set) -> list[FontWindow]:
    return list(set(fw.WINDOWS) - before)


def test_open_edit_save_and_save_as(qtbot, windows, saved_font, tmp_path, monkeypatch):
    start = show(qtbot, FontDocument(read_font(saved_font)))
    before = set(fw.WINDOWS)
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(saved_font), ""))
    qtbot.keyClick(start.grid, Qt.Key.Key_O, CTRL)
    (window,) = new_windows(before)
    assert window.doc.path == saved_font and "Test.ufo" in window.windowTitle()
    window.activateWindow()
    qtbot.waitUntil(lambda: QApplication.activeWindow() is window)
    window.grid.select_name("empty")
    qtbot.keyClick(window.grid, Qt.Key.Key_Delete)
    assert window.isWindowModified()
    qtbot.keyClick(window.grid, Qt.Key.Key_S, CTRL)
    assert not window.doc.modified and "empty" not in read_font(saved_font).glyphs
    copy = tmp_path / "Copy"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(copy), ""))
    qtbot.keyClick(window.grid, Qt.Key.Key_S, CTRL | SHIFT)
    assert window.doc.path == tmp_path / "Copy.ufo" and "Copy.ufo" in window.windowTitle()
    assert read_font(tmp_path / "Copy.ufo").glyphs["A"] == read_font(saved_font).glyphs["A"]


def test_import_opentype_then_save_asks_for_a_ufo(qtbot, windows, every_kind, tmp_path, monkeypatch):
    ttf = tmp_path / "Test.ttf"
    build_font(every_kind, ttf)
    start = show(qtbot, FontDocument(every_kind))
    before = set(fw.WINDOWS)
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(ttf), ""))
    qtbot.keyClick(start.grid, Qt.Key.Key_I, CTRL | SHIFT)
    (window,) = new_windows(before)
    assert window.doc.path is None and "Test.ttf (imported)" in window.windowTitle()
    assert window.doc.font.glyphs["A"].contours and window.doc.font.glyphs["A"].unicodes == [0x41]
    suggested = []
    monkeypatch.setattr(
        QFileDialog, "getSaveFileName", lambda _p, _c, name, _f: suggested.append(name) or ("", "")
    )
    assert not window.save()
    assert suggested == [str(tmp_path / "Test.ufo")]


def test_recent_files_menu_reopens_a_font(qtbot, windows, saved_font):
    start = show(qtbot, FontDocument(read_font(saved_font)))
    start.open_path(saved_font)
    before = set(fw.WINDOWS)
    start._fill_recent_menu()
    entries = [a for a in start.recent_menu.actions() if a.text() == str(saved_font.resolve())]
    assert len(entries) == 1
    entries[0].trigger()
    (window,) = new_windows(before)
    assert window.doc.path == saved_font.resolve()


def test_unsaved_changes_prompt_cancel_discard_and_save(qtbot, windows, saved_font):
    window = show(qtbot, FontDocument(read_font(saved_font), saved_font))
    window.grid.select_name("empty")
    qtbot.keyClick(window.grid, Qt.Key.Key_Delete)
    on_next_modal(press(QMessageBox.StandardButton.Cancel))
    window.close()
    assert window.isVisible()
    on_next_modal(press(QMessageBox.StandardButton.Save))
    window.close()
    assert not window.isVisible() and "empty" not in read_font(saved_font).glyphs

    other = show(qtbot, FontDocument(read_font(saved_font), saved_font))
    other.grid.select_name("A")
    qtbot.keyClick(other.grid, Qt.Key.Key_Delete)
    on_next_modal(press(QMessageBox.StandardButton.Discard))
    other.close()
    assert not other.isVisible() and "A" in read_font(saved_font).glyphs


def test_autosave_and_recovery_after_a_crash(qtbot, windows, saved_font):
    window = show(qtbot, FontDocument(read_font(saved_font), saved_font))
    window.autosaver.timer.setInterval(20)
    window.grid.select_name("empty")
    qtbot.keyClick(window.grid, Qt.Key.Key_Delete)
    qtbot.waitUntil(lambda: len(pending_recoveries()) == 1, timeout=3000)
    window.autosaver.timer.stop()  # the process "dies": nothing is saved or cleaned up
    fw.WINDOWS.discard(window)
    window.hide()

    before = set(fw.WINDOWS)
    on_next_modal(press(QMessageBox.StandardButton.Yes))
    (recovered,) = app_module.offer_recovery(None)
    assert recovered in new_windows(before)
    assert "empty" not in recovered.doc.font.glyphs and recovered.doc.modified
    assert recovered.doc.path == saved_font
    assert pending_recoveries() == [recovered.autosaver.note]
    recovered.save()
    assert pending_recoveries() == []


def test_font_info_dialog_edits_names_and_metrics_with_undo(qtbot, windows, every_kind):
    window = show(qtbot, FontDocument(every_kind))

    def fill(dialog) -> None:
        dialog.family.setText("Testing Sans")
        dialog.metrics["x_height"].setValue(520)
        dialog.accept()

    on_next_modal(fill)
    qtbot.keyClick(window.grid, Qt.Key.Key_I, CTRL | ALT)
    info = window.doc.font.info
    assert (info.family_name, info.x_height, info.cap_height) == ("Testing Sans", 520, 700)
    window.activateWindow()
    qtbot.waitUntil(lambda: QApplication.activeWindow() is window)
    qtbot.keyClick(window.grid, Qt.Key.Key_Z, CTRL)
    assert window.doc.font.info.family_name == "Untitled"


@pytest.mark.parametrize("fmt", ["otf", "ttf", "woff2"])
def test_export_dialog_builds_and_shows_the_validation(qtbot, windows, every_kind, tmp_path, fmt):
    from app.dialogs.export import ExportDialog

    dialog = ExportDialog(FontDocument(every_kind))
    qtbot.addWidget(dialog)
    dialog.format_combo.setCurrentIndex(dialog.format_combo.findData(fmt))
    dialog.path_edit.setText(str(tmp_path / "Out.ufo"))  # the format decides the extension
    qtbot.mouseClick(dialog.export_button, Qt.MouseButton.LeftButton)
    text = dialog.results.toPlainText()
    assert (tmp_path / f"Out.{fmt}").stat().st_size > 200
    assert text.startswith("Check: ") and f"Wrote {tmp_path / f'Out.{fmt}'}" in text


def test_editing_a_glyph_and_saving_keeps_what_the_edit_did_not_touch(
    qtbot, windows, ui, rich_ufo, ufo_fields
):
    """A UFO from another editor (layers, identifiers, anchors, guidelines, libs): one node dragged in the
    glyph window and the font saved; the .glif differs only in the points moved, nothing else in the UFO."""
    before = ufo_fields(rich_ufo)
    window = show(qtbot, fw.load_document(rich_ufo))
    assert window.layers_label.text() == (
        "Layers: foreground (edited), public.background (1 glyph, kept), sketches (1 glyph, kept)"
    )
    glyph_window = window.open_glyph("a")
    qtbot.waitExposed(glyph_window)
    canvas = glyph_window.canvas
    canvas.snap_to_grid = False
    ui.drag(canvas, (500, 0), (500, -40))
    node = canvas.glyph.contours[0].nodes[1]
    assert node.identifier == "p1" and node.y != 0
    assert window.save()
    after = ufo_fields(rich_ufo)
    assert {k for k in before if before[k] != after[k]} == {"foreground/a"}
    a_before, a_after = before["foreground/a"], after["foreground/a"]
    assert {k for k in a_before if a_before[k] != a_after[k]} == {"contours"}
    (ident, points), *rest = a_after["contours"]
    assert ident == "c0" and rest == a_before["contours"][1:]
    changed = [(old, new) for old, new in zip(a_before["contours"][0][1], points, strict=True) if old != new]
    # the node and the handle that travels with it moved, by the same amount, keeping their identifiers
    assert [(old[5], new[5], new[1] - old[1]) for old, new in changed] == [
        ("p1", "p1", node.y),
        ("h1", "h1", node.y),
    ]


def test_renaming_a_glyph_renames_it_in_the_other_layers_and_the_font_lib_and_undo_restores(
    qtbot, windows, rich_ufo
):
    window = show(qtbot, fw.load_document(rich_ufo))
    doc = window.doc
    from app.commands import RenameGlyph

    doc.undo_stack.push(RenameGlyph(doc, "a.alt", "a.ss01"))
    doc.undo_stack.push(RenameGlyph(doc, "a", "a.ss02"))
    assert [sorted(layer.glyphs) for layer in doc.font.layers] == [["a.ss02"], ["b"]]
    assert doc.font.layers[0].glyphs["a.ss02"].name == "a.ss02"
    lib = doc.font.lib  # still left out of exports, still with its PostScript name
    assert lib["public.skipExportGlyphs"] == ["a.ss01"] and lib["public.postscriptNames"] == {
        "a.ss01": "uni0061.alt"
    }
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert [sorted(layer.glyphs) for layer in doc.font.layers] == [["a"], ["b"]]
    assert lib["public.skipExportGlyphs"] == ["a.alt"] and lib["public.postscriptNames"] == {
        "a.alt": "uni0061.alt"
    }


def test_font_info_dialog_accepted_unchanged_changes_nothing(qtbot, windows, rich_ufo):
    """Metrics finer than the dialog shows (0.1 unit) and names with spaces come back as they were."""
    font = read_font(rich_ufo)
    font.info.descender, font.info.family_name = -448.25, "Rich "
    dialog = fw.FontInfoDialog(font.info)
    assert dialog.info() == font.info
    dialog.metrics["x_height"].setValue(1010)
    assert dialog.info().x_height == 1010 and dialog.info().descender == -448.25
