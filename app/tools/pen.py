"""The pen tool: click to add corner nodes joined by lines, press-and-drag to pull out handles (the
node becomes smooth and the segment a cubic), click the first node to close the contour, click an
open contour's end node to continue it, click on a segment to insert a node there. Escape or Return
ends the contour being drawn. Each click (with its drag) is one undo step."""

from __future__ import annotations

import math

from PyQt6.QtCore import Qt

from app.editing import insert_node
from app.tools.base import Tool
from core.model import Contour, Node, NodeType, Segment, SegmentKind

DRAG_PIXELS = 3.0


class PenTool(Tool):
    name = "Pen"
    shortcut = "P"
    cursor = Qt.CursorShape.CrossCursor

    def __init__(self, canvas) -> None:
        super().__init__(canvas)
        self.active: int | None = None  # index of the open contour being drawn
        self.pending_handle: tuple[float, float] | None = None  # out-handle pulled from the last node
        self.pressed = False
        self.press_screen = (0.0, 0.0)

    def deactivate(self) -> None:
        self.finish()

    def finish(self) -> None:
        self.active = None
        self.pending_handle = None

    def _active_contour(self) -> Contour | None:
        contours = self.canvas.glyph.contours
        if self.active is None or self.active >= len(contours) or contours[self.active].closed:
            self.active = None
            return None
        return contours[self.active]

    def mouse_press(self, event, x: float, y: float) -> None:
        canvas = self.canvas
        glyph = canvas.glyph
        contour = self._active_contour()
        hit = canvas.node_at(x, y)
        if contour is not None and hit == (self.active, 0) and len(contour.nodes) >= 2:
            with canvas.edit("Close Contour"):
                contour.segments.append(self._segment_to(contour.nodes[0].pos))
                contour.closed = True
            self._select(self.active, 0)
            self.finish()
            return
        if contour is None and hit is not None:
            ci, ni = hit
            target = glyph.contours[ci]
            if not target.closed and ni in (0, len(target.nodes) - 1) and len(target.nodes) >= 1:
                if ni == 0 and len(target.nodes) > 1:
                    with canvas.edit("Reverse Contour Direction"):
                        glyph.contours[ci] = target.reversed()
                self.active, self.pending_handle = ci, None
                self._select(ci, len(glyph.contours[ci].nodes) - 1)
                return
        if contour is None and hit is None:
            segment = canvas.segment_at(x, y)
            if segment is not None:
                ci, si, t = segment
                curve = canvas.scene.curve(ci, si)
                with canvas.edit("Insert Node"):
                    ni = insert_node(glyph.contours[ci], si, t, curve)
                self._select(ci, ni)
                return
        x, y = canvas.snap(x, y)
        canvas.begin_drag()
        if contour is None:
            glyph.contours.append(Contour([Node(x, y)], [], closed=False))
            self.active = len(glyph.contours) - 1
        else:
            contour.segments.append(self._segment_to((x, y)))
            contour.nodes.append(Node(x, y))
        self.pending_handle = None
        self.pressed = True
        self.press_screen = (event.position().x(), event.position().y())
        canvas.scene.rebuild()
        self._select(self.active, len(glyph.contours[self.active].nodes) - 1)

    def _segment_to(self, end: tuple[float, float]) -> Segment:
        if self.pending_handle is None:
            return Segment(SegmentKind.LINE)
        return Segment(SegmentKind.CUBIC, [self.pending_handle, end])

    def _select(self, ci: int, ni: int) -> None:
        self.canvas.selection.clear()
        self.canvas.selection.nodes.add((ci, ni))
        self.canvas.selectionChanged.emit()
        self.canvas.update()

    def mouse_move(self, event, x: float, y: float) -> None:
        if not self.pressed or self._active_contour() is None:
            return
        px, py = self.press_screen
        if math.hypot(event.position().x() - px, event.position().y() - py) < DRAG_PIXELS:
            return
        contour = self._active_contour()
        node = contour.nodes[-1]
        hx, hy = self.canvas.snap(x, y)
        node.type = NodeType.SMOOTH
        mirrored = (2 * node.x - hx, 2 * node.y - hy)
        if contour.segments:
            seg = contour.segments[-1]
            start = contour.nodes[-2]
            first = (
                seg.handles[0]
                if seg.kind == SegmentKind.CUBIC
                else (
                    start.x + (node.x - start.x) / 3,
                    start.y + (node.y - start.y) / 3,
                )
            )
            contour.segments[-1] = Segment(SegmentKind.CUBIC, [first, mirrored])
        self.pending_handle = (hx, hy)
        self.canvas.moved({}, {self.active})
        self.canvas.set_readout(f"handle {hx:g}, {hy:g}")

    def mouse_release(self, event, x: float, y: float) -> None:
        if self.pressed:
            self.pressed = False
            self.canvas.end_drag("Add Node")
            self.canvas.set_readout("")

    def key_press(self, event) -> bool:
        if (
            event.key() in (Qt.Key.Key_Escape, Qt.Key.Key_Return, Qt.Key.Key_Enter)
            and self.active is not None
        ):
            self.finish()
            self.canvas.selection.clear()
            self.canvas.selectionChanged.emit()
            self.canvas.update()
            return True
        return False
