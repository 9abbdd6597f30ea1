"""Design schemes: a contour's nodes, node types and shape parameters -> curves of core.geometry.

Rational cubic Hermite segments with two shape parameters (Sarfraz (3.1)/(3.4)), the C1 local scheme with
nine tangent estimators and the C2 global scheme (Sarfraz (3.27), corrected (5.8)), conic segments (circle by
tangent, radius or centre, ellipse, conic by weight or through a point, Sarfraz (5.15)-(5.25)) and lines, with
corner / smooth (G1) / g2 nodes honoured by all of them. Parameter names: ``core.splines.parameters``.
"""

from core.splines.contour import SplineContour, build_contour
from core.splines.tangents import END_CONDITIONS, TANGENT_METHODS

__all__ = ["END_CONDITIONS", "TANGENT_METHODS", "SplineContour", "build_contour"]
