"""Keyboard shortcuts on actions: a standard key gets every binding the platform defines for it."""

from __future__ import annotations

from PyQt6.QtGui import QAction, QKeySequence


def set_shortcut(action: QAction, shortcut) -> None:
    """``shortcut`` is None, a QKeySequence.StandardKey (all its platform bindings) or a key string."""
    if shortcut is None:
        return
    if isinstance(shortcut, QKeySequence.StandardKey):
        action.setShortcuts(shortcut)
    else:
        action.setShortcut(QKeySequence(shortcut))
