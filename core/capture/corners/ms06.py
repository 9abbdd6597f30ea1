"""MS06: Masood & Sarfraz sliding-rectangles corner detector (Sarfraz §11.6).

Three rectangles share their centre C_i and lie along the local slope (the line between the means of
C_{i-k..i} and C_{i..i+k}, k = 4, (11.13)): R1 = 2L x 2W, R2 = L x 2W, R3 = L x W (full length along the
slope x full width across it). For each point the neighbours C_{i-L}..C_{i+L} (C_i included) inside each
rectangle are counted. G = {C_i : nR1 = nR2} (11.14) keeps the points where the curve leaves R1 through its
sides before reaching the ends of R2: the broad view that rejects straight runs and noise bumps. Each run
of consecutive G points holds at most one corner: the point of least nR3, if that is below eta (the text,
L5663; the pseudo-code's nR1 is a typo, digest erratum 6). Borders are inclusive.
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, offset_indices, runs


def local_slopes(points: np.ndarray, k: int, closed: bool) -> np.ndarray:
    """Unit direction of the line from mean(C_{i-k..i}) to mean(C_{i..i+k}) (11.13); zero where undefined."""
    n = len(points)
    back_idx, back_ok = offset_indices(n, np.arange(-k, 1), closed)
    fwd_idx, fwd_ok = offset_indices(n, np.arange(0, k + 1), closed)

    def means(idx, ok):
        w = ok[..., None].astype(float)
        return (points[idx] * w).sum(axis=1) / w.sum(axis=1)

    d = means(fwd_idx, fwd_ok) - means(back_idx, back_ok)
    length = np.hypot(d[:, 0], d[:, 1])
    return np.where(length[:, None] > 0, d / np.where(length > 0, length, 1.0)[:, None], 0.0)


def rectangle_counts(
    points: np.ndarray, L: float, W: float, k: int, closed: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """nR1, nR2, nR3 for every point, and whether its slope is defined."""
    n = len(points)
    reach = int(np.floor(L))
    if closed:
        reach = min(reach, (n - 1) // 2)
    idx, ok = offset_indices(n, np.arange(-reach, reach + 1), closed)
    u = local_slopes(points, k, closed)
    rel = points[idx] - points[:, None, :]
    along = np.abs(rel[..., 0] * u[:, None, 0] + rel[..., 1] * u[:, None, 1])
    across = np.abs(-rel[..., 0] * u[:, None, 1] + rel[..., 1] * u[:, None, 0])
    r1 = ok & (along <= L) & (across <= W)
    r2 = ok & (along <= L / 2) & (across <= W)
    r3 = ok & (along <= L / 2) & (across <= W / 2)
    defined = np.any(u != 0, axis=1)
    return r1.sum(axis=1), r2.sum(axis=1), r3.sum(axis=1), defined


def ms06(
    points: np.ndarray,
    closed: bool = True,
    L: float = 16,
    W: float | None = None,
    eta: float | None = None,
    k: int = 4,
) -> Corners:
    """Corners of a boundary by MS06; strengths are 1 - nR3/eta (1 = the sharpest possible).

    L: rectangle size and neighbourhood in points (default 16); W: width (default L/8); eta: the nR3
    threshold (default 3L/4); k: points on each side for the local slope (default 4). The book tunes
    only L and derives W and eta from it.
    """
    if L <= 0 or k < 1:
        raise ValueError(f"MS06 needs L > 0 and k >= 1, got L={L}, k={k}")
    width = L / 8 if W is None else W
    threshold = 3 * L / 4 if eta is None else eta
    n1, n2, n3, defined = rectangle_counts(points, L, width, k, closed)
    in_g = (n1 == n2) & defined
    indices, strengths = [], []
    for group in runs(in_g, closed):
        below = group[n3[group] < threshold]
        if len(below) == 0:
            continue
        least = below[n3[below] == n3[below].min()]
        corner = least[len(least) // 2]
        indices.append(corner)
        strengths.append(1.0 - n3[corner] / threshold)
    return make_corners(indices, strengths)
