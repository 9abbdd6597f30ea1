"""Point markers (nodes, handles, shape knobs) as small pre-rendered pixmaps.

A glyph of hundreds of nodes repaints on every mouse move of a drag; blitting one cached pixmap per
marker is several times cheaper than filling and stroking as many antialiased shapes.
"""

from __future__ import annotations

from PyQt6.QtCore import QPointF, Qt
from PyQt6.QtGui import QColor, QPainter, QPainterPath, QPen, QPixmap

NODE_FILL = QColor(40, 110, 220)
NODE_EDGE = QColor(20, 60, 140)
SELECTED = QColor(230, 80, 20)
SELECTED_EDGE = QColor(120, 30, 0)
HANDLE_COLOR = QColor(120, 120, 120)
SHAPE_COLOR = QColor(150, 40, 170)

SIZE = 14  # pixels; markers are centred in the pixmap
_cache: dict[tuple[str, bool, float], QPixmap] = {}


def _shape(kind: str) -> QPainterPath:
    c = SIZE / 2
    path = QPainterPath()
    if kind == "corner":
        path.addRect(c - 4, c - 4, 8, 8)
    elif kind == "smooth":
        path.addEllipse(QPointF(c, c), 4.5, 4.5)
    elif kind == "handle":
        path.addEllipse(QPointF(c, c), 3, 3)
    else:  # "g2" node or shape "knob": a diamond
        r = 5.0
        path.moveTo(c, c - r)
        path.lineTo(c + r, c)
        path.lineTo(c, c + r)
        path.lineTo(c - r, c)
        path.closeSubpath()
    return path


def _colours(kind: str, selected: bool) -> tuple[QColor, QColor]:
    if selected:
        return SELECTED_EDGE, SELECTED
    if kind == "handle":
        return HANDLE_COLOR, QColor(255, 255, 255)
    if kind == "knob":
        return SHAPE_COLOR, QColor(255, 255, 255)
    return NODE_EDGE, NODE_FILL


def marker(kind: str, selected: bool, ratio: float) -> QPixmap:
    """The pixmap for a marker kind ("corner", "smooth", "g2", "handle", "knob") at a device pixel ratio."""
    key = (kind, selected, ratio)
    pixmap = _cache.get(key)
    if pixmap is None:
        pixmap = QPixmap(round(SIZE * ratio), round(SIZE * ratio))
        pixmap.setDevicePixelRatio(ratio)
        pixmap.fill(Qt.GlobalColor.transparent)
        painter = QPainter(pixmap)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        edge, fill = _colours(kind, selected)
        painter.setPen(QPen(edge, 1.2))
        painter.setBrush(fill)
        painter.drawPath(_shape(kind))
        painter.end()
        _cache[key] = pixmap
    return pixmap


def draw_markers(painter: QPainter, pixmap: QPixmap, points) -> None:
    """Blit the marker centred on each (x, y) screen point."""
    half = SIZE / 2
    for x, y in points:
        painter.drawPixmap(QPointF(x - half, y - half), pixmap)
