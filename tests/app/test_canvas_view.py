"""The glyph canvas view: zoom, pan, metrics, grid, snapping, filled preview, curvature comb."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import QPoint, Qt

from app.canvas.canvas import GlyphCanvas

CTRL = Qt.KeyboardModifier.ControlModifier
ALT = Qt.KeyboardModifier.AltModifier


def test_wheel_zooms_about_the_cursor(glyph_window, ui):
    canvas: GlyphCanvas = glyph_window.canvas
    anchor = QPoint(200, 150)
    before_font = canvas.to_font(anchor.toPointF())
    scale = canvas.scale
    ui.wheel(canvas, anchor, 2)
    assert canvas.scale == pytest.approx(scale * 1.44)
    assert canvas.to_font(anchor.toPointF()) == pytest.approx(before_font)
    ui.wheel(canvas, anchor, -2)
    assert canvas.scale == pytest.approx(scale)


def test_fit_and_actual_size_shortcuts(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    fitted = canvas.scale
    ui.wheel(canvas, QPoint(10, 10), 5)
    qtbot.keyClick(canvas, Qt.Key.Key_0, CTRL | ALT)
    assert canvas.scale == pytest.approx(1.0)
    qtbot.keyClick(canvas, Qt.Key.Key_0, CTRL)
    assert canvas.scale == pytest.approx(fitted)
    box = canvas.glyph_box()
    view = canvas.rect().toRectF()
    assert view.contains(canvas.to_screen(box.left(), box.bottom()))
    assert view.contains(canvas.to_screen(box.right(), box.top()))


def test_middle_button_and_space_drag_pan_without_editing(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    before = canvas.glyph.copy()
    origin = canvas.origin
    start = ui.screen(canvas, 250, 250)
    ui.drag_pixels(canvas, start, start + QPoint(40, 30), button=Qt.MouseButton.MiddleButton)
    assert (canvas.origin - origin) == QPoint(40, 30).toPointF()
    origin = canvas.origin
    qtbot.keyPress(canvas, Qt.Key.Key_Space)
    node = ui.screen(canvas, 100, 100)  # starts on a node: panning wins while space is held
    ui.drag_pixels(canvas, node, node + QPoint(-25, 10))
    qtbot.keyRelease(canvas, Qt.Key.Key_Space)
    assert (canvas.origin - origin) == QPoint(-25, 10).toPointF()
    assert canvas.glyph == before and not glyph_window.doc.modified


def test_metrics_lines_follow_the_font_info(glyph_window):
    info = glyph_window.doc.font.info
    lines = dict(glyph_window.canvas.metric_lines())
    assert lines == {
        "ascender": info.ascender,
        "cap height": info.cap_height,
        "x-height": info.x_height,
        "baseline": 0.0,
        "descender": info.descender,
    }
    image = glyph_window.canvas.grab().toImage()
    y = round(glyph_window.canvas.to_screen(0, info.x_height).y())
    x = 5
    while x < image.width() and image.pixelColor(x, y).blue() < 150:
        x += 1
    assert image.pixelColor(x + 20, y).blue() > image.pixelColor(x + 20, y).red()  # a blue metrics line


def test_snapping_rounds_dragged_nodes_to_the_grid(glyph_window, ui):
    canvas = glyph_window.canvas
    canvas.snap_to_grid = True
    ui.drag(canvas, (100, 100), (123.4, 86.2))
    node = canvas.glyph.contours[0].nodes[0]
    assert (node.x, node.y) == (120, 90)


def test_grid_preview_and_comb_toggles_change_what_is_drawn(qtbot, glyph_window):
    canvas = glyph_window.canvas
    plain = canvas.grab().toImage()
    qtbot.keyClick(canvas, Qt.Key.Key_F, CTRL | Qt.KeyboardModifier.ShiftModifier)
    assert canvas.show_preview
    preview = canvas.grab().toImage()
    inside = canvas.to_screen(250, 250).toPoint()
    assert preview.pixelColor(inside).lightness() < 40 < plain.pixelColor(inside).lightness()
    marker = canvas.to_screen(100, 100).toPoint() + QPoint(-3, 3)  # a node marker, outside the outline

    def blueness(image) -> int:
        return image.pixelColor(marker).blue() - image.pixelColor(marker).red()

    assert blueness(preview) < 10 < 50 < blueness(plain)  # the preview hides nodes
    qtbot.keyClick(canvas, Qt.Key.Key_F, CTRL | Qt.KeyboardModifier.ShiftModifier)
    qtbot.keyClick(canvas, Qt.Key.Key_K, CTRL | Qt.KeyboardModifier.ShiftModifier)
    assert canvas.show_comb
    assert canvas.grab().toImage() != plain
    canvas.show_comb = False
    qtbot.keyClick(canvas, Qt.Key.Key_Apostrophe, CTRL)
    assert not canvas.show_grid
    assert canvas.grab().toImage() != plain
