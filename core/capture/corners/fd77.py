"""FD77: Freeman & Davis corner detector (Sarfraz §11.3.3).

theta_ik is the direction of the backward k-vector (P_{i-k} -> P_i), delta_ik = theta_{i+1,k} - theta_{i-1,k}
the incremental curvature (11.4), and the k-strength S_ik = ln t1 * ln t2 * sum_{j=i..i+k} delta_jk (11.5),
where t1 and t2 count the straight steps (|delta| < Delta = arctan(1/(k-1)), (11.6)) before i and after i+k.
A point is a corner if |S_ik| > S and corners are at least k+1 points apart. Angles are in degrees: the
default S = 1500 is out of reach in radians (digest §1.4); an arm of t <= 1 step gives ln t <= 0, no corner.
"""

import numpy as np

from core.capture.corners.base import Corners, make_corners, offset_indices, separated_strongest


def straight_runs(small: np.ndarray, closed: bool) -> tuple[np.ndarray, np.ndarray]:
    """Per index j: how many consecutive True end at j (backward run) and start at j (forward run)."""
    n = len(small)
    tiled = np.tile(small, 3) if closed else small

    def run_lengths(mask):
        out = np.zeros(len(mask), dtype=int)
        count = 0
        for j, ok in enumerate(mask):
            count = count + 1 if ok else 0
            out[j] = count
        return out

    back = run_lengths(tiled)
    fwd = run_lengths(tiled[::-1])[::-1]
    if closed:
        return np.minimum(back[n : 2 * n], n), np.minimum(fwd[n : 2 * n], n)
    return back, fwd


def k_strength(points: np.ndarray, k: int, closed: bool, arm_cap: int | None = None) -> np.ndarray:
    """|S_ik| for every point (0 where the window or an arm leaves an open curve)."""
    n = len(points)
    if k < 2:
        raise ValueError(f"FD77/BT87 need a spacing k >= 2, got {k}")
    back, back_ok = offset_indices(n, [-k], closed)
    b = points - points[back[:, 0]]
    theta = np.degrees(np.arctan2(b[:, 1], b[:, 0]))
    nxt, nxt_ok = offset_indices(n, [1], closed)
    prv, prv_ok = offset_indices(n, [-1], closed)
    delta = (theta[nxt[:, 0]] - theta[prv[:, 0]] + 180.0) % 360.0 - 180.0
    ok = back_ok[:, 0] & back_ok[prv[:, 0], 0] & nxt_ok[:, 0] & prv_ok[:, 0]
    delta = np.where(ok, delta, np.inf)
    limit = np.degrees(np.arctan(1.0 / (k - 1)))
    back_run, fwd_run = straight_runs(np.abs(delta) < limit, closed)
    span, span_ok = offset_indices(n, np.arange(0, k + 1), closed)
    turn = np.where(span_ok.all(axis=1), delta[span].sum(axis=1), 0.0)
    turn = np.where(np.isfinite(turn), turn, 0.0)
    before, before_ok = offset_indices(n, [-1], closed)
    after, after_ok = offset_indices(n, [k + 1], closed)
    t1 = np.where(before_ok[:, 0], back_run[before[:, 0]], 0)
    t2 = np.where(after_ok[:, 0], fwd_run[after[:, 0]], 0)
    if arm_cap is not None:
        t1, t2 = np.minimum(t1, arm_cap), np.minimum(t2, arm_cap)
    arms = np.log(np.maximum(t1, 1)) * np.log(np.maximum(t2, 1))
    return np.abs(arms * turn)


def fd77(points: np.ndarray, closed: bool = True, k: int = 5, S: float = 1500.0) -> Corners:
    """Corners by FD77; strengths are |S_ik| (degrees x ln-arms).

    k: spacing (default 5); S: strength threshold (default 1500).
    """
    strength = k_strength(points, int(k), closed)
    corners = separated_strongest(strength, np.flatnonzero(strength > S), int(k) + 1, closed)
    return make_corners(corners, strength[corners])
