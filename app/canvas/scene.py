"""What the canvas derives from a glyph: one core.splines.SplineContour per contour, each segment's curve
as the cubic pieces it is drawn (and exported) with, and QPainterPaths built from them.

Dragging a node refits only the segments its contour's scheme says changed (SplineContour.update) and
re-derives only their pieces; the contour's path is re-assembled from the cached pieces. A contour the
scheme cannot build (say two nodes dragged onto each other) is drawn as straight lines and flagged, so
editing goes on and the designer sees where the problem is.
"""

from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QPainterPath

from core.geometry import Line, curves_to_cubics
from core.model import Contour, Glyph
from core.splines import SplineContour

DRAW_TOLERANCE = 0.05  # font units: how far a drawn cubic piece may stray from the exact curve
PIECE_CACHE_LIMIT = 20_000  # cubic pieces kept by curve, so undo and redo do not fit curves again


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
        self._piece_cache: dict[bytes, list] = {}
        self.rebuild()

    def matches(self, glyph: Glyph) -> bool:
        """Whether the scene was derived from exactly these contour objects (so it is up to date after a
        live edit of them)."""
        return len(self.splines) == len(glyph.contours) and all(
            getattr(sc, "contour", None) is c for sc, c in zip(self.splines, glyph.contours, strict=True)
        )

    def rebuild(self) -> None:
        """Derive everything again (after undo, a structural edit or a change made elsewhere)."""
        self.splines = [self._spline(c) for c in self.glyph.contours]
        self.pieces = [self._pieces(sc.curves) for sc in self.splines]
        self.contour_paths = [self._contour_path(ci) for ci in range(len(self.splines))]
        self._compose()

    def rebuild_contour(self, ci: int) -> None:
        """Derive one contour again (its handles or shape parameters changed)."""
        self.splines[ci] = self._spline(self.glyph.contours[ci])
        self.pieces[ci] = self._pieces(self.splines[ci].curves)
        self.contour_paths[ci] = self._contour_path(ci)
        self._compose()

    @staticmethod
    def _spline(contour: Contour):
        try:
            return SplineContour(contour)
        except ValueError as exc:
            return _Polygon(contour, str(exc))

    def problems(self) -> list[tuple[int, str]]:
        return [(ci, sc.reason) for ci, sc in enumerate(self.splines) if isinstance(sc, _Polygon)]

    def update(self, changed: dict[int, set[int]]) -> int:
        """Nodes moved during a drag: refit what their schemes say changed. Returns the segments refitted."""
        count = 0
        for ci, nodes in changed.items():
            spline = self.splines[ci]
            if isinstance(spline, _Polygon):
                self.rebuild_contour(ci)
                count += len(self.glyph.contours[ci].segments)
                continue
            try:
                refitted = spline.update(sorted(nodes))
            except ValueError as exc:
                self.splines[ci] = _Polygon(self.glyph.contours[ci], str(exc))
                refitted = list(range(len(self.glyph.contours[ci].segments)))
            curves = self.splines[ci].curves
            for si, pieces in zip(refitted, self._pieces([curves[si] for si in refitted]), strict=True):
                self.pieces[ci][si] = pieces
            count += len(refitted)
            self.contour_paths[ci] = self._contour_path(ci)
        self._compose()
        return count

    def _pieces(self, curves: list) -> list[list]:
        """Each curve's cubic pieces; curves seen before (same control points and weights) are not fitted
        again."""
        keys = [curve.homogeneous.tobytes() for curve in curves]
        missing = [i for i, key in enumerate(keys) if key not in self._piece_cache]
        if missing:
            if len(self._piece_cache) > PIECE_CACHE_LIMIT:
                self._piece_cache.clear()
            fitted = curves_to_cubics([curves[i] for i in missing], DRAW_TOLERANCE)
            for i, (cubics, _error) in zip(missing, fitted, strict=True):
                self._piece_cache[keys[i]] = cubics
        return [self._piece_cache[key] for key in keys]

    def _contour_path(self, ci: int) -> QPainterPath:
        contour = self.glyph.contours[ci]
        path = QPainterPath()
        if not contour.nodes:
            return path
        path.moveTo(contour.nodes[0].x, contour.nodes[0].y)
        for pieces in self.pieces[ci]:
            for c in pieces:
                path.cubicTo(c[1][0], c[1][1], c[2][0], c[2][1], c[3][0], c[3][1])
        if contour.closed:
            path.closeSubpath()
        return path

    def _compose(self) -> None:
        path = QPainterPath()
        path.setFillRule(Qt.FillRule.WindingFill)
        for sub in self.contour_paths:
            path.addPath(sub)
        self.path = path

    def curve(self, ci: int, si: int):
        return self.splines[ci].curves[si]

    def nearest_segment(self, x: float, y: float, reach: float) -> tuple[int, int, float, float] | None:
        """(contour, segment, t, distance) of the segment nearest to (x, y) within ``reach``."""
        best = None
        for ci, sc in enumerate(self.splines):
            for si, curve in enumerate(sc.curves):
                x0, y0, x1, y1 = curve.bounds()
                if x < x0 - reach or x > x1 + reach or y < y0 - reach or y > y1 + reach:
                    continue
                t, distance = curve.nearest((x, y))
                if distance <= reach and (best is None or distance < best[3]):
                    best = (ci, si, float(t), float(distance))
        return best
