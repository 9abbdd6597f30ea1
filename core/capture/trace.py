"""The capture pipeline end to end: image -> darkness -> level field -> boundaries -> corners -> fit -> Glyph.

``trace_contours`` stops in the image's pixel frame (x right, y down; what the SVG output wants);
``trace_image`` places the result in font units (y up) as a ``core.model.Glyph``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from core.capture.binarize import Binary, binarize
from core.capture.boundary import Boundary, notches, trace_boundaries
from core.capture.corners import detect_corners
from core.capture.fit import CornerMeet, FitSettings, Piece, corner_meets, fit_boundary
from core.capture.g2 import harmonise
from core.capture.load import load_image
from core.capture.options import DEFAULT_OPTIONS, FITTERS, CaptureOptions
from core.capture.place import place_contours
from core.capture.quantiles import median
from core.capture.structure import clean_pieces, pieces_to_contour
from core.model import Contour, Glyph

BINARY_TOLERANCE = 0.6  # px: a binary edge is known to +-0.5 px (and a fit is judged on raw points)
# px along each crossing's axis: the half-pixel interval it stands for, and 0.2 px of slack for the cubics
BINARY_AXIS_TOLERANCE = 0.7
# A binary image with more than ROUGH_NOTCHES notches per 100 px of boundary (boundary.notches) was
# resampled or is noisy: its edge is quantised twice and known to about +-0.8 px (bench/trace-degrade.md).
# A clean render has notches only at features narrower than two pixels, where two edges meet at a corner
# (the wedge where a small r's arch leaves its stem, a serif's tip), so notches within CORNER_NOTCH px of a
# corner found on the clean assumption are not counted: on a small glyph's short boundary one such notch
# alone would exceed the rate and the loose tolerance would round its corners.
ROUGH_NOTCHES = 0.2
CORNER_NOTCH = 2.0
ROUGH_TOLERANCE = 0.8
# px: sampling at pixel centres cuts a sharp corner by about half a pixel, so refinement moves corners that
# far; when it moves them further (median over the image), the image itself rounded them (blur, ink spread)
# and the straight arms are a better witness than the pixels beside the corner
SAMPLED_CORNER_MOVE = 0.85
GRADED_TOLERANCE = 0.12  # px: gray levels carry the edge to about a tenth of a pixel
G2_MAX_CHANGE = 2.0  # tolerances: how far a G2 node slide may move the pieces either side from their fit


def _length(b: Boundary) -> float:
    return float(np.hypot(*np.diff(np.vstack([b.points, b.points[:1]]), axis=0).T).sum())


def _total_length(boundaries: list[Boundary]) -> float:
    return sum(_length(b) for b in boundaries)


def feature_scale(boundaries: list[Boundary], length: float | None = None) -> float:
    """Arm length for corner detection: a third of the mean stroke width (2 area / perimeter), >= 2.4 px;
    ``length`` is the boundaries' total length if the caller has it."""
    area = sum(abs(b.area) for b in boundaries if not b.hole) - sum(abs(b.area) for b in boundaries if b.hole)
    length = _total_length(boundaries) if length is None else length
    stroke = 2.0 * area / length if length > 0 else 0.0
    return float(np.clip(stroke / 3.0, 2.4, 16.0))


def rough(
    boundaries: list[Boundary],
    options: CaptureOptions = DEFAULT_OPTIONS,
    found: dict[int, np.ndarray] | None = None,
    scale: float | None = None,
    length: float | None = None,
) -> bool:
    """Whether a binary image's edge was quantised twice (ROUGH_NOTCHES, CORNER_NOTCH). ``found``, if given,
    receives the corners detected on the clean assumption, by boundary index (detect_all reuses them when
    that assumption holds); ``scale`` and ``length`` are their feature_scale and total length if the caller
    has them."""
    length = _total_length(boundaries) if length is None else length
    clean = None
    count = 0
    for k, b in enumerate(boundaries):
        at = b.points[notches(b.points)]
        if not len(at):
            continue
        if clean is None:
            scale = feature_scale(boundaries, length) if scale is None else scale
            clean = _settings(scale, BINARY_TOLERANCE, BINARY_AXIS_TOLERANCE, False, options)
        idx = detect(b.points, clean, options)
        if found is not None:
            found[k] = idx
        corners = b.points[idx]
        if len(corners):
            gaps = np.hypot(*(at[:, None, :] - corners[None, :, :]).transpose(2, 0, 1)).min(axis=1)
            at = at[gaps > CORNER_NOTCH]
        count += len(at)
    return 100.0 * count > ROUGH_NOTCHES * length


def settings_for(
    boundaries: list[Boundary],
    graded: bool,
    options: CaptureOptions,
    found: dict[int, np.ndarray] | None = None,
) -> FitSettings:
    """The fit settings for these boundaries; ``found`` as for rough."""
    axis_tol = None  # clean binary pixels only: each crossing then stands for one exact 1-px interval
    length = _total_length(boundaries)
    scale = feature_scale(boundaries, length)
    if options.tolerance is not None:
        tol = options.tolerance
    elif graded:
        tol = GRADED_TOLERANCE
    elif rough(boundaries, options, found, scale, length):
        tol = ROUGH_TOLERANCE
    else:
        tol, axis_tol = BINARY_TOLERANCE, BINARY_AXIS_TOLERANCE
    return _settings(scale, tol, axis_tol, graded, options)


def _settings(
    scale: float, tol: float, axis_tol: float | None, graded: bool, options: CaptureOptions
) -> FitSettings:
    return FitSettings(
        tolerance=tol,
        scale=scale,
        smooth_passes=2 if graded else 8,
        newton_rounds=options.max_newton_rounds,
        conics=options.conics,
        rational=options.rational,
        axis_tolerance=axis_tol,
    )


def detect(points: np.ndarray, settings: FitSettings, options: CaptureOptions) -> np.ndarray:
    """Corner indices of one boundary by the chosen detector (twoscale gets the feature scale, the angle and
    the noise tolerance; the book's detectors run with the book's defaults)."""
    params = {}
    if options.corner_method == "twoscale":
        params = {"scale": settings.scale, "angle": options.corner_angle, "tolerance": settings.tolerance}
    return detect_corners(points, method=options.corner_method, **params).indices


def detect_all(
    boundaries: list[Boundary],
    settings: FitSettings,
    options: CaptureOptions,
    found: dict[int, np.ndarray] | None = None,
) -> tuple[list[np.ndarray], FitSettings, list[dict[int, CornerMeet]]]:
    """Stage 4 on every boundary: the corner indices of each, the settings the fit then uses (on clean
    binary pixels corners are held to the pixel centres beside them unless the image rounded its corners)
    and, where that decision needed them, where each corner's arms meet (for the fit to reuse).

    ``found`` are corners settings_for already detected on the clean binary assumption (the same scale):
    they stand when the settings kept its tolerance."""
    reuse = found if found is not None and settings.tolerance == BINARY_TOLERANCE else {}
    corners = [
        reuse[k] if k in reuse else detect(b.points, settings, options) for k, b in enumerate(boundaries)
    ]
    meets: list[dict[int, CornerMeet]] = [{} for _ in boundaries]
    if settings.axis_tolerance is not None:
        meets = [corner_meets(b.points, c, settings) for b, c in zip(boundaries, corners, strict=True)]
        moves = [m.move(b.points) for b, known in zip(boundaries, meets, strict=True) for m in known.values()]
        if len(moves) and median(moves) <= SAMPLED_CORNER_MOVE:
            settings = replace(settings, hold_corners=True)
    return corners, settings, meets


def fit(
    points: np.ndarray,
    corners: np.ndarray,
    settings: FitSettings,
    options: CaptureOptions,
    meets: dict[int, CornerMeet] | None = None,
) -> list[Piece]:
    """Stage 5 with the fitter the options name (the default one reuses stage 4's corner meets)."""
    if options.fitter == "default":
        return fit_boundary(points, corners, settings, options.corner_angle, meets)
    if options.fitter in FITTERS:
        from core.capture.aspline_fit import fit_boundary_aspline

        return fit_boundary_aspline(points, corners, settings, continuity=int(options.fitter[-1]))
    raise ValueError(f"unknown fitter {options.fitter!r}; choose from {', '.join(FITTERS)}")


def structure(pieces: list[Piece], settings: FitSettings, options: CaptureOptions) -> list[Piece]:
    """Stage 6 on fitted pieces: no tiny segments; curvature-continuous smooth joins if asked."""
    pieces = clean_pieces(pieces)
    if options.continuity == "g2":
        return harmonise(pieces, G2_MAX_CHANGE * settings.tolerance)
    if options.continuity != "g1":
        raise ValueError(f"unknown continuity {options.continuity!r}; choose g1 or g2")
    return pieces


def boundaries_of(binary: Binary) -> list[Boundary]:
    """Sub-pixel boundaries of a binarized image; anti-aliased coverage (a clean gray image thresholded at
    its midpoint) places its crossings by area, everything else by linear interpolation."""
    return trace_boundaries(binary.field, area=binary.graded and binary.method == "midpoint")


def trace_pieces(
    source, options: CaptureOptions = DEFAULT_OPTIONS
) -> tuple[list[list[Piece]], tuple[int, int]]:
    """Fitted pieces of every boundary (pixel frame) and the image size (width, height)."""
    dark = load_image(source, options.max_pixels)
    binary = binarize(dark, options)
    boundaries = boundaries_of(binary)
    if not boundaries:
        return [], (dark.shape[1], dark.shape[0])
    found: dict[int, np.ndarray] = {}
    settings = settings_for(boundaries, binary.graded, options, found)
    corners, settings, meets = detect_all(boundaries, settings, options, found)
    out = []
    for b, c, m in zip(boundaries, corners, meets, strict=True):
        pieces = structure(fit(b.points, c, settings, options, m), settings, options)
        if len(pieces) >= 2 or (pieces and pieces[0].kind != "line"):
            out.append(pieces)
    return out, (dark.shape[1], dark.shape[0])


def trace_contours(
    source, options: CaptureOptions = DEFAULT_OPTIONS
) -> tuple[list[Contour], tuple[int, int]]:
    """Closed contours in the image's pixel frame (x right, y down) and the image size (width, height)."""
    pieces, size = trace_pieces(source, options)
    return [pieces_to_contour(p) for p in pieces], size


def trace_image(source, options: CaptureOptions = DEFAULT_OPTIONS, name: str = "glyph") -> Glyph:
    """A glyph in font units (y up, outer contours counter-clockwise) traced from an image path or array."""
    contours, size = trace_contours(source, options)
    placed, width = place_contours(contours, size, options)
    return Glyph(name=name, width=width, contours=placed)
