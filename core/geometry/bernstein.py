"""Bernstein-form arithmetic on homogeneous control points, shared by every curve kind.

A polynomial Bézier curve is stored as a rational one with unit weights: every algorithm runs on the
homogeneous points ``[w_i b_i, w_i]`` and projects at the end (Farin §14.1; digest 04 D§11.2), so one code
path serves lines, polynomial and rational curves of any degree. Arrays of curves of the same degree are
evaluated together (``ctrl`` of shape (M, n+1, 3) with a curve index per parameter), which is what makes
flattening and conversion of a whole glyph cost a handful of numpy calls.
"""

from math import comb, perm

import numpy as np

# Coordinates beyond this are refused: squares of distances must stay far from overflow.
MAX_COORDINATE = 1e12
# Weights are refused when their ratio exceeds this: the homogeneous form loses accuracy (Farin L5501).
MAX_WEIGHT_RATIO = 1e12


def homogeneous(points, weights=None) -> np.ndarray:
    """Validate control points (and positive weights) and return the (n+1, 3) homogeneous array."""
    pts = np.array(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
        raise ValueError(f"control points must have shape (n+1, 2) with n >= 1, got {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("control points must be finite (no NaN or inf)")
    if np.max(np.abs(pts)) > MAX_COORDINATE:
        raise ValueError(f"control point coordinates must be within +-{MAX_COORDINATE:g}")
    if weights is None:
        w = np.ones(len(pts))
    else:
        w = np.array(weights, dtype=float)
        if w.shape != (len(pts),):
            raise ValueError(f"need one weight per control point ({len(pts)}), got shape {w.shape}")
        if not np.all(np.isfinite(w)):
            raise ValueError("weights must be finite (no NaN or inf)")
        if np.any(w <= 0):
            raise ValueError("weights must be positive (zero or negative weights break the convex hull)")
        if w.max() / w.min() > MAX_WEIGHT_RATIO:
            raise ValueError(f"weight ratio {w.max() / w.min():.3g} exceeds {MAX_WEIGHT_RATIO:g}")
    return np.column_stack([pts * w[:, None], w])


def parameters(t) -> tuple[np.ndarray, bool]:
    """Return t as a 1-D float array (and whether it was a scalar); t must lie in [0, 1]."""
    arr = np.asarray(t, dtype=float)
    scalar = arr.ndim == 0
    arr = np.atleast_1d(arr).ravel()
    if arr.size and not (np.all(np.isfinite(arr)) and arr.min() >= 0.0 and arr.max() <= 1.0):
        raise ValueError("curve parameters must be finite and within [0, 1]")
    return arr, scalar


def basis(n: int, t: np.ndarray) -> np.ndarray:
    """Bernstein polynomials B_i^n(t) (Farin (4.1)) as an array of shape t.shape + (n+1,)."""
    mt = 1.0 - t
    if n <= 3:  # the common degrees, written out: half the numpy calls
        if n == 0:
            return np.ones(t.shape + (1,))
        if n == 1:
            return np.stack([mt, t], axis=-1)
        t2, m2 = t * t, mt * mt
        if n == 2:
            return np.stack([m2, 2 * t * mt, t2], axis=-1)
        return np.stack([m2 * mt, 3 * t * m2, 3 * t2 * mt, t2 * t], axis=-1)
    out = np.empty(t.shape + (n + 1,))
    tp, mp = [np.ones_like(t)], [np.ones_like(t)]
    for _ in range(n):
        tp.append(tp[-1] * t)
        mp.append(mp[-1] * mt)
    for i in range(n + 1):
        out[..., i] = comb(n, i) * tp[i] * mp[n - i]
    return out


def polynomial(ctrl: np.ndarray, t: np.ndarray, order: int = 0, idx: np.ndarray | None = None) -> list:
    """Values and derivatives up to ``order`` of polynomial Bézier curves (Farin (4.20)).

    Three layouts: ctrl (n+1, c) with t of any shape; ctrl (P, n+1, c) with t (P, K), one curve per row;
    ctrl (M, n+1, c) with t (N,) and idx (N,) picking the curve of each parameter.
    Returns [b, b', ..., b^(order)], each t.shape + (c,).
    """
    n = ctrl.shape[-2] - 1
    out = []
    diff = ctrl
    for r in range(order + 1):
        if r > n:
            out.append(np.zeros(t.shape + ctrl.shape[-1:]))
            continue
        b = basis(n - r, t)
        h = np.einsum("ni,nic->nc", b, diff[idx]) if idx is not None else b @ diff
        out.append(h * perm(n, r) if r else h)
        diff = diff[..., 1:, :] - diff[..., :-1, :]
    return out


def evaluate(ctrl: np.ndarray, t: np.ndarray, order: int = 0, idx: np.ndarray | None = None) -> list:
    """Points and derivatives up to ``order`` of rational Bézier curves on homogeneous control points.

    Layouts as in ``polynomial``. The projected derivatives come from the Leibniz rule on P = W x:
    x^(k) = (P^(k) - sum_j C(k,j) W^(j) x^(k-j)) / W (digest D§11.2). Returns [x, x', ...].
    """
    homog = polynomial(ctrl, t, order, idx)
    w0 = homog[0][..., 2:3]
    out = [homog[0][..., :2] / w0]
    for k in range(1, order + 1):
        acc = homog[k][..., :2].copy()
        for j in range(1, k + 1):
            acc -= comb(k, j) * homog[j][..., 2:3] * out[k - j]
        out.append(acc / w0)
    return out


def subdivide(h: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """de Casteljau subdivision (Farin §4.6 (4.30)) of homogeneous points: left and right halves."""
    n = len(h) - 1
    left = np.empty_like(h)
    right = np.empty_like(h)
    work = h.copy()
    for r in range(n + 1):
        left[r] = work[0]
        right[n - r] = work[n - r]
        work[: n - r] = (1.0 - t) * work[: n - r] + t * work[1 : n - r + 1]
    return left, right


def elevate(h: np.ndarray) -> np.ndarray:
    """Degree elevation (Farin (5.1)) of homogeneous points; the rational case is exact too (D§2.1)."""
    n = len(h) - 1
    i = np.arange(1, n + 1)[:, None] / (n + 1)
    inner = i * h[:-1] + (1.0 - i) * h[1:]
    return np.vstack([h[:1], inner, h[-1:]])


def power_matrix(n: int) -> np.ndarray:
    """Matrix taking Bernstein coefficients of degree n to power-basis coefficients (Farin (5.28))."""
    m = np.zeros((n + 1, n + 1))
    for i in range(n + 1):
        for k in range(i, n + 1):
            m[k, i] = comb(n, i) * comb(n - i, k - i) * (-1) ** (k - i)
    return m


def pieces(ctrl: np.ndarray, k: int) -> np.ndarray:
    """Homogeneous control points of the k equal-parameter pieces of each curve: (M * k, n+1, 3).

    Piece j over [a, b] has control points given by the blossom b[a^(n-i), b^i] (Farin (3.12)), i.e. de
    Casteljau with parameter a for the first n-i steps and b for the remaining i.
    """
    m, n1, _ = ctrl.shape
    n = n1 - 1
    lo = np.tile(np.arange(k) / k, m)[:, None]
    hi = np.tile(np.arange(1, k + 1) / k, m)[:, None]
    base = np.repeat(ctrl, k, axis=0)
    out = np.empty_like(base)
    for i in range(n + 1):
        work = base.copy()
        for r in range(n):
            t = lo if r < n - i else hi
            work = (1.0 - t[:, :, None]) * work[:, :-1] + t[:, :, None] * work[:, 1:]
        out[:, i] = work[:, 0]
    return out


def elevation_matrix(n: int, d: int) -> np.ndarray:
    """The (d+1, n+1) matrix raising Bézier control points from degree n to d >= n (Farin (5.1))."""
    m = np.eye(n + 1)
    for k in range(n, d):
        step = np.zeros((k + 2, k + 1))
        i = np.arange(k + 2)
        step[i[1:], i[1:] - 1] = i[1:] / (k + 1)
        step[i[:-1], i[:-1]] = 1 - i[:-1] / (k + 1)
        m = step @ m
    return m
