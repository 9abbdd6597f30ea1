"""Background images and tracing: place (dialog or drop), move and scale, opacity, Trace with the
capture pipeline, and batch import of images with a cancellable progress dialog."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import QMimeData, QPointF, Qt, QTimer, QUrl
from PyQt6.QtGui import QColor, QDragEnterEvent, QDropEvent, QImage, QPainter
from PyQt6.QtWidgets import QApplication, QFileDialog, QProgressDialog, QPushButton

from app.dialogs.batch_import import import_images
from app.document import FontDocument
from core.model import Font, Glyph, NodeType

SHIFT = Qt.KeyboardModifier.ShiftModifier


def ink_image(path, box=(60, 40, 140, 160), disc=False, size=(200, 200)):
    """A white image with one black rectangle (or disc) in pixel box (x0, y0, x1, y1)."""
    image = QImage(*size, QImage.Format.Format_RGB32)
    image.fill(QColor("white"))
    painter = QPainter(image)
    painter.setPen(Qt.PenStyle.NoPen)
    painter.setBrush(QColor("black"))
    x0, y0, x1, y1 = box
    if disc:
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.drawEllipse(x0, y0, x1 - x0, y1 - y0)
    else:
        painter.drawRect(x0, y0, x1 - x0, y1 - y0)
    painter.end()
    assert image.save(str(path))
    return path


@pytest.fixture
def empty_glyph_window(qtbot, glyph_window_factory):
    return glyph_window_factory("empty")


def test_place_image_from_the_panel_then_undo(qtbot, empty_glyph_window, tmp_path, monkeypatch):
    window = empty_glyph_window
    path = ink_image(tmp_path / "sketch.jpg")
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(path), ""))
    qtbot.mouseClick(window.trace_panel.place_button, Qt.MouseButton.LeftButton)
    ref = window.canvas.glyph.image
    assert ref is not None and window.doc.font.images[ref.file_name][:4] == b"\x89PNG"
    info = window.doc.font.info
    assert ref.transform[3] * 200 == pytest.approx(info.ascender - info.descender)
    qtbot.keyClick(window.canvas, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert window.canvas.glyph.image is None


def test_drop_an_image_file_on_the_canvas(qtbot, empty_glyph_window, tmp_path):
    canvas = empty_glyph_window.canvas
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(ink_image(tmp_path / "drop.png")))])
    at = QPointF(100, 100)
    enter = QDragEnterEvent(
        at.toPoint(),
        Qt.DropAction.CopyAction,
        mime,
        Qt.MouseButton.LeftButton,
        Qt.KeyboardModifier.NoModifier,
    )
    QApplication.sendEvent(canvas, enter)
    assert enter.isAccepted()
    drop = QDropEvent(
        at, Qt.DropAction.CopyAction, mime, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier
    )
    QApplication.sendEvent(canvas, drop)
    assert canvas.glyph.image is not None


def test_image_tool_moves_and_scales_and_opacity_is_set(qtbot, empty_glyph_window, ui, tmp_path):
    window = empty_glyph_window
    canvas = window.canvas
    window.trace_panel.place(ink_image(tmp_path / "a.png"))
    a, b, c, d, e, f = canvas.glyph.image.transform
    qtbot.keyClick(canvas, Qt.Key.Key_I)
    ui.drag(canvas, (100, 100), (150, 80))
    moved = canvas.glyph.image.transform
    assert moved[:4] == (a, b, c, d) and (moved[4] - e, moved[5] - f) == pytest.approx((50, -20), abs=2)
    ui.drag(canvas, (100, 100), (400, 100), modifiers=SHIFT)
    scaled = canvas.glyph.image.transform
    assert scaled[0] / a == pytest.approx(2.718, rel=0.02) and scaled[4:] == moved[4:]
    window.trace_panel.opacity.setFocus()
    qtbot.keyClick(window.trace_panel.opacity, Qt.Key.Key_End)
    assert canvas.glyph.image.opacity == 1.0
    assert window.doc.undo_stack.count() == 4


def test_trace_puts_an_editable_outline_over_the_image(qtbot, empty_glyph_window, ui, tmp_path):
    window = empty_glyph_window
    canvas = window.canvas
    window.trace_panel.place(ink_image(tmp_path / "box.png", box=(60, 40, 140, 160)))
    qtbot.mouseClick(window.trace_panel.trace_button, Qt.MouseButton.LeftButton)
    (contour,) = canvas.glyph.contours
    s, _, _, _, _, descender = canvas.glyph.image.transform
    xs = sorted({round(n.x) for n in contour.nodes})
    ys = sorted({round(n.y) for n in contour.nodes})
    assert xs == [round(60 * s), round(140 * s)]
    assert ys == [round(descender + 40 * s), round(descender + 160 * s)]
    x, y = contour.nodes[0].pos
    ui.drag(canvas, (x, y), (x + 30, y))  # the traced outline is editable at once
    assert canvas.glyph.contours[0].nodes[0].x == pytest.approx(x + 30, abs=2)
    qtbot.keyClick(canvas, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    qtbot.keyClick(canvas, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert canvas.glyph.contours == []


def test_trace_of_a_disc_gives_curves(qtbot, empty_glyph_window, tmp_path):
    window = empty_glyph_window
    window.trace_panel.place(ink_image(tmp_path / "o.png", box=(30, 30, 170, 170), disc=True))
    window.trace_panel.trace()
    (contour,) = window.canvas.glyph.contours
    assert 2 <= len(contour.nodes) <= 8
    assert all(seg.kind.value != "line" for seg in contour.segments)


def test_trace_with_g2_joins_marks_the_smooth_nodes_g2(qtbot, empty_glyph_window, tmp_path):
    window = empty_glyph_window
    panel = window.trace_panel
    assert panel.rational.isChecked() and not panel.g2.isChecked()  # rational cubics on, as for UFO output
    panel.place(ink_image(tmp_path / "o.png", box=(30, 30, 170, 170), disc=True))
    panel.g2.setChecked(True)
    panel.trace()
    (contour,) = window.canvas.glyph.contours
    assert all(node.type == NodeType.G2 for node in contour.nodes)  # a circle's arcs meet with one curvature


def test_batch_import_names_glyphs_by_file_and_undoes_in_one_step(qtbot, tmp_path):
    font = Font()
    font.add_glyph(Glyph("A", [0x41], 500.0))
    doc = FontDocument(font)
    paths = [ink_image(tmp_path / "A.png"), ink_image(tmp_path / "uni0042.png"), tmp_path / "broken.png"]
    paths[2].write_bytes(b"not an image")
    imported, failures = import_images(None, doc, paths)
    assert imported == ["A", "B"] and len(failures) == 1 and "broken.png" in failures[0]
    assert font.glyphs["A"].contours and font.glyphs["B"].unicodes == [0x42] and font.glyphs["B"].width > 0
    doc.undo_stack.undo()
    assert "B" not in font.glyphs and font.glyphs["A"].contours == []


def test_batch_import_can_be_cancelled(qtbot, tmp_path):
    doc = FontDocument(Font())
    paths = [ink_image(tmp_path / f"{c}.png") for c in "abcd"]

    def cancel() -> None:
        """The user presses Cancel while the first image is being traced."""
        dialogs = [
            w for w in QApplication.topLevelWidgets() if isinstance(w, QProgressDialog) and w.isVisible()
        ]
        if dialogs:
            qtbot.mouseClick(dialogs[-1].findChild(QPushButton), Qt.MouseButton.LeftButton)
        else:
            QTimer.singleShot(5, cancel)

    QTimer.singleShot(0, cancel)
    imported, _failures = import_images(None, doc, paths)
    assert imported == ["a"] and sorted(doc.font.glyphs) == ["a"]
