"""The font info dialog: family and style names, version, units per em and the vertical metrics."""

from __future__ import annotations

import copy

from PyQt6.QtWidgets import QDialog, QDialogButtonBox, QDoubleSpinBox, QFormLayout, QLineEdit, QSpinBox

from core.model import FontInfo

METRICS = (
    ("ascender", "Ascender"),
    ("cap_height", "Cap height"),
    ("x_height", "x-height"),
    ("descender", "Descender"),
)


class FontInfoDialog(QDialog):
    def __init__(self, info: FontInfo, parent=None) -> None:
        super().__init__(parent)
        self.setWindowTitle("Font Info")
        self.original = info
        form = QFormLayout(self)
        self.family = QLineEdit(info.family_name)
        self.style = QLineEdit(info.style_name)
        self.major, self.minor = QSpinBox(), QSpinBox()
        for box, value in ((self.major, info.version_major), (self.minor, info.version_minor)):
            box.setRange(0, 65535)
            box.setValue(value)
        self.units = QSpinBox()
        self.units.setRange(16, 16384)
        self.units.setValue(info.units_per_em)
        form.addRow("Family name", self.family)
        form.addRow("Style name", self.style)
        form.addRow("Version major", self.major)
        form.addRow("Version minor", self.minor)
        form.addRow("Units per em", self.units)
        self.metrics: dict[str, QDoubleSpinBox] = {}
        for key, label in METRICS:
            box = QDoubleSpinBox()
            box.setRange(-16384, 16384)
            box.setDecimals(1)
            box.setValue(getattr(info, key))
            self.metrics[key] = box
            form.addRow(label, box)
        self._readers = {
            "family_name": lambda: self.family.text().strip(),
            "style_name": lambda: self.style.text().strip(),
            "version_major": self.major.value,
            "version_minor": self.minor.value,
            "units_per_em": self.units.value,
            **{key: box.value for key, box in self.metrics.items()},
        }
        self._shown = {key: read() for key, read in self._readers.items()}
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def info(self) -> FontInfo:
        """The edited info: a field is taken from the dialog only when its widget was changed (an empty name
        is no change), so that accepting it unchanged changes nothing, not even a metric finer than the
        0.1 unit shown; everything the dialog does not show is kept."""
        info = copy.deepcopy(self.original)
        for key, read in self._readers.items():
            value = read()
            if value != self._shown[key] and value != "":
                setattr(info, key, value)
        return info
