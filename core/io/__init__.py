"""Font files in and out of the model: UFO sources (``ufo``), OTF/TTF import (``binary``), OTF/TTF/WOFF2
export (``export``).

``open_font`` and ``save_font`` pick the reader or writer by the file's extension; readers and writers raise
GlyphsmithError naming the file for what they cannot do, and readers report what they could not keep as
warnings.
"""

from __future__ import annotations

import os
from pathlib import Path

from core.errors import GlyphsmithError
from core.model import Font

BINARY = (".otf", ".ttf", ".woff", ".woff2")
READABLE = (".ufo", *BINARY)
BUILDABLE = (".otf", ".ttf", ".woff2")
WRITABLE = (".ufo", *BUILDABLE)


def open_font(path: str | os.PathLike, warnings: list[str] | None = None) -> Font:
    """Read a .ufo source or import an .otf/.ttf (or WOFF-wrapped) font into the model."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".ufo":
        from core.io.ufo import read_font

        return read_font(path, warnings)
    if suffix in BINARY:
        from core.io.binary import import_font

        return import_font(path, warnings)
    if not path.exists():
        raise GlyphsmithError(f"{path}: no such file or directory")
    raise GlyphsmithError(
        f"{path}: unknown font format {suffix or '(no extension)'!r}; can open {', '.join(READABLE)}"
    )


def check_writable(path: str | os.PathLike) -> None:
    """Raise GlyphsmithError unless ``save_font`` can write this kind of file (checked before any work)."""
    suffix = Path(path).suffix.lower()
    if suffix not in WRITABLE:
        raise GlyphsmithError(
            f"{path}: cannot write {suffix or 'files without an extension'!r}; "
            f"can write {', '.join(WRITABLE)}"
        )


def features_folder(source: str | os.PathLike | None) -> Path | None:
    """Where relative ``include()`` paths in a font's features resolve: the folder that holds its UFO (the
    UFO specification's rule). Fonts read from binaries bring no feature source, so they have none."""
    if source is None or Path(source).suffix.lower() != ".ufo":
        return None
    return Path(source).resolve().parent


def save_font(
    font: Font,
    path: str | os.PathLike,
    warnings: list[str] | None = None,
    include_dir: str | os.PathLike | None = None,
) -> None:
    """Write the font in the format named by the extension; the one place where output formats are chosen.

    Binary fonts are built by ``core.io.export.build_font`` with its defaults (features' relative includes
    resolving in ``include_dir``); what the build had to change or drop is appended to ``warnings``.
    """
    check_writable(path)
    if Path(path).suffix.lower() in BUILDABLE:
        from core.io.export import build_font

        report = build_font(font, path, include_dir=include_dir)
        if warnings is not None:
            warnings.extend(report.warnings)
        return
    from core.io.ufo import write_font

    write_font(font, path)
