"""The export dialog: OTF, TTF or WOFF2 through core.io.export, with the validation result shown.

Before building, the outlines are checked (core.io.export.check: open contours, direction,
self-intersections, missing extrema, ...); the build report adds the error bound of the curve conversion
and what the builder had to fix. Both are listed in the dialog; errors in the check do not stop the
export (the designer decides), but they are counted first.
"""

from __future__ import annotations

from pathlib import Path

from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLineEdit,
    QPlainTextEdit,
    QPushButton,
    QVBoxLayout,
)

from app.document import FontDocument
from core.errors import GlyphsmithError
from core.io import features_folder
from core.io.export import FORMATS, build_font
from core.io.export.check import ERROR, check_font

LABELS = {"otf": "OpenType CFF (.otf)", "ttf": "TrueType (.ttf)", "woff2": "WOFF2 web font (.woff2)"}


class ExportDialog(QDialog):
    def __init__(self, doc: FontDocument, parent=None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.setWindowTitle("Export Font")
        self.resize(560, 420)
        layout = QVBoxLayout(self)
        form = QFormLayout()
        self.format_combo = QComboBox()
        for fmt in FORMATS:
            self.format_combo.addItem(LABELS[fmt], fmt)
        self.path_edit = QLineEdit(str(self._default_path("otf")))
        browse = QPushButton("Browse…")
        browse.clicked.connect(self.browse)
        row = QHBoxLayout()
        row.addWidget(self.path_edit, 1)
        row.addWidget(browse)
        self.remove_overlaps = QCheckBox("Remove overlaps")
        self.remove_overlaps.setChecked(True)
        form.addRow("Format", self.format_combo)
        form.addRow("File", row)
        form.addRow("", self.remove_overlaps)
        layout.addLayout(form)
        self.results = QPlainTextEdit()
        self.results.setReadOnly(True)
        self.results.setPlaceholderText("The check and build results appear here.")
        layout.addWidget(self.results, 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        self.export_button = buttons.addButton("Export", QDialogButtonBox.ButtonRole.ApplyRole)
        self.export_button.clicked.connect(self.export)
        buttons.rejected.connect(self.reject)
        layout.addWidget(buttons)
        self.format_combo.currentIndexChanged.connect(self._format_changed)

    def _default_path(self, fmt: str) -> Path:
        base = (
            self.doc.path or self.doc.imported_from or Path.home() / f"{self.doc.font.info.family_name}.ufo"
        )
        return base.with_suffix(f".{fmt}")

    def _format_changed(self, _index: int) -> None:
        fmt = self.format_combo.currentData()
        self.path_edit.setText(str(Path(self.path_edit.text()).with_suffix(f".{fmt}")))

    def browse(self) -> None:
        fmt = self.format_combo.currentData()
        name, _ = QFileDialog.getSaveFileName(self, "Export Font", self.path_edit.text(), LABELS[fmt])
        if name:
            self.path_edit.setText(str(Path(name).with_suffix(f".{fmt}")))

    def export(self) -> bool:
        """Check, then build; the results (or the error) are listed. True when a file was written."""
        fmt = self.format_combo.currentData()
        path = Path(self.path_edit.text()).expanduser().with_suffix(f".{fmt}")
        problems = check_font(self.doc.font, truetype=fmt != "otf")
        errors = sum(p.severity == ERROR for p in problems)
        lines = [f"Check: {errors} errors, {len(problems) - errors} warnings"]
        lines += [f"  {p}" for p in problems]
        try:
            report = build_font(
                self.doc.font,
                path,
                fmt,
                keep_overlaps=not self.remove_overlaps.isChecked(),
                include_dir=features_folder(self.doc.path),
            )
        except (GlyphsmithError, OSError, ValueError) as exc:
            lines.append(f"Export failed: {exc}")
            self.results.setPlainText("\n".join(lines))
            return False
        lines.append(
            f"Wrote {report.path} ({report.format.upper()}, {report.glyph_count} glyphs); outlines within "
            f"{report.error_bound:.3g} units of the design"
        )
        lines += [f"  {w}" for w in report.warnings]
        self.results.setPlainText("\n".join(lines))
        return True
