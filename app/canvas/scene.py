"""What the canvas derives from a glyph: one core.splines.SplineContour per contour, each segment's curve,
how it is drawn, its shape-parameter knobs, and QPainterPaths built from them.

Dragging a node refits only the segments its contour's scheme says changed (SplineContour.update), and
only those segments' drawing and knobs are derived again; a contour's path is re-assembled from what is
cached per segment. Polynomial curves up to cubics are drawn exactly (lineTo, quadTo, cubicTo). Conics
and rational cubics are drawn as the cubics they export to (``to_cubics``, so the canvas shows what will
ship), except while a drag is live, when a flattened polyline within the same tolerance stands in (it is
several times cheaper) until ``refine()`` at the end of the drag. A contour the scheme cannot build (two
nodes dragged onto each other, say) is drawn as straight lines and flagged, so editing goes on and the
designer sees where the problem is.
"""

from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QPainterPath

from app.canvas.shape_handles import ShapeHandle, segment_knobs
from app.outline import append_bezier, append_polyline, drawn_exactly
from core.geometry import BernsteinCurve, Line, curves_to_cubics, flatten_curves
from core.geometry.chain import pieces_of
from core.model import Contour, Glyph
from core.splines import SplineContour

DRAW_TOLERANCE = 0.05  # font units: how far the drawing may stray from the exact curve
PIECE_CACHE_LIMIT = 20_000  # drawings kept by curve, so undo and redo do not fit curves again


class _Polygon:
    """Stand-in for a contour its scheme rejected: a line per segment, and the reason."""

    def __init__(self, contour: Contour, reason: str) -> None:
        self.contour = contour
        self.reason = reason
        nodes = contour.nodes
        self.curves = [
            Line(nodes[i].pos, nodes[(i + 1) % len(nodes)].pos) for i in range(len(contour.segments))
        ]


class GlyphScene:
    def __init__(self, glyph: Glyph) -> None:
        self.glyph = glyph
        self._drawing_cache: dict[bytes, tuple[str, object]] = {}
        self.coarse: set[tuple[int, int]] = set()  # segments drawn as polylines during a drag
        self.rebuild()

    # -- deriving ------------------------------------------------------------------------------------
    def rebuild(self) -> None:
        """Derive everything again (after undo, a structural edit or a change made elsewhere)."""
        self.splines, self.curves, self.drawings, self.knobs, self.contour_paths = [], [], [], [], []
        self.signatures: list[list] = []
        self.coarse.clear()
        for ci in range(len(self.glyph.contours)):
            self.splines.append(None)
            self.curves.append([])
            self.signatures.append([])
            self.drawings.append([])
            self.knobs.append([])
            self.contour_paths.append(QPainterPath())
            self._derive_contour(ci)
        self._compose()

    def rebuild_contour(self, ci: int, live: bool = False) -> None:
        """Derive one contour again (its handles or shape parameters changed)."""
        self._derive_contour(ci, live)
        self._compose()

    def _derive_contour(self, ci: int, live: bool = False) -> None:
        contour = self.glyph.contours[ci]
        try:
            spline = SplineContour(contour)
        except ValueError as exc:
            spline = _Polygon(contour, str(exc))
        self.splines[ci] = spline
        old, old_signatures = self.curves[ci], self.signatures[ci]
        new = list(spline.curves)
        signatures = [(s.kind, sorted(s.params.items())) for s in contour.segments]
        same = len(old) == len(new) == len(old_signatures)
        changed = [
            si
            for si, curve in enumerate(new)
            if not (same and old[si] == curve and old_signatures[si] == signatures[si])
        ]
        self.curves[ci], self.signatures[ci] = new, signatures
        if not same:
            self.drawings[ci] = [None] * len(new)
            self.knobs[ci] = [[] for _ in new]
        self._derive_segments(ci, changed, live)

    def _derive_segments(self, ci: int, segments: list[int], live: bool) -> None:
        curves = self.curves[ci]
        contour = self.glyph.contours[ci]
        for si, drawing in zip(segments, self._drawings([curves[si] for si in segments], live), strict=True):
            self.drawings[ci][si] = drawing
            if any(kind == "polyline" for kind, _data in drawing):
                self.coarse.add((ci, si))
            else:
                self.coarse.discard((ci, si))
            self.knobs[ci][si] = segment_knobs(ci, si, contour.segments[si], curves[si])
        self.contour_paths[ci] = self._contour_path(ci)

    def _drawings(self, curves: list, live: bool) -> list[list[tuple[str, object]]]:
        """How each segment's curve is drawn, piece by piece (a TrueType run is a chain of pieces):
        ("exact", curve), ("cubics", pieces) or ("polyline", points)."""
        pieces = [pieces_of(curve) for curve in curves]
        flat = [piece for group in pieces for piece in group]
        out: list = [None] * len(flat)
        keys = {}
        fit = []
        for i, piece in enumerate(flat):
            if drawn_exactly(piece):
                out[i] = ("exact", piece)
                continue
            if not isinstance(piece, BernsteinCurve):  # an implicit A-spline piece converts itself
                drawn = piece.flatten(DRAW_TOLERANCE) if live else piece.to_cubics(DRAW_TOLERANCE)[0]
                out[i] = ("polyline", drawn) if live else ("cubics", drawn)
                continue
            key = piece.homogeneous.tobytes()
            keys[i] = key
            if key in self._drawing_cache:
                out[i] = self._drawing_cache[key]
            else:
                fit.append(i)
        if fit and live:
            for i, points in zip(fit, flatten_curves([flat[i] for i in fit], DRAW_TOLERANCE), strict=True):
                out[i] = ("polyline", points)
        elif fit:
            if len(self._drawing_cache) > PIECE_CACHE_LIMIT:
                self._drawing_cache.clear()
            fitted = curves_to_cubics([flat[i] for i in fit], DRAW_TOLERANCE)
            for i, (cubics, _error) in zip(fit, fitted, strict=True):
                out[i] = self._drawing_cache[keys[i]] = ("cubics", cubics)
        grouped, k = [], 0
        for group in pieces:
            grouped.append(out[k : k + len(group)])
            k += len(group)
        return grouped

    def update(self, changed: dict[int, set[int]]) -> int:
        """Nodes moved during a drag: refit what their schemes say changed. Returns the segments refitted."""
        count = 0
        for ci, nodes in changed.items():
            spline = self.splines[ci]
            if isinstance(spline, _Polygon):
                self._derive_contour(ci, live=True)
                count += len(self.glyph.contours[ci].segments)
                continue
            try:
                refitted = spline.update(sorted(nodes))
            except ValueError as exc:
                self.splines[ci] = spline = _Polygon(self.glyph.contours[ci], str(exc))
                refitted = list(range(len(self.glyph.contours[ci].segments)))
            curves = spline.curves
            for si in refitted:
                self.curves[ci][si] = curves[si]
            self._derive_segments(ci, refitted, live=True)
            count += len(refitted)
        self._compose()
        return count

    def refine(self) -> None:
        """Replace the polylines drawn during a drag by the exported cubics."""
        by_contour: dict[int, list[int]] = {}
        for ci, si in self.coarse:
            by_contour.setdefault(ci, []).append(si)
        for ci, segments in by_contour.items():
            self._derive_segments(ci, segments, live=False)
        if by_contour:
            self._compose()

    def matches(self, glyph: Glyph) -> bool:
        """Whether the scene was derived from exactly these contour objects (so it is up to date after a
        live edit of them)."""
        return len(self.splines) == len(glyph.contours) and all(
            sc.contour is c for sc, c in zip(self.splines, glyph.contours, strict=True)
        )

    def problems(self) -> list[tuple[int, str]]:
        return [(ci, sc.reason) for ci, sc in enumerate(self.splines) if isinstance(sc, _Polygon)]

    # -- paths ---------------------------------------------------------------------------------------
    def _contour_path(self, ci: int) -> QPainterPath:
        contour = self.glyph.contours[ci]
        path = QPainterPath()
        if not contour.nodes:
            return path
        path.moveTo(contour.nodes[0].x, contour.nodes[0].y)
        for kind, data in (item for drawing in self.drawings[ci] for item in drawing):
            if kind == "polyline":
                append_polyline(path, data)
            elif kind == "exact":
                append_bezier(path, data.points)
            else:
                for cubic in data:
                    append_bezier(path, cubic)
        if contour.closed:
            path.closeSubpath()
        return path

    def _compose(self) -> None:
        path = QPainterPath()
        path.setFillRule(Qt.FillRule.WindingFill)
        for sub in self.contour_paths:
            path.addPath(sub)
        self.path = path

    # -- queries -------------------------------------------------------------------------------------
    def curve(self, ci: int, si: int):
        return self.curves[ci][si]

    def shape_handles(self) -> list[ShapeHandle]:
        return [knob for contour in self.knobs for segment in contour for knob in segment]

    def nearest_segment(self, x: float, y: float, reach: float) -> tuple[int, int, float, float] | None:
        """(contour, segment, t, distance) of the segment nearest to (x, y) within ``reach``."""
        best = None
        for ci, curves in enumerate(self.curves):
            for si, curve in enumerate(curves):
                x0, y0, x1, y1 = curve.bounds()
                if x < x0 - reach or x > x1 + reach or y < y0 - reach or y > y1 + reach:
                    continue
                t, distance = curve.nearest((x, y))
                if distance <= reach and (best is None or distance < best[3]):
                    best = (ci, si, float(t), float(distance))
        return best
