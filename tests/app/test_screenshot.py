"""The README's screenshots come from app.screenshot: it writes real, non-blank images of both windows."""

from __future__ import annotations

from PyQt6.QtGui import QImage

from app.screenshot import take_screenshots


def test_screenshots_show_the_windows(tmp_path, ink):
    font_png, glyph_png = take_screenshots(tmp_path)
    for path, minimum in ((font_png, 0.15), (glyph_png, 0.25)):
        image = QImage(str(path))
        assert image.width() >= 800 and image.height() >= 600
        assert ink(image) > minimum
