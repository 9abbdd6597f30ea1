"""Batch import of images into a font: each image is traced (core.capture.trace_image) into the glyph its
file name names (``A.png``, ``uni0041.png``, ``U+0041.png``, ``Aring.png``: core.capture.names), new or
replacing the outline of an existing one. A progress dialog shows each file and can be cancelled; what
was imported before the cancel stays, as one undo step with the rest of the batch."""

from __future__ import annotations

from pathlib import Path

from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QApplication, QProgressDialog, QWidget

from app.commands import AddGlyphs, GlyphEdit
from app.document import FontDocument
from core.capture.names import glyph_identity
from core.capture.options import EDITOR_OPTIONS, CaptureOptions
from core.capture.trace import trace_image
from core.errors import GlyphsmithError


def import_images(
    parent: QWidget | None, doc: FontDocument, paths: list[Path], options: CaptureOptions = EDITOR_OPTIONS
) -> tuple[list[str], list[str]]:
    """Trace the images into glyphs. Returns (glyph names imported, one line per file that failed)."""
    progress = QProgressDialog("Tracing images…", "Cancel", 0, len(paths), parent)
    progress.setWindowTitle("Import Images")
    progress.setWindowModality(Qt.WindowModality.WindowModal)
    progress.setMinimumDuration(0)
    progress.show()
    stack = doc.undo_stack
    imported: list[str] = []
    failures: list[str] = []
    macro = False
    for i, path in enumerate(paths):
        if progress.wasCanceled():
            break
        progress.setValue(i)
        progress.setLabelText(f"Tracing {Path(path).name} ({i + 1} of {len(paths)})")
        QApplication.processEvents()
        name, code = glyph_identity(Path(path).stem)
        try:
            traced = trace_image(path, options, name)
        except (GlyphsmithError, ValueError, OSError) as exc:
            failures.append(f"{Path(path).name}: {exc}")
            continue
        if not macro:
            stack.beginMacro(f"Import {len(paths)} Images")
            macro = True
        existing = doc.font.glyphs.get(name)
        if existing is None:
            traced.unicodes = [code] if code is not None else []
            stack.push(AddGlyphs(doc, [traced], f"Add {name}"))
        else:
            before = existing.copy()
            existing.contours, existing.width = traced.contours, traced.width
            if code is not None and code not in existing.unicodes:
                existing.unicodes = [code, *existing.unicodes]
            stack.push(GlyphEdit(doc, existing, before, f"Trace {name}"))
        imported.append(name)
    if macro:
        stack.endMacro()
    progress.setValue(len(paths))
    progress.deleteLater()
    return imported, failures
