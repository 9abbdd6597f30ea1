"""CS99: Chetverikov & Szabo (IPAN99) inscribed-triangle corner detector (Sarfraz §11.4).

Pass 1 tries triangles (P-, P, P+) with P+ a forward and P- a backward neighbour, each at a distance in
[d_min, d_max] from P (11.7), (11.8), the two arms chosen independently (IPAN99's "variable triangle");
a triangle is admissible if its opening angle alpha <= alpha_max (11.9), and P keeps its smallest
admissible alpha. Pass 2 drops a candidate that has a sharper valid neighbour, a candidate within d_max.
Neighbours are looked for along the curve (up to the arm reach), so the far side of a thin stroke never
suppresses a corner. d_max = 9 is IPAN99's default: the book never states one (digest erratum 11).
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, offset_indices, unique_order

CHUNK = 4_000_000  # triangles tried at once: long boundaries are done in row blocks


def opening_angles(points: np.ndarray, d_min: float, d_max: float, closed: bool) -> tuple[np.ndarray, int]:
    """Smallest admissible opening angle (degrees) per point, inf where no triangle fits; and the reach
    in points that was searched on each side."""
    n = len(points)
    step = np.median(np.hypot(*np.diff(points, axis=0).T)) if n > 1 else 1.0
    reach = int(np.ceil(1.5 * d_max / max(step, 1e-9))) + 1
    reach = min(reach, (n - 1) // 2) if closed else min(reach, n - 1)
    offsets = np.arange(1, reach + 1)
    alpha = np.full(n, np.inf)
    block = max(1, CHUNK // max(1, reach * reach))
    for first in range(0, n, block):
        rows = np.arange(first, min(n, first + block))
        fwd, fwd_ok = offset_indices(n, offsets, closed, rows)
        back, back_ok = offset_indices(n, -offsets, closed, rows)
        a_vec = points[fwd] - points[rows, None, :]
        b_vec = points[back] - points[rows, None, :]
        a = np.hypot(a_vec[..., 0], a_vec[..., 1])
        b = np.hypot(b_vec[..., 0], b_vec[..., 1])
        a_ok = fwd_ok & (a >= d_min) & (a <= d_max)
        b_ok = back_ok & (b >= d_min) & (b <= d_max)
        dot = np.einsum("ipc,iqc->ipq", a_vec, b_vec)
        with np.errstate(invalid="ignore", divide="ignore"):
            cos = dot / (a[:, :, None] * b[:, None, :])
        angle = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
        angle = np.where(a_ok[:, :, None] & b_ok[:, None, :], angle, np.inf)
        alpha[rows] = angle.reshape(len(rows), -1).min(axis=1)
    return alpha, reach


def cs99(
    points: np.ndarray, closed: bool = True, d_min: float = 7.0, d_max: float = 9.0, alpha_max: float = 150.0
) -> Corners:
    """Corners by CS99; strengths are 180 - alpha in degrees (larger = sharper).

    d_min, d_max: the arm length window (defaults 7 and 9); alpha_max: the widest opening angle accepted
    as a corner, in degrees (default 150).
    """
    if not 0 < d_min <= d_max:
        raise ValueError(f"CS99 needs 0 < d_min <= d_max, got d_min={d_min}, d_max={d_max}")
    alpha, reach = opening_angles(points, d_min, d_max, closed)
    candidate = alpha <= alpha_max
    n = len(points)
    sharpness = np.where(candidate, 180.0 - alpha, -np.inf)
    rank = np.where(candidate, unique_order(sharpness), -1)
    near, near_ok = offset_indices(
        n, np.concatenate([-np.arange(1, reach + 1), np.arange(1, reach + 1)]), closed
    )
    dist = np.hypot(*(points[near] - points[:, None, :]).transpose(2, 0, 1))
    valid = near_ok & (dist <= d_max) & candidate[near]
    sharper = (valid & (rank[near] > rank[:, None])).any(axis=1)
    corners = np.flatnonzero(candidate & ~sharper)
    return make_corners(corners, sharpness[corners])
