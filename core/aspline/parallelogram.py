"""The parallelogram (D4) families of Bajaj-Xu III §4: bidegree nets interpolating p1 = (0,0) and
p4 = (1,1) of the cell, with the formulas as corrected in the seed digest (03, §3 and §10).

Each function returns ``(net, cell)``. Tangents are unit vectors in the direction of travel; G2
curvature vectors are ``k * normal(t)`` (unit-speed, L120).
"""

from __future__ import annotations

import numpy as np

from core.aspline import bernstein
from core.aspline.cell import (
    Cell,
    DegenerateEdge,
    EdgeData,
    normal,
    skew_cell,
    tangent_intersection,
    triangle_cell,
)


def thm41(edge: EdgeData, lam: float) -> tuple[np.ndarray, Cell]:
    """Thm 4.1 (L186-225): G1 on a convex edge, bidegree (1,1). The basic cell p1, p2', p3' is
    stretched by lam > 1 along its p2'-p3' diagonal (4.2); b01 = (1 - lam)/lam (4.1)."""
    if not lam > 1:
        raise ValueError(f"Thm 4.1 needs lam > 1, got {lam}")
    apex = tangent_intersection(edge)
    opposite = edge.p0 + edge.p1 - apex
    cell = Cell(edge.p0, lam * apex + (1 - lam) * opposite, (1 - lam) * apex + lam * opposite)
    return np.array([[0.0, (1 - lam) / lam], [1.0, 0.0]]), cell


def cone(cell: Cell, edge: EdgeData) -> tuple[np.ndarray, np.ndarray]:
    """(alpha_1, beta_1) of both end tangents; Thms 4.2 and 4.4 need beta >= alpha >= 0 at both ends
    (the tangents inside the cell's cone on the p2 side). delta, gamma = alpha/beta at each end."""
    da, db = cell.decompose(edge.t0), cell.decompose(edge.t1)
    tol = 1e-12
    for d in (da, db):
        if not (d[1] >= d[0] - tol and d[0] >= -tol and d[1] > tol):
            raise DegenerateEdge("an end tangent leaves the cell's cone (Thm 4.2/4.4 cell assumption)")
    return np.maximum(da, 0.0), np.maximum(db, 0.0)


def thm42(edge: EdgeData, b02: float, height: float) -> tuple[np.ndarray, Cell]:
    """Thm 4.2 (L227-259): G1 on a nonconvex edge, bidegree (1,2), free b02 < 0 (4.5)-(4.6)."""
    if not b02 < 0:
        raise ValueError(f"Thm 4.2 needs b02 < 0, got {b02}")
    cell = skew_cell(edge, height)
    da, db = cone(cell, edge)
    delta, gamma = da[0] / da[1], db[0] / db[1]
    return np.array([[0.0, -0.5 * delta, b02], [1.0, -0.5 * gamma * b02, 0.0]]), cell


def _curvature_uv(cell: Cell, t: np.ndarray, k: float) -> np.ndarray:
    """(alpha_2, beta_2) of the unit-speed second derivative k * normal(t)."""
    return cell.decompose(k * normal(t))


def thm43(edge: EdgeData, b20: float) -> tuple[np.ndarray, Cell]:
    """Thm 4.3 (L265-305): G2 on a convex edge, bidegree (2,2) in the basic cell, free b20 (4.8)-(4.10),
    with the corrected corner gradient (A.7) that gives (4.9). For b20 <= 0 only the part in the
    triangle p1 p2 p4 (u <= v) is the piece."""
    cell = triangle_cell(edge)
    beta1_a, alpha1_b = cell.decompose(edge.t0)[1], cell.decompose(edge.t1)[0]
    alpha2_a = _curvature_uv(cell, edge.t0, edge.k0)[0]
    beta2_b = _curvature_uv(cell, edge.t1, edge.k1)[1]
    if not (alpha2_a > 0 and beta2_b < 0):
        raise DegenerateEdge("Thm 4.3 needs both end curvatures to bend towards the chord")
    b10 = beta1_a**2 / alpha2_a
    b21 = -(alpha1_b**2) / beta2_b
    b11 = (2 * b10 + 2 * b21 + 1 - b20) / 4
    return np.array([[0.0, 0.0, -1.0], [b10, b11, 0.0], [b20, b21, 0.0]]), cell


def thm44_basis(edge: EdgeData, height: float) -> tuple[np.ndarray, np.ndarray, Cell]:
    """Thm 4.4 (L307-326): G2 on a nonconvex edge, bidegree (2,2). Returns the nets G(.;b02=1,b20=0)
    and G(.;0,1); the piece for free b20 > 0 is ``b20 * G01 - G10`` (linear structure, L324).

    b01 = -delta b10, b21 = -gamma b12 (4.15) and 4 b11 = 2(b12 + b01 + b10 + b21) - (b02 + b20)
    (4.16); b10, b12 solve the two G2 conditions (3.6) at the ends directly (the digest's advice: the
    printed (4.17)/(4.18) hold only when alpha_1(a) alpha_1(b) = 0)."""
    cell = skew_cell(edge, height)
    da, db = cone(cell, edge)
    delta, gamma = da[0] / da[1], db[0] / db[1]
    ca = _curvature_uv(cell, edge.t0, edge.k0)
    cb = _curvature_uv(cell, edge.t1, edge.k1)
    if not (ca[0] - delta * ca[1] > 0 and gamma * cb[1] - cb[0] > 0):
        raise DegenerateEdge("Thm 4.4 needs end curvatures that fit an S (D_a > 0, D_b > 0, L607)")

    def net(b02: float, b20: float, b10: float, b12: float) -> np.ndarray:
        b01, b21 = -delta * b10, -gamma * b12
        b11 = (2 * (b12 + b01 + b10 + b21) - (b02 + b20)) / 4
        return np.array([[0.0, b01, b02], [b10, b11, b12], [b20, b21, 0.0]])

    def g2_residuals(b: np.ndarray) -> np.ndarray:
        out = []
        for (u, v), d1, d2 in (((0.0, 0.0), da, ca), ((1.0, 1.0), db, cb)):
            out.append(d2 @ bernstein.gradient(b, u, v) + d1 @ bernstein.hessian(b, u, v) @ d1)
        return np.array(out)

    def solve(b02: float, b20: float) -> np.ndarray:
        r0 = g2_residuals(net(b02, b20, 0.0, 0.0))
        jac = np.column_stack(
            [g2_residuals(net(b02, b20, 1.0, 0.0)) - r0, g2_residuals(net(b02, b20, 0.0, 1.0)) - r0]
        )
        b10, b12 = np.linalg.solve(jac, -r0)
        return net(b02, b20, b10, b12)

    return solve(1.0, 0.0), solve(0.0, 1.0), cell


def thm44(edge: EdgeData, b20: float, height: float) -> tuple[np.ndarray, Cell]:
    """Thm 4.4 piece with b02 = -1 and free b20 > 0."""
    if not b20 > 0:
        raise ValueError(f"Thm 4.4 needs b20 > 0, got {b20}")
    g10, g01, cell = thm44_basis(edge, height)
    return b20 * g01 - g10, cell
