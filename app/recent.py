"""Recently opened fonts, most recent first, kept in QSettings like every Qt application does."""

from __future__ import annotations

from pathlib import Path

from PyQt6.QtCore import QSettings

KEY = "recentFiles"
LIMIT = 10


def recent_files() -> list[Path]:
    value = QSettings().value(KEY, [])
    names = [value] if isinstance(value, str) else list(value or [])
    return [Path(n) for n in names]


def add_recent_file(path: Path) -> None:
    path = Path(path).resolve()
    names = [str(path)] + [str(p) for p in recent_files() if p != path]
    QSettings().setValue(KEY, names[:LIMIT])


def clear_recent_files() -> None:
    QSettings().remove(KEY)
