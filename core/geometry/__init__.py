"""Curve primitives behind one protocol: Line, Bezier (any degree), RationalBezier (any degree, conics),
and CurveChain (joined curves, e.g. a TrueType quadratic spline from ``quadratic_spline``).

Every kind offers point/derivative/curvature (vectorised), split, bounds, extrema, nearest, flatten and
to_cubics/to_quadratics with a measured geometric error. Batched versions for many curves at once:
``flatten_curves``, ``flatten_contour(s)``, ``curves_to_cubics``, ``curves_to_quadratics``.
"""

from core.geometry.chain import CurveChain, quadratic_spline
from core.geometry.convert import curves_to_cubics, curves_to_quadratics
from core.geometry.curves import BernsteinCurve, Bezier, Curve, Line, RationalBezier
from core.geometry.flatten import flatten_contour, flatten_contours, flatten_curves
from core.geometry.measure import arc_length, hausdorff

__all__ = [
    "BernsteinCurve",
    "Bezier",
    "Curve",
    "CurveChain",
    "Line",
    "RationalBezier",
    "arc_length",
    "curves_to_cubics",
    "curves_to_quadratics",
    "flatten_contour",
    "flatten_contours",
    "flatten_curves",
    "hausdorff",
    "quadratic_spline",
]
