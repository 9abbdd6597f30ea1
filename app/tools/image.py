"""The image tool: drag the glyph's background image to move it, shift-drag to scale it about its
lower-left corner. A whole drag is one undo step."""

from __future__ import annotations

import math

from PyQt6.QtCore import Qt

from app.tools.base import Tool

SCALE_UNITS = 300.0  # a shift-drag this far to the right scales by e: scale = exp(dx / SCALE_UNITS)


class ImageTool(Tool):
    name = "Image"
    shortcut = "I"
    cursor = Qt.CursorShape.SizeAllCursor

    def __init__(self, canvas) -> None:
        super().__init__(canvas)
        self.start = None
        self.press = (0.0, 0.0)
        self.scaling = False

    def mouse_press(self, event, x: float, y: float) -> None:
        if self.canvas.glyph.image is None:
            return
        self.start = self.canvas.glyph.image.transform
        self.press = (x, y)
        self.scaling = bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier)
        self.canvas.begin_drag()

    def mouse_move(self, event, x: float, y: float) -> None:
        if self.start is None:
            return
        a, b, c, d, e, f = self.start
        dx, dy = x - self.press[0], y - self.press[1]
        if self.scaling:
            k = math.exp(dx / SCALE_UNITS)
            transform = (a * k, b * k, c * k, d * k, e, f)
            self.canvas.set_readout(f"image scale × {k:.3f}")
        else:
            transform = (a, b, c, d, e + dx, f + dy)
            self.canvas.set_readout(f"image offset {e + dx:g}, {f + dy:g}")
        self.canvas.glyph.image.transform = transform
        self.canvas.update()

    def mouse_release(self, event, x: float, y: float) -> None:
        if self.start is not None:
            self.start = None
            self.canvas.end_drag("Scale Image" if self.scaling else "Move Image")
            self.canvas.set_readout("")
