"""A photographed page (rendered text, perspective-warped, unevenly lit, noisy) segments into its letters."""

import cv2
import numpy as np

from core.capture.binarize import binarize
from core.capture.load import load_image
from core.capture.trace import trace_contours


def _page(text: str) -> tuple[np.ndarray, int]:
    clean = np.full((220, 760), 255, np.uint8)
    cv2.putText(clean, text, (20, 150), cv2.FONT_HERSHEY_SIMPLEX, 4.0, 0, 14, cv2.LINE_AA)
    letters = cv2.connectedComponents((clean < 128).astype(np.uint8))[0] - 1
    h, w = clean.shape
    src = np.float32([[0, 0], [w, 0], [w, h], [0, h]])
    dst = np.float32([[30, 12], [w - 10, 0], [w - 40, h - 6], [0, h - 20]])
    warped = cv2.warpPerspective(clean, cv2.getPerspectiveTransform(src, dst), (w, h), borderValue=255)
    yy, xx = np.mgrid[0:h, 0:w]
    light = 0.35 + 0.65 * (xx / w) * (0.6 + 0.4 * yy / h)  # dark left corner, bright right
    rng = np.random.default_rng(7)
    photo = warped.astype(np.float32) * light + rng.normal(0, 6, warped.shape)
    return np.clip(photo, 0, 255).astype(np.uint8), letters


def test_uneven_light_is_thresholded_locally():
    photo, _ = _page("TRACE")
    assert binarize(load_image(photo)).method == "adaptive"


def test_photographed_page_segments_into_its_letters():
    photo, letters = _page("TRACE KIT")
    contours, _ = trace_contours(photo)
    outer = [c for c in contours if _signed_area(c) > 0]
    assert len(outer) == letters


def _signed_area(contour) -> float:
    """Area in font orientation (y up) of the node polygon: positive for outer contours."""
    p = np.array([n.pos for n in contour.nodes])
    x, y = p[:, 0], -p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
