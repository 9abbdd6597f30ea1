"""The glyph window: the canvas, the tool bar, the inspector, and the glyph's menus and shortcuts."""

from __future__ import annotations

from functools import partial

from PyQt6.QtCore import QPoint, Qt, QTimer
from PyQt6.QtGui import QAction, QActionGroup, QKeySequence
from PyQt6.QtWidgets import QMainWindow, QMenu

from app import glyph_actions as actions
from app.canvas.canvas import GlyphCanvas
from app.document import FontDocument
from app.panels.inspector import Inspector
from app.panels.trace_panel import TracePanel
from app.preview import PreviewPanel, glyph_text
from app.shortcuts import set_shortcut
from app.tools.image import ImageTool
from app.tools.pen import PenTool
from app.tools.select import SelectTool
from core.model import Glyph, NodeType, SegmentKind

LIVE_PREVIEW_MS = 100
NODE_SHORTCUTS = {NodeType.CORNER: "Ctrl+1", NodeType.SMOOTH: "Ctrl+2", NodeType.G2: "Ctrl+3"}
SEGMENT_SHORTCUTS = {
    SegmentKind.LINE: "Ctrl+Shift+L",
    SegmentKind.CUBIC: "Ctrl+Shift+C",
    SegmentKind.QUADRATIC: "Ctrl+Shift+Q",
    SegmentKind.CONIC: "Ctrl+Shift+O",
    SegmentKind.RATIONAL_CUBIC: "Ctrl+Shift+T",
    SegmentKind.ASPLINE: "Ctrl+Shift+A",
}


class GlyphWindow(QMainWindow):
    def __init__(self, doc: FontDocument, glyph: Glyph, parent=None) -> None:
        super().__init__(parent, Qt.WindowType.Window)
        self.doc = doc
        self.glyph = glyph
        self.canvas = GlyphCanvas(doc, glyph, self)
        self.setCentralWidget(self.canvas)
        self.tools = {cls.name: cls(self.canvas) for cls in (SelectTool, PenTool, ImageTool)}
        self.inspector = Inspector(self.canvas, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.inspector)
        self.trace_panel = TracePanel(self.canvas, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.trace_panel)
        self.tabifyDockWidget(self.inspector, self.trace_panel)
        self.inspector.raise_()
        self.canvas.imageDropped.connect(self.trace_panel.place)
        self.preview = PreviewPanel(doc, self)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.preview)
        self.preview.field.setText(glyph_text(doc.font, glyph))
        self._live = QTimer(self)  # previews follow a drag, a few times a second
        self._live.setSingleShot(True)
        self._live.setInterval(LIVE_PREVIEW_MS)
        self._live.timeout.connect(self._refresh_previews)
        self.canvas.geometryChanged.connect(self._live.start)
        self.canvas.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.canvas.customContextMenuRequested.connect(self.show_context_menu)
        self.canvas.readoutChanged.connect(self._show_readout)
        self.canvas.statusMessage.connect(self.statusBar().showMessage)
        self._build_actions()
        self.canvas.set_tool(self.tools["Select"])
        doc.glyphListChanged.connect(self._update_title)
        doc.glyphChanged.connect(self._glyph_changed)
        self._update_title()
        self.resize(900, 700)

    def _refresh_previews(self) -> None:
        self.doc.outlines.invalidate(self.glyph.name)
        self.preview.line.update()

    def _update_title(self) -> None:
        self.setWindowTitle(f"{self.glyph.name} — {self.doc.display_name}")

    def _glyph_changed(self, name: str) -> None:
        if name == self.glyph.name:
            problems = self.canvas.scene.problems()
            if problems:
                self.statusBar().showMessage(f"contour {problems[0][0] + 1}: {problems[0][1]}")

    def _show_readout(self, text: str) -> None:
        if text:
            self.statusBar().showMessage(text)

    # -- actions -------------------------------------------------------------------------------------
    def _add(self, menu: QMenu, text: str, slot, shortcut=None, checkable=False, checked=False) -> QAction:
        action = QAction(text, self)
        set_shortcut(action, shortcut)
        action.setCheckable(checkable)
        if checkable:
            action.setChecked(checked)
            action.toggled.connect(slot)
        else:
            action.triggered.connect(lambda _checked=False: slot())
        menu.addAction(action)
        self.addAction(action)  # shortcuts work wherever the focus is in this window
        return action

    def _build_actions(self) -> None:
        canvas = self.canvas
        bar = self.menuBar()
        edit = bar.addMenu("&Edit")
        undo = self.doc.undo_stack.createUndoAction(self, "&Undo")
        undo.setShortcuts(QKeySequence.StandardKey.Undo)
        redo = self.doc.undo_stack.createRedoAction(self, "&Redo")
        redo.setShortcuts(QKeySequence.StandardKey.Redo)
        edit.addActions([undo, redo])
        self.addActions([undo, redo])
        edit.addSeparator()
        self._add(
            edit, "Select &All", partial(actions.select_all, canvas), QKeySequence.StandardKey.SelectAll
        )
        self.delete_action = self._add(
            edit, "&Delete Nodes", partial(actions.delete_selection, canvas), QKeySequence.StandardKey.Delete
        )
        backspace = QAction(self)
        backspace.setShortcut(QKeySequence(Qt.Key.Key_Backspace))
        backspace.triggered.connect(lambda _c=False: actions.delete_selection(canvas))
        self.addAction(backspace)

        view = bar.addMenu("&View")
        self._add(
            view,
            "Zoom &In",
            lambda: canvas.zoom_at(1.25, canvas.rect().center().toPointF()),
            QKeySequence.StandardKey.ZoomIn,
        )
        self._add(
            view,
            "Zoom &Out",
            lambda: canvas.zoom_at(0.8, canvas.rect().center().toPointF()),
            QKeySequence.StandardKey.ZoomOut,
        )
        self._add(view, "&Fit Glyph", canvas.fit, "Ctrl+0")
        self._add(view, "&Actual Size (100%)", canvas.actual_size, "Ctrl+Alt+0")
        view.addSeparator()
        self._add(view, "Filled &Preview", self._set_preview, "Ctrl+Shift+F", checkable=True)
        self._add(view, "Show &Grid", self._set_grid, "Ctrl+'", checkable=True, checked=canvas.show_grid)
        self._add(
            view, "&Snap to Grid", self._set_snap, "Ctrl+Shift+'", checkable=True, checked=canvas.snap_to_grid
        )
        self._add(view, "&Curvature Comb", self._set_comb, "Ctrl+Shift+K", checkable=True)

        tools = bar.addMenu("&Tools")
        toolbar = self.addToolBar("Tools")
        toolbar.setObjectName("tools")
        group = QActionGroup(self)
        self.tool_actions = {}
        for name, tool in self.tools.items():
            action = self._add(
                tools, name, partial(self._tool_toggled, name), tool.shortcut, checkable=True, checked=False
            )
            group.addAction(action)
            toolbar.addAction(action)
            self.tool_actions[name] = action
        self.tool_actions["Select"].setChecked(True)

        contour = bar.addMenu("&Contour")
        node_menu = contour.addMenu("&Node Type")
        for node_type, label in actions.NODE_LABELS.items():
            self._add(
                node_menu, label, partial(actions.set_node_type, canvas, node_type), NODE_SHORTCUTS[node_type]
            )
        segment_menu = contour.addMenu("&Segment Kind")
        for kind, label in actions.SEGMENT_LABELS.items():
            self._add(
                segment_menu, label, partial(actions.set_segment_kind, canvas, kind), SEGMENT_SHORTCUTS[kind]
            )
        contour.addSeparator()
        self._add(
            contour, "&Break Contour at Node", partial(actions.break_at_selection, canvas), "Ctrl+Shift+B"
        )
        self._add(contour, "&Join Contours", partial(actions.join_selection, canvas), "Ctrl+J")
        self._add(contour, "&Reverse Direction", partial(actions.reverse_contours, canvas), "Ctrl+Shift+R")

    def _tool_toggled(self, name: str, checked: bool) -> None:
        if checked:
            self.canvas.set_tool(self.tools[name])

    def _set_preview(self, on: bool) -> None:
        self.canvas.show_preview = on
        self.canvas.update()

    def _set_grid(self, on: bool) -> None:
        self.canvas.show_grid = on
        self.canvas.update()

    def _set_snap(self, on: bool) -> None:
        self.canvas.snap_to_grid = on

    def _set_comb(self, on: bool) -> None:
        self.canvas.show_comb = on
        self.canvas.update()

    # -- context menu --------------------------------------------------------------------------------
    def context_menu(self, pos: QPoint) -> QMenu:
        """The menu for what is under ``pos``: a node (selected first), or a segment."""
        canvas = self.canvas
        x, y = canvas.to_font(pos.toPointF())
        node = canvas.node_at(x, y)
        segment = None if node else canvas.segment_at(x, y)
        if node is not None and node not in canvas.selection.nodes:
            canvas.selection.clear()
            canvas.selection.nodes.add(node)
            canvas.selectionChanged.emit()
            canvas.update()
        menu = QMenu(self)
        if canvas.selection.nodes:
            for node_type, label in actions.NODE_LABELS.items():
                menu.addAction(label, partial(actions.set_node_type, canvas, node_type))
            menu.addSeparator()
        targets = [segment[:2]] if segment else actions.selected_segments(canvas)
        if targets:
            kinds = menu.addMenu("Segment Kind")
            for kind, label in actions.SEGMENT_LABELS.items():
                kinds.addAction(label, partial(actions.set_segment_kind, canvas, kind, targets))
        if segment:
            menu.addAction("Insert Node Here", partial(actions.insert_node, canvas, *segment))
        if canvas.selection.nodes:
            menu.addAction("Delete Nodes", partial(actions.delete_selection, canvas))
            menu.addAction("Break Contour at Node", partial(actions.break_at_selection, canvas))
            menu.addAction("Join Contours", partial(actions.join_selection, canvas))
        menu.addAction("Reverse Direction", partial(actions.reverse_contours, canvas))
        return menu

    def show_context_menu(self, pos: QPoint) -> None:
        self.context_menu(pos).exec(self.canvas.mapToGlobal(pos))
