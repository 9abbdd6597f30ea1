"""A seeded random session on the canvas: thousands of clicks, drags, key presses, undo and redo across
every tool. Nothing may raise (pytest-qt fails the test on any exception inside a Qt event handler), the
model stays valid after every action, and undoing everything gives back the original glyph."""

from __future__ import annotations

import random

from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtGui import QColor, QImage

from app.background import fitted_transform, store_image
from core.model import ImageRef

SEED = 20261212
ACTIONS = 900  # one to six Qt events each (2.8 on average): about 2500 events

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier
NONE = Qt.KeyboardModifier.NoModifier
KEYS = [
    (Qt.Key.Key_V, NONE),
    (Qt.Key.Key_P, NONE),
    (Qt.Key.Key_I, NONE),
    (Qt.Key.Key_Left, NONE),
    (Qt.Key.Key_Right, SHIFT),
    (Qt.Key.Key_Up, NONE),
    (Qt.Key.Key_Down, SHIFT),
    (Qt.Key.Key_Delete, NONE),
    (Qt.Key.Key_Backspace, NONE),
    (Qt.Key.Key_Escape, NONE),
    (Qt.Key.Key_1, CTRL),
    (Qt.Key.Key_2, CTRL),
    (Qt.Key.Key_3, CTRL),
    (Qt.Key.Key_L, CTRL | SHIFT),
    (Qt.Key.Key_C, CTRL | SHIFT),
    (Qt.Key.Key_O, CTRL | SHIFT),
    (Qt.Key.Key_T, CTRL | SHIFT),
    (Qt.Key.Key_Q, CTRL | SHIFT),
    (Qt.Key.Key_B, CTRL | SHIFT),
    (Qt.Key.Key_J, CTRL),
    (Qt.Key.Key_R, CTRL | SHIFT),
    (Qt.Key.Key_A, CTRL),
    (Qt.Key.Key_Z, CTRL),
    (Qt.Key.Key_Z, CTRL | SHIFT),
    (Qt.Key.Key_0, CTRL),
]


def check_valid(canvas) -> None:
    glyph = canvas.glyph
    for contour in glyph.contours:
        contour.validate()
    assert len(canvas.scene.splines) == len(glyph.contours)
    for ci, ni in canvas.selection.nodes:
        assert ni < len(glyph.contours[ci].nodes)


def test_random_session_keeps_the_model_valid_and_undoes_to_the_original(qtbot, glyph_window, ui):
    rng = random.Random(SEED)
    canvas = glyph_window.canvas
    backdrop = QImage(64, 64, QImage.Format.Format_RGB32)  # something for the image tool to move
    backdrop.fill(QColor("gray"))
    font = glyph_window.doc.font
    canvas.glyph.image = ImageRef(
        store_image(font, backdrop, "backdrop"), fitted_transform(font, backdrop), 0.5
    )
    canvas.scene.rebuild()
    original = canvas.glyph.copy()
    stack = glyph_window.doc.undo_stack

    def somewhere() -> tuple[float, float]:
        """A node, a point on a segment, a shape knob, or anywhere in the glyph box."""
        glyph = canvas.glyph
        choice = rng.random()
        nodes = [n for c in glyph.contours for n in c.nodes]
        if choice < 0.35 and nodes:
            return rng.choice(nodes).pos
        if choice < 0.55 and canvas.scene.splines and any(sc.curves for sc in canvas.scene.splines):
            curves = [c for sc in canvas.scene.splines for c in sc.curves]
            x, y = rng.choice(curves).point(rng.random())
            return float(x), float(y)
        if choice < 0.65:
            knobs = canvas.shape_handles()
            if knobs:
                knob = rng.choice(knobs)
                return knob.x, knob.y
        return rng.uniform(-100, 900), rng.uniform(-300, 900)

    for _ in range(ACTIONS):
        kind = rng.random()
        if kind < 0.3:
            ui.click(canvas, *somewhere(), SHIFT if rng.random() < 0.2 else NONE)
        elif kind < 0.6:
            start = somewhere()
            end = (start[0] + rng.uniform(-150, 150), start[1] + rng.uniform(-150, 150))
            ui.drag(
                canvas, start, end, steps=rng.randint(1, 4), modifiers=SHIFT if rng.random() < 0.1 else NONE
            )
        elif kind < 0.65:
            qtbot.mouseDClick(canvas, Qt.MouseButton.LeftButton, pos=ui.screen(canvas, *somewhere()))
        elif kind < 0.68:
            ui.wheel(
                canvas,
                QPoint(rng.randint(0, canvas.width()), rng.randint(0, canvas.height())),
                rng.choice([-1, 1]),
            )
        else:
            key, modifiers = rng.choice(KEYS)
            qtbot.keyClick(canvas, key, modifiers)
        check_valid(canvas)

    assert stack.count() > ACTIONS // 10  # the session really edited
    final = canvas.glyph.copy()
    while stack.canUndo():
        stack.undo()
    assert canvas.glyph == original
    while stack.canRedo():
        stack.redo()
    assert canvas.glyph == final
