"""GUI test set-up: offscreen Qt, settings in a temporary folder, helpers to drive real widgets."""

from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QPointF, QSettings, Qt, QTimer
from PyQt6.QtGui import QContextMenuEvent, QImage, QWheelEvent
from PyQt6.QtWidgets import QApplication

from app.application import application
from app.document import FontDocument
from app.windows.glyph_window import GlyphWindow
from core.aspline.segment import make_segment
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind

LEFT = Qt.MouseButton.LeftButton
SHIFT = Qt.KeyboardModifier.ShiftModifier
CTRL = Qt.KeyboardModifier.ControlModifier
NONE = Qt.KeyboardModifier.NoModifier


@pytest.fixture(autouse=True)
def isolated_settings(tmp_path_factory, qapp, monkeypatch):
    """QSettings (recent files, preferences) and recovery files live in a fresh folder per test."""
    folder = tmp_path_factory.mktemp("settings")
    monkeypatch.setenv("XDG_DATA_HOME", str(folder / "data"))
    for fmt in (QSettings.Format.NativeFormat, QSettings.Format.IniFormat):
        QSettings.setPath(fmt, QSettings.Scope.UserScope, str(folder))
    application()
    QSettings().clear()
    yield folder
    QSettings().clear()


def square() -> Contour:
    """100..400 square drawn with a line, a cubic, a conic arc and a rational cubic with hand-set handles."""
    nodes = [Node(100, 100), Node(400, 100), Node(400, 400, NodeType.SMOOTH), Node(100, 400)]
    segments = [
        Segment(SegmentKind.LINE),
        Segment(SegmentKind.CUBIC, [(450, 200), (450, 300)]),
        Segment(SegmentKind.CONIC, [(400, 500)], {"weight": 0.7}),
        Segment(SegmentKind.RATIONAL_CUBIC, [(50, 300), (50, 200)], {"v": 3.0, "w": 3.0}),
    ]
    return Contour(nodes, segments)


def stroke() -> Contour:
    """An open three-node contour of lines, from (600, 100) up to (600, 500)."""
    nodes = [Node(600, 100), Node(650, 300), Node(600, 500)]
    return Contour(nodes, [Segment(SegmentKind.LINE), Segment(SegmentKind.LINE)], closed=False)


def every_kind_font() -> Font:
    font = Font()
    font.add_glyph(Glyph("A", [0x41], 800.0, [square(), stroke()]))
    font.add_glyph(Glyph("empty", [], 500.0))
    return font


def open_glyph_window(qtbot, name: str = "A", font: Font | None = None) -> GlyphWindow:
    doc = FontDocument(font or every_kind_font())
    window = GlyphWindow(doc, doc.font.glyphs[name])
    window.show()
    qtbot.waitExposed(window)
    window.activateWindow()
    window.canvas.setFocus()
    window.canvas.snap_to_grid = False
    return window


class UI:
    """Real mouse, wheel and key events aimed at font coordinates of a canvas."""

    def __init__(self, qtbot) -> None:
        self.qtbot = qtbot

    def screen(self, canvas, x: float, y: float) -> QPoint:
        return canvas.to_screen(x, y).toPoint()

    def click(self, canvas, x, y, modifiers=NONE) -> None:
        self.qtbot.mouseClick(canvas, LEFT, modifiers, self.screen(canvas, x, y))

    def drag(self, canvas, start, end, steps: int = 4, modifiers=NONE, button=LEFT) -> None:
        """Press at ``start``, move in steps to ``end`` and release (font coordinates)."""
        self.qtbot.mousePress(canvas, button, modifiers, self.screen(canvas, *start))
        for k in range(1, steps + 1):
            x = start[0] + (end[0] - start[0]) * k / steps
            y = start[1] + (end[1] - start[1]) * k / steps
            self.qtbot.mouseMove(canvas, self.screen(canvas, x, y))
        self.qtbot.mouseRelease(canvas, button, modifiers, self.screen(canvas, *end))

    def right_click(self, canvas, x: float, y: float) -> None:
        """A right click as the window system delivers it: the mouse press and release, and the context
        menu event Qt makes of them (QTest sends only the mouse events)."""
        at = self.screen(canvas, x, y)
        self.qtbot.mouseClick(canvas, Qt.MouseButton.RightButton, NONE, at)
        event = QContextMenuEvent(QContextMenuEvent.Reason.Mouse, at, canvas.mapToGlobal(at))
        QApplication.sendEvent(canvas, event)

    def drag_pixels(self, canvas, start: QPoint, end: QPoint, steps: int = 4, button=LEFT) -> None:
        """A drag in screen pixels (for panning, where font coordinates move under the mouse)."""
        self.qtbot.mousePress(canvas, button, NONE, start)
        for k in range(1, steps + 1):
            self.qtbot.mouseMove(canvas, start + (end - start) * (k / steps))
        self.qtbot.mouseRelease(canvas, button, NONE, end)

    def wheel(self, canvas, at: QPoint, steps: int) -> None:
        event = QWheelEvent(
            QPointF(at),
            QPointF(canvas.mapToGlobal(at)),
            QPoint(0, 0),
            QPoint(0, 120 * steps),
            Qt.MouseButton.NoButton,
            NONE,
            Qt.ScrollPhase.NoScrollPhase,
            False,
        )
        QApplication.sendEvent(canvas, event)

    @staticmethod
    def choose_from_popup(path: list[str], seen: list[list[str]]) -> None:
        """When the context menu pops up, record its entries, then trigger the entry at ``path`` (submenu
        titles, then the action) and close the menu (the menu's exec() blocks the test until then)."""

        def attempt() -> None:
            menu = QApplication.activePopupWidget()
            if menu is None:
                QTimer.singleShot(10, attempt)
                return
            seen.append([a.text() for a in menu.actions()])
            current = menu
            for title in path[:-1]:
                current = next(a.menu() for a in current.actions() if a.text() == title)
            next(a for a in current.actions() if a.text() == path[-1]).trigger()
            menu.close()

        QTimer.singleShot(0, attempt)

    def activate(self, window) -> None:
        """Make ``window`` the active one again. A window manager does this when a popup or dialog closes;
        the offscreen platform has none, and key events sent to an inactive window skip its shortcuts."""
        window.activateWindow()
        self.qtbot.waitUntil(lambda: QApplication.activeWindow() is window, timeout=2000)

    def undo(self, window, times: int = 1) -> None:
        self.activate(window)
        for _ in range(times):
            self.qtbot.keyClick(window.canvas, Qt.Key.Key_Z, CTRL)

    def redo(self, window) -> None:
        self.activate(window)
        self.qtbot.keyClick(window.canvas, Qt.Key.Key_Z, CTRL | SHIFT)


def ink_fraction(image: QImage) -> float:
    """Share of pixels that differ from the most common (background) colour."""
    image = image.convertToFormat(QImage.Format.Format_RGB32)
    ptr = image.constBits()
    ptr.setsize(image.sizeInBytes())
    pixels = np.frombuffer(ptr, dtype=np.uint32).reshape(image.height(), image.bytesPerLine() // 4)
    _values, counts = np.unique(pixels, return_counts=True)
    return 1.0 - float(counts.max()) / pixels.size


@pytest.fixture
def ink():
    """ink_fraction, for tests that check an image is not blank."""
    return ink_fraction


@pytest.fixture
def every_kind() -> Font:
    return every_kind_font()


@pytest.fixture
def ui(qtbot) -> UI:
    return UI(qtbot)


@pytest.fixture
def glyph_window_factory(qtbot):
    """Opens glyph windows (glyph name, optional font) and closes them after the test."""
    opened = []

    def make(name: str = "A", font: Font | None = None) -> GlyphWindow:
        opened.append(open_glyph_window(qtbot, name, font))
        return opened[-1]

    yield make
    for window in opened:
        window.close()


@pytest.fixture
def glyph_window(glyph_window_factory):
    return glyph_window_factory()


@pytest.fixture
def lens_font() -> Font:
    """A lens of two A-spline segments: Thm 5.1 on a 40-unit rectangle on top, Thm 4.1 below."""
    a, b = (100.0, 300.0), (500.0, 300.0)
    top = make_segment(a, b, (1.0, 1.0), (1.0, -1.0), size=40.0)  # Thm 5.1, rectangle 40 units wide
    bottom = make_segment(b, a, (-1.0, -1.0), (-1.0, 1.0), cell="parallelogram")  # Thm 4.1
    font = Font()
    font.add_glyph(
        Glyph(
            "o",
            [0x6F],
            600.0,
            [Contour([Node(*a, NodeType.CORNER), Node(*b, NodeType.CORNER)], [top, bottom])],
        )
    )
    return font
