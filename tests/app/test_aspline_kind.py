"""A-spline as a segment kind the designer picks: from the context menu, the shortcut and the inspector's
Kind combo; one undo step; refused, with a status-bar message, where the end tangents admit none."""

from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt

from core.aspline.segment import piece_of
from core.model import SegmentKind

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier


def unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.hypot(*v)


def test_context_menu_makes_an_aspline_keeping_the_end_tangents_and_undo_restores(glyph_window, ui):
    canvas = glyph_window.canvas
    contour = canvas.glyph.contours[0]
    before = contour.segments[1].copy()  # the cubic (400,100) -> (400,400), handles (450,200), (450,300)
    x, y = canvas.scene.curve(0, 1).point(0.5)
    seen: list[list[str]] = []
    ui.choose_from_popup(["Segment Kind", "A-spline"], seen)
    ui.right_click(canvas, x, y)
    seg = contour.segments[1]
    assert seg.kind == SegmentKind.ASPLINE
    assert seg.params["family"] == 5.1 and seg.params["b11"] < 0.5 and seg.params["eps"] > 0
    start, end = contour.nodes[1].pos, contour.nodes[2].pos
    assert unit(np.subtract(seg.handles[0], start)) == pytest.approx(unit((50, 100)))
    assert unit(np.subtract(end, seg.handles[1])) == pytest.approx(unit((-50, 100)))
    drawn = canvas.scene.curve(0, 1)  # the canvas draws the A-spline piece through both nodes
    assert tuple(drawn.start) == pytest.approx(start) and tuple(drawn.end) == pytest.approx(end)
    piece_of(start, end, seg)  # the stored data read back as a valid piece
    assert glyph_window.doc.undo_stack.count() == 1
    ui.undo(glyph_window)  # Ctrl+Z after the context menu closed
    assert canvas.glyph.contours[0].segments[1] == before


def test_shortcut_on_a_line_is_refused_with_a_message_and_nothing_changes(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 100, 100)
    ui.click(canvas, 400, 100, SHIFT)  # both ends of the line segment 0
    before = canvas.glyph.copy()
    qtbot.keyClick(canvas, Qt.Key.Key_A, CTRL | SHIFT)
    assert canvas.glyph == before
    assert glyph_window.doc.undo_stack.count() == 0
    message = glyph_window.statusBar().currentMessage()
    assert message.startswith("cannot make A-spline") and "straight line" in message


def test_inspector_kind_combo_makes_an_aspline_and_shows_its_family(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    inspector = glyph_window.inspector
    ui.click(canvas, 400, 100)
    ui.click(canvas, 400, 400, SHIFT)  # the cubic segment 1
    assert inspector.family_label.text() == ""
    qtbot.keyClick(inspector.kind_combo, Qt.Key.Key_End)  # the last entry, A-spline
    seg = canvas.glyph.contours[0].segments[1]
    assert seg.kind == SegmentKind.ASPLINE
    assert inspector.family_label.text() == "Thm 5.1: G1, rectangle, convex"
    assert inspector.free_label.text() == f"b11 = {seg.params['b11']:.4f}"
    assert glyph_window.doc.undo_stack.count() == 1
    ui.undo(glyph_window)
    assert canvas.glyph.contours[0].segments[1].kind == SegmentKind.CUBIC
    assert inspector.kind_combo.currentData() == SegmentKind.CUBIC
