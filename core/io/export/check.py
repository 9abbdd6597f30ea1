"""Outline problems a type designer cares about, glyph by glyph, as errors and warnings.

Errors change what the font renders (open contours, a counter running the same way as the contour around it,
self-intersecting contours); warnings are craft problems (direction against the convention, missing points
at extrema, tiny segments, nearly horizontal or vertical lines, duplicate points, glyphs far outside the em
box, glyphs without code points). The convention is PostScript's (outer contours counter-clockwise) for UFO
and CFF sources, TrueType's (clockwise) for glyf ones.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pathops
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.boundsPen import BoundsPen
from fontTools.pens.pointInsidePen import PointInsidePen
from fontTools.pens.recordingPen import DecomposingRecordingPen, RecordingPen

from core.io.export.build import valid_components
from core.io.export.outlines import ModelGlyphSet, encloses_area
from core.io.export.segments import SegmentPen, axis_extrema, point_at, sample_segments
from core.model import Contour, Font, Glyph
from core.model.pens import draw_glyph

ERROR, WARNING = "error", "warning"
# Thresholds per 1000 units per em (scaled to the font's).
TINY_SEGMENT = 2.0
NEAR_AXIS_DEGREES = 2.0
EXTREMUM_BULGE = 0.5
FAR_OUTSIDE_EM = 0.5


@dataclass(frozen=True, slots=True)
class Problem:
    glyph: str
    severity: str
    message: str

    def __str__(self) -> str:
        return f"{self.glyph}: {self.severity}: {self.message}"


def _fmt(p) -> str:
    return f"({p[0]:g}, {p[1]:g})"


def _area(segments: list[np.ndarray]) -> float:
    pen = AreaPen()
    _draw_contour(segments, pen)
    return pen.value


def _draw_contour(segments: list[np.ndarray], pen) -> None:
    pen.moveTo(tuple(segments[0][0]))
    for ctrl in segments:
        pts = [tuple(p) for p in ctrl[1:]]
        {2: pen.lineTo, 3: pen.qCurveTo, 4: pen.curveTo}[len(ctrl)](*pts)
    pen.closePath()


def _ops(segments: list[np.ndarray]):
    rec = RecordingPen()
    _draw_contour(segments, rec)
    return rec.value


def _inside(segments: list[np.ndarray], point) -> bool:
    pen = PointInsidePen(None, tuple(point))
    _draw_contour(segments, pen)
    return pen.getResult()


def _self_intersection(segments: list[np.ndarray], spacing: float):
    """Where a contour crosses itself (None if it does not): pathops decides, a polyline test locates."""
    path = pathops.Path()
    _draw_contour(segments, path.getPen())
    simple = pathops.simplify(path, fix_winding=False, keep_starting_points=True)
    if len(list(simple.contours)) == 1 and math.isclose(abs(simple.area), abs(path.area), rel_tol=1e-6):
        return None
    pts, _ = sample_segments(segments, spacing)
    pts = pts[np.r_[np.any(pts[1:] != pts[:-1], axis=1), True]]  # joins once; ring closes itself
    pts = pts[:-1] if np.array_equal(pts[0], pts[-1]) else pts
    a, b = pts, np.roll(pts, -1, axis=0)
    n = len(a)
    for i in range(n):
        j = np.arange(i + 2, n if i else n - 1)
        if not len(j):
            continue
        p, r = a[i], b[i] - a[i]
        q, s = a[j], b[j] - a[j]
        denom = r[0] * s[:, 1] - r[1] * s[:, 0]
        qp = q - p
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (qp[:, 0] * s[:, 1] - qp[:, 1] * s[:, 0]) / denom
            u = (qp[:, 0] * r[1] - qp[:, 1] * r[0]) / denom
        hit = (denom != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
        if hit.any():
            return p + t[hit][0] * r
    return tuple(segments[0][0])


def model_segment_numbers(contour: Contour | None, segments: list[np.ndarray]) -> list[int]:
    """For each drawn piece of a contour, the model segment it belongs to: a conic, rational cubic or A-spline
    reaches the pen as several cubics and a TrueType run as several quadratics, and the user knows the
    segments of the model. A piece ends its segment where it reaches the segment's end node. Without the
    model contour (or when the drawing does not follow its nodes), the pieces are numbered as drawn."""
    if contour is None or not contour.nodes or not np.allclose(segments[0][0], contour.nodes[0].pos):
        return list(range(len(segments)))
    n = len(contour.nodes)
    out, current = [], 0
    for ctrl in segments:
        out.append(min(current, len(contour.segments) - 1))
        if np.allclose(ctrl[-1], contour.nodes[(current + 1) % n].pos):
            current += 1
    return out


def _segment_problems(
    name: str, k: int, segments: list[np.ndarray], scale: float, numbers: list[int]
) -> list[Problem]:
    out = []
    tiny = TINY_SEGMENT * scale
    for i, ctrl in zip(numbers, segments, strict=True):
        start, end = ctrl[0], ctrl[-1]
        where = f"contour {k}, segment {i} at {_fmt(start)}"
        chord = float(np.hypot(*(end - start)))
        if chord == 0 and np.all(ctrl == start):
            out.append(Problem(name, WARNING, f"duplicate point {where}"))
            continue
        if chord < tiny:
            out.append(Problem(name, WARNING, f"tiny segment ({chord:.2g} units) {where}"))
        if len(ctrl) == 2:
            dx, dy = abs(end - start)
            off_axis = math.degrees(math.atan2(min(dx, dy), max(dx, dy)))
            if 0 < off_axis < NEAR_AXIS_DEGREES and chord >= tiny:
                axis = "horizontal" if dx > dy else "vertical"
                out.append(Problem(name, WARNING, f"nearly {axis} line ({off_axis:.2f} degrees off) {where}"))
            continue
        for t in axis_extrema(ctrl):
            if not 1e-3 < t < 1 - 1e-3:
                continue
            p = point_at(ctrl, t)
            bulge = min(float(np.max(np.abs(p - start))), float(np.max(np.abs(p - end))))
            if bulge > EXTREMUM_BULGE * scale:
                message = f"missing point at extremum {_fmt(np.round(p, 1))} ({where})"
                out.append(Problem(name, WARNING, message))
                break
    return out


def _direction_problems(name: str, contours: list[list[np.ndarray]], truetype: bool) -> list[Problem]:
    """Counters running the same way as their parent contour (filled: error); direction against the
    convention (warning). Nesting = every segment's midpoint lies inside the other contour."""
    areas = [_area(c) for c in contours]
    # Segment midpoints decide nesting: nodes may sit on another contour where the two touch.
    middles = [[point_at(s, 0.5) for s in c] for c in contours]
    parents = [
        [
            j
            for j, other in enumerate(contours)
            if j != i and abs(areas[j]) > abs(areas[i]) and all(_inside(other, p) for p in middles[i])
        ]
        for i in range(len(contours))
    ]
    out = []
    for i, c in enumerate(contours):
        ccw = areas[i] > 0
        where = f"contour {i} at {_fmt(c[0][0])}"
        if parents[i]:
            parent = min(parents[i], key=lambda j: abs(areas[j]))
            if (areas[parent] > 0) == ccw:
                message = f"{where} runs the same way as the contour around it, so it is filled"
                out.append(Problem(name, ERROR, message))
                continue
        outer = len(parents[i]) % 2 == 0
        want_ccw = outer != truetype
        if ccw != want_ccw:
            convention = "TrueType" if truetype else "PostScript"
            out.append(Problem(name, WARNING, f"wrong direction for {convention} outlines: {where}"))
    return out


def check_glyph(glyph: Glyph, font: Font, *, truetype: bool = False, used: frozenset = frozenset()) -> list:
    """The problems of one glyph; ``used`` names glyphs reached without a code point (components)."""
    scale = font.info.units_per_em / 1000
    name = glyph.name
    pen = SegmentPen()
    draw_glyph(Glyph(name, contours=glyph.contours), pen)
    out = []
    closed_contours = []
    for k, (segments, closed) in enumerate(zip(pen.contours, pen.closed, strict=True)):
        if not segments:
            continue
        if not closed:
            out.append(Problem(name, ERROR, f"open contour {k} starting at {_fmt(segments[0][0])}"))
            continue
        if not encloses_area(_ops(segments)):
            out.append(Problem(name, WARNING, f"degenerate contour {k} (no area) at {_fmt(segments[0][0])}"))
            continue
        crossing = _self_intersection(segments, spacing=scale)
        if crossing is not None:
            out.append(Problem(name, ERROR, f"contour {k} intersects itself near {_fmt(np.round(crossing))}"))
        model = glyph.contours[k] if len(pen.contours) == len(glyph.contours) else None
        out += _segment_problems(name, k, segments, scale, model_segment_numbers(model, segments))
        closed_contours.append(segments)
    out += _direction_problems(name, closed_contours, truetype)
    out += _placement_problems(glyph, font, scale)
    if not glyph.unicodes and name not in used and not ("." in name or "_" in name):
        out.append(Problem(name, WARNING, "no code point (and not used as a component)"))
    return out


def _placement_problems(glyph: Glyph, font: Font, scale: float) -> list[Problem]:
    rec = DecomposingRecordingPen(ModelGlyphSet(font.glyphs))
    draw_glyph(glyph, rec)
    bounds_pen = BoundsPen(None)
    rec.replay(bounds_pen)
    if bounds_pen.bounds is None:
        return []
    x0, y0, x1, y1 = bounds_pen.bounds
    margin = FAR_OUTSIDE_EM * 1000 * scale
    info = font.info
    outside_y = y0 < info.descender - margin or y1 > info.ascender + margin
    if outside_y or x1 < -margin or x0 > glyph.width + margin:
        box = f"({x0:g}, {y0:g}, {x1:g}, {y1:g})"
        return [Problem(glyph.name, WARNING, f"far outside the em box: bounds {box}")]
    return []


def check_font(font: Font, *, truetype: bool = False) -> list[Problem]:
    """Every glyph's problems, in glyph order."""
    out: list[Problem] = []
    glyphs = valid_components(font.glyphs, lambda name, message: out.append(Problem(name, ERROR, message)))
    font = Font(font.info, glyphs, font.glyph_order)
    used = frozenset(c.base for g in glyphs.values() for c in g.components)
    for glyph in font.ordered_glyphs():
        out += check_glyph(glyph, font, truetype=truetype, used=used)
    return out
