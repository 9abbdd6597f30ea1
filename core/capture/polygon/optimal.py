"""Optimal polygons by dynamic programming (Sarfraz §12.6): the reference the heuristics are judged by.

Least error for a given number of vertices (the book calls it min-#; standard usage says min-epsilon,
digest §2.3): E(n, m) = min_j E(j, m-1) + e(s_j, s_n) (12.26), e the ISE of the points an edge spans.
Perez and Vidal write the same recurrence over segments, g[n, m] = min_i g[i, m-1] + error(i, n)
(§12.6.2); the tables here are theirs, g indexed by segments and `father` kept for the backtrack.
Fewest vertices for a bound (min-#, the book's min-epsilon): every point within sqrt(epsilon) of its
edge's line, ties broken by the least ISE. Closed curves try every start point (§12.6.1). Edge errors
come from prefix sums of x, y, x^2, y^2, xy, so one edge costs O(1) (digest note) and a closed curve
O(M N^3) in all.
"""

import numpy as np

from core.capture.corners.base import as_boundary


def unrolled(points: np.ndarray, closed: bool) -> np.ndarray:
    """The points, followed on a closed curve by a second lap and the first point again (2N + 1)."""
    return np.vstack([points, points, points[:1]]) if closed else points


def edge_ise(path: np.ndarray) -> np.ndarray:
    """cost[a, b] = sum of squared distances of path[a+1 .. b-1] to the line path[a] path[b], for a < b
    (inf elsewhere)."""
    m = len(path)
    x, y = path[:, 0], path[:, 1]
    prefix = [np.concatenate([[0.0], np.cumsum(v)]) for v in (np.ones(m), x, y, x * x, y * y, x * y)]
    a, b = np.triu_indices(m, k=1)
    cnt, sx, sy, sxx, syy, sxy = (p[b] - p[a + 1] for p in prefix)
    xa, ya = x[a], y[a]
    dx, dy = x[b] - xa, y[b] - ya
    uu = sxx - 2 * xa * sx + cnt * xa * xa
    vv = syy - 2 * ya * sy + cnt * ya * ya
    uv = sxy - xa * sy - ya * sx + cnt * xa * ya
    chord = dx * dx + dy * dy
    with np.errstate(invalid="ignore", divide="ignore"):
        value = np.where(chord > 0, (dy * dy * uu - 2 * dx * dy * uv + dx * dx * vv) / chord, uu + vv)
    cost = np.full((m, m), np.inf)
    cost[a, b] = np.maximum(value, 0.0)
    return cost


def edge_max_sq(path: np.ndarray) -> np.ndarray:
    """dev[a, b] = largest squared distance of path[a+1 .. b-1] to the line path[a] path[b] (a < b)."""
    m = len(path)
    dev = np.full((m, m), np.inf)
    j = np.arange(m)
    for a in range(m - 1):
        chord = path[a + 1 :] - path[a]  # to every b > a
        rel = path - path[a]  # every j
        cross = chord[:, None, 0] * rel[None, :, 1] - chord[:, None, 1] * rel[None, :, 0]
        length = (chord**2).sum(axis=1)
        sq = np.where(
            length[:, None] > 0, cross**2 / np.where(length > 0, length, 1.0)[:, None], (rel**2).sum(1)
        )
        between = (j[None, :] > a) & (j[None, :] < np.arange(a + 1, m)[:, None])
        dev[a, a + 1 :] = np.where(between, sq, 0.0).max(axis=1)
    return dev


def perez_vidal(cost: np.ndarray, first: int, last: int, segments: int) -> tuple[np.ndarray, np.ndarray]:
    """Perez-Vidal's tables over positions first..last: g[n, m], the least error reaching position
    first + n with m segments, and father[n, m], where that last segment starts."""
    span = last - first + 1
    g = np.full((span, segments + 1), np.inf)
    father = np.zeros((span, segments + 1), dtype=int)
    g[0, 0] = 0.0
    block = cost[first : last + 1, first : last + 1]
    for m in range(1, segments + 1):
        totals = g[:, m - 1][:, None] + block
        father[:, m] = np.argmin(totals, axis=0)
        g[:, m] = totals[father[:, m], np.arange(span)]
    return g, father


def backtrack(father: np.ndarray, first: int, segments: int) -> list[int]:
    """The vertices (positions) of the path that ends at the last position with `segments` segments."""
    vertices = [len(father) - 1]
    for m in range(segments, 0, -1):
        vertices.append(int(father[vertices[-1], m]))
    return [first + v for v in reversed(vertices)]


MAX_POINTS = 1000  # the edge tables are (2N+1)^2 and every start is tried: a reference, not a tool for huge N


def check_points(points) -> np.ndarray:
    points = as_boundary(points)
    if not 3 <= len(points) <= MAX_POINTS:
        raise ValueError(f"the optimal programme takes 3 to {MAX_POINTS} points, got {len(points)}")
    return points


def optimal_polygon(points, vertices: int, closed: bool = True) -> tuple[np.ndarray, float]:
    """The polygon of `vertices` boundary points with the least ISE, and that ISE (§12.6.1).

    An open curve's polygon starts at its first point and ends at its last.
    """
    points = check_points(points)
    n = len(points)
    if not (3 if closed else 2) <= vertices <= n:
        raise ValueError(f"cannot place {vertices} vertices on a boundary of {n} points")
    segments = vertices if closed else vertices - 1
    best, start, father = min(
        ((float(g[-1, segments]), s, f) for s, g, f in each_start(points, segments, closed)),
        key=lambda item: item[:2],
    )
    return np.array(sorted({v % n for v in backtrack(father, start, segments)})), best


def optimal_ise_curve(points, max_vertices: int, closed: bool = True) -> np.ndarray:
    """curve[m] = the least ISE of any polygon of m boundary points, for m up to max_vertices (inf below
    the smallest polygon): every count from one pass of the tables."""
    points = check_points(points)
    segments = max_vertices if closed else max_vertices - 1
    if not 1 <= segments <= len(points):
        raise ValueError(f"cannot place {max_vertices} vertices on a boundary of {len(points)} points")
    best = np.min([g[-1] for _, g, _ in each_start(points, segments, closed)], axis=0)
    curve = np.full(max_vertices + 1, np.inf)
    if closed:
        curve[3:] = best[3:]
    else:
        curve[2:] = best[1:]
    return curve


def each_start(points: np.ndarray, segments: int, closed: bool):
    """(start, g, father) of Perez-Vidal's tables for every start point (only the first if open)."""
    n = len(points)
    cost = edge_ise(unrolled(points, closed))
    for start in range(n) if closed else [0]:
        g, father = perez_vidal(cost, start, start + n if closed else n - 1, segments)
        yield start, g, father


def fewest_vertices(points, epsilon: float, closed: bool = True) -> np.ndarray:
    """The fewest boundary points whose polygon keeps every point within squared distance epsilon of its
    edge's line; of those, the one with the least ISE."""
    points = check_points(points)
    if epsilon < 0:
        raise ValueError(f"epsilon must be >= 0, got {epsilon}")
    n = len(points)
    path = unrolled(points, closed)
    cost = edge_ise(path)
    cost[edge_max_sq(path) > epsilon] = np.inf
    fewest = 3 if closed else 1
    best: tuple[int, float, list[int]] = (n if closed else n - 1, np.inf, [])
    for start in range(n) if closed else [0]:
        g, father = perez_vidal(cost, start, start + n if closed else n - 1, best[0])
        reachable = np.flatnonzero(np.isfinite(g[-1, fewest:]))
        if len(reachable):
            segments = fewest + int(reachable[0])
            if (segments, g[-1, segments]) < best[:2]:
                best = (segments, float(g[-1, segments]), backtrack(father, start, segments))
    return np.array(sorted({v % n for v in best[2]}))
