"""The README's screenshots come from app.screenshot: it writes real, non-blank images of both windows."""

from __future__ import annotations

from PyQt6.QtGui import QImage

from app.screenshot import take_screenshots


def test_screenshots_show_the_windows(tmp_path):
    font_png, glyph_png = take_screenshots(tmp_path)
    for path, minimum in ((font_png, 0.03), (glyph_png, 0.1)):
        image = QImage(str(path))
        assert image.width() >= 800 and image.height() >= 600
        sampled = [
            image.pixelColor(x, y) for x in range(0, image.width(), 7) for y in range(0, image.height(), 7)
        ]
        drawn = sum(c.lightness() < 200 for c in sampled) / len(sampled)
        assert drawn > minimum
