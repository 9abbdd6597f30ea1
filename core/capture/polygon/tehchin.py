"""Teh-Chin dominant points (Sarfraz §12.3.1): each point's region of support, a significance measure
evaluated over it, and non-maximum suppression in three or four passes.

Step 1: k_i is the first k at which the chord p_{i-k} p_{i+k} stops growing (12.6) or the relative
distance d_ik / l_ik of p_i to it stops growing in magnitude (12.7), (12.8). Step 2: one of three measures
at k = k_i: the k-cosine (12.10), reported as 1 + cos so that a straight run scores 0 and |S| grows with
sharpness; the k-curvature (12.11) and the 1-curvature (12.12), on chain codes unwrapped so differences
lie in (-4, 4]. Step 3: the passes of the book, in index order.
"""

import numpy as np

from core.capture.corners.base import runs, suppress_non_maxima
from core.capture.polygon.chaincode import encode

MEASURES = ("k-cosine", "k-curvature", "1-curvature")


def chord_terms(points: np.ndarray, idx: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """l_ik, the signed distance d_ik of p_i to the chord p_{i-k} p_{i+k}, and d_ik / l_ik, for i in idx."""
    n = len(points)
    a, b = points[(idx - k) % n], points[(idx + k) % n]
    chord = b - a
    length = np.hypot(chord[:, 0], chord[:, 1])
    rel = points[idx] - a
    safe = np.where(length > 0, length, 1.0)
    signed = (chord[:, 0] * rel[:, 1] - chord[:, 1] * rel[:, 0]) / safe
    return length, signed, signed / safe


def regions_of_support(points: np.ndarray) -> np.ndarray:
    """k_i of every point of a closed curve (Step 1); at most (n - 1) // 2. Grows k only for the points
    still growing, so memory stays O(n)."""
    n = len(points)
    kmax = max(1, (n - 1) // 2)
    k_i = np.full(n, kmax)
    active = np.arange(n)
    length, signed, ratio = chord_terms(points, active, 1)
    for k in range(1, kmax):
        if not len(active):
            break
        length2, signed2, ratio2 = chord_terms(points, active, k + 1)
        stop = (length >= length2) | ((signed > 0) & (ratio >= ratio2)) | ((signed < 0) & (ratio <= ratio2))
        k_i[active[stop]] = k
        go = ~stop
        active, length, signed, ratio = active[go], length2[go], signed2[go], ratio2[go]
    return k_i


def one_curvature(points: np.ndarray) -> np.ndarray:
    """f_{i+1} - f_i reduced to (-4, 4], f_i being the chain code arriving at p_i (12.12)."""
    leaving = encode(points)
    arriving = np.roll(leaving, 1)
    return (leaving - arriving + 3) % 8 - 3


def k_curvature(points: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Mean of the k codes leaving p_i minus the mean of the k codes arriving up to p_i (12.11), from prefix
    sums of the chain code unwrapped over three laps (k <= n/2)."""
    n = len(points)
    turns = one_curvature(points)
    arriving = np.roll(encode(points), 1)
    lap = arriving[0] + np.concatenate([[0], np.cumsum(turns[:-1])])  # f_0 .. f_{n-1}, unwrapped
    total = turns.sum()  # +-8 once round a simple closed curve
    f = np.concatenate([lap - total, lap, lap + total])  # f_j for j = -n .. 2n-1
    prefix = np.concatenate([[0], np.cumsum(f)])

    def window_sum(first, last):  # sum of f_j for j = first..last
        return prefix[last + n + 1] - prefix[first + n]

    i = np.arange(n)
    return (window_sum(i + 1, i + k) - window_sum(i - k + 1, i)) / k


def significance(points: np.ndarray, k: np.ndarray, measure: str) -> np.ndarray:
    """|S(p_i)| at each point's own k_i."""
    n = len(points)
    if measure == "k-cosine":
        i = np.arange(n)
        a = points[(i - k) % n] - points
        b = points[(i + k) % n] - points
        norm = np.hypot(a[:, 0], a[:, 1]) * np.hypot(b[:, 0], b[:, 1])
        return 1.0 + (a * b).sum(axis=1) / np.where(norm > 0, norm, 1.0)
    if measure == "1-curvature":
        return np.abs(one_curvature(points)).astype(float)
    return np.abs(k_curvature(points, k))


def teh_chin(points, measure: str = "k-cosine") -> np.ndarray:
    """Dominant point indices (ascending) of a closed 8-connected chain."""
    if measure not in MEASURES:
        raise ValueError(f"unknown Teh-Chin measure {measure!r}; choose from {', '.join(MEASURES)}")
    points = np.asarray(points)
    n = len(points)
    k = regions_of_support(points)
    s = significance(points, k, measure)
    alive = np.zeros(n, dtype=bool)
    alive[suppress_non_maxima(s, np.arange(n), k // 2, closed=True, ties="keep")] = True
    alive &= one_curvature(points) != 0
    for i in np.flatnonzero(alive):
        left, right = (i - 1) % n, (i + 1) % n
        if k[i] == 1 and ((alive[left] and s[i] <= s[left]) or (alive[right] and s[i] <= s[right])):
            alive[i] = False
    if measure == "1-curvature":
        for group in runs(alive, closed=True):
            if len(group) > 2 and len(group) < n:
                alive[group[1:-1]] = False
            elif len(group) == 2:
                first, second = group
                if s[first] > s[second] or (s[first] == s[second] and k[first] > k[second]):
                    alive[second] = False
                else:
                    alive[first] = False
    return np.flatnonzero(alive)


OPENCV_MODES = {"1-curvature": "CHAIN_APPROX_TC89_L1", "k-cosine": "CHAIN_APPROX_TC89_KCOS"}


def opencv_teh_chin(points, measure: str = "k-cosine") -> tuple[np.ndarray, np.ndarray]:
    """OpenCV's Teh-Chin (findContours with CHAIN_APPROX_TC89_L1 / _KCOS) on the region a closed chain
    encloses: the boundary OpenCV traces (CHAIN_APPROX_NONE, 8-connected, so a chain's redundant 4-steps
    are cut) and the indices of OpenCV's dominant points on it. For comparison with `teh_chin`."""
    import cv2

    if measure not in OPENCV_MODES:
        raise ValueError(f"OpenCV implements Teh-Chin with {' and '.join(OPENCV_MODES)} only")
    pts = np.asarray(points, dtype=int)
    pts = pts - pts.min(axis=0) + 2
    image = np.zeros((pts[:, 1].max() + 3, pts[:, 0].max() + 3), np.uint8)
    image[pts[:, 1], pts[:, 0]] = 255
    outside = image.copy()
    cv2.floodFill(outside, None, (0, 0), 128)
    region = np.where(outside == 128, 0, 255).astype(np.uint8)

    def trace(mode):
        contours, _ = cv2.findContours(region, cv2.RETR_EXTERNAL, getattr(cv2, mode))
        return max(contours, key=len)[:, 0, :]

    boundary = trace("CHAIN_APPROX_NONE")
    where = {tuple(p): i for i, p in enumerate(boundary)}
    return boundary.astype(float), np.array(sorted(where[tuple(p)] for p in trace(OPENCV_MODES[measure])))
