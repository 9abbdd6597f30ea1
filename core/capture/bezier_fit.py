"""Least-squares cubic fitting with Newton reparameterisation (Sarfraz §13.5-13.6, the digest's §3.5-3.7).

The end points are given. Each end tangent is either a fixed unit direction (a smooth node: only the handle
length is solved, which keeps G1 with the neighbour, Schneider's variant of the scheme) or free (a corner: the
handle point itself is solved, Sarfraz's 2 x 2 system). After each solve every parameter t_i is refined by one
Newton step on (Q(t) - p) . Q'(t) = 0 and the curve is solved again, for a capped number of rounds.

The fitter is the pipeline's inner loop (tens of points per fit, a few rounds each, fifteen or more fits per
glyph), so the rounds run in C (core/capture/_bezier.c), where numpy's per-call overhead, most of the cost on
arrays this small, is gone. A round there: the power sums sum t_i^k (k <= 6) and moments sum t_i^k p_i give
the normal equations through the Gram matrix of the Bernstein basis functions b1, b2 (a constant combination
of the power sums); a 2 x 2 solve by Cramer's rule gives the handles (the minimum-norm solution where the
system is singular); the power form of Q, Q' and Q'' gives the residuals and the Newton step. Coordinates are
taken relative to the start point, which keeps the power form's cancellations small.
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np

from core.capture import _bezier


class CubicFit(NamedTuple):
    control: np.ndarray  # (4, 2)
    error: float  # max distance (px) of the points to the curve
    worst: int  # index of the point farthest from the curve
    t: np.ndarray  # parameters of the points


def bernstein(t: np.ndarray) -> np.ndarray:
    s = 1.0 - t
    return np.column_stack([s**3, 3 * s * s * t, 3 * s * t * t, t**3])


@lru_cache(maxsize=64)
def _dense_basis(m: int) -> np.ndarray:
    """Cubic Bernstein basis at m + 1 even parameters (the distance polyline), computed once per m."""
    return bernstein(np.linspace(0.0, 1.0, m + 1))


def _polyline_segments(points: int) -> int:
    return int(np.clip(points // 2, 24, 64))


def distances_to_curve(control: np.ndarray, points: np.ndarray, m: int | None = None) -> np.ndarray:
    """Distance of each point to the curve (to a dense polyline of it, m segments: by default from the
    number of points)."""
    m = _polyline_segments(len(points)) if m is None else m
    return distances_to_polyline(_dense_basis(m) @ control, points)


def distances_to_polyline(poly: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance of each point to an open polyline (m, 2)."""
    poly = np.ascontiguousarray(poly, float)
    points = np.ascontiguousarray(points, float)
    out = np.empty(len(points))
    _bezier.polyline_distances(poly, len(poly), points, len(points), out)
    return out


AXIS_FLOOR = 0.5  # offsets at more than 60 degrees to a point's axis count as if at 60


def fit_cubic(
    points, p0, p3, d0=None, d3=None, rounds: int = 4, tolerance: float = 0.0, axes=None
) -> CubicFit:
    """Fit one cubic from p0 to p3 to the points (p0 and p3 need not be among them).

    With ``axes`` (a unit vector per point: the axis along which that point is uncertain, e.g. the pixel
    pair a boundary crossing lies between) errors are offsets along those axes (floored at AXIS_FLOOR).

    Rounds of solve and Newton step run until the fit is within ``tolerance``, or more than 4 tolerances
    off (hopeless: the caller splits, refining the parameters would not rescue it), or ``rounds`` are done.
    The distance at each point's own parameter bounds the true distance from above: cheap, and enough to
    accept; the true distance (to a dense polyline of the curve, as distances_to_curve) is measured once,
    for the best round, when that bound is too high but within 2.5 tolerances.
    """
    pts = np.ascontiguousarray(points, float).reshape(-1, 2)
    n = len(pts)
    control, t = np.empty((4, 2)), np.empty(n)
    if axes is not None:
        axes = np.ascontiguousarray(axes, float)
    error, worst = _bezier.fit_cubic(pts, n, p0, p3, d0, d3, rounds, tolerance, axes, AXIS_FLOOR, control, t)
    return CubicFit(control, error, worst, t)
