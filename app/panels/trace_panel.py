"""The background and trace panel: place an image behind the glyph, set its opacity and scale, and trace
it with the capture pipeline's main parameters (CaptureOptions). The traced outline replaces the glyph's
contours in one undo step and is editable at once."""

from __future__ import annotations

from pathlib import Path

from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import (
    QApplication,
    QCheckBox,
    QComboBox,
    QDockWidget,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGroupBox,
    QMessageBox,
    QPushButton,
    QSlider,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app.background import IMAGE_FILTER, place_image, trace_background
from core.capture.corners import DETECTORS
from core.capture.options import EDITOR_OPTIONS, CaptureOptions
from core.errors import GlyphsmithError

INVERT = {"auto": None, "no": False, "yes": True}


class TracePanel(QDockWidget):
    def __init__(self, canvas, parent=None) -> None:
        super().__init__("Image && Trace", parent)
        self.setObjectName("trace")
        self.canvas = canvas
        body = QWidget()
        layout = QVBoxLayout(body)

        image_box = QGroupBox("Background image")
        form = QFormLayout(image_box)
        self.place_button = QPushButton("Place Image…")
        self.place_button.clicked.connect(self.place_dialog)
        self.opacity = QSlider(Qt.Orientation.Horizontal)
        self.opacity.setRange(0, 100)
        self.opacity.setTracking(False)  # one change (and undo step) per slider drag or key press
        self.opacity.valueChanged.connect(self._opacity_edited)
        self.remove_button = QPushButton("Remove Image")
        self.remove_button.clicked.connect(self.remove_image)
        form.addRow(self.place_button)
        form.addRow("Opacity", self.opacity)
        form.addRow(self.remove_button)
        layout.addWidget(image_box)

        trace_box = QGroupBox("Trace")
        form = QFormLayout(trace_box)
        defaults = EDITOR_OPTIONS
        self.threshold = QComboBox()
        self.threshold.addItems(["auto", "otsu", "adaptive"])
        self.invert = QComboBox()
        self.invert.addItems(list(INVERT))
        self.despeckle = QSpinBox()
        self.despeckle.setRange(0, 100000)
        self.despeckle.setValue(defaults.despeckle_area)
        self.corner_method = QComboBox()
        self.corner_method.addItems(["twoscale", *DETECTORS])
        self.corner_angle = QDoubleSpinBox()
        self.corner_angle.setRange(1, 179)
        self.corner_angle.setValue(defaults.corner_angle)
        self.tolerance = QDoubleSpinBox()
        self.tolerance.setRange(0, 50)
        self.tolerance.setDecimals(2)
        self.tolerance.setSpecialValueText("auto")
        self.conics = QCheckBox("Conic arcs")
        self.conics.setChecked(defaults.conics)
        self.rational = QCheckBox("Rational cubics")
        self.rational.setToolTip("One rational cubic (with tension) where cubics need two or more")
        self.rational.setChecked(defaults.rational)
        self.g2 = QCheckBox("G2 joins")
        self.g2.setToolTip("Curvature-continuous smooth joins where that keeps the outline close")
        self.g2.setChecked(defaults.continuity == "g2")
        form.addRow("Threshold", self.threshold)
        form.addRow("White on black", self.invert)
        form.addRow("Despeckle (px²)", self.despeckle)
        form.addRow("Corners", self.corner_method)
        form.addRow("Corner angle (°)", self.corner_angle)
        form.addRow("Tolerance (px)", self.tolerance)
        form.addRow(self.conics)
        form.addRow(self.rational)
        form.addRow(self.g2)
        self.trace_button = QPushButton("Trace")
        self.trace_button.clicked.connect(self.trace)
        form.addRow(self.trace_button)
        layout.addWidget(trace_box)
        layout.addStretch(1)
        self.setWidget(body)
        canvas.doc.glyphChanged.connect(lambda _name: self.refresh())
        self.refresh()

    def refresh(self) -> None:
        ref = self.canvas.glyph.image
        has_image = ref is not None
        self.opacity.setEnabled(has_image)
        self.remove_button.setEnabled(has_image)
        self.trace_button.setEnabled(has_image)
        if has_image:
            self.opacity.setValue(round(ref.opacity * 100))

    def options(self) -> CaptureOptions:
        return CaptureOptions(
            threshold=self.threshold.currentText(),
            invert=INVERT[self.invert.currentText()],
            despeckle_area=self.despeckle.value(),
            corner_method=self.corner_method.currentText(),
            corner_angle=self.corner_angle.value(),
            tolerance=self.tolerance.value() or None,
            conics=self.conics.isChecked(),
            rational=self.rational.isChecked(),
            continuity="g2" if self.g2.isChecked() else "g1",
        )

    def place(self, path: Path) -> None:
        canvas = self.canvas
        try:
            with canvas.edit("Place Image"):
                place_image(canvas.doc.font, canvas.glyph, Path(path))
        except GlyphsmithError as exc:
            QMessageBox.warning(self, "Place Image", str(exc))

    def place_dialog(self) -> None:
        name, _ = QFileDialog.getOpenFileName(self, "Place Image", "", IMAGE_FILTER)
        if name:
            self.place(Path(name))

    def remove_image(self) -> None:
        with self.canvas.edit("Remove Image"):
            self.canvas.glyph.image = None

    def _opacity_edited(self, _value: int) -> None:
        ref = self.canvas.glyph.image
        if ref is not None and round(ref.opacity * 100) != self.opacity.value():
            with self.canvas.edit("Image Opacity"):
                ref.opacity = self.opacity.value() / 100

    def trace(self) -> None:
        """Replace the glyph's contours by the outline traced from its background image."""
        canvas = self.canvas
        QApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            contours = trace_background(canvas.doc.font, canvas.glyph, self.options())
        except (GlyphsmithError, ValueError) as exc:
            QApplication.restoreOverrideCursor()
            QMessageBox.warning(self, "Trace", str(exc))
            return
        QApplication.restoreOverrideCursor()
        with canvas.edit("Trace"):
            canvas.glyph.contours = contours
        canvas.selection.clear()
        canvas.selectionChanged.emit()
