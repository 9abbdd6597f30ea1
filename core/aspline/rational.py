"""Exact rational Bezier form of the A-spline pieces with min(m, n) = 1 (digest 03 §5.2, derived from
the explicit forms L221-225, L255-259, L440-444 with the sign of L442/L444 corrected).

For n = 1 the piece is v(u) = P0(u) / W(u) with W = P0 - P1, i.e. the homogeneous curve
(u W, P0, W) in the cell; for m = 1 it is u(v) = C0(v) / W(v) with W = C0 - C1. Lifting to one degree
higher gives the control points and weights; a top coefficient that vanishes (Thm 5.2's cubic
condition (5.6)) lowers the degree again exactly.
"""

from __future__ import annotations

import numpy as np

from core.aspline.cell import Cell


def _elevate(c: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of the same polynomial one degree higher."""
    k = len(c) - 1
    out = np.zeros(k + 2)
    for j in range(k + 2):
        a = j / (k + 1)
        out[j] = (a * c[j - 1] if j >= 1 else 0.0) + ((1 - a) * c[j] if j <= k else 0.0)
    return out


def _times_t(c: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of t * p(t), one degree higher."""
    k = len(c) - 1
    out = np.zeros(k + 2)
    out[1:] = c * np.arange(1, k + 2) / (k + 1)
    return out


def _reduce(c: np.ndarray) -> np.ndarray | None:
    """Exact degree reduction, or None when the top monomial coefficient is not zero."""
    k = len(c) - 1
    out = np.zeros(k)
    out[0] = c[0]
    for i in range(1, k):
        out[i] = (k * c[i] - i * out[i - 1]) / (k - i)
    if np.allclose(_elevate(out), c, rtol=0.0, atol=1e-13 * np.abs(c).max()):
        out[-1] = c[-1]
        return out
    return None


def rational_form(b: np.ndarray, cell: Cell) -> tuple[np.ndarray, np.ndarray]:
    """Control points (K, 2) in xy and weights (K,) of the piece G = 0 of a bidegree (m, 1) or (1, n)
    net, with the end weights normalised to 1 (a Moebius reparametrisation)."""
    m, n = b.shape[0] - 1, b.shape[1] - 1
    if n == 1:
        w = b[:, 0] - b[:, 1]
        hom = [_times_t(w), _elevate(b[:, 0]), _elevate(w)]
    elif m == 1:
        w = b[0, :] - b[1, :]
        hom = [_elevate(b[0, :]), _times_t(w), _elevate(w)]
    else:
        raise ValueError(f"no rational Bezier form for bidegree ({m}, {n}): needs min(m, n) = 1")
    while len(hom[0]) > 3:
        lower = [_reduce(c) for c in hom]
        if any(c is None for c in lower):
            break
        hom = lower
    u, v, weight = hom
    if weight[0] < 0 and weight[-1] < 0:
        u, v, weight = -u, -v, -weight
    if not (weight[0] > 0 and weight[-1] > 0):
        raise ValueError("end weights of the rational form are not positive: not a regular piece")
    k = len(weight) - 1
    rho = (weight[0] / weight[-1]) ** (1.0 / k)
    scale = rho ** np.arange(k + 1) / weight[0]
    uu, vv, weight = u * scale, v * scale, weight * scale
    return cell.to_xy(uu / weight, vv / weight), weight
