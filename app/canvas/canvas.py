"""The glyph canvas: shows one glyph (outline, nodes, handles, metrics, grid, curvature comb,
background image) and hands mouse and keyboard events to the current tool.

Font units have y up; the view keeps a scale (pixels per unit) and the screen position of the font's
origin. The wheel zooms about the cursor; space-drag and the middle button pan. Every change to the
glyph is pushed on the document's undo stack as one GlyphEdit: tools call ``edit()`` for instant
changes, and ``begin_drag()`` / ``end_drag()`` around a drag, so that a whole drag is one step.
"""

from __future__ import annotations

import math
from contextlib import contextmanager

import numpy as np
from PyQt6.QtCore import QPointF, QRectF, Qt, pyqtSignal
from PyQt6.QtGui import QColor, QImage, QPainter, QPainterPath, QPen, QPixmap, QTransform
from PyQt6.QtWidgets import QWidget

from app.canvas.markers import HANDLE_COLOR, NODE_FILL, SHAPE_COLOR, draw_markers, marker
from app.canvas.scene import GlyphScene
from app.canvas.selection import Selection
from app.canvas.shape_handles import ShapeHandle
from app.commands import GlyphEdit, assign_glyph
from app.document import FontDocument
from core.model import Glyph, SegmentKind

HIT_PIXELS = 6.0
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".gif", ".tif", ".tiff", ".webp")
ZOOM_RANGE = (0.02, 64.0)
COMB_SAMPLES = 24
COMB_PIXELS = 60.0  # length of the longest comb tooth on screen

OUTLINE = QColor(30, 30, 30)
FILL = QColor(0, 0, 0, 28)
METRIC_COLOR = QColor(60, 140, 200, 160)
GRID_COLOR = QColor(0, 0, 0, 18)
COMB_COLOR = QColor(220, 60, 120, 150)


class GlyphCanvas(QWidget):
    selectionChanged = pyqtSignal()
    viewChanged = pyqtSignal()  # zoom or pan
    readoutChanged = pyqtSignal(str)  # a live value while dragging (e.g. "v = 3.40")
    statusMessage = pyqtSignal(str)  # a one-off message for the status bar (e.g. why an edit was refused)
    geometryChanged = pyqtSignal()  # the glyph changed live, during a drag
    imageDropped = pyqtSignal(str)  # an image file was dropped on the canvas

    def __init__(self, doc: FontDocument, glyph: Glyph, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.glyph = glyph
        self.scene = GlyphScene(glyph)
        self.selection = Selection()
        self.scale = 0.5
        self.origin = QPointF(100.0, 500.0)
        self.show_preview = False
        self.show_grid = True
        self.snap_to_grid = True
        self.grid_step = 10
        self.show_comb = False
        self.readout = ""
        self.tool = None
        self._fitted = False
        self._pan_from: QPointF | None = None
        self._space_down = False
        self._drag_before: Glyph | None = None
        self._live_push = False
        self._image_cache: tuple[str, QImage] | None = None
        self._backdrop_cache: tuple[tuple, QPixmap] | None = None
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setMouseTracking(True)
        self.setMinimumSize(320, 240)
        self.setAttribute(Qt.WidgetAttribute.WA_OpaquePaintEvent)
        self.setAcceptDrops(True)
        doc.glyphChanged.connect(self._glyph_changed)
        doc.infoChanged.connect(self.update)

    # -- tools ---------------------------------------------------------------------------------------
    def set_tool(self, tool) -> None:
        if self.tool is not None:
            self.tool.deactivate()
        self.tool = tool
        tool.activate()
        self.setCursor(tool.cursor)
        self.update()

    # -- coordinates ---------------------------------------------------------------------------------
    def to_screen(self, x: float, y: float) -> QPointF:
        return QPointF(self.origin.x() + x * self.scale, self.origin.y() - y * self.scale)

    def to_font(self, point: QPointF) -> tuple[float, float]:
        return (point.x() - self.origin.x()) / self.scale, (self.origin.y() - point.y()) / self.scale

    def view_transform(self) -> QTransform:
        return QTransform(self.scale, 0.0, 0.0, -self.scale, self.origin.x(), self.origin.y())

    def hit_distance(self) -> float:
        """The hit radius in font units."""
        return HIT_PIXELS / self.scale

    def snap(self, x: float, y: float) -> tuple[float, float]:
        if not self.snap_to_grid:
            return x, y
        step = self.grid_step
        return round(x / step) * step, round(y / step) * step

    # -- zoom and pan --------------------------------------------------------------------------------
    def zoom_at(self, factor: float, anchor: QPointF) -> None:
        """Zoom by factor keeping the font point under ``anchor`` (screen) where it is."""
        new_scale = min(max(self.scale * factor, ZOOM_RANGE[0]), ZOOM_RANGE[1])
        fx, fy = self.to_font(anchor)
        self.scale = new_scale
        self.origin = QPointF(anchor.x() - fx * new_scale, anchor.y() + fy * new_scale)
        self.viewChanged.emit()
        self.update()

    def glyph_box(self) -> QRectF:
        """The box to fit: advance width by descender..ascender, grown to the outline's bounds."""
        info = self.doc.font.info
        box = QRectF(0.0, info.descender, max(self.glyph.width, 1.0), info.ascender - info.descender)
        bounds = self.scene.path.boundingRect()
        return box.united(bounds) if not bounds.isEmpty() else box

    def fit(self) -> None:
        box = self.glyph_box()
        margin = 40.0
        w, h = max(self.width() - 2 * margin, 10.0), max(self.height() - 2 * margin, 10.0)
        self.scale = min(max(min(w / box.width(), h / box.height()), ZOOM_RANGE[0]), ZOOM_RANGE[1])
        self.origin = QPointF(
            self.width() / 2 - box.center().x() * self.scale,
            self.height() / 2 + box.center().y() * self.scale,
        )
        self._fitted = True
        self.viewChanged.emit()
        self.update()

    def actual_size(self) -> None:
        """100 %: one font unit per pixel, centred on the glyph box."""
        self.zoom_at(1.0 / self.scale, self.to_screen(*_center(self.glyph_box())))

    def pan_by(self, dx: float, dy: float) -> None:
        self.origin = QPointF(self.origin.x() + dx, self.origin.y() + dy)
        self.viewChanged.emit()
        self.update()

    # -- editing -------------------------------------------------------------------------------------
    @contextmanager
    def edit(self, text: str):
        """Change the glyph in the body; one undo step when something changed. If the body fails, the
        glyph is put back as it was, so a failed edit leaves nothing half done."""
        before = self.glyph.copy()
        try:
            yield
        except BaseException:
            assign_glyph(self.glyph, before)
            self.scene.rebuild()
            self.selection.prune(self.glyph)
            raise
        self._push_if_changed(before, text)

    def begin_drag(self) -> None:
        self._drag_before = self.glyph.copy()

    def end_drag(self, text: str) -> None:
        self.scene.refine()
        before, self._drag_before = self._drag_before, None
        if before is not None:
            self._push_if_changed(before, text, live=True)

    def _push_if_changed(self, before: Glyph, text: str, live: bool = False) -> None:
        """Push the edit. After a drag (``live``) the scene already shows it, having refitted as the mouse
        moved, so it is not derived again; other edits changed what the scene has not seen."""
        if before == self.glyph:
            self.update()
            return
        self._live_push = live
        try:
            self.doc.undo_stack.push(GlyphEdit(self.doc, self.glyph, before, text))
        finally:
            self._live_push = False

    def moved(self, changed: dict[int, set[int]], rebuilt: set[int] = frozenset()) -> None:
        """Nodes moved during a drag (``changed``: {contour: nodes}) or handles and shape parameters
        changed (``rebuilt``: contours): refit only the affected segments and repaint."""
        for ci in rebuilt:
            self.scene.rebuild_contour(ci, live=True)
        self.scene.update({ci: nodes for ci, nodes in changed.items() if ci not in rebuilt})
        self.geometryChanged.emit()
        self.update()

    def _glyph_changed(self, name: str) -> None:
        if name == self.glyph.name:
            if not (self._live_push and self.scene.matches(self.glyph)):
                self.scene.rebuild()
            self.selection.prune(self.glyph)
            self.selectionChanged.emit()
            self.update()

    def set_readout(self, text: str) -> None:
        self.readout = text
        self.readoutChanged.emit(text)
        self.update()

    # -- hit testing ---------------------------------------------------------------------------------
    def node_at(self, x: float, y: float) -> tuple[int, int] | None:
        best, limit = None, self.hit_distance()
        for ci, contour in enumerate(self.glyph.contours):
            for ni, node in enumerate(contour.nodes):
                d = math.hypot(node.x - x, node.y - y)
                if d <= limit:
                    best, limit = (ci, ni), d
        return best

    def handle_at(self, x: float, y: float) -> tuple[int, int, int] | None:
        best, limit = None, self.hit_distance()
        for ci, contour in enumerate(self.glyph.contours):
            for si, seg in enumerate(contour.segments):
                for hi, (hx, hy) in enumerate(seg.handles):
                    d = math.hypot(hx - x, hy - y)
                    if d <= limit:
                        best, limit = (ci, si, hi), d
        return best

    def shape_handles(self) -> list[ShapeHandle]:
        return self.scene.shape_handles()

    def shape_handle_at(self, x: float, y: float) -> ShapeHandle | None:
        best, limit = None, self.hit_distance()
        for knob in self.shape_handles():
            d = math.hypot(knob.x - x, knob.y - y)
            if d <= limit:
                best, limit = knob, d
        return best

    def segment_at(self, x: float, y: float) -> tuple[int, int, float] | None:
        hit = self.scene.nearest_segment(x, y, self.hit_distance())
        return None if hit is None else hit[:3]

    def items_in_rect(self, rect: QRectF) -> Selection:
        """Nodes and handles inside a rectangle given in font units."""
        found = Selection()
        for ci, contour in enumerate(self.glyph.contours):
            for ni, node in enumerate(contour.nodes):
                if rect.contains(QPointF(node.x, node.y)):
                    found.nodes.add((ci, ni))
            for si, seg in enumerate(contour.segments):
                for hi, (hx, hy) in enumerate(seg.handles):
                    if rect.contains(QPointF(hx, hy)):
                        found.handles.add((ci, si, hi))
        return found

    # -- events --------------------------------------------------------------------------------------
    def _font_pos(self, event) -> tuple[float, float]:
        return self.to_font(event.position())

    def mousePressEvent(self, event) -> None:
        if event.button() == Qt.MouseButton.MiddleButton or (
            self._space_down and event.button() == Qt.MouseButton.LeftButton
        ):
            self._pan_from = event.position()
            self.setCursor(Qt.CursorShape.ClosedHandCursor)
            return
        if event.button() == Qt.MouseButton.LeftButton and self.tool is not None:
            self.tool.mouse_press(event, *self._font_pos(event))

    def mouseMoveEvent(self, event) -> None:
        if self._pan_from is not None:
            delta = event.position() - self._pan_from
            self._pan_from = event.position()
            self.pan_by(delta.x(), delta.y())
            return
        if self.tool is not None:
            self.tool.mouse_move(event, *self._font_pos(event))

    def mouseReleaseEvent(self, event) -> None:
        if self._pan_from is not None:
            self._pan_from = None
            self.setCursor(Qt.CursorShape.OpenHandCursor if self._space_down else self.tool.cursor)
            return
        if event.button() == Qt.MouseButton.LeftButton and self.tool is not None:
            self.tool.mouse_release(event, *self._font_pos(event))

    def mouseDoubleClickEvent(self, event) -> None:
        if event.button() == Qt.MouseButton.LeftButton and self.tool is not None:
            self.tool.double_click(event, *self._font_pos(event))

    def wheelEvent(self, event) -> None:
        steps = event.angleDelta().y() / 120.0
        if steps:
            self.zoom_at(1.2**steps, event.position())

    def keyPressEvent(self, event) -> None:
        if event.key() == Qt.Key.Key_Space:
            if not event.isAutoRepeat():
                self._space_down = True
                self.setCursor(Qt.CursorShape.OpenHandCursor)
            return
        arrows = {
            Qt.Key.Key_Left: (-1, 0),
            Qt.Key.Key_Right: (1, 0),
            Qt.Key.Key_Up: (0, 1),
            Qt.Key.Key_Down: (0, -1),
        }
        if event.key() in arrows and self.selection:
            step = 10 if event.modifiers() & Qt.KeyboardModifier.ShiftModifier else 1
            if event.modifiers() & Qt.KeyboardModifier.ControlModifier:
                step = 100
            dx, dy = arrows[event.key()]
            self.nudge(dx * step, dy * step)
            return
        if self.tool is not None and self.tool.key_press(event):
            return
        super().keyPressEvent(event)

    def keyReleaseEvent(self, event) -> None:
        if event.key() == Qt.Key.Key_Space and not event.isAutoRepeat():
            self._space_down = False
            self._pan_from = None
            self.setCursor(self.tool.cursor if self.tool else Qt.CursorShape.ArrowCursor)
            return
        super().keyReleaseEvent(event)

    def nudge(self, dx: float, dy: float) -> None:
        """Move the selection by (dx, dy) units as one undo step (arrow keys)."""
        from app.tools.moving import PointMover

        with self.edit("Nudge"):
            PointMover(self.glyph, self.selection).move_by(dx, dy)

    def _dropped_image(self, event) -> str | None:
        urls = event.mimeData().urls() if event.mimeData().hasUrls() else []
        local = [u.toLocalFile() for u in urls if u.isLocalFile()]
        return local[0] if local and local[0].lower().endswith(IMAGE_SUFFIXES) else None

    def dragEnterEvent(self, event) -> None:
        if self._dropped_image(event):
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        path = self._dropped_image(event)
        if path:
            event.acceptProposedAction()
            self.imageDropped.emit(path)

    def showEvent(self, event) -> None:
        if not self._fitted:
            self.fit()
        super().showEvent(event)

    def resizeEvent(self, event) -> None:
        if not self._fitted or event.oldSize().width() <= 0:
            self.fit()
        super().resizeEvent(event)

    # -- painting ------------------------------------------------------------------------------------
    def _backdrop(self) -> QPixmap:
        """Paper, background image, grid and metrics: unchanged while nodes are dragged, so drawn once
        into a pixmap and reused until the view, the metrics or the image change."""
        info = self.doc.font.info
        ref = self.glyph.image
        key = (
            (self.width(), self.height(), self.devicePixelRatioF()),
            (self.scale, self.origin.x(), self.origin.y(), self.show_grid, self.grid_step),
            (self.glyph.width, info.ascender, info.cap_height, info.x_height, info.descender),
            None if ref is None else (ref.file_name, ref.transform, ref.opacity),
        )
        if self._backdrop_cache is None or self._backdrop_cache[0] != key:
            ratio = self.devicePixelRatioF()
            pixmap = QPixmap(round(self.width() * ratio), round(self.height() * ratio))
            pixmap.setDevicePixelRatio(ratio)
            pixmap.fill(QColor(255, 255, 255))
            painter = QPainter(pixmap)
            painter.setRenderHint(QPainter.RenderHint.Antialiasing)
            self._paint_image(painter)
            if self.show_grid:
                self._paint_grid(painter)
            self._paint_metrics(painter)
            painter.end()
            self._backdrop_cache = (key, pixmap)
        return self._backdrop_cache[1]

    def paintEvent(self, event) -> None:
        painter = QPainter(self)
        painter.drawPixmap(0, 0, self._backdrop())
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        self._paint_outline(painter)
        if not self.show_preview:
            if self.show_comb:
                self._paint_comb(painter)
            self._paint_handles(painter)
            self._paint_nodes(painter)
            self._paint_shape_handles(painter)
        if self.tool is not None:
            self.tool.paint(painter)
        if self.readout:
            painter.setPen(SHAPE_COLOR)
            painter.drawText(QRectF(8, self.height() - 24, self.width() - 16, 20), self.readout)
        painter.end()

    def _paint_image(self, painter: QPainter) -> None:
        ref = self.glyph.image
        if ref is None or ref.file_name not in self.doc.font.images:
            return
        if self._image_cache is None or self._image_cache[0] != ref.file_name:
            self._image_cache = (ref.file_name, QImage.fromData(self.doc.font.images[ref.file_name]))
        image = self._image_cache[1]
        a, b, c, d, e, f = ref.transform
        painter.save()
        painter.setTransform(
            QTransform(1, 0, 0, -1, 0, image.height()) * QTransform(a, b, c, d, e, f) * self.view_transform()
        )
        painter.setOpacity(ref.opacity)
        painter.drawImage(0, 0, image)
        painter.restore()

    def _paint_grid(self, painter: QPainter) -> None:
        step = self.grid_step
        while step * self.scale < 8:
            step *= 10
        x0, y1 = self.to_font(QPointF(0, 0))
        x1, y0 = self.to_font(QPointF(self.width(), self.height()))
        painter.setPen(QPen(GRID_COLOR, 0))
        for k in range(math.floor(x0 / step), math.ceil(x1 / step) + 1):
            sx = self.to_screen(k * step, 0).x()
            painter.drawLine(QPointF(sx, 0), QPointF(sx, self.height()))
        for k in range(math.floor(y0 / step), math.ceil(y1 / step) + 1):
            sy = self.to_screen(0, k * step).y()
            painter.drawLine(QPointF(0, sy), QPointF(self.width(), sy))

    def metric_lines(self) -> list[tuple[str, float]]:
        info = self.doc.font.info
        return [
            ("ascender", info.ascender),
            ("cap height", info.cap_height),
            ("x-height", info.x_height),
            ("baseline", 0.0),
            ("descender", info.descender),
        ]

    def _paint_metrics(self, painter: QPainter) -> None:
        painter.setPen(QPen(METRIC_COLOR, 1))
        left, right = self.to_screen(0, 0).x(), self.to_screen(self.glyph.width, 0).x()
        for label, y in self.metric_lines():
            sy = self.to_screen(0, y).y()
            painter.drawLine(QPointF(0, sy), QPointF(self.width(), sy))
            painter.drawText(QPointF(4, sy - 3), f"{label} {y:g}")
        for sx in (left, right):
            painter.drawLine(QPointF(sx, 0), QPointF(sx, self.height()))
        painter.drawText(QPointF(right + 4, 14), f"width {self.glyph.width:g}")

    def _paint_outline(self, painter: QPainter) -> None:
        painter.save()
        painter.setTransform(self.view_transform())
        components = QPainterPath()
        for component in self.glyph.components:
            if component.base in self.doc.font.glyphs:
                a, b, c, d, e, f = component.transform
                components.addPath(QTransform(a, b, c, d, e, f).map(self.doc.outlines.path(component.base)))
        if self.show_preview:
            painter.setPen(Qt.PenStyle.NoPen)
            painter.setBrush(QColor(0, 0, 0))
            painter.drawPath(self.scene.path)
            painter.drawPath(components)
        else:
            painter.setBrush(QColor(0, 0, 0, 40))
            painter.setPen(Qt.PenStyle.NoPen)
            painter.drawPath(components)
            painter.setBrush(FILL)
            painter.setPen(QPen(OUTLINE, 1.2 / self.scale))
            painter.drawPath(self.scene.path)
        painter.restore()

    def _paint_comb(self, painter: QPainter) -> None:
        """Curvature comb: teeth along the normal, of length proportional to curvature (the book's
        curvature plots, Sarfraz Figs 5.3, 5.9), computed from the exact curves, not the drawn cubics."""
        t = np.linspace(0.0, 1.0, COMB_SAMPLES)
        samples = []
        for curves in self.scene.curves:
            for curve in curves:
                points = np.asarray(curve.point(t), float)
                tangents = np.asarray(curve.derivative(t), float)
                kappa = np.nan_to_num(np.asarray(curve.curvature(t), float))
                lengths = np.hypot(tangents[:, 0], tangents[:, 1])
                normals = (
                    np.stack([-tangents[:, 1], tangents[:, 0]], axis=1) / np.maximum(lengths, 1e-12)[:, None]
                )
                samples.append((points, normals, kappa))
        if not samples:
            return
        peak = max(float(np.max(np.abs(k))) for _p, _n, k in samples)
        if peak <= 0:
            return
        gain = COMB_PIXELS / self.scale / peak
        painter.save()
        painter.setTransform(self.view_transform())
        painter.setPen(QPen(COMB_COLOR, 0))
        for points, normals, kappa in samples:
            teeth = points - normals * (kappa * gain)[:, None]
            hull = QPainterPath(QPointF(*teeth[0]))
            for (px, py), (tx, ty) in zip(points, teeth, strict=True):
                painter.drawLine(QPointF(px, py), QPointF(tx, ty))
                hull.lineTo(tx, ty)
            painter.drawPath(hull)
        painter.restore()

    def _screen_points(self, points):
        ox, oy, s = self.origin.x(), self.origin.y(), self.scale
        return [(ox + x * s, oy - y * s) for x, y in points]

    def _paint_handles(self, painter: QPainter) -> None:
        lines = QPainterPath()
        plain, chosen = [], []
        for ci, contour in enumerate(self.glyph.contours):
            for si, seg in enumerate(contour.segments):
                if not seg.handles:
                    continue
                start, end = contour.segment_ends(si)
                points = self._screen_points([start.pos, *seg.handles, end.pos])
                if seg.kind in (SegmentKind.CONIC, SegmentKind.QUADRATIC):
                    lines.moveTo(*points[0])
                    for p in points[1:]:
                        lines.lineTo(*p)
                else:
                    lines.moveTo(*points[0])
                    lines.lineTo(*points[1])
                    lines.moveTo(*points[-1])
                    lines.lineTo(*points[-2])
                for hi, p in enumerate(points[1:-1]):
                    (chosen if (ci, si, hi) in self.selection.handles else plain).append(p)
        painter.setPen(QPen(HANDLE_COLOR, 1))
        painter.setBrush(Qt.BrushStyle.NoBrush)
        painter.drawPath(lines)
        ratio = self.devicePixelRatioF()
        draw_markers(painter, marker("handle", False, ratio), plain)
        draw_markers(painter, marker("handle", True, ratio), chosen)

    def _paint_nodes(self, painter: QPainter) -> None:
        groups: dict[tuple[str, bool], list] = {}
        selected = self.selection.nodes
        for ci, contour in enumerate(self.glyph.contours):
            points = self._screen_points([node.pos for node in contour.nodes])
            for ni, (node, p) in enumerate(zip(contour.nodes, points, strict=True)):
                groups.setdefault((node.type.value, (ci, ni) in selected), []).append(p)
            if len(contour.nodes) > 1:
                self._paint_start_arrow(painter, ci)
        ratio = self.devicePixelRatioF()
        for (kind, chosen), points in groups.items():
            draw_markers(painter, marker(kind, chosen, ratio), points)

    def _paint_start_arrow(self, painter: QPainter, ci: int) -> None:
        """A small arrow at each contour's first node showing its direction."""
        curve = self.scene.curve(ci, 0)
        d = np.asarray(curve.derivative(0.0), float)
        length = float(np.hypot(*d))
        if length == 0:
            return
        ux, uy = d[0] / length, -d[1] / length  # screen direction (y down)
        p = self.to_screen(*self.glyph.contours[ci].nodes[0].pos)
        tip = QPointF(p.x() + ux * 14, p.y() + uy * 14)
        painter.setPen(QPen(NODE_FILL, 1.5))
        painter.drawLine(QPointF(p.x() + ux * 6, p.y() + uy * 6), tip)
        painter.drawLine(tip, QPointF(tip.x() - ux * 5 - uy * 4, tip.y() - uy * 5 + ux * 4))
        painter.drawLine(tip, QPointF(tip.x() - ux * 5 + uy * 4, tip.y() - uy * 5 - ux * 4))

    def _paint_shape_handles(self, painter: QPainter) -> None:
        """Diamonds on every conic and rational cubic segment."""
        knobs = self._screen_points([(k.x, k.y) for k in self.shape_handles()])
        draw_markers(painter, marker("knob", False, self.devicePixelRatioF()), knobs)


def _center(rect: QRectF) -> tuple[float, float]:
    return rect.center().x(), rect.center().y()
