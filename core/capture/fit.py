"""Stage 5: fit one closed boundary with lines, cubics and conic arcs between its corners (Sarfraz ch.13).

Nodes come first: the corners (moved to where the straight arms either side meet, since pixels cut the tip
off), then inside each corner-to-corner run the points where the smoothed boundary has a horizontal or
vertical tangent (fonts want nodes at extrema, and the handles there are axis-aligned, so G1 holds exactly).
Each span between nodes becomes a line if the points lie within tolerance of the chord, else a least-squares
cubic with Newton reparameterisation (bezier_fit), split at its worst point with a shared tangent (G1) until
every piece is within tolerance. A boundary with no corners that a circle fits becomes four circular arcs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.capture import _corner
from core.capture.arclength import cumulative_length, points_at
from core.capture.bezier_fit import AXIS_FLOOR, distances_to_curve, fit_cubic
from core.capture.boundary import polygon_area
from core.capture.conic_fit import circle_nodes, fit_circle, fit_conic_weight
from core.capture.rational_fit import fit_rational
from core.capture.small_fits import parabola
from core.capture.smooth import smooth_boundary

SQRT_HALF = 0.5**0.5
ARM_REACH = 6.0  # a straight corner arm reaches on up to this many times the detector's own arm
VERTEX_MIN = 0.5  # px: a few points off their curve by more than this show a vertex, whatever the input
# px: how far the arms' meet may lie from a concave corner's detected point. Where two edges meet in a wedge
# of paper narrower than a pixel (the inner V of a serif M, where a b's bowl leaves its stem), no pixel
# centre falls near its tip, so the pixels fill it in and the detected corner sits at the wedge's mouth, a
# few pixels short of the tip its arms point to. A convex corner loses at most about half a pixel to the grid.
WEDGE_MOVE = 3.0
# a concave corner's arm bends where its points leave their line by more than CURVED_ARM times the
# tolerance; its points within one arm are extrapolated (a parabola) only where they leave their own line by
# at least CROTCH_BEND times the tolerance, through at least CROTCH_POINTS crossings and with a radius of at
# least CROTCH_RADIUS px: fewer points, or a tighter bend, is one pixel step. Only where one arm is at most
# CROTCH_ARM px long (text sizes, 48 ppem): a longer one has room for its own line to point at the tip
CURVED_ARM = 0.6
CROTCH_POINTS = 6
CROTCH_RADIUS = 3.3
CROTCH_BEND = 0.5
CROTCH_ARM = 5.0
CUT_TIP = 1.5  # px: no vertex this close to a corner, where the pixel grid cut the corner's tip off


@dataclass(slots=True)
class Piece:
    """One fitted segment in pixel coordinates: kind, start point, off-curve points, shape parameters."""

    kind: str  # "line", "cubic", "conic" or "rational_cubic"
    start: np.ndarray
    handles: list[np.ndarray]
    params: dict[str, float]
    smooth_start: bool  # the node at the start joins its neighbours with a common tangent
    g2: bool = False  # ... and a common curvature (core.capture.g2)


@dataclass(frozen=True, slots=True)
class FitSettings:
    tolerance: float  # max distance of the boundary points to the fitted pieces (px)
    scale: float  # arm length of the corner detector (px): the size of a feature
    smooth_passes: int
    newton_rounds: int
    conics: bool
    rational: bool = False  # a Sarfraz rational cubic where it replaces two or more cubics (rational_fit)
    # binary boundaries: each point stands for a 1-px interval between an ink and a paper centre, so the fit
    # is judged by its offset along that interval's axis against this (px); None = perpendicular distance
    # against ``tolerance``
    axis_tolerance: float | None = None
    # pixels sampled at their centres, corners not rounded by the image itself: a refined corner may not put
    # a pixel centre beside it on the wrong side (core.capture.trace decides, from the corner meets)
    hold_corners: bool = False


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = math.hypot(v[0], v[1])
    return v / n if n > 1e-9 else None


def crossing_axes(pts: np.ndarray) -> np.ndarray:
    """Unit axis of the pixel-centre pair each boundary point lies between (core.capture.boundary: a crossing
    between horizontal neighbours sits on a row of centres, y = k + 1/2; one between vertical neighbours on
    a column, x = k + 1/2)."""
    horizontal = _on_rows(pts)
    axes = np.empty((len(pts), 2))
    axes[:, 0] = horizontal
    axes[:, 1] = ~horizontal
    return axes


def _on_rows(pts: np.ndarray) -> np.ndarray:
    """Which boundary points lie between horizontal neighbours (on a row of centres, y = k + 1/2)."""
    return np.abs(np.mod(pts[:, 1], 1.0) - 0.5) < 1e-6


@dataclass(frozen=True, slots=True)
class CornerMeet:
    """Where the straight arms either side of a detected corner meet, before any hold to the pixels: what
    stage 4's hold decision (core.capture.trace) and the fit both need, so it is found once."""

    i: int  # the corner's boundary index
    room: tuple[float, float]  # the arc length its arms had (to the previous and the next corner)
    meet: np.ndarray | None  # None: the arms are unreliable or meet too far off, the corner stays at raw[i]
    behind: np.ndarray | None = None  # a point on the arm before the corner (its centroid) ...
    ahead: np.ndarray | None = None  # ... and on the arm after it
    near: np.ndarray | None = None  # indices of the points within one arm of the corner

    def move(self, raw: np.ndarray) -> float:
        """How far the meeting point lies from the detected one (px)."""
        return 0.0 if self.meet is None else math.hypot(*(self.meet - raw[self.i]))


def corner_meet(
    raw: np.ndarray,
    s: np.ndarray,
    total: float,
    i: int,
    settings: FitSettings,
    room: tuple[float, float] = (np.inf, np.inf),
) -> CornerMeet:
    """Where the straight arms either side of corner i meet (within reach of the detected point).

    ``room`` is the arc length to the previous and the next corner: an arm stops short of its neighbour, so
    the two corners of a serif or a bar end each get their own edge, not the turn beyond it.
    """
    p = raw[i]
    near = 0.8 if settings.tolerance >= 0.3 else 0.4
    far = max(2.0 * settings.scale, near + 2.0)
    longest = min(ARM_REACH * far, 0.5 * total)  # how far a straight arm may reach on
    # each arm skips the points the pixel grid cut off next to the corner (``near``; half that where a short
    # edge leaves fewer than three) and reaches ``far``, then on in steps while a line still fits it within
    # 0.75 tolerance: a longer run of pixel steps gives its direction far better than the few steps next to
    # the corner. Their lines meet unless within ~12 deg of parallel (_corner.corner_arms)
    lines, strays, close, meet = np.empty(8), np.empty(2), np.empty(len(raw), np.int64), np.empty(2)
    reach_fit = 0.75 * settings.tolerance
    on_ahead, on_behind, count, crossing, concave = _corner.corner_arms(
        raw, s, len(raw), total, i, near, far, longest, *room, reach_fit, lines, strays, close, meet
    )
    if on_ahead < 2 or on_behind < 2:  # too few points for a line
        return CornerMeet(i, room, None)
    la, lb = (lines[:2], lines[2:4]), (lines[4:6], lines[6:])
    close = close[:count]  # the points within ``far`` of the corner either way
    q = meet if crossing else None
    if concave and far <= CROTCH_ARM:
        d = s[close] - s[i]
        ahead, behind, pts = np.mod(d, total), np.mod(-d, total), raw[close]
        sa = (ahead > 0) & (ahead < min(far, room[1]))
        sb = (behind > 0) & (behind < min(far, room[0]))
        curves = pts[sa][np.argsort(ahead[sa])], pts[sb][np.argsort(-behind[sb])]
        crotch = _crotch_meet(p, (strays[0], strays[1]), (la, lb), curves, settings)
        if crotch is not None:
            q, end, side = crotch
            la, lb = ((end, la[1]), lb) if side == 0 else (la, (end, lb[1]))
    limit = max(grid_cut(settings), WEDGE_MOVE if concave else 0.0)
    if q is None or np.hypot(*(q - p)) > limit:
        return CornerMeet(i, room, None)
    return CornerMeet(i, room, q, lb[0], la[0], close)


def _crotch_meet(
    p: np.ndarray,
    strays: tuple[float, float],
    lines: tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]],
    curves: tuple[np.ndarray, np.ndarray],
    settings: FitSettings,
) -> tuple[np.ndarray, np.ndarray, int] | None:
    """Where a concave corner's straight arm meets its curved one, an arch leaving its stem (a serif
    italic n, m, r): the arch's edge is too short and too curved for a line, so it is extrapolated as a
    parabola to the stem's line. ``strays`` are how far the straight arms' points ahead and behind
    lie from their ``lines`` at most, ``curves`` the points within one arm ahead and behind in the order of
    travel. Returns the meet, a point on the curved arm near the corner (the end of its edge for the hold
    to the pixels) and which side is curved (0 ahead, 1 behind); None where the two are not one straight
    and one gently curved arm bulging out into the paper (a bracketed serif's fillet curves the other way
    and meets its stem tangentially, without a tip)."""
    straight = [r <= CURVED_ARM * settings.tolerance for r in strays]
    if straight[0] == straight[1]:
        return None
    side = 0 if straight[1] else 1
    pts = curves[side]
    # a line meets it well enough
    too_straight = _corner.tls_residual(pts, len(pts)) < CROTCH_BEND * settings.tolerance
    if len(pts) < CROTCH_POINTS or too_straight or not _bulges_out(pts):
        return None
    line = lines[1 - side]
    meet = _line_parabola(line[0], line[1], pts, p)
    beyond = pts[np.hypot(*(pts - p).T) >= 1.0]
    if meet is None or not len(beyond):
        return None
    return meet, beyond[np.argmin(np.hypot(*(beyond - p).T))], side


def _bulges_out(pts: np.ndarray) -> bool:
    """Do points (in the order of travel) bow out of their chord to the right of travel, into the paper?"""
    e = pts[-1] - pts[0]
    w = pts[1:-1] - pts[0]
    return float((e[0] * w[:, 1] - e[1] * w[:, 0]).sum()) > 0  # > 0: right of travel on screen (y down)


def _line_parabola(c: np.ndarray, d: np.ndarray, pts: np.ndarray, p: np.ndarray) -> np.ndarray | None:
    """The crossing nearest p of the line c + t d and a least-squares parabola through pts (in the frame
    of their chord from p), None where they miss or the parabola bends more than a crotch's arch does."""
    chord = _unit(pts[np.argmax(np.hypot(*(pts - p).T))] - p)
    if chord is None:
        return None
    normal = np.array([-chord[1], chord[0]])
    w = pts - p
    c0, c1, c2 = parabola(w @ chord, w @ normal)
    if abs(2.0 * c2) * CROTCH_RADIUS > 1.0:  # a pixel step read as a bend
        return None
    # the line in that frame, u = a0 + a1 t, v = b0 + b1 t, put into v = c0 + c1 u + c2 u^2
    a0, a1 = float((c - p) @ chord), float(d @ chord)
    b0, b1 = float((c - p) @ normal), float(d @ normal)
    qa = c2 * a1 * a1
    qb = c1 * a1 + 2.0 * c2 * a0 * a1 - b1
    qc = c0 + c1 * a0 + c2 * a0 * a0 - b0
    if abs(qa) < 1e-12:
        roots = [] if abs(qb) < 1e-12 else [-qc / qb]
    else:
        disc = qb * qb - 4.0 * qa * qc
        if disc < 0:
            return None
        sq = math.sqrt(disc)
        roots = [(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)]
    if not roots:
        return None
    return min((c + t * d for t in roots), key=lambda x: math.hypot(*(x - p)))


def grid_cut(settings: FitSettings) -> float:
    """How far (px) the arms' meet may lie from a convex corner's detected point: the pixel grid cuts a
    corner by about half a pixel, an arm's direction errs a little more."""
    return max(1.5, 0.6 * settings.scale)


def place_corner(raw: np.ndarray, meet: CornerMeet, settings: FitSettings) -> np.ndarray:
    """The refined corner: where its arms meet, or with ``hold_corners`` (and always when they meet further
    off than ``grid_cut``, a concave corner's reach into a wedge) no further towards there than keeps the
    pixel centres beside it on their own sides."""
    p = raw[meet.i]
    q = meet.meet
    if q is None:
        return p
    if not settings.hold_corners and math.hypot(*(q - p)) <= grid_cut(settings):
        return q
    # binary pixels: the corner may not move where its two edges would put a pixel centre beside it on the
    # wrong side (a notch's last paper pixel inside the ink): it stops short, towards the detected point, at
    # the first of 1, 3/4, 1/2, 1/4 of the way that keeps the ink and the paper centre beside each point near
    # the corner (half a pixel along its crossing axis) on the left and the right of the path behind ->
    # corner -> ahead, each judged by the nearer edge where it lies within 1.5 px of either corner position
    near = meet.near
    lam = _corner.hold(raw, len(raw), near, len(near), p, q, meet.behind, meet.ahead)
    return p + lam * (q - p) if lam > 0 else p


def corner_meets(points: np.ndarray, corners: np.ndarray, settings: FitSettings) -> dict[int, CornerMeet]:
    """Where the arms of each corner (indices ascending) meet, by boundary index."""
    raw = np.ascontiguousarray(points, float)  # the C loops read it as a buffer
    s, total = cumulative_length(raw)
    rooms = corner_room(s, total, corners)
    pairs = zip(corners, rooms, strict=True)
    return {int(i): corner_meet(raw, s, total, int(i), settings, r) for i, r in pairs}


def corner_room(s: np.ndarray, total: float, corners: np.ndarray) -> list[tuple[float, float]]:
    """Arc length from each corner (indices ascending) back to the previous one and on to the next."""
    if len(corners) < 2:
        return [(np.inf, np.inf)] * len(corners)
    at = s[np.asarray(corners, int)].tolist()
    # corner k to corner k+1 (a loop of no length, all its points at one place, has no room: NaN, as np.mod)
    gap = [(at[(k + 1) % len(at)] - a) % total if total else math.nan for k, a in enumerate(at)]
    return [(gap[k - 1], gap[k]) for k in range(len(at))]


def _tangent_at(pts: np.ndarray, s: np.ndarray, total: float, i: int, h: float) -> np.ndarray:
    q = points_at(pts, s, total, np.array([s[i] - h, s[i] + h]))
    t = _unit(q[1] - q[0])
    return t if t is not None else np.array([1.0, 0.0])


def run_extrema(
    sm: np.ndarray, s: np.ndarray, total: float, run: np.ndarray, h: float
) -> list[tuple[int, np.ndarray]]:
    """Points of a run (indices into sm, in order) with a horizontal or vertical tangent, and that tangent.

    The tangent is the smoothed boundary's chord over arc length +-h; under ~1.5 deg off an axis counts as
    on it. Sign changes of its component across an axis that come in close pairs (closer than 2h) are noise
    and cancel; an odd cluster gives one extremum at its middle, at least h from the run's ends and from
    the one before (_corner.run_extrema).
    """
    if len(run) < 5:
        return []
    found = _corner.run_extrema(sm, s, len(sm), total, run, len(run), h)
    return [(i, np.array([tx, ty])) for i, tx, ty in found]


def extremum_position(raw: np.ndarray, s: np.ndarray, total: float, i: int, tangent: np.ndarray, w: float):
    """Where the boundary near point i peaks along the normal of an axis-aligned tangent: the vertex of a
    least-squares parabola through the raw points within arc length w (a binary staircase's flat top says
    little on its own; the parabola pools the points around it). Point i itself where fewer than five points
    or less than a pixel along the tangent give no parabola, or a vertex more than w/2 along (_corner)."""
    out = np.empty(2)
    _corner.extremum_position(raw, s, len(raw), total, i, 0 if abs(tangent[0]) > 0.5 else 1, w, out)
    return out


def _line_fits(pts: np.ndarray, p0: np.ndarray, p3: np.ndarray, tol: float, along_axes: bool = False) -> bool:
    """Do the points lie within tol of the chord p0-p3 (measured along their crossing axes if asked)? A
    closed loop from a node back to itself is never a line."""
    if len(pts) == 0:
        return True
    pts = np.ascontiguousarray(pts, float)
    ends = (float(p0[0]), float(p0[1])), (float(p3[0]), float(p3[1]))
    off = _corner.chord_offset(pts, len(pts), *ends, along_axes, AXIS_FLOOR)
    return 0.0 <= off <= tol


def fit_span(
    pts, p0, p3, d0, d3, settings: FitSettings, smooth_start: bool, depth: int = 0, smoothed=None
) -> list[Piece]:
    """Pieces from p0 to p3 through the points, with end tangents d0/d3 (None = free); ``smoothed`` are
    the same points after smoothing (for break points and their tangents)."""
    tol = span_tolerance(settings)
    along = settings.axis_tolerance is not None
    aligned = True
    chord = _unit(p3 - p0)
    if chord is not None:
        for d in (d0, d3):
            if d is not None and float(np.dot(d, chord)) < 0.995:
                aligned = False
    if aligned and _line_fits(pts, p0, p3, tol, along):
        return [Piece("line", p0, [], {}, smooth_start)]
    unknowns = (1 if d0 is not None else 2) + (1 if d3 is not None else 2)
    if len(pts) < unknowns + 1:  # too few points to solve: handles a third of the chord along the tangents
        if chord is None or (len(pts) == 0 and d0 is None and d3 is None):
            return [Piece("line", p0, [], {}, smooth_start)]
        if d0 is None and d3 is None:
            # a few points off the chord (a serif's end, a notch a pixel or two across): a polygon vertex
            # at the farthest one, as the pixels show it, rather than a line that cuts the feature off
            v = _vertex_split(pts, p0, p3, d0, d3, settings, smooth_start, depth, _off_chord(pts, p0, chord))
            return v if v is not None else [Piece("line", p0, [], {}, smooth_start)]
        third = float(np.hypot(*(p3 - p0))) / 3.0
        h1 = p0 + third * (d0 if d0 is not None else chord)
        h2 = p3 - third * (d3 if d3 is not None else chord)
        ctrl = np.array([p0, h1, h2, p3])
        dist = distances_to_curve(ctrl, pts)
        err = dist / (_axis_divisor(pts, p3 - p0) if along else 1.0)
        if len(pts) and float(err.max()) > tol and float(dist.max()) > VERTEX_MIN and depth <= 12:
            v = _vertex_split(pts, p0, p3, d0, d3, settings, smooth_start, depth, int(np.argmax(dist)))
            if v is not None:
                return v
        return [Piece("cubic", p0, [h1, h2], {}, smooth_start)]
    fit = fit_cubic(pts, p0, p3, d0, d3, settings.newton_rounds, tol, crossing_axes(pts) if along else None)
    if fit.error > tol and settings.conics and d0 is not None and d3 is not None:
        # an arc may cover what a cubic cannot; judged by its plain distance to the points (the conic fit
        # does not measure along crossing axes), so at the perpendicular tolerance
        conic = fit_conic_weight(pts, p0, p3, d0, d3, settings.tolerance)
        if conic is not None and conic[1] <= settings.tolerance:
            apex, _, w = conic
            return [Piece("conic", p0, [apex], {"weight": w}, smooth_start)]
    if fit.error > tol and settings.rational:
        rational = fit_rational(pts, fit, d0, d3, settings.newton_rounds + 4, tol)
        if rational is not None and rational.error <= tol:
            handles = [rational.control[1], rational.control[2]]
            return [Piece("rational_cubic", p0, handles, {"v": rational.v, "w": rational.w}, smooth_start)]
    if fit.error <= tol or depth > 12 or len(pts) < 6:
        return [Piece("cubic", p0, [fit.control[1], fit.control[2]], {}, smooth_start)]
    m = min(max(fit.worst, 2), len(pts) - 3)
    # the break point and its tangent come from the smoothed boundary: raw pixel steps quantise directions
    sm = smoothed if smoothed is not None else pts
    s, _ = cumulative_length(sm, closed=False)
    h = max(1.0, 0.5 * settings.scale)
    k0 = int(np.searchsorted(s, s[m] - h))
    k1 = min(int(np.searchsorted(s, s[m] + h)), len(sm) - 1)
    t = _unit(sm[k1] - sm[k0])
    if t is None:
        return [Piece("cubic", p0, [fit.control[1], fit.control[2]], {}, smooth_start)]
    q = sm[m]
    left = fit_span(pts[:m], p0, q, d0, t, settings, smooth_start, depth + 1, sm[:m])
    right = fit_span(pts[m + 1 :], q, p3, t, d3, settings, True, depth + 1, sm[m + 1 :])
    return left + right


def _off_chord(pts: np.ndarray, p0: np.ndarray, chord: np.ndarray) -> int:
    w = pts - p0
    return int(np.argmax(np.abs(w[:, 0] * chord[1] - w[:, 1] * chord[0])))


def _axis_divisor(pts: np.ndarray, chord: np.ndarray) -> np.ndarray:
    """Per point, what turns a distance from the chord into one along the point's crossing axis."""
    d = _unit(chord)
    if d is None:
        return np.ones(len(pts))
    # the chord normal (-d[1], d[0]) along each point's axis: (1, 0) on a row of centres, else (0, 1)
    return np.maximum(np.where(_on_rows(pts), abs(d[1]), abs(d[0])), AXIS_FLOOR)


def span_tolerance(settings: FitSettings) -> float:
    return settings.axis_tolerance if settings.axis_tolerance is not None else settings.tolerance


def _vertex_split(pts, p0, p3, d0, d3, settings, smooth_start, depth, m) -> list[Piece]:
    """Pieces p0 -> pts[m] -> p3 with a corner at pts[m]: what a span of a few points that no curve
    through its ends explains shows (a serif's end, a notch a pixel or two across)."""
    q = pts[m]
    if (d0 is None and np.hypot(*(q - p0)) < CUT_TIP) or (d3 is None and np.hypot(*(q - p3)) < CUT_TIP):
        return None  # the pixels a corner's own tip leaves beside it, not a second corner
    chord = p3 - p0
    along = float(np.dot(q - p0, chord))
    if not 0.0 < along < float(np.dot(chord, chord)):  # behind an end (a node set off its own point)
        return None
    return fit_span(pts[:m], p0, q, d0, None, settings, smooth_start, depth + 1) + fit_span(
        pts[m + 1 :], q, p3, None, d3, settings, False, depth + 1
    )


Unit = tuple[float, float]  # a unit vector as plain floats


def _direction(a: list[float], b: list[float]) -> Unit | None:
    """Unit vector from a to b, None where they (nearly) coincide (plain floats: a few per piece)."""
    x, y = b[0] - a[0], b[1] - a[1]
    n = math.hypot(x, y)
    return (x / n, y / n) if n > 1e-9 else None


def _leaving(piece: Piece, end: np.ndarray) -> Unit | None:
    """Direction of travel at the start of a piece (towards its first control point apart from the start)."""
    start = piece.start.tolist()
    return next((t for a in (*piece.handles, end) if (t := _direction(start, a.tolist())) is not None), None)


def _arriving(piece: Piece, end: np.ndarray) -> Unit | None:
    """Direction of travel at the end of a piece (from its last control point apart from the end)."""
    stop = end.tolist()
    return next(
        (t for a in (*piece.handles[::-1], piece.start) if (t := _direction(a.tolist(), stop)) is not None),
        None,
    )


def corner_turns(pieces: list[Piece]) -> dict[int, float]:
    """Turn in degrees at the start node of every piece that starts at a corner (not ``smooth_start``), by
    piece index, from the fitted tangents either side (0 where a piece has no direction)."""
    turns = {}
    for k, p in enumerate(pieces):
        if p.smooth_start:
            continue
        t_in = _arriving(pieces[k - 1], p.start)
        t_out = _leaving(p, pieces[(k + 1) % len(pieces)].start)
        if t_in is None or t_out is None:
            turns[k] = 0.0
            continue
        cos = t_in[0] * t_out[0] + t_in[1] * t_out[1]
        turns[k] = math.degrees(math.acos(min(max(cos, -1.0), 1.0)))
    return turns


def fit_boundary(
    points: np.ndarray,
    corners: np.ndarray,
    settings: FitSettings,
    min_turn: float = 0.0,
    meets: dict[int, CornerMeet] | None = None,
) -> list[Piece]:
    """Pieces of one closed boundary, given its corner indices (ascending) and, if stage 4 found them
    already, where their arms meet (corner_meets; one whose room changed is found again).

    A detected corner where the fitted pieces either side turn by less than ``min_turn`` degrees was noise
    (a pixel step read as a corner): it is dropped and the boundary fitted again without it.
    """
    meets = {} if meets is None else meets
    pieces, starts = _fit_boundary(points, corners, settings, meets)
    if min_turn > 0 and len(corners):
        weak = {starts[k] for k, turn in corner_turns(pieces).items() if turn < min_turn}
        if weak:
            keep = np.array([c for c in corners if int(c) not in weak], int)
            pieces, _ = _fit_boundary(points, keep, settings, meets)
    return pieces


def _fit_boundary(
    points: np.ndarray, corners: np.ndarray, settings: FitSettings, meets: dict[int, CornerMeet]
) -> tuple[list[Piece], list[int]]:
    """Pieces and the boundary index each piece starts at."""
    raw = np.ascontiguousarray(points, float)  # the C loops read it as a buffer
    n = len(raw)
    s_raw, total_raw = cumulative_length(raw)
    if len(corners) == 0 and settings.conics:
        circle = fit_circle(raw)
        if circle is not None and circle[2] <= 1.5 * settings.tolerance:
            ring = circle_nodes(*circle[:2])
            if polygon_area(raw) > 0:  # a hole: the arcs run clockwise on screen, as its points do
                ring = [(ring[-k % 4][0], ring[(-k - 1) % 4][1]) for k in range(4)]
            arcs = [Piece("conic", p, [a], {"weight": SQRT_HALF}, True) for p, a in ring]
            return arcs, [0] * 4
    sm = smooth_boundary(raw, corners, settings.smooth_passes)
    s, total = cumulative_length(sm)
    h = max(1.0, settings.scale)
    cut = 0.8 if settings.tolerance >= 0.3 else 0.3  # skip points the pixel grid cut off at a corner
    # nodes: (index, position, tangent or None)
    nodes: list[tuple[int, np.ndarray, np.ndarray | None]] = []
    if len(corners):
        room = corner_room(s_raw, total_raw, corners)
        cpos = []
        for i, r in zip(corners, room, strict=True):
            meet = meets.get(int(i))
            if meet is None or meet.room != r:
                meet = corner_meet(raw, s_raw, total_raw, int(i), settings, r)
            cpos.append(place_corner(raw, meet, settings))
        for k, i in enumerate(corners):
            nodes.append((int(i), cpos[k], None))
            j = int(corners[(k + 1) % len(corners)])
            stop = j + (n if j <= i else 0)
            ends = cpos[k], cpos[(k + 1) % len(corners)]
            inner, _ = _span_points(raw, None, i + 1, stop, ends[0], cut, ends[1], cut)
            if _line_fits(inner, *ends, span_tolerance(settings), settings.axis_tolerance is not None):
                continue  # a straight run between two corners: one line, no extrema inside
            run = np.arange(i, stop + 1) % n
            nodes += [
                (m, extremum_position(raw, s_raw, total_raw, m, d, 2 * h), d)
                for m, d in run_extrema(sm, s, total, run, h)
            ]
    else:
        # start the loop where the tangent is most diagonal: an extremum at the start would be lost
        tangent = np.roll(sm, -1, axis=0) - np.roll(sm, 1, axis=0)
        start = int(np.argmax(np.abs(tangent[:, 0] * tangent[:, 1]) / np.maximum((tangent**2).sum(1), 1e-12)))
        run = (np.arange(n + 1) + start) % n
        ext = run_extrema(sm, s, total, run, h)
        if len(ext) < 2:
            i = int(np.argmin(sm[:, 1]))
            ext = [(i, _tangent_at(sm, s, total, i, h)), ((i + n // 2) % n, None)]
            ext[1] = (ext[1][0], _tangent_at(sm, s, total, ext[1][0], h))
        nodes = [(m, extremum_position(raw, s_raw, total_raw, m, d, 2 * h), d) for m, d in ext]
    pieces: list[Piece] = []
    starts: list[int] = []
    for k, (i, p0, d0) in enumerate(nodes):
        j, p3, d3 = nodes[(k + 1) % len(nodes)]
        stop = j + (n if j <= i else 0) if len(nodes) > 1 else i + n
        cuts = (cut if d0 is None else -1.0), (cut if d3 is None else -1.0)  # only next to a corner
        pts, spts = _span_points(raw, sm, i + 1, stop, p0, cuts[0], p3, cuts[1])
        new = fit_span(pts, p0, p3, d0, d3, settings, d0 is not None, 0, spts)
        pieces += new
        starts += [i] * len(new)
    return pieces, starts


def _span_points(
    raw: np.ndarray,
    sm: np.ndarray | None,
    start: int,
    stop: int,
    p0: np.ndarray,
    cut0: float,
    p3: np.ndarray,
    cut3: float,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The boundary points start .. stop - 1 (indices wrap) farther than cut0 from node p0 and cut3 from p3
    (a negative cut keeps them all), and the same points of the smoothed boundary ``sm`` if given."""
    m = max(stop - start, 0)
    pts, spts = np.empty((m, 2)), (None if sm is None else np.empty((m, 2)))
    kept = _corner.span_points(raw, sm, len(raw), start, stop, p0, cut0, p3, cut3, pts, spts)
    return pts[:kept], (None if spts is None else spts[:kept])
