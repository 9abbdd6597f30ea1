"""The one options object of the capture pipeline: every stage reads its parameters from here."""

from __future__ import annotations

from dataclasses import dataclass

# Stage 5 fitters: lines, cubics and conic arcs (core.capture.fit), or a regular algebraic spline with G1 or
# G2 joins (Bajaj-Xu; core.capture.aspline_fit).
FITTERS = ("default", "aspline-g1", "aspline-g2")


@dataclass(frozen=True, slots=True)
class CaptureOptions:
    """Parameters of every capture stage, with defaults that suit glyph images of 40-500 px per em.

    Distances are in image pixels unless a name says otherwise.
    """

    # load
    max_pixels: int = 100_000_000  # decompression-bomb guard, checked from the file header when possible
    # binarize
    threshold: str = (
        "auto"  # "auto" (midpoint of paper and ink for clean images, else Otsu), "otsu", "adaptive"
    )
    adaptive_block: int = 0  # adaptive window in px (odd); 0 = from the image size
    invert: bool | None = None  # None = detect white-on-black from the image border
    despeckle_area: int = (
        4  # ink specks and holes smaller than this many pixels are removed (potrace's turdsize)
    )
    # boundary and fitting tolerance (px); None = from the input: binary pixels or gray levels
    tolerance: float | None = None
    # corners
    corner_method: str = "twoscale"
    corner_angle: float = 35.0  # degrees of turn that make a corner
    # fitting
    fitter: str = "default"  # one of FITTERS
    max_newton_rounds: int = 4
    conics: bool = True  # circular/conic arcs where they beat cubics (a disc becomes four arcs)
    rational: bool = False  # Sarfraz rational cubics where one replaces two or more cubics
    continuity: str = "g1"  # at smooth joins: "g1" (common tangent) or "g2" (and curvature, core.capture.g2)
    # placement in font units: em_px pixels per em with the baseline at image row baseline_px; or, when
    # em_px is None, scaled so the ink box is ink_height units tall and placed on the baseline
    units_per_em: int = 1000
    em_px: float | None = None
    baseline_px: float | None = None
    ink_height: float = 700.0
    side_bearing: float = 50.0


DEFAULT_OPTIONS = CaptureOptions()
# What outlines for the editor are traced with (GLIF and UFO output, the Trace panel, image import): rational
# cubic segments keep their tension there; SVG output, which has none, uses DEFAULT_OPTIONS.
EDITOR_OPTIONS = CaptureOptions(rational=True)
