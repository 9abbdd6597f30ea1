"""Stage 2: darkness in, a signed level field and an ink mask out.

The field is positive on ink and negative on paper; its zero level is the boundary that stage 3 traces, so a
gray (anti-aliased) image keeps its sub-pixel edge while a binary one gives edges half-way between pixel
centres.
Thresholds: the midpoint between paper and ink levels for clean images (the 50% coverage level of an
anti-aliased render), Otsu's for the rest, and a locally normalised Otsu (paper brightness estimated by a
morphological closing) for unevenly lit photographs. White-on-black input is detected from the image border.
Ink specks and holes smaller than ``despeckle_area`` pixels are removed (potrace's turdsize).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from core.capture.options import DEFAULT_OPTIONS, CaptureOptions
from core.capture.quantiles import median, percentile

UNEVEN_LIGHT = (
    0.2  # paper-level spread (5th-75th percentile: glyph edge pixels stay above) for "auto" to go local
)


@dataclass(frozen=True, slots=True)
class Binary:
    """The level field (ink > 0), the ink mask it implies, and what was decided on the way."""

    field: np.ndarray  # float32 H x W
    ink: np.ndarray  # bool H x W, == field > 0
    graded: bool  # gray levels carry the edge position (anti-aliased or scanned gray input)
    inverted: bool  # the input was white on black
    method: str  # "midpoint", "otsu" or "adaptive"


def otsu_level(values: np.ndarray) -> float:
    """Otsu's threshold of values in [0, 1] (a 256-bin histogram)."""
    u8 = np.clip(np.rint(values * 255.0), 0, 255).astype(np.uint8).reshape(1, -1)
    t, _ = cv2.threshold(u8, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    return (float(t) + 0.5) / 255.0


def paper_brightness(brightness: np.ndarray, block: int) -> np.ndarray:
    """Paper brightness under uneven light: a closing removes strokes thinner than ``block``, then a blur."""
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (block, block))
    closed = cv2.morphologyEx(brightness, cv2.MORPH_CLOSE, kernel, borderType=cv2.BORDER_REPLICATE)
    return cv2.GaussianBlur(closed, (0, 0), block / 4.0)


def _block_size(shape: tuple[int, ...], requested: int) -> int:
    b = requested or max(15, min(shape[:2]) // 8)
    return b | 1


def _median(values: np.ndarray) -> float:
    """The median; of a constant array (each side of a binary image) without sorting anything."""
    first = values.flat[0]
    return float(first) if values.min() == values.max() else median(values)


def _split(values: np.ndarray) -> tuple[float, float, np.ndarray]:
    """Otsu's threshold, the midpoint between the median paper and median ink levels it separates, and the
    paper values (below the threshold)."""
    t = otsu_level(values)
    below = values < t
    lo, hi = values[below], values[~below]
    if lo.size and hi.size:
        return t, 0.5 * (_median(lo) + _median(hi)), lo
    return t, t, lo


def midpoint_level(values: np.ndarray) -> tuple[float, float]:
    """Otsu's threshold and the midpoint between the median paper and median ink levels it separates.

    The midpoint is the 50% coverage level of an anti-aliased edge and lies half-way between a binary
    image's two values, so the traced boundary sits where the edge is, not against one side's pixel centres.
    """
    t, mid, _ = _split(values)
    return t, mid


def level_field(dark: np.ndarray, options: CaptureOptions) -> tuple[np.ndarray, str]:
    """Signed field (ink > 0) of a darkness image, and the method used."""
    method = options.threshold
    if method not in ("auto", "otsu", "adaptive"):
        raise ValueError(f"unknown threshold method {method!r}; choose auto, otsu or adaptive")
    t, mid, paper_values = _split(dark)
    if method == "otsu":
        return (dark - t).astype(np.float32), "otsu"
    uneven = (
        paper_values.size > 0
        and paper_values.min() != paper_values.max()  # even paper (a binary image) has no spread to measure
        and float(percentile(paper_values, 75) - percentile(paper_values, 5)) > UNEVEN_LIGHT
    )
    if (method == "adaptive" or uneven) and min(dark.shape) >= 16:
        light = 1.0 - dark
        paper = paper_brightness(light, _block_size(dark.shape, options.adaptive_block))
        rdark = 1.0 - np.clip(light / np.maximum(paper, 1e-3), 0.0, 1.0)
        _, rmid = midpoint_level(rdark)
        return (rdark - rmid).astype(np.float32), "adaptive"
    return (dark - mid).astype(np.float32), "midpoint"


def _border_ink_fraction(ink: np.ndarray) -> float:
    border = np.concatenate([ink[0], ink[-1], ink[1:-1, 0], ink[1:-1, -1]])
    return float(border.mean()) if border.size else 0.0


def despeckle(field: np.ndarray, ink: np.ndarray, min_area: int) -> tuple[np.ndarray, np.ndarray]:
    """Remove ink components and paper holes smaller than min_area pixels; the field follows the mask."""
    if min_area <= 1:
        return field, ink
    out = ink.copy()
    changed = False
    for value, connectivity in ((True, 8), (False, 4)):
        mask = (out == value).view(np.uint8)
        n, labels = cv2.connectedComponents(mask, connectivity=connectivity)
        area = np.bincount(labels.ravel(), minlength=n)
        small = area < min_area
        small[0] = False  # label 0 is the other colour
        if not value:  # paper components touching the border are the background, never holes
            small[labels[[0, -1]]] = False
            small[labels[:, [0, -1]]] = False
        if small.any():
            out[small[labels]] = not value
            changed = True
    if not changed:
        return field, ink
    f = field.copy()
    f[out & (f <= 0)] = 0.5
    f[~out & (f > 0)] = -0.5
    return f, out


def is_graded(dark: np.ndarray, ink: np.ndarray) -> bool:
    """Do gray levels carry the edge (anti-aliasing), or is the image binary at heart?"""
    mid = int(np.count_nonzero((dark > 0.04) & (dark < 0.96)))
    edge = int(np.count_nonzero(ink[:, 1:] != ink[:, :-1])) + int(np.count_nonzero(ink[1:] != ink[:-1]))
    return edge > 0 and mid > 0.3 * edge


def binarize(dark: np.ndarray, options: CaptureOptions = DEFAULT_OPTIONS) -> Binary:
    """Level field and ink mask of a darkness image (see the module docstring)."""
    inverted = bool(options.invert)
    if inverted:
        dark = 1.0 - dark
    field, method = level_field(dark, options)
    ink = field > 0
    if options.invert is None and _border_ink_fraction(ink) > 0.5:
        inverted = True
        dark = 1.0 - dark
        field, method = level_field(dark, options)
        ink = field > 0
    graded = is_graded(dark, ink)
    field, ink = despeckle(field, ink, options.despeckle_area)
    return Binary(field, ink, graded, inverted, method)
