"""The inspector: exact values of the glyph, the selected node, segment and contour, editable.

It shows the advance width and unicode of the glyph; x, y and type of a single selected node; kind and
shape parameters (v and w of a rational cubic, the weight of a conic; an A-spline's family and free
parameter, read-only, as its knob on the canvas sets them) of the selected segment; the
scheme (C1 local or C2 global, tangent method) of the contour. Values follow live drags; every edit
made here is one undo step.
"""

from __future__ import annotations

from PyQt6.QtWidgets import (
    QComboBox,
    QDockWidget,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QLabel,
    QVBoxLayout,
    QWidget,
)

from app import glyph_actions as actions
from app.canvas.shape_handles import WEIGHT_RANGE, tension_range
from core.aspline.segment import family_of
from core.model import NodeType, SegmentKind
from core.splines import TANGENT_METHODS


def _spin(low: float, high: float, decimals: int, step: float) -> QDoubleSpinBox:
    box = QDoubleSpinBox()
    box.setRange(low, high)
    box.setDecimals(decimals)
    box.setSingleStep(step)
    box.setKeyboardTracking(False)
    return box


def aspline_family_text(seg) -> str:
    """The family of an A-spline segment by its Bajaj-Xu III theorem, join, cell and inflections."""
    family = family_of(seg)
    cell = "rectangle" if family.rectangle else "parallelogram"
    shape = "convex" if family.convex else "one inflection"
    return f"Thm {family.value}: G{family.continuity}, {cell}, {shape}"


def aspline_parameter_text(seg) -> str:
    name = family_of(seg).parameter
    return f"{name} = {seg.params.get(name, float('nan')):.4f}"


class Inspector(QDockWidget):
    def __init__(self, canvas, parent=None) -> None:
        super().__init__("Inspector", parent)
        self.setObjectName("inspector")
        self.canvas = canvas
        self._refreshing = False
        body = QWidget()
        layout = QVBoxLayout(body)

        glyph_box = QGroupBox("Glyph")
        form = QFormLayout(glyph_box)
        self.width_box = _spin(0, 100000, 1, 10)
        self.unicode_label = QLabel()
        form.addRow("Width", self.width_box)
        form.addRow("Unicode", self.unicode_label)
        layout.addWidget(glyph_box)

        self.node_box = QGroupBox("Node")
        form = QFormLayout(self.node_box)
        self.x_box, self.y_box = _spin(-100000, 100000, 2, 1), _spin(-100000, 100000, 2, 1)
        self.type_combo = QComboBox()
        for node_type, label in actions.NODE_LABELS.items():
            self.type_combo.addItem(label, node_type)
        form.addRow("x", self.x_box)
        form.addRow("y", self.y_box)
        form.addRow("Type", self.type_combo)
        layout.addWidget(self.node_box)

        self.segment_box = QGroupBox("Segment")
        form = QFormLayout(self.segment_box)
        self.kind_combo = QComboBox()
        for kind, label in actions.SEGMENT_LABELS.items():
            self.kind_combo.addItem(label, kind)
        self.v_box, self.w_box = _spin(0.01, 1000, 4, 0.1), _spin(0.01, 1000, 4, 0.1)
        self.weight_box = _spin(WEIGHT_RANGE[0], WEIGHT_RANGE[1], 4, 0.05)
        form.addRow("Kind", self.kind_combo)
        form.addRow("v (tension at start)", self.v_box)
        form.addRow("w (tension at end)", self.w_box)
        form.addRow("Conic weight", self.weight_box)
        self.family_label, self.free_label = QLabel(), QLabel()
        form.addRow("A-spline family", self.family_label)
        form.addRow("Free parameter", self.free_label)
        layout.addWidget(self.segment_box)

        self.contour_box = QGroupBox("Contour")
        form = QFormLayout(self.contour_box)
        self.continuity_combo = QComboBox()
        self.continuity_combo.addItem("C1 (local)", "c1")
        self.continuity_combo.addItem("C2 (global)", "c2")
        self.tangents_combo = QComboBox()
        for method in TANGENT_METHODS:
            self.tangents_combo.addItem(method.replace("_", " "), method)
        form.addRow("Continuity", self.continuity_combo)
        form.addRow("Tangents", self.tangents_combo)
        layout.addWidget(self.contour_box)
        layout.addStretch(1)
        self.setWidget(body)

        self.width_box.valueChanged.connect(self._width_edited)
        self.x_box.valueChanged.connect(self._position_edited)
        self.y_box.valueChanged.connect(self._position_edited)
        self.type_combo.activated.connect(self._type_edited)
        self.kind_combo.activated.connect(self._kind_edited)
        self.v_box.valueChanged.connect(lambda value: self._param_edited("v", value))
        self.w_box.valueChanged.connect(lambda value: self._param_edited("w", value))
        self.weight_box.valueChanged.connect(lambda value: self._param_edited("weight", value))
        self.continuity_combo.activated.connect(
            lambda _i: self._contour_edited("continuity", self.continuity_combo)
        )
        self.tangents_combo.activated.connect(
            lambda _i: self._contour_edited("tangents", self.tangents_combo)
        )
        canvas.selectionChanged.connect(self.refresh)
        canvas.geometryChanged.connect(self.refresh)
        canvas.doc.glyphChanged.connect(lambda _name: self.refresh())
        self.refresh()

    # -- what is shown -------------------------------------------------------------------------------
    def node(self):
        nodes = self.canvas.selection.nodes
        return next(iter(nodes)) if len(nodes) == 1 else None

    def segment(self):
        segments = actions.selected_segments(self.canvas)
        return segments[0] if len(segments) == 1 else None

    def contour_index(self):
        chosen = {ci for ci, _ni in self.canvas.selection.nodes}
        return next(iter(chosen)) if len(chosen) == 1 else None

    def refresh(self) -> None:
        glyph = self.canvas.glyph
        self._refreshing = True
        try:
            self.width_box.setValue(glyph.width)
            self.unicode_label.setText(" ".join(f"U+{u:04X}" for u in glyph.unicodes) or "none")
            node = self.node()
            self.node_box.setEnabled(node is not None)
            if node is not None:
                n = glyph.contours[node[0]].nodes[node[1]]
                self.x_box.setValue(n.x)
                self.y_box.setValue(n.y)
                self.type_combo.setCurrentIndex(self.type_combo.findData(n.type))
            segment = self.segment()
            self.segment_box.setEnabled(segment is not None)
            kind = None
            if segment is not None:
                contour = glyph.contours[segment[0]]
                seg = contour.segments[segment[1]]
                kind = seg.kind
                self.kind_combo.setCurrentIndex(self.kind_combo.findData(kind))
                low, high = tension_range(contour)
                for box, key in ((self.v_box, "v"), (self.w_box, "w")):
                    box.setRange(low, high)
                    box.setValue(seg.params.get(key, 3.0))
                self.weight_box.setValue(seg.params.get("weight", 1.0))
            self.family_label.setText(aspline_family_text(seg) if kind == SegmentKind.ASPLINE else "")
            self.free_label.setText(aspline_parameter_text(seg) if kind == SegmentKind.ASPLINE else "")
            self.v_box.setEnabled(kind == SegmentKind.RATIONAL_CUBIC)
            self.w_box.setEnabled(kind == SegmentKind.RATIONAL_CUBIC)
            self.weight_box.setEnabled(kind == SegmentKind.CONIC)
            ci = self.contour_index()
            self.contour_box.setEnabled(ci is not None)
            if ci is not None:
                params = glyph.contours[ci].params
                self.continuity_combo.setCurrentIndex(
                    self.continuity_combo.findData(params.get("continuity", "c1"))
                )
                self.tangents_combo.setCurrentIndex(
                    self.tangents_combo.findData(params.get("tangents", "distance"))
                )
        finally:
            self._refreshing = False

    # -- edits ---------------------------------------------------------------------------------------
    def _width_edited(self, value: float) -> None:
        if not self._refreshing and value != self.canvas.glyph.width:
            with self.canvas.edit("Set Width"):
                self.canvas.glyph.width = value

    def _position_edited(self, _value: float) -> None:
        node = self.node()
        if self._refreshing or node is None:
            return
        target = self.canvas.glyph.contours[node[0]].nodes[node[1]]
        with self.canvas.edit("Move Node"):
            target.x, target.y = self.x_box.value(), self.y_box.value()

    def _type_edited(self, _index: int) -> None:
        if self.node() is not None:
            actions.set_node_type(self.canvas, NodeType(self.type_combo.currentData()))

    def _kind_edited(self, _index: int) -> None:
        if self.segment() is not None:
            actions.set_segment_kind(
                self.canvas, SegmentKind(self.kind_combo.currentData()), [self.segment()]
            )
            self.refresh()  # a refused change leaves the combo showing the kind the segment kept

    def _param_edited(self, key: str, value: float) -> None:
        segment = self.segment()
        if self._refreshing or segment is None:
            return
        seg = self.canvas.glyph.contours[segment[0]].segments[segment[1]]
        with self.canvas.edit(f"Set {key}"):
            seg.params[key] = value

    def _contour_edited(self, key: str, combo: QComboBox) -> None:
        ci = self.contour_index()
        if ci is not None:
            with self.canvas.edit(f"Set Contour {key.title()}"):
                self.canvas.glyph.contours[ci].params[key] = combo.currentData()
