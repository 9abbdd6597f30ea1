"""GUI test set-up: offscreen Qt, settings in a temporary folder, helpers to drive real widgets."""

from __future__ import annotations

import pytest
from PyQt6.QtCore import QSettings

from app.application import application


@pytest.fixture(autouse=True)
def isolated_settings(tmp_path_factory, qapp):
    """QSettings (recent files, preferences) and recovery files live in a fresh folder per test."""
    folder = tmp_path_factory.mktemp("settings")
    for fmt in (QSettings.Format.NativeFormat, QSettings.Format.IniFormat):
        QSettings.setPath(fmt, QSettings.Scope.UserScope, str(folder))
    application()
    QSettings().clear()
    yield folder
    QSettings().clear()
