"""The six A-spline families of Bajaj-Xu III as one table: which theorem, which cell, which free
parameter with its admissible open interval and a default (digest 03 §0 and §12).

| family | theorem | join | cell                   | edge      | free parameter | cell size |
|--------|---------|------|------------------------|-----------|----------------|-----------|
| 4.1    | 4.1     | G1   | stretched tangent cell | convex    | lam in (1, oo) | -         |
| 4.2    | 4.2     | G1   | skew parallelogram     | nonconvex | b02 < 0        | height    |
| 4.3    | 4.3     | G2   | tangent cell           | convex    | b20 in R       | -         |
| 4.4    | 4.4     | G2   | skew parallelogram     | nonconvex | b20 > 0        | height    |
| 5.1    | 5.1     | G1   | rectangle              | convex    | b11 < b11*     | eps       |
| 5.2    | 5.2     | G1   | rectangle              | nonconvex | b20 > lo       | eps       |

A convex piece has no inflection, a nonconvex piece exactly one, and every piece stays in its cell.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from core.aspline import parallelogram, rectangle
from core.aspline.bernstein import evaluate
from core.aspline.cell import Cell, EdgeData


class Family(StrEnum):
    """A family by the number of its theorem."""

    G1_CONVEX_D4 = "4.1"
    G1_NONCONVEX_D4 = "4.2"
    G2_CONVEX_D4 = "4.3"
    G2_NONCONVEX_D4 = "4.4"
    G1_CONVEX_D3 = "5.1"
    G1_NONCONVEX_D3 = "5.2"

    @property
    def convex(self) -> bool:
        return self in (Family.G1_CONVEX_D4, Family.G2_CONVEX_D4, Family.G1_CONVEX_D3)

    @property
    def continuity(self) -> int:
        return 2 if self in (Family.G2_CONVEX_D4, Family.G2_NONCONVEX_D4) else 1

    @property
    def rectangle(self) -> bool:
        return self in (Family.G1_CONVEX_D3, Family.G1_NONCONVEX_D3)

    @property
    def parameter(self) -> str:
        """Name of the free parameter."""
        return {"4.1": "lam", "4.2": "b02", "5.1": "b11"}.get(self.value, "b20")

    @property
    def size(self) -> str | None:
        """Name of the cell-size parameter: rectangle half-width, skew cell height, or none."""
        if self.rectangle:
            return "eps"
        return "height" if self in (Family.G1_NONCONVEX_D4, Family.G2_NONCONVEX_D4) else None

    @property
    def inflections(self) -> int:
        """Inflections the family promises (0 convex, 1 nonconvex)."""
        return 0 if self.convex else 1

    def sibling(self, convex: bool) -> Family:
        """The family with the same join and cell for an edge of the given class."""
        if convex == self.convex:
            return self
        pairs = {"4.1": "4.2", "4.2": "4.1", "4.3": "4.4", "4.4": "4.3", "5.1": "5.2", "5.2": "5.1"}
        return Family(pairs[self.value])


@dataclass(frozen=True)
class Piece:
    """One A-spline piece: G(u, v) = sum b_ij B_i(u) B_j(v) = 0 in ``cell``, from ``start`` to ``end``
    (cell parameters (0,0)-(1,1) for D4, (0,1/2)-(1,1/2) for D3). ``triangle``: only u <= v counts
    (Thm 4.3 with b20 <= 0)."""

    family: Family
    value: float
    b: np.ndarray
    cell: Cell
    edge: EdgeData

    @property
    def triangle(self) -> bool:
        return self.family is Family.G2_CONVEX_D4 and self.value <= 0

    @property
    def uv_ends(self) -> tuple[tuple[float, float], tuple[float, float]]:
        return ((0.0, 0.5), (1.0, 0.5)) if self.family.rectangle else ((0.0, 0.0), (1.0, 1.0))

    def implicit(self, p) -> np.ndarray:
        """G at xy points (..., 2): zero on the piece."""
        uv = self.cell.to_uv(p)
        return evaluate(self.b, uv[..., 0], uv[..., 1])


def interval(family: Family, edge: EdgeData, size: float | None = None) -> tuple[float, float]:
    """Admissible open interval of the free parameter for this edge (and cell size)."""
    if family is Family.G1_CONVEX_D4:
        return 1.0, np.inf
    if family is Family.G1_NONCONVEX_D4:
        return -np.inf, 0.0
    if family is Family.G2_CONVEX_D4:
        return -np.inf, np.inf
    if family is Family.G2_NONCONVEX_D4:
        return 0.0, np.inf
    alpha, beta, _ = rectangle.slopes(edge, size)
    if family is Family.G1_CONVEX_D3:
        return -np.inf, rectangle.thm51_limit(alpha, beta)
    return rectangle.thm52_lower(alpha, beta), np.inf


def default_value(family: Family, edge: EdgeData, size: float | None = None) -> float:
    """Starting values that behave well (digest §12): lam = 2, b02 = -1, b20 = 1 (4.3: the exact
    circle on circular data), b11 = b11* - 1/2, b20 = lo + 1/2."""
    if family is Family.G1_CONVEX_D3:
        return interval(family, edge, size)[1] - 0.5
    if family is Family.G1_NONCONVEX_D3:
        return interval(family, edge, size)[0] + 0.5
    return {"4.1": 2.0, "4.2": -1.0}.get(family.value, 1.0)


def build(family: Family, edge: EdgeData, value: float, size: float | None = None) -> Piece:
    """The piece of ``family`` over ``edge`` with free parameter ``value``; ValueError when the value
    is outside the interval, DegenerateEdge when the edge breaks the family's assumptions."""
    if family is Family.G1_CONVEX_D4:
        b, cell = parallelogram.thm41(edge, value)
    elif family is Family.G1_NONCONVEX_D4:
        b, cell = parallelogram.thm42(edge, value, size)
    elif family is Family.G2_CONVEX_D4:
        b, cell = parallelogram.thm43(edge, value)
    elif family is Family.G2_NONCONVEX_D4:
        b, cell = parallelogram.thm44(edge, value, size)
    elif family is Family.G1_CONVEX_D3:
        b, cell = rectangle.thm51(edge, value, size)
    else:
        b, cell = rectangle.thm52(edge, value, size)
    return Piece(family, float(value), b, cell, edge)
