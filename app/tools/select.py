"""The select tool: click, shift-click and marquee selection; drags of nodes, handles, segments and
shape-parameter knobs (a whole drag is one undo step); double-click toggles a node smooth/corner, or
selects a whole contour when it lands on a segment."""

from __future__ import annotations

from PyQt6.QtCore import QRectF, Qt
from PyQt6.QtGui import QColor, QPainter, QPen

from app.canvas.selection import Selection
from app.canvas.shape_handles import ASPLINE_KNOB, TensionDrag, conic_weight_at, drag_aspline
from app.editing import make_smooth
from app.tools.base import Tool
from app.tools.moving import PointMover
from core.model import NodeType, SegmentKind


class SelectTool(Tool):
    name = "Select"
    shortcut = "V"

    def __init__(self, canvas) -> None:
        super().__init__(canvas)
        self.mode: str | None = None
        self.press = (0.0, 0.0)
        self.anchor = (0.0, 0.0)
        self.mover: PointMover | None = None
        self.knob = None
        self.tension: TensionDrag | None = None
        self.marquee_end = (0.0, 0.0)
        self.marquee_base = Selection()

    def mouse_press(self, event, x: float, y: float) -> None:
        canvas = self.canvas
        selection = canvas.selection
        shift = bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier)
        self.press = (x, y)
        node = canvas.node_at(x, y)
        handle = None if node else canvas.handle_at(x, y)
        knob = None if node or handle else canvas.shape_handle_at(x, y)
        segment = None if node or handle or knob else canvas.segment_at(x, y)
        if node or handle:
            store, item = (selection.nodes, node) if node else (selection.handles, handle)
            if shift:
                store.symmetric_difference_update({item})
            elif item not in store:
                selection.clear()
                store.add(item)
            self.anchor = self._position(node, handle)
            self._start_move(item in store)
        elif knob is not None:
            self.knob = knob
            contour = canvas.glyph.contours[knob.contour]
            if knob.param not in ("weight", ASPLINE_KNOB):
                bulge = canvas.scene.curve(knob.contour, knob.segment).point(0.5)
                self.tension = TensionDrag(contour, knob.segment, knob.param, x, y, bulge)
            self.mode = "shape"
            canvas.begin_drag()
        elif segment is not None:
            ci, si, _t = segment
            n = len(canvas.glyph.contours[ci].nodes)
            ends = {(ci, si), (ci, (si + 1) % n)}
            if not shift:
                selection.clear()
            selection.nodes |= ends
            self.anchor = canvas.glyph.contours[ci].nodes[si].pos
            self._start_move(True)
        else:
            self.marquee_base = (
                Selection(set(selection.nodes), set(selection.handles)) if shift else Selection()
            )
            if not shift:
                selection.clear()
            self.mode = "marquee"
            self.marquee_end = (x, y)
        canvas.selectionChanged.emit()
        canvas.update()

    def _position(self, node, handle) -> tuple[float, float]:
        contours = self.canvas.glyph.contours
        if node:
            return contours[node[0]].nodes[node[1]].pos
        ci, si, hi = handle
        return contours[ci].segments[si].handles[hi]

    def _start_move(self, drag: bool) -> None:
        if not drag:
            self.mode = None
            return
        self.mode = "move"
        self.mover = PointMover(self.canvas.glyph, self.canvas.selection)
        self.canvas.begin_drag()

    def mouse_move(self, event, x: float, y: float) -> None:
        canvas = self.canvas
        if self.mode == "move":
            ax, ay = self.anchor
            sx, sy = canvas.snap(ax + x - self.press[0], ay + y - self.press[1])
            canvas.moved(self.mover.move_by(sx - ax, sy - ay))
            canvas.set_readout(f"x {sx:g}  y {sy:g}  (Δ {sx - ax:g}, {sy - ay:g})")
        elif self.mode == "shape":
            knob = self.knob
            contour = canvas.glyph.contours[knob.contour]
            if knob.param == ASPLINE_KNOB:
                name, value = drag_aspline(contour, knob.segment, x, y)
            else:
                name = knob.param
                if knob.param == "weight":
                    value = conic_weight_at(contour, knob.segment, x, y)
                else:
                    value = self.tension.value_at(x, y)
                contour.segments[knob.segment].params[name] = value
            canvas.moved({}, {knob.contour})
            canvas.set_readout(f"{name} = {value:.3f}")
        elif self.mode == "marquee":
            self.marquee_end = (x, y)
            canvas.update()

    def mouse_release(self, event, x: float, y: float) -> None:
        canvas = self.canvas
        mode, self.mode = self.mode, None
        if mode == "move":
            canvas.end_drag("Move")
        elif mode == "shape":
            canvas.end_drag(f"Change {self.knob.param}")
        elif mode == "marquee":
            found = canvas.items_in_rect(self._marquee_rect())
            base = self.marquee_base
            canvas.selection.nodes = base.nodes ^ found.nodes
            canvas.selection.handles = base.handles ^ found.handles
            canvas.selectionChanged.emit()
        self.mover = self.knob = self.tension = None
        canvas.set_readout("")

    def _marquee_rect(self) -> QRectF:
        (x0, y0), (x1, y1) = self.press, self.marquee_end
        return QRectF(min(x0, x1), min(y0, y1), abs(x1 - x0), abs(y1 - y0))

    def double_click(self, event, x: float, y: float) -> None:
        canvas = self.canvas
        node = canvas.node_at(x, y)
        if node is not None:
            target = canvas.glyph.contours[node[0]].nodes[node[1]]
            with canvas.edit("Toggle Smooth"):
                target.type = NodeType.CORNER if target.type != NodeType.CORNER else NodeType.SMOOTH
                if target.type == NodeType.SMOOTH:
                    make_smooth(canvas.glyph.contours[node[0]], node[1])
            return
        segment = canvas.segment_at(x, y)
        if segment is not None:
            ci = segment[0]
            canvas.selection.nodes |= {(ci, ni) for ni in range(len(canvas.glyph.contours[ci].nodes))}
            canvas.selection.handles |= {
                (ci, si, hi)
                for si, seg in enumerate(canvas.glyph.contours[ci].segments)
                if seg.kind != SegmentKind.RATIONAL_CUBIC or seg.handles
                for hi in range(len(seg.handles))
            }
            canvas.selectionChanged.emit()
            canvas.update()

    def paint(self, painter: QPainter) -> None:
        if self.mode != "marquee":
            return
        rect = self._marquee_rect()
        top_left = self.canvas.to_screen(rect.left(), rect.bottom())
        bottom_right = self.canvas.to_screen(rect.right(), rect.top())
        painter.setPen(QPen(QColor(40, 110, 220), 1, Qt.PenStyle.DashLine))
        painter.setBrush(QColor(40, 110, 220, 30))
        painter.drawRect(QRectF(top_left, bottom_right))
        painter.setBrush(Qt.BrushStyle.NoBrush)
