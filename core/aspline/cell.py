"""Cells and edge data of A-spline pieces (Bajaj-Xu III, §3 (3.1)-(3.2), §4 Step 1, §5 Step 1).

A cell is a parallelogram given by p1, p2, p3 (p4 = p2 + p3 - p1) with the affine map (3.1)
``p(u, v) = p1 + (p3 - p1) u + (p2 - p1) v`` onto the unit square. Parallelogram (D4) pieces run
from p1 = (0, 0) to p4 = (1, 1) along the diagonal; rectangle (D3) pieces run from (0, 1/2) to
(1, 1/2). Everything is affine invariant, so the orientation of p1, p2, p4, p3 does not matter.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


class DegenerateEdge(ValueError):
    """The end data of an edge violate a family's assumptions (the message says which)."""


def cross(a, b) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def unit(a) -> np.ndarray:
    a = np.asarray(a, float)
    n = float(np.hypot(a[0], a[1]))
    if not n > 0:
        raise DegenerateEdge("zero-length tangent or edge")
    return a / n


def normal(t) -> np.ndarray:
    """t turned a quarter turn counter-clockwise."""
    return np.array([-t[1], t[0]], float)


@dataclass(frozen=True)
class EdgeData:
    """One chain edge with its end data: points, unit tangents (direction of travel) and, for G2,
    signed curvatures (positive = turning counter-clockwise). The curvature vector is k * normal(t)."""

    p0: np.ndarray
    t0: np.ndarray
    p1: np.ndarray
    t1: np.ndarray
    k0: float = 0.0
    k1: float = 0.0

    @staticmethod
    def make(p0, t0, p1, t1, k0: float = 0.0, k1: float = 0.0) -> EdgeData:
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        if not np.hypot(*(p1 - p0)) > 0:
            raise DegenerateEdge("edge of zero length")
        return EdgeData(p0, unit(t0), p1, unit(t1), float(k0), float(k1))

    @property
    def chord(self) -> np.ndarray:
        return self.p1 - self.p0

    def convex(self) -> bool:
        """Digest §2.5 (L158-160): the end tangents lie on opposite sides of the edge."""
        e = self.chord
        return cross(e, self.t0) * cross(e, self.t1) < 0

    def side(self) -> float:
        """+1 or -1: the side of the edge the start tangent points to (the end tangent if the start
        tangent runs along the edge). 0 when both run along it: the edge is straight."""
        e = unit(self.chord)
        for t in (self.t0, self.t1):
            c = cross(e, t)
            if abs(c) > 1e-12:
                return float(np.sign(c))
        return 0.0


@dataclass(frozen=True)
class Cell:
    """Parallelogram p1, p2, p3 (p4 = p2 + p3 - p1) with the local map (3.1)."""

    p1: np.ndarray
    p2: np.ndarray
    p3: np.ndarray

    @property
    def p4(self) -> np.ndarray:
        return self.p2 + self.p3 - self.p1

    @cached_property
    def A(self) -> np.ndarray:
        """Columns p3 - p1 and p2 - p1: xy = p1 + A (u, v)."""
        return np.column_stack([self.p3 - self.p1, self.p2 - self.p1])

    @cached_property
    def M(self) -> np.ndarray:
        """Inverse of A: (u, v) = M (xy - p1), and (3.2) (alpha, beta) = M r (DegenerateEdge if flat)."""
        a = self.A
        if not abs(np.linalg.det(a)) > 1e-12 * np.linalg.norm(a[:, 0]) * np.linalg.norm(a[:, 1]):
            raise DegenerateEdge("the cell is flat: its sides are parallel")
        return np.linalg.inv(a)

    def corners(self) -> np.ndarray:
        """p1, p3, p4, p2 in order round the cell, shape (4, 2)."""
        return np.array([self.p1, self.p3, self.p4, self.p2])

    def to_xy(self, u, v) -> np.ndarray:
        """Points (..., 2) of the cell parameters u, v."""
        u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
        return self.p1 + u[..., None] * (self.p3 - self.p1) + v[..., None] * (self.p2 - self.p1)

    def to_uv(self, p) -> np.ndarray:
        """Cell parameters (..., 2) of xy points (..., 2)."""
        return (np.asarray(p, float) - self.p1) @ self.M.T

    def decompose(self, r) -> np.ndarray:
        """(3.2): (alpha, beta) with r = alpha (p3 - p1) + beta (p2 - p1)."""
        return self.M @ np.asarray(r, float)


def tangent_intersection(edge: EdgeData) -> np.ndarray:
    """The apex p2' where the end tangent lines meet, ahead of the start and behind the end
    (Assumption 4.1, L178); DegenerateEdge when the lines are parallel or meet elsewhere."""
    a = np.column_stack([edge.t0, -edge.t1])
    if abs(np.linalg.det(a)) < 1e-12:
        raise DegenerateEdge("end tangents are parallel: no tangent triangle (Assumption 4.1)")
    s, tau = np.linalg.solve(a, edge.chord)
    if not (s > 0 and tau < 0):
        raise DegenerateEdge("end tangents do not meet ahead of the start (Assumption 4.1)")
    return edge.p0 + s * edge.t0


def triangle_cell(edge: EdgeData) -> Cell:
    """The basic convex cell (§4 Step 1): p2 = tangent apex, p3 = p1 + p4 - p2 (Thms 4.1, 4.3)."""
    apex = tangent_intersection(edge)
    return Cell(edge.p0, apex, edge.p0 + edge.p1 - apex)


def skew_cell(edge: EdgeData, height: float) -> Cell:
    """A cell for a nonconvex edge (§4 Step 1, L176; the choice is free, this default is the digest's
    §3.0): p2 - p1 runs along the end tangent at the larger angle from the edge, so alpha_1 = 0 at
    that end (Thm 4.4 needs it), and p2, p3 lie ``height`` from the edge line on either side."""
    if not height > 0:
        raise ValueError(f"cell height must be positive, got {height}")
    e = unit(edge.chord)
    a0 = abs(np.arctan2(cross(e, edge.t0), e @ edge.t0))
    a1 = abs(np.arctan2(cross(e, edge.t1), e @ edge.t1))
    d = edge.t0 if a0 >= a1 else edge.t1
    sin = abs(cross(e, d))
    if sin < 1e-9:
        raise DegenerateEdge("both tangents run along the edge: the piece is a straight line")
    p2 = edge.p0 + d * (height / sin)
    return Cell(edge.p0, p2, edge.p0 + edge.p1 - p2)


def rectangle_cell(edge: EdgeData, eps: float) -> Cell:
    """Rectangle of half-width eps round the edge (§5 Step 1, Fig. 5.1), its p2 side on the side the
    tangents point to: v0 = (p1+p2)/2 and v1 = (p3+p4)/2 are the edge's ends."""
    if not eps > 0:
        raise ValueError(f"rectangle half-width must be positive, got {eps}")
    side = edge.side() or 1.0
    n = side * normal(unit(edge.chord))
    return Cell(edge.p0 - eps * n, edge.p0 + eps * n, edge.p1 - eps * n)
