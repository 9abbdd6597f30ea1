"""Background images of glyphs: placing an image file, reading it back as pixels, and tracing it in place.

The image is stored in the font's image store as PNG (what UFO requires) and referenced by the glyph's
ImageRef, whose affine transform maps image pixels, with y flipped so the image stands upright, to font
units. Tracing runs the capture pipeline (core.capture.trace_contours) on the image's pixels and maps
the contours through the same transform, so the outline lands exactly on the image as placed.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QBuffer, QByteArray, QIODevice
from PyQt6.QtGui import QImage

from core.capture.options import CaptureOptions
from core.capture.trace import trace_contours
from core.errors import GlyphsmithError
from core.model import Contour, Font, Glyph, ImageRef, Node, Segment

IMAGE_FILTER = "Images (*.png *.jpg *.jpeg *.bmp *.gif *.tif *.tiff *.webp)"


def read_image(path: Path) -> QImage:
    image = QImage(str(path))
    if image.isNull():
        raise GlyphsmithError(f"{path}: not an image Glyphsmith can read")
    return image


def png_bytes(image: QImage) -> bytes:
    data = QByteArray()
    buffer = QBuffer(data)
    buffer.open(QIODevice.OpenModeFlag.WriteOnly)
    image.save(buffer, "PNG")
    return bytes(data)


def store_image(font: Font, image: QImage, stem: str) -> str:
    """Put the image in the font's image store as PNG; the file name is unique to its content."""
    data = png_bytes(image)
    name = f"{stem}-{hashlib.sha1(data).hexdigest()[:8]}.png"
    font.images[name] = data
    return name


def fitted_transform(font: Font, image: QImage) -> tuple[float, float, float, float, float, float]:
    """Scale the image so its height spans descender to ascender, its bottom on the descender line."""
    info = font.info
    scale = (info.ascender - info.descender) / max(image.height(), 1)
    return (scale, 0.0, 0.0, scale, 0.0, info.descender)


def place_image(font: Font, glyph: Glyph, path: Path) -> None:
    """Make the image at ``path`` the glyph's background (the caller records the undo step)."""
    image = read_image(path)
    name = store_image(font, image, Path(path).stem)
    glyph.image = ImageRef(name, fitted_transform(font, image), 0.5)


def background_pixels(font: Font, ref: ImageRef) -> np.ndarray:
    """The background image as an (H, W) uint8 gray array, rows from the top."""
    image = QImage.fromData(font.images[ref.file_name]).convertToFormat(QImage.Format.Format_Grayscale8)
    if image.isNull():
        raise GlyphsmithError(f"image {ref.file_name}: cannot be decoded")
    ptr = image.constBits()
    ptr.setsize(image.sizeInBytes())
    rows = np.frombuffer(ptr, np.uint8).reshape(image.height(), image.bytesPerLine())
    return rows[:, : image.width()].copy()


def pixel_to_font(ref: ImageRef, height: int):
    """The map from image pixels (x right, y down) to font units for this placement."""
    a, b, c, d, e, f = ref.transform

    def apply(x: float, y: float) -> tuple[float, float]:
        y = height - y
        return a * x + c * y + e, b * x + d * y + f

    return apply


def trace_background(font: Font, glyph: Glyph, options: CaptureOptions) -> list[Contour]:
    """Contours traced from the glyph's background image, in font units over the image as placed."""
    if glyph.image is None or glyph.image.file_name not in font.images:
        raise GlyphsmithError(f"glyph {glyph.name!r} has no background image to trace")
    pixels = background_pixels(font, glyph.image)
    contours, _size = trace_contours(pixels, options)
    tx = pixel_to_font(glyph.image, pixels.shape[0])
    return [
        Contour(
            [Node(*tx(n.x, n.y), n.type) for n in c.nodes],
            [Segment(s.kind, [tx(*h) for h in s.handles], dict(s.params)) for s in c.segments],
            c.closed,
            dict(c.params),
        )
        for c in contours
    ]
