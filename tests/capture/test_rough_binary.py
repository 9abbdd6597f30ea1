"""Binary images quantised twice (resampled after binarisation, or noisy) are fitted at a looser tolerance."""

import cv2
import numpy as np

from core.capture.binarize import binarize
from core.capture.boundary import notches
from core.capture.load import load_image
from core.capture.options import CaptureOptions
from core.capture.trace import (
    BINARY_TOLERANCE,
    ROUGH_TOLERANCE,
    boundaries_of,
    rough,
    settings_for,
    trace_contours,
)
from core.model import NodeType, SegmentKind


def _letters() -> np.ndarray:
    img = np.full((200, 260), 255, np.uint8)
    cv2.putText(img, "So", (10, 150), cv2.FONT_HERSHEY_SIMPLEX, 4.5, 0, 14, cv2.LINE_8)
    return img


def _rotated(img: np.ndarray, degrees: float) -> np.ndarray:
    """Rotated with bilinear interpolation and thresholded again at 50%: a binary image resampled."""
    h, w = img.shape
    m = cv2.getRotationMatrix2D((w / 2, h / 2), degrees, 1.0)
    gray = cv2.warpAffine(img.astype(np.float32), m, (w, h), flags=cv2.INTER_LINEAR, borderValue=255.0)
    return np.where(gray < 127.5, 0, 255).astype(np.uint8)


def _boundaries(img):
    return boundaries_of(binarize(load_image(img)))


def test_clean_binary_has_no_notches_and_keeps_the_tight_tolerance(disc):
    for img in (_letters(), disc(40.0)):
        b = _boundaries(img)
        assert not any(len(notches(x.points)) for x in b)
        assert settings_for(b, False, CaptureOptions()).tolerance == BINARY_TOLERANCE


def test_one_narrow_feature_on_a_small_clean_glyph_keeps_its_corners():
    """A notch at a corner is a feature of the design (a tip narrower than two pixels), not resampling: on
    a short boundary it alone would exceed the notch rate, and the loose tolerance would round the corners."""
    img = np.full((50, 30), 255, np.uint8)
    img[8:42, 9:17] = 0  # a stem 8 x 34 px
    img[8, 15] = 255  # its top right corner a one-pixel tip
    b = _boundaries(img)
    assert sum(len(notches(x.points)) for x in b) == 1 and not rough(b)
    assert settings_for(b, False, CaptureOptions()).tolerance == BINARY_TOLERANCE
    (contour,), _ = trace_contours(img)
    corners = [(n.x, n.y) for n in contour.nodes if n.type == NodeType.CORNER]
    assert len(corners) == 4
    for corner in ((9.0, 8.0), (17.0, 8.0), (9.0, 42.0), (17.0, 42.0)):
        assert min(np.hypot(x - corner[0], y - corner[1]) for x, y in corners) < 0.6


def test_a_resampled_binary_disc_is_still_one_circle(disc):
    img = _rotated(disc(40.0), 7.0)
    b = _boundaries(img)
    assert rough(b)
    assert settings_for(b, False, CaptureOptions()).tolerance == ROUGH_TOLERANCE
    (loose,), _ = trace_contours(img)
    assert [s.kind for s in loose.segments] == [SegmentKind.CONIC] * 4
    m = cv2.getRotationMatrix2D((80.0, 80.0), 7.0, 1.0)  # as _rotated turned it (pixel centres at .5)
    cx, cy = m @ np.array([80.3 - 0.5, 79.6 - 0.5, 1.0]) + 0.5
    radii = [np.hypot(n.x - cx, n.y - cy) for n in loose.nodes]
    assert max(abs(r - 40.0) for r in radii) < 0.2
    # at the clean-binary tolerance the second quantisation's jitter is fitted with many cubics
    (tight,), _ = trace_contours(img, CaptureOptions(tolerance=BINARY_TOLERANCE))
    assert len(tight.segments) > 3 * len(loose.segments)
