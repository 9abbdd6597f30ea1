"""A smooth node between a line and a curve keeps the curve leaving along the line (Glyphs' "tangent"
node): made smooth, the handle turns onto the line; moving the line turns it; dragging it slides it."""

import math

import numpy as np
import pytest
from PyQt6.QtCore import Qt

from core.model import NodeType

CTRL = Qt.KeyboardModifier.ControlModifier


def cross(a, b) -> float:
    return a[0] * b[1] - a[1] * b[0]


def assert_tangent(contour, far, node, handle):
    """The handle lies on the line's extension beyond the node: no kink where the curve leaves the line."""
    line = np.subtract(contour.nodes[node].pos, contour.nodes[far].pos)
    arm = np.subtract(handle, contour.nodes[node].pos)
    assert abs(cross(line, arm)) / (np.hypot(*line) * np.hypot(*arm)) < 1e-9
    assert line @ arm > 0


def test_making_a_node_smooth_turns_the_curve_handle_onto_the_line(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    contour = canvas.glyph.contours[0]  # line (100,100)->(400,100), then a cubic up with handle (450,200)
    ui.click(canvas, 400, 100)
    qtbot.keyClick(canvas, Qt.Key.Key_2, CTRL)
    assert contour.nodes[1].type == NodeType.SMOOTH
    handle = contour.segments[1].handles[0]
    assert_tangent(contour, 0, 1, handle)
    assert math.dist(handle, (400, 100)) == pytest.approx(math.hypot(50, 100))  # its length kept
    ui.undo(glyph_window)
    contour = canvas.glyph.contours[0]
    assert contour.segments[1].handles[0] == (450, 200) and contour.nodes[1].type == NodeType.CORNER


def test_moving_the_line_turns_the_handle_and_dragging_the_handle_slides_it(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    contour = canvas.glyph.contours[0]
    qtbot.mouseDClick(canvas, Qt.MouseButton.LeftButton, pos=ui.screen(canvas, 400, 100))  # toggle smooth
    assert contour.nodes[1].type == NodeType.SMOOTH
    length = math.dist(contour.segments[1].handles[0], (400, 100))
    ui.click(canvas, 250, -200)  # clear the selection
    ui.drag(canvas, (100, 100), (100, 30))  # the line's far end: the line tilts
    assert_tangent(contour, 0, 1, contour.segments[1].handles[0])
    assert math.dist(contour.segments[1].handles[0], contour.nodes[1].pos) == pytest.approx(length)
    hx, hy = contour.segments[1].handles[0]
    ui.click(canvas, 250, -200)
    ui.drag(canvas, (hx, hy), (hx + 40, hy + 60))  # off the line: it slides along the line instead
    handle = contour.segments[1].handles[0]
    assert_tangent(contour, 0, 1, handle)
    assert math.dist(handle, contour.nodes[1].pos) > length  # moved outwards, as far as the drag projects
    ui.click(canvas, 250, -200)
    ui.drag(canvas, (400, 100), (420, 130))  # the node itself: the handle travels and stays tangent
    assert_tangent(contour, 0, 1, contour.segments[1].handles[0])
    drawn = canvas.scene.curve(0, 1)
    assert tuple(drawn.start) == pytest.approx(contour.nodes[1].pos)


def test_a_corner_next_to_a_line_is_left_free(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    contour = canvas.glyph.contours[0]
    ui.drag(canvas, (100, 100), (100, 30))
    assert contour.segments[1].handles[0] == (450, 200)
