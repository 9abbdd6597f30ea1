"""The rectangle (D3) families of Bajaj-Xu III §5: nets of bidegree (m, 1) interpolating (0, 1/2) and
(1, 1/2) of a rectangle of half-width eps round the edge, formulas as corrected in the seed digest
(03, §4 and §10). The piece is the graph v(u) = P0/(P0 - P1) over the edge, so it stays within eps of it.
"""

from __future__ import annotations

import numpy as np

from core.aspline.bernstein import bernstein
from core.aspline.cell import Cell, DegenerateEdge, EdgeData, rectangle_cell


def slopes(edge: EdgeData, eps: float) -> tuple[float, float, Cell]:
    """alpha = beta_1(a)/alpha_1(a), beta = beta_1(b)/alpha_1(b) of the rectangle (§5 Step 1):
    (L / 2 eps) tan(theta) of each end tangent, theta measured from the edge towards the p2 side."""
    cell = rectangle_cell(edge, eps)
    da, db = cell.decompose(edge.t0), cell.decompose(edge.t1)
    if not (da[0] > 0 and db[0] > 0):
        raise DegenerateEdge("an end tangent points backwards along the edge (Assumption 5.1)")
    return da[1] / da[0], db[1] / db[0], cell


def thm51_limit(alpha: float, beta: float) -> float:
    """b11* of (5.3) with the corrected conic term alpha (1 + 1/(2 beta)) - 1/2: the admissible
    free parameter is b11 < b11* (the piece stays in the rectangle and has no inflection)."""
    return min(np.sqrt(-alpha / beta), alpha * (1 + 1 / (2 * beta)) - 0.5)


def thm51(edge: EdgeData, b11: float, eps: float) -> tuple[np.ndarray, Cell]:
    """Thm 5.1 (L371-392): G1 on a convex edge, bidegree (2,1): b00 = 1, b01 = -1, b20 = -alpha/beta,
    b21 = -b20, b10 = 2 alpha - b11 (5.1)-(5.2), free b11 < b11*."""
    alpha, beta, cell = slopes(edge, eps)
    if not (alpha > 0 > beta):
        raise DegenerateEdge("Thm 5.1 needs a convex edge (alpha > 0 > beta)")
    if not b11 < thm51_limit(alpha, beta):
        raise ValueError(f"Thm 5.1 needs b11 < b11* = {thm51_limit(alpha, beta)}, got {b11}")
    return thm51_net(alpha, beta, b11), cell


def thm51_net(alpha: float, beta: float, b11: float) -> np.ndarray:
    """(5.1)-(5.2): the net of Thm 5.1 for slopes alpha > 0 > beta."""
    b20 = -alpha / beta
    return np.array([[1.0, -1.0], [2 * alpha - b11, b11], [b20, -b20]])


def thm52_net(alpha: float, beta: float, b20: float) -> np.ndarray:
    """(5.4)-(5.7): b00 = b30 = 1, b01 = b31 = -1, b10 = b20 + c, b11 = 2(alpha - beta)/3 - b20,
    b21 = b11 - c with c = 2(alpha + beta)/3."""
    c = 2 * (alpha + beta) / 3
    b11 = 2 * (alpha - beta) / 3 - b20
    return np.array([[1.0, -1.0], [b20 + c, b11], [b20, b11 - c], [1.0, -1.0]])


def thm52_lower(alpha: float, beta: float) -> float:
    """Lower end ``lo`` of the admissible b20 of Thm 5.2, (5.8)/(5.9) (L415-425): the D3 root bounds
    b20* (largest negative root of h) or b11* (smallest positive root of g), and the two tangent-line
    terms that keep one inflection (digest §4.2, correction 13: the family ends at lo, not b20*)."""
    poly = np.polynomial.Polynomial
    c = 2 * (alpha + beta) / 3
    x = poly([0.0, 1.0])
    h = 1 + 4 * (x + c) ** 3 + 4 * x**3 - 3 * (x + c) ** 2 * x**2 - 6 * (x + c) * x
    g = 1 - 4 * x**3 - 4 * (x - c) ** 3 - 3 * x**2 * (x - c) ** 2 - 6 * x * (x - c)
    h_roots = [r.real for r in h.roots() if abs(r.imag) < 1e-9 and r.real < 0]
    g_roots = [r.real for r in g.roots() if abs(r.imag) < 1e-9 and r.real > 0]
    if alpha <= beta:
        terms = [max(h_roots, default=-np.inf)]
        if beta > 0:  # beta = 0 here means alpha = beta = 0: a straight piece, refused by the caller
            terms.append((beta - alpha - 2 * beta**2) / (3 * beta))
        if alpha > 0:
            terms.append((alpha - beta - 2 * alpha * beta) / (3 * alpha))
        return max(terms)
    terms = [min(g_roots, default=np.inf), (beta - alpha + 2 * alpha**2) / (3 * alpha)]
    if beta > 0:
        terms.append((alpha - beta + 2 * alpha * beta) / (3 * beta))
    return 2 * (alpha - beta) / 3 - min(terms)


def thm52(edge: EdgeData, b20: float, eps: float) -> tuple[np.ndarray, Cell]:
    """Thm 5.2 (L394-438): G1 on a nonconvex edge, bidegree (3,1) with the cubic condition (5.6),
    free b20 > lo; exactly one inflection, at the common point u* = alpha/(alpha + beta)."""
    alpha, beta, cell = slopes(edge, eps)
    if not (alpha >= 0 and beta >= 0):
        raise DegenerateEdge("Thm 5.2 needs a nonconvex edge (alpha, beta >= 0)")
    if alpha + beta < 1e-12:
        raise DegenerateEdge("both tangents run along the edge: the piece is a straight line")
    if not b20 > thm52_lower(alpha, beta):
        raise ValueError(f"Thm 5.2 needs b20 > {thm52_lower(alpha, beta)}, got {b20}")
    return thm52_net(alpha, beta, b20), cell


def graph(b: np.ndarray, u) -> np.ndarray:
    """v(u) = P0 / (P0 - P1) of a bidegree (m, 1) net (§5.1 of the digest; the printed L442/L444 has
    the sign wrong)."""
    bu = bernstein(b.shape[0] - 1, u)
    p0, p1 = b[:, 0] @ bu, b[:, 1] @ bu
    return p0 / (p0 - p1)
