"""Trace speed at 150 ppem: median ms per glyph, and where the time goes, stage by stage.

Glyphs A-Z a-z 0-9 of DejaVu Sans rendered by FreeType (binary, unhinted, 8 px margin, as the trace
benchmark renders them), traced in one process. Prints the median over glyphs of the whole pipeline and
of each stage (load from an array, binarize, boundary, corners, fit + structure, SVG text), in CPU time of
this process (the machine may be shared; wall time is printed beside it).
"""

from __future__ import annotations

import string
import sys
import time
from pathlib import Path

import numpy as np

from core.capture.binarize import binarize
from core.capture.fit import fit_boundary
from core.capture.load import load_image
from core.capture.options import DEFAULT_OPTIONS
from core.capture.structure import clean_pieces, pieces_to_contour
from core.capture.svg import contours_to_svg
from core.capture.trace import boundaries_of, detect, settings_for

FONT_DIRS = ["/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu", "/usr/local/share/fonts"]
PPEM = 150


def render_glyphs(ppem: int, font: str = "DejaVuSans.ttf", aa: bool = False) -> list[np.ndarray]:
    """A-Z a-z 0-9 of a DejaVu font, unhinted, black on white with an 8 px margin: binary (FreeType's
    mono render) or, with ``aa``, 8-bit anti-aliased coverage."""
    import freetype

    path = next((Path(d) / font for d in FONT_DIRS if (Path(d) / font).exists()), None)
    if path is None:
        sys.exit(f"{font} not found (Debian: fonts-dejavu-core)")
    face = freetype.Face(str(path))
    face.set_pixel_sizes(0, ppem)
    target = freetype.FT_LOAD_TARGET_NORMAL if aa else freetype.FT_LOAD_TARGET_MONO
    images = []
    for ch in string.ascii_uppercase + string.ascii_lowercase + string.digits:
        face.load_char(ch, freetype.FT_LOAD_NO_HINTING | freetype.FT_LOAD_RENDER | target)
        bm = face.glyph.bitmap
        rows = np.array(bm.buffer, np.uint8).reshape(bm.rows, bm.pitch)
        bits = rows[:, : bm.width] if aa else np.unpackbits(rows, axis=1)[:, : bm.width] * np.uint8(255)
        img = np.full((bm.rows + 16, bm.width + 16), 255, np.uint8)
        img[8:-8, 8:-8] = 255 - bits
        images.append(img)
    return images


def trace_timed(image: np.ndarray, times: dict[str, list[float]]) -> None:
    wall = time.perf_counter()
    marks = [time.process_time()]
    dark = load_image(image)
    marks.append(time.process_time())
    binary = binarize(dark)
    marks.append(time.process_time())
    boundaries = boundaries_of(binary)
    marks.append(time.process_time())
    settings = settings_for(boundaries, binary.graded, DEFAULT_OPTIONS)
    corners = [detect(b.points, settings, DEFAULT_OPTIONS) for b in boundaries]
    marks.append(time.process_time())
    turn = 0.8 * DEFAULT_OPTIONS.corner_angle
    contours = [
        pieces_to_contour(clean_pieces(fit_boundary(b.points, c, settings, turn)))
        for b, c in zip(boundaries, corners, strict=True)
    ]
    marks.append(time.process_time())
    contours_to_svg(contours, (image.shape[1], image.shape[0]))
    marks.append(time.process_time())
    for name, a, b in zip(STAGES, marks[:-1], marks[1:], strict=True):
        times[name].append(1000 * (b - a))
    times["total"].append(1000 * (marks[-1] - marks[0]))
    times["wall"].append(1000 * (time.perf_counter() - wall))


STAGES = ["load", "binarize", "boundary", "corners", "fit", "svg"]


def main() -> int:
    images = render_glyphs(PPEM)
    times: dict[str, list[float]] = {k: [] for k in [*STAGES, "total", "wall"]}
    for img in images:  # warm-up pass, then the measured one
        trace_timed(img, {k: [] for k in times})
    for img in images:
        trace_timed(img, times)
    print(f"trace speed, DejaVu Sans A-Za-z0-9 at {PPEM} ppem, {len(images)} glyphs, binary render")
    total, wall = np.median(times["total"]), np.median(times["wall"])
    print(
        f"  median {total:.2f} CPU ms/glyph (mean {np.mean(times['total']):.2f}; wall median {wall:.2f} ms)"
    )
    for name in STAGES:
        share = 100 * sum(times[name]) / sum(times["total"])
        print(f"  {name:9s} median {np.median(times[name]):7.2f} ms   {share:5.1f}% of the time")
    return 0


if __name__ == "__main__":
    sys.exit(main())
