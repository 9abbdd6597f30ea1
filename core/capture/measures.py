"""Error measures of a polygonal approximation (Sarfraz §12.2.3, §12.5) and the distances under them.

With e_i the squared perpendicular distance of boundary point i to the polygon edge that spans it:
ISE = sum e_i (12.1); the tables' "Max Error" is the plain distance sqrt(max e_i) (the book defines it on
e_i, but every printed row is a plain distance, digest §2.2); CR = N / DP; FOM = CR / ISE (Sarkar).
"""

from dataclasses import dataclass

import numpy as np


def line_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Perpendicular distances of points to the infinite line through a and b (to a itself if a == b).

    This is Sarfraz (11.11) written with the cross product, which needs no vertical-line case.
    """
    points = np.asarray(points, dtype=float)
    chord = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    rel = points - a
    length = np.hypot(*chord)
    if length == 0.0:
        return np.hypot(rel[..., 0], rel[..., 1])
    return np.abs(chord[0] * rel[..., 1] - chord[1] * rel[..., 0]) / length


def segment_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances of points to the line segment a-b (to the nearer end beyond either end)."""
    points = np.asarray(points, dtype=float)
    a = np.asarray(a, dtype=float)
    chord = np.asarray(b, dtype=float) - a
    sq = float(chord @ chord)
    t = np.clip((points - a) @ chord / sq, 0.0, 1.0) if sq > 0 else np.zeros(len(points))
    gap = points - (a + t[:, None] * chord)
    return np.hypot(gap[:, 0], gap[:, 1])


@dataclass(frozen=True)
class ApproximationError:
    """The figures of Sarfraz Tables 12.1-12.6 for one polygon on one boundary."""

    dominant_points: int
    compression_ratio: float
    max_error: float
    ise: float
    fom: float


def squared_deviations(points: np.ndarray, vertices, closed: bool = True) -> np.ndarray:
    """e_i for every boundary point: its squared distance to the line of the polygon edge that spans it.

    Vertices are indices into the boundary; they are sorted here. An open boundary's polygon must start at
    its first point and end at its last; points outside [first vertex, last vertex] count as errors of
    the end edges' lines.
    """
    points = np.asarray(points, dtype=float)
    n = len(points)
    v = np.unique(np.asarray(vertices, dtype=int))
    if len(v) == 0 or v[0] < 0 or v[-1] >= n:
        raise ValueError("polygon vertices must be indices into the boundary")
    e = np.zeros(n)
    if len(v) == 1:
        return e
    ends = np.append(v[1:], v[0] + n) if closed else v[1:]
    for start, end in zip(v[: len(ends)], ends, strict=True):
        span = np.arange(start + 1, end) % n
        e[span] = line_distances(points[span], points[start], points[end % n]) ** 2
    if not closed:
        e[: v[0]] = line_distances(points[: v[0]], points[v[0]], points[v[1]]) ** 2
        e[v[-1] + 1 :] = line_distances(points[v[-1] + 1 :], points[v[-2]], points[v[-1]]) ** 2
    return e


def approximation_error(points: np.ndarray, vertices, closed: bool = True) -> ApproximationError:
    """DP, CR, max error (plain distance), ISE and FOM of the polygon through the given boundary indices."""
    e = squared_deviations(points, vertices, closed)
    dp = len(np.unique(np.asarray(vertices, dtype=int)))
    cr = len(points) / dp
    ise = float(e.sum())
    return ApproximationError(
        dominant_points=dp,
        compression_ratio=cr,
        max_error=float(np.sqrt(e.max())),
        ise=ise,
        fom=cr / ise if ise > 0 else float("inf"),
    )
