"""Least-squares fit of one Sarfraz rational cubic between two nodes (Sarfraz (3.1)/(3.4), digest 01 §2.1).

The segment is the rational Bézier with control points F0, V, W, F1 and weights (1, v/3, w/3, 1), exactly
what core.splines draws for a ``rational_cubic`` segment with handles [V, W] and params {"v", "w"}
(v = w = 3 is the ordinary cubic). At a smooth node the handle keeps the node's tangent direction, so only
its length is solved and G1 holds; at a corner the handle point is free. With the end weights at 1 the two
inner weights are true shape freedoms (the Möbius reparameterisation that could trade them needs end
weights other than 1, digest §2.1), so a G1 rational cubic has four degrees of freedom where a G1 cubic has
two: it follows a span that a cubic covers only in two or more pieces.

The fit starts from the least-squares cubic of the same points (bezier_fit) with v = w = 3. Each round
reparameterises the points by Newton steps on (Q(t) - p) . Q'(t) = 0 (Sarfraz §13.6, for the rational
curve) and takes a Levenberg-Marquardt step on (handle lengths or points, log v, log w) that minimises the
squared distances along the curve normals (tangent-distance minimisation; outside source: Wang, Pottmann
and Liu 2006 compare it with plain point distances, which converge slowly because shape and parameters
fight). A fit is kept only if the points are within the tolerance of the curve and the curve within the
tolerance of the points.

GLIF output, font import and the editor's Trace panel try a rational fit on every span a cubic misses, each
a few rounds on tens of points, so the rounds run in C (core/capture/_rational.c), where numpy's per-call
overhead, most of the cost on arrays this small, is gone; the arithmetic there follows the numpy it
replaced (element-wise as written, numpy's pairwise sums, the BLAS kernels' fused sums), and a singular
step or an input that is not finite gives None.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.capture import _rational
from core.capture.bezier_fit import CubicFit, distances_to_polyline

# The shape parameters a fit may return: inside this range the segment stays editable (dragging tension
# from here is gradual) and far from the degenerate limits (v, w -> 0: a handle loses its pull; -> inf: the
# curve collapses onto its control polygon, Sarfraz (3.12)).
SHAPE_RANGE = (0.3, 30.0)
# A fit still farther than HOPELESS tolerances from some point after HOPELESS_ROUND rounds is abandoned.
HOPELESS, HOPELESS_ROUND = 3.0, 3


@dataclass(frozen=True, slots=True)
class RationalFit:
    control: np.ndarray  # (4, 2): F0, V, W, F1
    v: float
    w: float
    error: float  # max distance (px) of the points to the curve and of the curve to the points' polyline


def fit_rational(
    points: np.ndarray, start: CubicFit, d0, d3, rounds: int = 8, tolerance: float = 0.0
) -> RationalFit | None:
    """The rational cubic nearest the points from start.control[0] to start.control[3], or None when the
    least-squares optimum leaves the editable shape range or turns a handle backwards (a loop or a cusp,
    not a shape a font wants).

    Each round projects the points onto the curve and takes a damped Gauss-Newton step on the squared
    distances along the normals (the tangent distance of Wang, Pottmann and Liu 2006, with a small share of
    the tangential offset for stability): points are free to slide along the curve, so shape and
    parameters do not fight each other as in plain point-distance minimisation. The rounds run in
    core/capture/_rational.c; the two-way error of the result is measured here (distances_to_polyline).
    """
    pts = np.ascontiguousarray(points, float).reshape(-1, 2)
    if len(pts) < 6:
        return None
    m = int(np.clip(len(pts), 48, 128))  # segments of the polyline that measures the curve
    control, poly = np.empty((4, 2)), np.empty((m + 1, 2))
    start_control, start_t = np.ascontiguousarray(start.control, float), np.ascontiguousarray(start.t, float)
    given = pts, len(pts), start_control[0], start_control[3], d0, d3, start_control, start_t
    limits = SHAPE_RANGE, HOPELESS, HOPELESS_ROUND
    shape = _rational.fit_rational(*given, rounds, tolerance, *limits, control, poly, m)
    if shape is None:
        return None
    # both ways: a high weight pulls the curve towards its handle points, where there may be no points
    chain = np.vstack([control[0], pts, control[3]])
    error = max(distances_to_polyline(poly, pts).max(), distances_to_polyline(chain, poly).max())
    return RationalFit(control, *shape, float(error))
