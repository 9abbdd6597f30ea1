"""Tridiagonal solves in O(n): scipy's banded LU, and the cyclic (closed contour) case by Sherman-Morrison.

Rows are given as three diagonals: ``lower[i]`` multiplies x_{i-1}, ``diag[i]`` x_i, ``upper[i]`` x_{i+1};
in the cyclic case ``lower[0]`` multiplies x_{n-1} and ``upper[n-1]`` multiplies x_0. The right-hand side
has one column per coordinate (and more for superposed solutions).
"""

from __future__ import annotations

import numpy as np


def _check(x: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(x)):
        raise ValueError("the spline's tangent system is singular for these shape parameters")
    return x


def solve_tridiagonal(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve the open tridiagonal system (lower[0] and upper[-1] are ignored)."""
    n = len(diag)
    if n == 1:
        return _check(rhs / diag[0])
    ab = np.empty((3, n))
    ab[0, 1:] = upper[:-1]
    ab[0, 0] = 0.0
    ab[1] = diag
    ab[2, :-1] = lower[1:]
    ab[2, -1] = 0.0
    from scipy.linalg import solve_banded  # here: importing scipy.linalg costs ~0.15 s of every command

    try:
        x = solve_banded((1, 1), ab, rhs, check_finite=False)
    except np.linalg.LinAlgError as exc:
        raise ValueError("the spline's tangent system is singular for these shape parameters") from exc
    return _check(x)


def solve_cyclic(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve the cyclic tridiagonal system: the open part plus a rank-one correction (Sherman-Morrison)."""
    n = len(diag)
    if n < 3:
        a = np.zeros((n, n))
        for i in range(n):
            a[i, i] += diag[i]
            a[i, (i - 1) % n] += lower[i]
            a[i, (i + 1) % n] += upper[i]
        try:
            return _check(np.linalg.solve(a, rhs))
        except np.linalg.LinAlgError as exc:
            raise ValueError("the spline's tangent system is singular for these shape parameters") from exc
    alpha, beta = upper[-1], lower[0]  # A[n-1, 0] and A[0, n-1]
    gamma = -diag[0]
    d = diag.copy()
    d[0] -= gamma
    d[-1] -= alpha * beta / gamma
    u = np.zeros(n)
    u[0], u[-1] = gamma, alpha
    both = solve_tridiagonal(lower, d, upper, np.column_stack([rhs, u]))
    y, z = both[:, :-1], both[:, -1]
    vy = y[0] + beta / gamma * y[-1]
    vz = z[0] + beta / gamma * z[-1]
    return _check(y - np.outer(z, vy / (1.0 + vz)))
