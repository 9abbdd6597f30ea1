"""The tool protocol: the canvas hands each tool its mouse and key events in font units."""

from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QPainter


class Tool:
    """Base class: a tool reacts to events on one canvas and may draw an overlay."""

    name = ""
    shortcut = ""
    cursor = Qt.CursorShape.ArrowCursor

    def __init__(self, canvas) -> None:
        self.canvas = canvas

    def activate(self) -> None:
        pass

    def deactivate(self) -> None:
        pass

    def mouse_press(self, event, x: float, y: float) -> None:
        pass

    def mouse_move(self, event, x: float, y: float) -> None:
        pass

    def mouse_release(self, event, x: float, y: float) -> None:
        pass

    def double_click(self, event, x: float, y: float) -> None:
        pass

    def key_press(self, event) -> bool:
        """Return True when the key was used."""
        return False

    def paint(self, painter: QPainter) -> None:
        pass
