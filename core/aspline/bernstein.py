"""Tensor-product Bernstein-Bezier polynomials G(u, v) on the unit square (Bajaj-Xu III, §3, L99).

A coefficient net ``b`` of shape (m+1, n+1) stands for
``G(u, v) = sum_ij b[i, j] B_i^m(u) B_j^n(v)``. Everything here is vectorised over arrays of u, v.
"""

from __future__ import annotations

from math import comb

import numpy as np


def bernstein(n: int, x) -> np.ndarray:
    """Bernstein basis values B_i^n(x), shape (n+1,) + shape(x)."""
    x = np.asarray(x, float)[None]
    i = np.arange(n + 1).reshape((-1,) + (1,) * (x.ndim - 1))
    return np.array([comb(n, k) for k in range(n + 1)]).reshape(i.shape) * x**i * (1 - x) ** (n - i)


def evaluate(b: np.ndarray, u, v) -> np.ndarray:
    """G(u, v) for the net b, broadcast over u and v."""
    b = np.asarray(b, float)
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    return np.einsum("ij,i...,j...->...", b, bernstein(b.shape[0] - 1, u), bernstein(b.shape[1] - 1, v))


def diff_u(b: np.ndarray) -> np.ndarray:
    """Net of dG/du (bidegree (m-1, n)): coefficients m (b[i+1, j] - b[i, j])."""
    m = b.shape[0] - 1
    return m * (b[1:] - b[:-1]) if m > 0 else np.zeros((1, b.shape[1]))


def diff_v(b: np.ndarray) -> np.ndarray:
    """Net of dG/dv (bidegree (m, n-1)): coefficients n (b[i, j+1] - b[i, j])."""
    n = b.shape[1] - 1
    return n * (b[:, 1:] - b[:, :-1]) if n > 0 else np.zeros((b.shape[0], 1))


def gradient(b: np.ndarray, u, v) -> np.ndarray:
    """(G_u, G_v), shape (2,) + broadcast shape."""
    return np.array([evaluate(diff_u(b), u, v), evaluate(diff_v(b), u, v)])


def hessian(b: np.ndarray, u, v) -> np.ndarray:
    """[[G_uu, G_uv], [G_uv, G_vv]], shape (2, 2) + broadcast shape."""
    huu = evaluate(diff_u(diff_u(b)), u, v)
    hvv = evaluate(diff_v(diff_v(b)), u, v)
    huv = evaluate(diff_u(diff_v(b)), u, v)
    return np.array([[huu, huv], [huv, hvv]])


def halve(c: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """De Casteljau split of a net at 1/2 along one axis: the nets of the two halves."""
    c = np.moveaxis(np.asarray(c, float), axis, 0)
    left, right = [c[0]], [c[-1]]
    cur = c
    for _ in range(c.shape[0] - 1):
        cur = 0.5 * (cur[:-1] + cur[1:])
        left.append(cur[0])
        right.append(cur[-1])
    return np.moveaxis(np.array(left), 0, axis), np.moveaxis(np.array(right[::-1]), 0, axis)
