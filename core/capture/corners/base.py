"""What every corner detector shares: the checked boundary, the result type and cyclic index helpers.

A boundary is an ordered (N, 2) array of points, integer chain points or sub-pixel floats. On a closed
boundary indices wrap (Sarfraz §11.2: "indices are modulo n"); on an open one they are clipped to the ends.
"""

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Corners:
    """Corner positions (indices into the boundary, ascending) and their strengths (larger = sharper).

    A strength is on the detector's own scale (SAM06: chord distance in px, MS06: 1 - nR3/eta, ...), so
    strengths compare corners of one run, not detectors with each other.
    """

    indices: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    strengths: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=float))

    def __len__(self) -> int:
        return len(self.indices)


def as_boundary(points) -> np.ndarray:
    """The points as a float (N, 2) array; ValueError for any other shape or a non-finite coordinate."""
    arr = np.asarray(points, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"a boundary is an (N, 2) array of points, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("a boundary contains NaN or infinite coordinates")
    return arr


def make_corners(indices, strengths) -> Corners:
    """Corners sorted by index."""
    indices = np.asarray(indices, dtype=int).reshape(-1)
    strengths = np.asarray(strengths, dtype=float).reshape(-1)
    order = np.argsort(indices, kind="stable")
    return Corners(indices[order], strengths[order])


def offset_indices(n: int, offsets, closed: bool, rows=None) -> tuple[np.ndarray, np.ndarray]:
    """Index table idx[r, j] = rows[r] + offsets[j] (rows: every point by default), and a mask of the
    entries that exist.

    Closed boundaries wrap modulo n; on open ones entries that fall off either end are masked out (their
    index is clipped so that the table can still be used for gathering).
    """
    rows = np.arange(n) if rows is None else np.asarray(rows, dtype=int)
    raw = rows[:, None] + np.asarray(offsets, dtype=int)[None, :]
    if closed:
        return raw % n, np.ones(raw.shape, dtype=bool)
    valid = (raw >= 0) & (raw < n)
    return np.clip(raw, 0, n - 1), valid


def runs(mask: np.ndarray, closed: bool) -> list[np.ndarray]:
    """Runs of consecutive True entries, as index arrays; on a closed boundary a run may wrap past the end."""
    mask = np.asarray(mask, dtype=bool)
    n = len(mask)
    if n == 0 or not mask.any():
        return []
    if mask.all():
        return [np.arange(n)]
    idx = np.flatnonzero(mask)
    breaks = np.flatnonzero(np.diff(idx) > 1) + 1
    groups = np.split(idx, breaks)
    if closed and len(groups) > 1 and mask[0] and mask[-1]:
        groups[0] = np.concatenate([groups.pop(), groups[0]])
    return groups


def unique_order(values: np.ndarray) -> np.ndarray:
    """A strict total order on the values: rank[i] > rank[j] when values[i] > values[j], ties go to the
    lower index, so non-maximum suppression never keeps two equal neighbours."""
    order = np.lexsort((-np.arange(len(values)), values))
    rank = np.empty(len(values), dtype=int)
    rank[order] = np.arange(len(values))
    return rank


def window(i: int, reach: int, n: int, closed: bool) -> np.ndarray:
    """Indices within `reach` points of i on either side, i itself excluded."""
    if closed:
        reach = min(reach, n - 1)
    w = np.concatenate([np.arange(i - reach, i), np.arange(i + 1, i + reach + 1)])
    return w % n if closed else w[(w >= 0) & (w < n)]


def plateau(score: np.ndarray, i: int, closed: bool) -> tuple[int, int]:
    """First and last index (unwrapped, lo <= i <= hi) of the run of equal scores around i."""
    n = len(score)
    lo = hi = i
    while hi - lo < n - 1 and (closed or lo > 0) and score[(lo - 1) % n] == score[i]:
        lo -= 1
    while hi - lo < n - 1 and (closed or hi < n - 1) and score[(hi + 1) % n] == score[i]:
        hi += 1
    return lo, hi


def suppress_non_maxima(
    strengths: np.ndarray, candidates, reach, closed: bool, ties: str = "first"
) -> np.ndarray:
    """The candidates whose strength beats every other candidate's within `reach` points on each side.

    `reach` is one number or one per point (RJ73 and Teh-Chin use each point's region of support).
    `ties`: "first" keeps the lower index of equal strengths, "keep" keeps all of them (>=), "plateau"
    treats a run of equal neighbours as one maximum, kept at its middle, that must beat every other point
    strictly (RJ73's ">", which would otherwise drop both points of a symmetric two-point corner).
    """
    n = len(strengths)
    candidates = np.asarray(candidates, dtype=int)
    if len(candidates) == 0:
        return candidates
    member = np.zeros(n, dtype=bool)
    member[candidates] = True
    score = unique_order(strengths) if ties == "first" else np.asarray(strengths, dtype=float)
    score = np.where(member, score, -np.inf)
    reach = np.broadcast_to(np.asarray(reach, dtype=int), (n,))
    keep = []
    for i in candidates:
        w = window(int(i), int(reach[i]), n, closed)
        if ties == "plateau":
            lo, hi = plateau(score, int(i), closed)
            if i != (lo + hi) // 2 % n:
                continue
            run = np.arange(lo, hi + 1) % n
            w = w[~np.isin(w, run)]
        best = score[w].max() if len(w) else -np.inf
        if score[i] > best or (ties == "keep" and score[i] == best):
            keep.append(i)
    return np.asarray(keep, dtype=int)


def separated_strongest(strengths: np.ndarray, candidates, spacing: int, closed: bool) -> np.ndarray:
    """Greedy pick, strongest first, of candidates at least `spacing` points from every pick so far
    (FD77/BT87: "corners separated by at least k+1 steps")."""
    n = len(strengths)
    chosen: list[int] = []
    for i in sorted(np.asarray(candidates, dtype=int), key=lambda j: (-strengths[j], j)):
        gaps = [abs(int(i) - j) for j in chosen]
        if closed:
            gaps = [min(g, n - g) for g in gaps]
        if all(g >= spacing for g in gaps):
            chosen.append(int(i))
    return np.asarray(sorted(chosen), dtype=int)
