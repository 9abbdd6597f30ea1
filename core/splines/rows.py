"""Tangents of one rational cubic run as a tridiagonal system with mixed rows, solved block by block.

Each node of a run has one row: *known* (an estimated or clamped tangent: the identity row), or an equation
coupling it to its neighbours: the C2 consistency row Sarfraz (3.27) (corrected: Delta for nabla)

    h_i D_{i-1} + [h_i(w_{i-1} - 1) + h_{i-1}(v_i - 1)] D_i + h_{i-1} D_{i+1}
        = h_i v_{i-1} Delta_{i-1} + h_{i-1} w_i Delta_i,

with v = w = gamma + 1 this is the corrected (5.8), or the natural end rows from corrected (3.26):
(v_0 - 1) D_0 + D_1 = w_0 Delta_0 and D_{m-1} + (w_{m-1} - 1) D_m = v_{m-1} Delta_{m-1}. Consecutive equation
rows form blocks; each block is solved with its known neighbours moved to the right-hand side, so that a known
row's tangent is exactly its value and a block far from an edit is not touched. A closed run with no known
row is the cyclic system (Sherman-Morrison).
"""

from __future__ import annotations

import numpy as np

from core.splines.banded import solve_cyclic, solve_tridiagonal


class Rows:
    """The tridiagonal rows of a run of N nodes (N = segments + 1 open, = segments closed)."""

    def __init__(self, n: int, columns: int, cyclic: bool) -> None:
        self.lower = np.zeros(n)
        self.diag = np.ones(n)
        self.upper = np.zeros(n)
        self.rhs = np.zeros((n, columns))
        self.known = np.ones(n, dtype=bool)
        self.cyclic = cyclic

    def consistency(self, idx: np.ndarray, f: np.ndarray, h: np.ndarray, v: np.ndarray, w: np.ndarray):
        """Make rows ``idx`` the C2 rows (3.27); segment j joins node j to node j+1 (mod N if cyclic)."""
        if len(idx) == 0:
            return
        m = len(h)
        prev = (idx - 1) % m
        cur = idx % m
        delta = (f[1:] - f[:-1]) / h[:, None]
        self.lower[idx] = h[cur]
        self.upper[idx] = h[prev]
        self.diag[idx] = h[cur] * (w[prev] - 1.0) + h[prev] * (v[cur] - 1.0)
        left = (h[cur] * v[prev])[:, None] * delta[prev]
        self.rhs[idx, :2] = left + (h[prev] * w[cur])[:, None] * delta[cur]
        self.rhs[idx, 2:] = 0.0
        self.known[idx] = False

    def natural_start(self, f: np.ndarray, h: np.ndarray, v: np.ndarray, w: np.ndarray) -> None:
        self.lower[0], self.diag[0], self.upper[0] = 0.0, v[0] - 1.0, 1.0
        self.rhs[0, :2] = w[0] * (f[1] - f[0]) / h[0]
        self.rhs[0, 2:] = 0.0
        self.known[0] = False

    def natural_end(self, f: np.ndarray, h: np.ndarray, v: np.ndarray, w: np.ndarray) -> None:
        self.lower[-1], self.diag[-1], self.upper[-1] = 1.0, w[-1] - 1.0, 0.0
        self.rhs[-1, :2] = v[-1] * (f[-1] - f[-2]) / h[-1]
        self.rhs[-1, 2:] = 0.0
        self.known[-1] = False

    def solve(self) -> np.ndarray:
        n = len(self.diag)
        x = self.rhs.copy()
        unknown = ~self.known
        if not unknown.any():
            return x
        if self.cyclic and unknown.all():
            return solve_cyclic(self.lower, self.diag, self.upper, self.rhs)
        shift = int(np.argmax(self.known)) if self.cyclic else 0
        order = (np.arange(n) + shift) % n
        flags = unknown[order]
        # blocks of consecutive unknown rows in (rotated) order
        edges = np.flatnonzero(np.diff(np.concatenate([[0], flags.astype(np.int8), [0]])))
        for a, b in zip(edges[::2], edges[1::2], strict=True):
            rows = order[a:b]
            rhs = self.rhs[rows].copy()
            first, last = rows[0], rows[-1]
            if a > 0 or self.cyclic:
                rhs[0] -= self.lower[first] * x[order[a - 1]]
            if b < n or self.cyclic:
                rhs[-1] -= self.upper[last] * x[order[b % n]]
            x[rows] = solve_tridiagonal(self.lower[rows], self.diag[rows], self.upper[rows], rhs)
        return x
