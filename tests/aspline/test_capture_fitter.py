"""The A-spline fitter in the capture pipeline: traced outlines made of A-spline segments, written as SVG,
and placed in font units without changing shape."""

import numpy as np
import pytest

from core.aspline.curve import curve_of
from core.aspline.segment import piece_of
from core.capture.options import CaptureOptions
from core.capture.place import ink_box
from core.capture.svg import contours_to_svg
from core.capture.trace import trace_contours, trace_image
from core.model import SegmentKind


def ring() -> np.ndarray:
    """A black ring with a square notch, on white (8-bit gray)."""
    y, x = np.mgrid[0:160, 0:160]
    r = np.hypot(x - 80, y - 80)
    ink = (r < 60) & (r > 30)
    ink[70:90, 120:160] = False
    return np.where(ink, 0, 255).astype(np.uint8)


@pytest.mark.parametrize("fitter", ["aspline-g1", "aspline-g2"])
def test_traced_outline_is_made_of_asplines_and_draws_as_svg(fitter):
    contours, size = trace_contours(ring(), CaptureOptions(fitter=fitter))
    kinds = {s.kind for c in contours for s in c.segments}
    assert SegmentKind.ASPLINE in kinds
    assert contours_to_svg(contours, size).count("C") > 10
    # the traced boundary follows the ring: outer radius 60 and inner 30 (within the pixel staircase)
    for c in contours:
        for i, seg in enumerate(c.segments):
            if seg.kind is SegmentKind.ASPLINE:
                a, b = c.segment_ends(i)
                pts = curve_of(piece_of(a.pos, b.pos, seg)).point(np.linspace(0, 1, 9))
                r = np.hypot(*(pts - 80).T)
                assert np.all((np.abs(r - 60) < 1.5) | (np.abs(r - 30) < 1.5) | (pts[:, 0] > 115))


def test_placement_in_font_units_keeps_the_shape():
    options = CaptureOptions(fitter="aspline-g2", em_px=100.0, baseline_px=150.0, side_bearing=0.0)
    pixel, _ = trace_contours(ring(), options)
    glyph = trace_image(ring(), options)
    scale = options.units_per_em / options.em_px
    x0 = ink_box(pixel)[0]
    for cp, cf in zip(pixel, glyph.contours, strict=True):
        for i, seg in enumerate(cp.segments):
            if seg.kind is not SegmentKind.ASPLINE:
                continue
            a, b = cp.segment_ends(i)
            fa, fb = cf.segment_ends(i)
            t = np.linspace(0, 1, 7)
            p = curve_of(piece_of(a.pos, b.pos, seg)).point(t)
            q = curve_of(piece_of(fa.pos, fb.pos, cf.segments[i])).point(t)
            expected = np.c_[(p[:, 0] - x0) * scale, (150.0 - p[:, 1]) * scale]
            np.testing.assert_allclose(q, expected, atol=1e-6 * scale * 160)
