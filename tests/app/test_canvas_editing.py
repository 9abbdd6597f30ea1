"""Editing on the canvas with real mouse and key events: selection, drags, nudges, pen, structure
edits, node types and segment kinds, shape-parameter handles; each one undoable in one step."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt

from core.model import NodeType, SegmentKind

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier


def node_pos(glyph, ci, ni):
    return glyph.contours[ci].nodes[ni].pos


def test_click_shift_click_and_marquee_select(glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 100, 100)
    assert canvas.selection.nodes == {(0, 0)}
    ui.click(canvas, 400, 100, SHIFT)
    assert canvas.selection.nodes == {(0, 0), (0, 1)}
    ui.click(canvas, 100, 100, SHIFT)
    assert canvas.selection.nodes == {(0, 1)}
    ui.click(canvas, 250, -100)  # empty space clears
    assert not canvas.selection
    ui.drag(canvas, (550, 50), (700, 350))  # marquee round the stroke's lower two nodes
    assert canvas.selection.nodes == {(1, 0), (1, 1)}
    ui.drag(canvas, (80, 80), (420, 120), modifiers=SHIFT)  # shift-marquee adds
    assert canvas.selection.nodes == {(1, 0), (1, 1), (0, 0), (0, 1)}


def test_dragging_a_node_refits_only_nearby_segments_and_is_one_undo_step(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    doc = glyph_window.doc
    original = canvas.glyph.copy()
    refits = []
    real_update = canvas.scene.update
    canvas.scene.update = lambda changed: refits.append(real_update(changed)) or refits[-1]
    ui.drag(canvas, (650, 300), (700, 320), steps=6)
    assert node_pos(canvas.glyph, 1, 1) == pytest.approx((700, 320), abs=1.0 / canvas.scale)
    assert len(refits) == 6 and max(refits) <= 2  # the stroke's two lines only
    assert doc.undo_stack.count() == 1
    ui.undo(glyph_window)
    assert canvas.glyph == original
    ui.redo(glyph_window)
    assert node_pos(canvas.glyph, 1, 1) == pytest.approx((700, 320), abs=1.0 / canvas.scale)


def test_dragging_a_node_carries_its_handles_and_a_handle_keeps_a_smooth_node_smooth(glyph_window, ui):
    canvas = glyph_window.canvas
    glyph = canvas.glyph
    ui.drag(canvas, (400, 100), (410, 90))
    dx, dy = node_pos(glyph, 0, 1)[0] - 400, node_pos(glyph, 0, 1)[1] - 100
    assert glyph.contours[0].segments[1].handles[0] == pytest.approx((450 + dx, 200 + dy))
    # make node 2 sit between two cubics, then turn the handle before it
    glyph.contours[0].segments[2].kind = SegmentKind.CUBIC
    glyph.contours[0].segments[2].handles = [(400, 450), (300, 450)]
    canvas.scene.rebuild()
    ui.drag(canvas, (450, 300), (500, 350))
    hx, hy = glyph.contours[0].segments[1].handles[1]
    ox, oy = glyph.contours[0].segments[2].handles[0]
    cross = (hx - 400) * (oy - 400) - (hy - 400) * (ox - 400)
    assert abs(cross) < 1e-6 and (hx - 400) * (ox - 400) + (hy - 400) * (oy - 400) < 0
    # the drawn curves follow both handles (refitted live, not only at the end)
    assert canvas.scene.curve(0, 1).points[2] == pytest.approx((hx, hy))
    assert canvas.scene.curve(0, 2).points[1] == pytest.approx((ox, oy))


def test_arrow_keys_nudge_by_one_and_shift_by_ten(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 100, 100)
    qtbot.keyClick(canvas, Qt.Key.Key_Right)
    qtbot.keyClick(canvas, Qt.Key.Key_Up, SHIFT)
    assert node_pos(canvas.glyph, 0, 0) == (101, 110)
    assert glyph_window.doc.undo_stack.count() == 2
    ui.undo(glyph_window)
    assert node_pos(canvas.glyph, 0, 0) == (101, 100)


def test_pen_tool_draws_a_closed_contour_with_a_dragged_curve(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    canvas.snap_to_grid = True
    qtbot.keyClick(canvas, Qt.Key.Key_P)
    assert canvas.tool is glyph_window.tools["Pen"]
    ui.click(canvas, 100, 600)
    ui.drag(canvas, (300, 600), (350, 650))  # pulls out handles: a smooth node, a cubic segment
    ui.click(canvas, 300, 800)
    ui.click(canvas, 100, 600)  # back on the first node closes the contour
    contour = canvas.glyph.contours[-1]
    assert contour.closed and [n.pos for n in contour.nodes] == [(100, 600), (300, 600), (300, 800)]
    assert contour.nodes[1].type == NodeType.SMOOTH
    assert [s.kind for s in contour.segments] == [SegmentKind.CUBIC, SegmentKind.CUBIC, SegmentKind.LINE]
    assert contour.segments[0].handles[1] == pytest.approx((250, 550), abs=2)
    assert glyph_window.doc.undo_stack.count() == 4
    ui.undo(glyph_window, 4)
    assert len(canvas.glyph.contours) == 2


def test_pen_click_on_a_segment_inserts_a_node_keeping_the_shape(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    before = canvas.scene.curve(0, 1)
    qtbot.keyClick(canvas, Qt.Key.Key_P)
    x, y = before.point(0.5)
    ui.click(canvas, x, y)
    contour = canvas.glyph.contours[0]
    assert len(contour.nodes) == 5 and [s.kind for s in contour.segments][1:3] == [SegmentKind.CUBIC] * 2
    for t in (0.1, 0.3):
        px, py = canvas.scene.curve(0, 1).point(t)
        assert before.nearest((px, py))[1] < 0.01
    ui.undo(glyph_window)
    assert len(canvas.glyph.contours[0].nodes) == 4


def test_delete_key_removes_a_node_and_the_neighbours_rebuild(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 650, 300)
    qtbot.keyClick(canvas, Qt.Key.Key_Delete)
    stroke = canvas.glyph.contours[1]
    assert [n.pos for n in stroke.nodes] == [(600, 100), (600, 500)] and len(stroke.segments) == 1
    assert canvas.scene.curve(1, 0).point(0.5) == pytest.approx((600, 300))
    ui.undo(glyph_window)
    assert len(canvas.glyph.contours[1].nodes) == 3


def test_break_and_join_contours_with_shortcuts(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 650, 300)
    qtbot.keyClick(canvas, Qt.Key.Key_B, CTRL | SHIFT)
    assert len(canvas.glyph.contours) == 3
    assert [len(c.nodes) for c in canvas.glyph.contours[1:]] == [2, 2]
    ui.click(canvas, 600, 100)
    ui.click(canvas, 600, 500, SHIFT)
    qtbot.keyClick(canvas, Qt.Key.Key_J, CTRL)
    joined = canvas.glyph.contours[1]
    assert len(canvas.glyph.contours) == 2 and len(joined.nodes) == 4 and not joined.closed
    ui.click(canvas, 400, 400)  # break the closed square open at a node
    qtbot.keyClick(canvas, Qt.Key.Key_B, CTRL | SHIFT)
    square = canvas.glyph.contours[0]
    assert not square.closed and square.nodes[0].pos == square.nodes[-1].pos == (400, 400)
    ui.click(canvas, 400, 400)
    assert canvas.selection.nodes <= {(0, 0), (0, 4)}
    canvas.selection.nodes = {(0, 0), (0, 4)}
    qtbot.keyClick(canvas, Qt.Key.Key_J, CTRL)  # both ends of one contour: it closes again
    assert canvas.glyph.contours[0].closed and len(canvas.glyph.contours[0].nodes) == 4
    ui.undo(glyph_window, 4)
    assert canvas.glyph.contours[0].closed and len(canvas.glyph.contours) == 2


def test_reverse_direction_shortcut(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    ui.click(canvas, 650, 300)
    qtbot.keyClick(canvas, Qt.Key.Key_R, CTRL | SHIFT)
    assert [n.pos for n in canvas.glyph.contours[1].nodes] == [(600, 500), (650, 300), (600, 100)]
    assert canvas.glyph.contours[0].nodes[1].pos == (400, 100)  # other contours untouched


def test_node_type_and_segment_kind_from_shortcuts(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    glyph = canvas.glyph
    ui.click(canvas, 100, 100)
    qtbot.keyClick(canvas, Qt.Key.Key_2, CTRL)
    assert glyph.contours[0].nodes[0].type == NodeType.SMOOTH
    qtbot.keyClick(canvas, Qt.Key.Key_3, CTRL)
    assert glyph.contours[0].nodes[0].type == NodeType.G2
    ui.click(canvas, 400, 100, SHIFT)  # both ends of the line segment
    qtbot.keyClick(canvas, Qt.Key.Key_O, CTRL | SHIFT)
    seg = glyph.contours[0].segments[0]
    assert seg.kind == SegmentKind.CONIC and len(seg.handles) == 1 and seg.params["weight"] > 0
    qtbot.keyClick(canvas, Qt.Key.Key_T, CTRL | SHIFT)
    assert glyph.contours[0].segments[0].kind == SegmentKind.RATIONAL_CUBIC
    qtbot.keyClick(canvas, Qt.Key.Key_C, CTRL | SHIFT)
    assert glyph.contours[0].segments[0].kind == SegmentKind.CUBIC
    qtbot.keyClick(canvas, Qt.Key.Key_L, CTRL | SHIFT)
    assert glyph.contours[0].segments[0].kind == SegmentKind.LINE
    ui.undo(glyph_window, 6)
    assert glyph.contours[0].nodes[0].type == NodeType.CORNER


def test_context_menu_offers_node_types_segment_kinds_and_insert(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    x, y = canvas.scene.curve(0, 2).point(0.5)
    seen: list[list[str]] = []
    ui.choose_from_popup(["Segment Kind", "Line"], seen)
    ui.right_click(canvas, x, y)
    assert "Insert Node Here" in seen[0] and "Segment Kind" in seen[0]
    assert canvas.glyph.contours[0].segments[2].kind == SegmentKind.LINE
    ui.choose_from_popup(["Smooth"], seen)
    ui.right_click(canvas, 100, 400)
    assert canvas.selection.nodes == {(0, 3)}
    assert canvas.glyph.contours[0].nodes[3].type == NodeType.SMOOTH
    x, y = canvas.scene.curve(0, 0).point(0.25)
    ui.choose_from_popup(["Insert Node Here"], seen)
    ui.right_click(canvas, x, y)
    assert len(canvas.glyph.contours[0].nodes) == 5
    assert canvas.glyph.contours[0].nodes[1].pos == pytest.approx((175, 100), abs=1.0 / canvas.scale)


def test_shape_handles_change_conic_weight_and_rational_tension_with_readout(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas

    def seg(i):
        return canvas.glyph.contours[0].segments[i]

    knobs = {(k.segment, k.param): k for k in canvas.shape_handles()}
    assert set(knobs) == {(2, "weight"), (3, "v"), (3, "w")}
    conic = knobs[(2, "weight")]
    # shoulder = M + w/(1+w)(A - M) with M = (250, 400), A = (400, 500): pull it towards the apex
    qtbot.mousePress(canvas, Qt.MouseButton.LeftButton, pos=ui.screen(canvas, conic.x, conic.y))
    target = ui.screen(canvas, 250 + 0.6 * 150, 400 + 0.6 * 100)
    qtbot.mouseMove(canvas, target)
    readout = glyph_window.statusBar().currentMessage()
    assert readout.startswith("weight = ") and float(readout.split("=")[1]) == pytest.approx(1.5, rel=0.03)
    qtbot.mouseRelease(canvas, Qt.MouseButton.LeftButton, pos=target)
    assert seg(2).params["weight"] == pytest.approx(1.5, rel=0.03)
    v_knob = knobs[(3, "v")]
    ui.drag(canvas, (v_knob.x, v_knob.y), (v_knob.x + 30, v_knob.y))  # towards the chord x = 100
    assert seg(3).params["v"] > 3.5 and seg(3).params["w"] == 3.0
    assert glyph_window.doc.undo_stack.count() == 2
    ui.undo(glyph_window, 2)
    assert seg(2).params["weight"] == 0.7 and seg(3).params["v"] == 3.0


def test_inspector_shows_and_edits_exact_values(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    inspector = glyph_window.inspector
    ui.click(canvas, 100, 400)
    ui.click(canvas, 100, 100, SHIFT)  # the rational cubic segment 3
    assert inspector.v_box.isEnabled() and inspector.v_box.value() == 3.0
    inspector.v_box.setValue(4.25)
    assert canvas.glyph.contours[0].segments[3].params["v"] == 4.25
    ui.click(canvas, 400, 100)
    assert inspector.x_box.value() == 400
    inspector.y_box.setValue(90)
    assert canvas.glyph.contours[0].nodes[1].pos == (400, 90)
    ui.drag(canvas, (400, 90), (420, 90))
    assert inspector.x_box.value() == pytest.approx(420, abs=1.0 / canvas.scale)
    ui.undo(glyph_window, 3)
    assert canvas.glyph.contours[0].segments[3].params["v"] == 3.0


def test_double_click_toggles_smooth_and_selects_a_contour(qtbot, glyph_window, ui):
    canvas = glyph_window.canvas
    qtbot.mouseDClick(canvas, Qt.MouseButton.LeftButton, pos=ui.screen(canvas, 100, 100))
    assert canvas.glyph.contours[0].nodes[0].type == NodeType.SMOOTH
    canvas.selection.clear()
    qtbot.mouseDClick(canvas, Qt.MouseButton.LeftButton, pos=ui.screen(canvas, 625, 200))
    assert {ni for ci, ni in canvas.selection.nodes if ci == 1} == {0, 1, 2}


def test_undo_after_a_drag_leaves_no_stale_curves(glyph_window, ui):
    canvas = glyph_window.canvas
    ui.drag(canvas, (100, 100), (50, 50))
    ui.undo(glyph_window)
    assert canvas.scene.curve(0, 0).point(0.0) == pytest.approx((100, 100))
