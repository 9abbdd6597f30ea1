"""SAMAPA: Sarfraz-Asim-Masood polygonal approximation (Sarfraz §12.4).

Preprocessing (§12.4.1): break points (BP) are the points where the chain code changes; they are the only
allowed line ends. Initial dominant points (IDP) are the 135-degree turns (|C_k - C_{k+1}| in {3, 5}),
else the 90-degree ones ({2, 6}), else the first BP. The curve is cut at the IDPs and every segment is
approximated on its own.

Step I (SegAppxC / SegAppxA): walking forward (backward) from the segment's start (end), each line is
extended BP by BP as far as its points stay within squared distance < eps of it (distance to the line
segment between the two ends: with the infinite line, 2 fewer table rows reproduce), looking ahead while
the deviation is below 2*eps. The seed's loop conditions are garbled (digest §2.9). Read literally
(`tighten=False`, the default) the outer loop keeps its first approximation; the digest's variant B
(`tighten=True`) tightens eps to the max squared error achieved and repeats while the number of points
stays the same. The literal reading reproduces more rows of Tables 12.4 and 12.6 (bench/bench_catalogue.py).

Step II (SAMAPA): the points both directions agree on split the segment, and the pieces are approximated
again; otherwise the shorter list wins, and at equal lengths one point of each consecutive pair of the
merged lists is kept, the choice minimizing the ISE (the book leaves the search open: ours is exact, a
Viterbi pass over the pairs).
"""

import numpy as np

from core.capture.corners.base import as_boundary
from core.capture.measures import line_distances, segment_distances
from core.capture.polygon.chaincode import encode

DEFAULT_EPSILON = 0.7


def break_points(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Break points of a closed chain, and its initial dominant points (§12.4.1)."""
    leaving = encode(points)
    arriving = np.roll(leaving, 1)
    change = np.abs(leaving - arriving)
    bps = np.flatnonzero(change != 0)
    for turn in ({3, 5}, {2, 6}):
        idps = np.flatnonzero(np.isin(change, list(turn)))
        if len(idps):
            return bps, idps
    return bps, bps[:1]


def max_sq_deviation(points: np.ndarray, path: np.ndarray, a: int, b: int) -> float:
    """Largest squared distance of path[a+1 .. b-1] to the segment path[a] path[b] (positions along path)."""
    if b - a < 2:
        return 0.0
    between = points[path[a + 1 : b]]
    return float((segment_distances(between, points[path[a]], points[path[b]]) ** 2).max())


def walk(points: np.ndarray, path: np.ndarray, is_bp: np.ndarray, eps: float) -> list[int]:
    """One pass of SegAppx along `path` (indices of the segment, in walking order): interior line ends."""
    last = len(path) - 1
    ends = [j for j in range(1, last + 1) if is_bp[j] or j == last]
    chosen = []
    start = 0
    while start < last:
        candidates = [j for j in ends if j > start]
        best = None
        for j in candidates:
            dev = max_sq_deviation(points, path, start, j)
            if dev < eps:
                best = j
            if dev >= 2 * eps:
                break
        best = candidates[0] if best is None else best
        if best < last:
            chosen.append(best)
        start = best
    return chosen


def polygon_max_sq(points: np.ndarray, path: np.ndarray, interior: list[int]) -> float:
    knots = [0, *interior, len(path) - 1]
    return max(max_sq_deviation(points, path, a, b) for a, b in zip(knots, knots[1:], strict=False))


def seg_appx(points: np.ndarray, path: np.ndarray, is_bp: np.ndarray, eps: float, tighten: bool) -> list[int]:
    """SegAppxC along path (SegAppxA is the same on the reversed path): interior DP positions."""
    kept = walk(points, path, is_bp, eps)
    bound = polygon_max_sq(points, path, kept)
    while tighten and bound > 0:
        again = walk(points, path, is_bp, bound)
        error = polygon_max_sq(points, path, again)
        if len(again) != len(kept) or error >= bound:
            break
        kept, bound = again, error
    return kept


def segment_ise(points: np.ndarray, path: np.ndarray, knots: list[int]) -> float:
    total = 0.0
    for a, b in zip(knots, knots[1:], strict=False):
        if b - a >= 2:
            total += float(
                (line_distances(points[path[a + 1 : b]], points[path[a]], points[path[b]]) ** 2).sum()
            )
    return total


def pick_from_pairs(points: np.ndarray, path: np.ndarray, pairs: list[tuple[int, int]]) -> list[int]:
    """One position per pair, the choice minimizing the segment's ISE (Viterbi over the pairs)."""
    last = len(path) - 1

    def edge(a, b):
        return segment_ise(points, path, [a, b])

    cost = {p: edge(0, p) for p in pairs[0]}
    back: list[dict[int, int]] = []
    for pair in pairs[1:]:
        step_cost, step_back = {}, {}
        for p in pair:
            prev = min(cost, key=lambda q, p=p: cost[q] + edge(q, p))
            step_cost[p], step_back[p] = cost[prev] + edge(prev, p), prev
        cost, back = step_cost, [*back, step_back]
    end = min(cost, key=lambda q: cost[q] + edge(q, last))
    chosen = [end]
    for step in reversed(back):
        chosen.append(step[chosen[-1]])
    return chosen[::-1]


def samapa_segment(
    points: np.ndarray, path: np.ndarray, is_bp: np.ndarray, eps: float, tighten: bool
) -> list[int]:
    """Interior DP positions of one segment, recursively (Step II)."""
    last = len(path) - 1
    forward = seg_appx(points, path, is_bp, eps, tighten)
    backward = [last - j for j in seg_appx(points, path[::-1], is_bp[::-1], eps, tighten)]
    both = sorted(set(forward) & set(backward))
    if not forward and not backward:
        return []
    if both:
        knots = [0, *both, last]
        out = list(both)
        for a, b in zip(knots, knots[1:], strict=False):
            out += [a + j for j in samapa_segment(points, path[a : b + 1], is_bp[a : b + 1], eps, tighten)]
        return sorted(out)
    if len(forward) != len(backward):
        return forward if len(forward) < len(backward) else sorted(backward)
    merged = sorted(set(forward) | set(backward))
    pairs = [(merged[2 * m], merged[2 * m + 1]) for m in range(len(merged) // 2)]
    return pick_from_pairs(points, path, pairs)


def samapa(points, epsilon: float = DEFAULT_EPSILON, tighten: bool = False) -> np.ndarray:
    """Dominant point indices (ascending) of a closed 8-connected chain; epsilon bounds squared distances."""
    if epsilon <= 0:
        raise ValueError(f"SAMAPA needs epsilon > 0, got {epsilon}")
    points = as_boundary(points)
    n = len(points)
    bps, idps = break_points(points)
    if len(bps) == 0:
        return np.zeros(0, dtype=int)
    is_bp = np.zeros(n, dtype=bool)
    is_bp[bps] = True
    dominant = set(idps.tolist())
    cuts = [*idps.tolist(), idps[0] + n]
    for a, b in zip(cuts, cuts[1:], strict=False):
        path = np.arange(a, b + 1) % n
        dominant |= {int(path[j]) for j in samapa_segment(points, path, is_bp[path], epsilon, tighten)}
    return np.array(sorted(dominant), dtype=int)
