"""The font window: a grid of glyph cells, shown and rendered for real."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtGui import QImage
from PyQt6.QtWidgets import QApplication, QInputDialog, QMessageBox

from app.application import first_window
from app.document import FontDocument, new_font
from app.windows.font_window import FontWindow
from app.windows.glyph_grid import LABEL_HEIGHT


def test_new_font_grid_has_a_cell_per_glyph(qtbot):
    window = FontWindow(FontDocument(new_font()))
    qtbot.addWidget(window)
    window.show()
    qtbot.waitExposed(window)
    names = [window.grid.model().index(r).data() for r in range(window.grid.model().rowCount())]
    assert names[:3] == ["space", "exclam", "quotedbl"]
    assert len(names) == 95
    assert "Untitled" in window.windowTitle()


def test_main_window_renders_to_a_png_that_is_not_blank(qtbot, tmp_path, ink):
    window = first_window(None)
    qtbot.addWidget(window)
    window.show()
    qtbot.waitExposed(window)
    target = tmp_path / "window.png"
    assert window.grab().save(str(target))
    image = QImage(str(target))
    assert image.width() >= 600 and image.height() >= 400
    assert ink(image) > 0.02


def click_cell(qtbot, window: FontWindow, name: str) -> None:
    grid = window.grid
    index = grid.model().index(grid.model().names.index(name))
    grid.scrollTo(index)
    qtbot.mouseClick(grid.viewport(), Qt.MouseButton.LeftButton, pos=grid.visualRect(index).center())


def answer_next_dialog(text: str) -> None:
    """Type into the next modal input dialog and accept it (run from a timer, as the dialog blocks)."""

    def answer() -> None:
        dialog = QApplication.activeModalWidget()
        assert isinstance(dialog, QInputDialog)
        dialog.setTextValue(text)
        dialog.accept()

    QTimer.singleShot(0, answer)


def dismiss_next_message() -> None:
    """Close the next message box once it is up."""

    def attempt() -> None:
        box = QApplication.activeModalWidget()
        if isinstance(box, QMessageBox):
            box.accept()
        else:
            QTimer.singleShot(10, attempt)

    QTimer.singleShot(0, attempt)


def reactivate(qtbot, window) -> None:
    """Give the window back its activation after a modal dialog (the offscreen platform does not)."""
    window.activateWindow()
    qtbot.waitUntil(lambda: QApplication.activeWindow() is window, timeout=2000)


@pytest.fixture
def font_window(qtbot):
    window = FontWindow(FontDocument(new_font()))
    window.show()
    qtbot.waitExposed(window)
    window.activateWindow()
    yield window
    window.doc.undo_stack.setClean()  # no unsaved-changes prompt when the test closes the window
    window.close()


def test_delete_rename_add_glyphs_with_keys_and_undo_each(qtbot, font_window):
    font = font_window.doc.font
    click_cell(qtbot, font_window, "A")
    assert font_window.grid.selected_names() == ["A"]
    qtbot.keyClick(font_window.grid, Qt.Key.Key_Delete)
    assert "A" not in font.glyphs and font_window.doc.modified
    qtbot.keyClick(font_window.grid, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert font.glyph_order.index("A") == 33 and not font_window.doc.modified

    click_cell(qtbot, font_window, "B")
    answer_next_dialog("B.alt")
    qtbot.keyClick(font_window.grid, Qt.Key.Key_F2)
    reactivate(qtbot, font_window)
    assert "B" not in font.glyphs and font.glyphs["B.alt"].unicodes == [0x42]
    assert font_window.grid.selected_names() == ["B.alt"]

    answer_next_dialog("U+0042 0x")  # not hexadecimal: refused with a message
    QTimer.singleShot(
        50, lambda: QApplication.activeModalWidget() and QApplication.activeModalWidget().accept()
    )
    qtbot.keyClick(font_window.grid, Qt.Key.Key_U, Qt.KeyboardModifier.ControlModifier)
    reactivate(qtbot, font_window)
    answer_next_dialog("0042 E000")
    qtbot.keyClick(font_window.grid, Qt.Key.Key_U, Qt.KeyboardModifier.ControlModifier)
    reactivate(qtbot, font_window)
    assert font.glyphs["B.alt"].unicodes == [0x42, 0xE000]

    answer_next_dialog("Aring uni0141 A")
    qtbot.keyClick(
        font_window.grid,
        Qt.Key.Key_N,
        Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier,
    )
    reactivate(qtbot, font_window)
    assert font.glyph_order[-2:] == ["Aring", "uni0141"]
    for _ in range(3):
        qtbot.keyClick(font_window.grid, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert font.glyph_order == new_font().glyph_order


def test_double_click_opens_the_glyph_and_edits_redraw_its_cell(qtbot, font_window, ink):
    grid = font_window.grid
    index = grid.model().index(grid.model().names.index("A"))
    centre = grid.visualRect(index).center()
    qtbot.mouseClick(grid.viewport(), Qt.MouseButton.LeftButton, pos=centre)  # a double-click's first click
    qtbot.mouseDClick(grid.viewport(), Qt.MouseButton.LeftButton, pos=centre)
    window = font_window.glyph_windows[id(font_window.doc.font.glyphs["A"])]
    assert window.isVisible() and window.canvas.glyph is font_window.doc.font.glyphs["A"]
    outline_box = grid.visualRect(index).adjusted(0, 0, 0, -LABEL_HEIGHT)
    blank = grid.viewport().grab(outline_box).toImage()
    reactivate(qtbot, window)
    qtbot.keyClick(window.canvas, Qt.Key.Key_P)
    canvas = window.canvas
    for x, y in ((100, 0), (400, 0), (250, 600), (100, 0)):
        qtbot.mouseClick(canvas, Qt.MouseButton.LeftButton, pos=canvas.to_screen(x, y).toPoint())
    assert len(font_window.doc.font.glyphs["A"].contours) == 1
    drawn = grid.viewport().grab(outline_box).toImage()
    assert ink(drawn) > ink(blank) + 0.05


def test_glyphsmith_on_a_file_that_is_not_a_font_says_so_and_exits_2(tmp_path, capsys):
    from app.main import main

    bad = tmp_path / "notes.ufo"
    bad.write_text("not a font")
    assert main([str(bad)]) == 2
    message = capsys.readouterr().err.strip()
    assert message.startswith("glyphsmith: ") and str(bad) in message and "\n" not in message
