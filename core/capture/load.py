"""Stage 1: an image file or array in, ink darkness in [0, 1] out (0 = paper, 1 = ink).

Colour goes to luminance, alpha composites over white paper (a transparent pixel is paper), 16-bit and
float images are scaled to [0, 1]. The pixel count is checked against ``max_pixels`` from the file header
before decoding (PNG, JPEG, BMP, GIF, TIFF, WebP), so a small file claiming a huge image never allocates it.
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

import numpy as np

from core.errors import GlyphsmithError


def image_size_from_header(data: bytes) -> tuple[int, int] | None:
    """(width, height) read from the header of a PNG, JPEG, BMP, GIF, TIFF or WebP file; None if unknown."""
    if data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= 24:
        return struct.unpack(">II", data[16:24])
    if data[:2] == b"BM" and len(data) >= 26:
        w, h = struct.unpack("<ii", data[18:26])
        return abs(w), abs(h)
    if data[:6] in (b"GIF87a", b"GIF89a") and len(data) >= 10:
        return struct.unpack("<HH", data[6:10])
    if data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        return _webp_size(data)
    if data[:2] == b"\xff\xd8":
        return _jpeg_size(data)
    if data[:4] in (b"II*\x00", b"MM\x00*"):
        return _tiff_size(data)
    return None


def _webp_size(data: bytes) -> tuple[int, int] | None:
    chunk = data[12:16]
    if chunk == b"VP8X" and len(data) >= 30:
        w = int.from_bytes(data[24:27], "little") + 1
        h = int.from_bytes(data[27:30], "little") + 1
        return w, h
    if chunk == b"VP8L" and len(data) >= 25:
        bits = int.from_bytes(data[21:25], "little")
        return (bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1
    if chunk == b"VP8 " and len(data) >= 30:
        w, h = struct.unpack("<HH", data[26:30])
        return w & 0x3FFF, h & 0x3FFF
    return None


def _jpeg_size(data: bytes) -> tuple[int, int] | None:
    i = 2
    while i + 9 < len(data):
        if data[i] != 0xFF:
            return None
        marker = data[i + 1]
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:
            i += 2
            continue
        length = struct.unpack(">H", data[i + 2 : i + 4])[0]
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            h, w = struct.unpack(">HH", data[i + 5 : i + 9])
            return w, h
        i += 2 + length
    return None


def _tiff_size(data: bytes) -> tuple[int, int] | None:
    end = "<" if data[:2] == b"II" else ">"
    (ifd,) = struct.unpack(end + "I", data[4:8])
    if ifd + 2 > len(data):
        return None
    (count,) = struct.unpack(end + "H", data[ifd : ifd + 2])
    size: dict[int, int] = {}
    for k in range(count):
        entry = data[ifd + 2 + 12 * k : ifd + 14 + 12 * k]
        if len(entry) < 12:
            break
        tag, typ = struct.unpack(end + "HH", entry[:4])
        if tag in (256, 257):
            fmt = "H" if typ == 3 else "I"
            size[tag] = struct.unpack(end + fmt, entry[8 : 8 + struct.calcsize(fmt)])[0]
    if 256 in size and 257 in size:
        return size[256], size[257]
    return None


def _check_pixels(width: int, height: int, max_pixels: int, name: str) -> None:
    if width * height > max_pixels:
        raise GlyphsmithError(
            f"{name}: image of {width} x {height} pixels is larger than the limit of {max_pixels} pixels"
        )


def read_image_file(path: str | os.PathLike, max_pixels: int) -> np.ndarray:
    """Decode an image file with OpenCV, keeping alpha and bit depth; clear errors for bad files."""
    import cv2

    name = Path(path).name
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise GlyphsmithError(f"{name}: cannot read ({exc.strerror or exc})") from None
    if not data:
        raise GlyphsmithError(f"{name}: the file is empty")
    size = image_size_from_header(data)
    if size is not None:
        _check_pixels(*size, max_pixels, name)
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if image is None or image.size == 0:
        raise GlyphsmithError(f"{name}: not a readable image (corrupt, truncated or unsupported format)")
    _check_pixels(image.shape[1], image.shape[0], max_pixels, name)
    return image


def to_darkness(image: np.ndarray, bgr: bool = True) -> np.ndarray:
    """Ink darkness in [0, 1] (float32, H x W) of a gray, BGR(A) or RGB(A) array of any depth.

    ``bgr`` says the channel order is OpenCV's (files); arrays handed in by the app are RGB(A).
    """
    arr = np.asarray(image)
    if arr.ndim not in (2, 3) or arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"an image is an H x W or H x W x C array, got shape {arr.shape}")
    if arr.dtype == np.bool_:
        arr = np.where(arr, 1.0, 0.0).astype(np.float32)
        return arr if arr.ndim == 2 else arr[..., 0]
    scale = float(np.iinfo(arr.dtype).max) if np.issubdtype(arr.dtype, np.integer) else 1.0
    v = arr.astype(np.float32) / scale
    if not np.all(np.isfinite(v)):
        raise ValueError("the image contains NaN or infinite values")
    v = np.clip(v, 0.0, 1.0)
    alpha = None
    if v.ndim == 3:
        channels = v.shape[2]
        if channels in (2, 4):
            alpha = v[..., -1]
            v = v[..., :-1]
        if v.shape[2] >= 3:
            b, g, r = (v[..., 0], v[..., 1], v[..., 2]) if bgr else (v[..., 2], v[..., 1], v[..., 0])
            v = 0.299 * r + 0.587 * g + 0.114 * b
        else:
            v = v[..., 0]
    if alpha is not None:
        v = alpha * v + (1.0 - alpha)  # over white paper
    return (1.0 - v).astype(np.float32)


def load_image(source, max_pixels: int = 100_000_000) -> np.ndarray:
    """Ink darkness (H x W float32 in [0, 1]) of an image path or array (arrays: gray, RGB or RGBA)."""
    if isinstance(source, (str, os.PathLike)):
        return to_darkness(read_image_file(source, max_pixels), bgr=True)
    arr = np.asarray(source)
    if arr.ndim >= 2:
        _check_pixels(arr.shape[1], arr.shape[0], max_pixels, "image")
    return to_darkness(arr, bgr=False)
