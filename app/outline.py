"""Glyph outlines as QPainterPaths for the font grid, previews and components, cached per glyph.

Each contour's curves come from the spline engine (core.splines.build_contour). Lines, quadratics and
cubics are drawn exactly; conics and rational cubics as polylines within ``TOLERANCE`` font units
(core.geometry's flatten, batched), which at overview sizes is far below a pixel and much cheaper than
fitting export cubics. Components resolve through the font, so a composite shows its base glyphs. A
glyph's path is dropped when it changes, and so are the paths of composites, which may use it.
"""

from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QPainterPath, QTransform

from app.document import FontDocument
from core.geometry import BernsteinCurve, flatten_curves
from core.geometry.chain import pieces_of
from core.model import Font
from core.splines import build_contour

TOLERANCE = 0.1  # font units
MAX_COMPONENT_DEPTH = 8


def append_polyline(path: QPainterPath, points) -> None:
    """Continue ``path`` through the points after the first (where the path already is)."""
    for x, y in points[1:]:
        path.lineTo(x, y)


def append_bezier(path: QPainterPath, c) -> None:
    """Continue ``path`` along a polynomial Bézier of degree 1 to 3 given by its control points."""
    if len(c) == 2:
        path.lineTo(c[1][0], c[1][1])
    elif len(c) == 3:
        path.quadTo(c[1][0], c[1][1], c[2][0], c[2][1])
    else:
        path.cubicTo(c[1][0], c[1][1], c[2][0], c[2][1], c[3][0], c[3][1])


def drawn_exactly(curve) -> bool:
    """A line, quadratic or cubic Bézier: QPainterPath draws it as it is."""
    return isinstance(curve, BernsteinCurve) and curve.is_polynomial and curve.degree <= 3


def curves_path(path: QPainterPath, curves: list, closed: bool) -> None:
    """Append one contour's curves to ``path``."""
    curves = [piece for curve in curves for piece in pieces_of(curve)]  # TrueType runs: their pieces
    if not curves:
        return
    rational = [i for i, c in enumerate(curves) if isinstance(c, BernsteinCurve) and not drawn_exactly(c)]
    polylines = dict(zip(rational, flatten_curves([curves[i] for i in rational], TOLERANCE), strict=True))
    # an implicit A-spline piece (Bajaj-Xu (2,2) families) is no Bernstein curve: it flattens itself
    polylines |= {i: c.flatten(TOLERANCE) for i, c in enumerate(curves) if not isinstance(c, BernsteinCurve)}
    start = curves[0].start
    path.moveTo(float(start[0]), float(start[1]))
    for i, curve in enumerate(curves):
        if i in polylines:
            append_polyline(path, polylines[i])
        else:
            append_bezier(path, curve.points)
    if closed:
        path.closeSubpath()


def glyph_path(font: Font, name: str, depth: int = 0) -> QPainterPath:
    """The filled outline of a glyph, components included (missing or cyclic bases are skipped; a contour
    the spline engine rejects is left out)."""
    glyph = font.glyphs[name]
    path = QPainterPath()
    path.setFillRule(Qt.FillRule.WindingFill)
    for contour in glyph.contours:
        try:
            curves = build_contour(contour)
        except ValueError:
            continue
        curves_path(path, curves, contour.closed)
    if depth < MAX_COMPONENT_DEPTH:
        for component in glyph.components:
            if component.base in font.glyphs and component.base != name:
                a, b, c, d, e, f = component.transform
                path.addPath(QTransform(a, b, c, d, e, f).map(glyph_path(font, component.base, depth + 1)))
    return path


class OutlineCache:
    def __init__(self, doc: FontDocument) -> None:
        self.doc = doc
        self.paths: dict[str, QPainterPath] = {}
        doc.glyphChanged.connect(self.invalidate)
        doc.glyphListChanged.connect(self.paths.clear)

    def invalidate(self, name: str) -> None:
        self.paths.pop(name, None)
        for other, glyph in self.doc.font.glyphs.items():
            if glyph.components:
                self.paths.pop(other, None)

    def path(self, name: str) -> QPainterPath:
        path = self.paths.get(name)
        if path is None:
            path = self.paths[name] = glyph_path(self.doc.font, name)
        return path
