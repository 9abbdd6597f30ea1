"""The crotch where an arch leaves its stem, at a text size: DejaVu Serif Italic n at 48 ppem."""

from pathlib import Path

import freetype
import numpy as np
import pytest

from core.capture.trace import trace_contours
from core.splines import build_contour

FONT = Path("/usr/share/fonts/truetype/dejavu/DejaVuSerif-Italic.ttf")
MARGIN = 8


def _render(char: str, ppem: int) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """A monochrome FreeType render (ink black on white, a margin round it), the outline's points in its
    pixel frame (x right, y down) and which of them are on the curve."""
    face = freetype.Face(str(FONT))
    face.set_pixel_sizes(0, ppem)
    face.load_char(char, freetype.FT_LOAD_DEFAULT | freetype.FT_LOAD_NO_HINTING)
    slot = face.glyph
    pts = np.array(slot.outline.points, float) / 64.0  # 26.6 fixed point
    tags = [t & 1 for t in slot.outline.tags]
    slot.render(freetype.FT_RENDER_MODE_MONO)
    bm = slot.bitmap
    rows = np.unpackbits(np.array(bm.buffer, np.uint8).reshape(bm.rows, bm.pitch), axis=1)[:, : bm.width]
    img = np.full((bm.rows + 2 * MARGIN, bm.width + 2 * MARGIN), 255, np.uint8)
    img[MARGIN : MARGIN + bm.rows, MARGIN : MARGIN + bm.width] = np.where(rows > 0, 0, 255)
    frame = np.column_stack([pts[:, 0] - slot.bitmap_left + MARGIN, slot.bitmap_top - pts[:, 1] + MARGIN])
    return img, frame, tags


def _sharpest_concave(frame: np.ndarray, on: list[int]) -> np.ndarray:
    """The on-curve point where the outline's control polygon (one contour, TrueType's direction) turns
    most sharply away from the ink (a negative turn in the pixel frame)."""
    prev, nxt = np.roll(frame, 1, axis=0), np.roll(frame, -1, axis=0)
    a, b = frame - prev, nxt - frame
    turn = np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], (a * b).sum(axis=1))
    concave = np.where(np.array(on) == 1, turn, np.inf)
    return frame[int(np.argmin(concave))]


@pytest.mark.skipif(not FONT.exists(), reason="DejaVu Serif Italic is not installed")
def test_the_tip_of_the_crotch_where_an_arch_leaves_its_stem_is_reached():
    """The n's arch leaves its stem in a sharp concave crotch narrower than a pixel near its tip, so the
    pixels fill it in; the arch's edge is curved and too short for a straight arm, and a line through it
    points well above the tip (1.5 px off). The arch is followed as a parabola to the stem's line instead."""
    img, frame, on = _render("n", 48)
    tip = _sharpest_concave(frame, on)
    contours, _ = trace_contours(img)
    pts = np.vstack([c.flatten(0.01) for k in contours for c in build_contour(k)])
    assert float(np.min(np.hypot(*(pts - tip).T))) < 1.0
