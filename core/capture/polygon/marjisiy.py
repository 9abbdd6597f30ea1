"""Marji-Siy dominant points (Sarfraz §12.3.2): regions of support by an objective function, and nodes
(the support-arm ends) made dominant strongest first.

The right arm of p_j grows from k = j + 2 while F = L_jk - E_jk does not decrease (12.15), L the chord
length and E the sum of squared distances of the points between to the chord; the left arm likewise
backward. A node's strength is how many arms end at it. Nodes are visited strongest first (the book gives
no order; digest §2.6): a node on uncovered ground becomes dominant and covers its own region of support,
and where that cover overlaps earlier cover, the strongest node of the overlap becomes a candidate split
point; a node on covered ground, and every candidate at the end of each visit, becomes dominant if it lies
more than 0.95 from the line joining its neighbouring dominant points. Rule (e) (neighbouring support ends
both marked: the stronger wins, both on a tie) is applied to adjacent dominant points at the end.
"""

import numpy as np

from core.capture.corners.base import as_boundary
from core.capture.measures import line_distances

SPLIT_DISTANCE = 0.95


def arm(points: np.ndarray, j: int, direction: int) -> int:
    """Offset (>= 1) of the end of p_j's support arm in the given direction (+1 right, -1 left)."""
    n = len(points)
    f_old = 0.0
    for k in range(2, n // 2 + 1):
        end = points[(j + direction * k) % n]
        between = points[(j + direction * np.arange(1, k)) % n]
        f_new = np.hypot(*(end - points[j])) - float((line_distances(between, points[j], end) ** 2).sum())
        if f_new < f_old:
            return k - 1
        f_old = f_new
    return n // 2


def supports(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Left and right arm lengths of every point of a closed curve."""
    n = len(points)
    return (
        np.array([arm(points, j, -1) for j in range(n)]),
        np.array([arm(points, j, +1) for j in range(n)]),
    )


def distance_to_neighbours(points: np.ndarray, i: int, dominant: set[int]) -> float:
    """Distance of p_i to the line through the dominant points on either side of it (inf if < 2 of them)."""
    others = sorted(dominant - {i})
    n = len(points)
    if len(others) < 2:
        return np.inf
    after = min(others, key=lambda d: (d - i) % n)
    before = min(others, key=lambda d: (i - d) % n)
    return float(line_distances(points[i], points[before], points[after]))


def marji_siy(points) -> np.ndarray:
    """Dominant point indices (ascending) of a closed curve."""
    points = as_boundary(points)
    n = len(points)
    left, right = supports(points)
    strength = np.zeros(n, dtype=int)
    np.add.at(strength, (np.arange(n) - left) % n, 1)
    np.add.at(strength, (np.arange(n) + right) % n, 1)
    covered = np.zeros(n, dtype=bool)
    dominant: set[int] = set()
    candidates: set[int] = set()
    for node in sorted(np.flatnonzero(strength), key=lambda i: (-strength[i], i)):
        node = int(node)
        region = (node + np.arange(-left[node], right[node] + 1)) % n
        if not covered[node]:
            dominant.add(node)
            overlap = region[covered[region]]
            if len(overlap):
                best = overlap[strength[overlap] == strength[overlap].max()]
                candidates |= {int(c) for c in best} - dominant
            covered[region] = True
        elif distance_to_neighbours(points, node, dominant) > SPLIT_DISTANCE:
            dominant.add(node)
            covered[region] = True
        for c in sorted(candidates):
            if distance_to_neighbours(points, c, dominant) > SPLIT_DISTANCE:
                dominant.add(c)
        candidates -= dominant
    for i in sorted(dominant):
        j = (i + 1) % n
        if j in dominant and i in dominant and strength[i] != strength[j]:
            dominant.discard(j if strength[i] > strength[j] else i)
    return np.array(sorted(dominant), dtype=int)
