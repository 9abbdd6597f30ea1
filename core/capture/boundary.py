"""Stage 3: closed boundaries of the ink, sub-pixel, with holes, oriented as fonts want them.

Marching squares on the level field (Lorensen & Cline's cell cases in 2-D): every boundary vertex lies on the
segment between two neighbouring pixel centres where the field changes sign, placed by linear interpolation
of the field. On a gray (anti-aliased) image that is the iso-contour at the threshold, good to about a
tenth of a pixel; on a binary image it is the midpoint between an ink and a paper centre, the best a binary
pixel can say.
Diagonal (saddle) cells join the ink, as 8-connected ink does in findContours.

Coordinates are the image's pixel frame: x right, y down, pixel (i, j) is the square [j, j+1] x [i, i+1]
(its centre at (j + 0.5, i + 0.5)). Orientation: ink lies on the left of the direction of travel, so outer
boundaries run counter-clockwise as seen on screen and holes clockwise; after flipping y into font space
(y up) outer contours are counter-clockwise (positive area), the PostScript/CFF convention.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# edges of a cell: 0 top (tl-tr), 1 right (tr-br), 2 bottom (bl-br), 3 left (tl-bl)
# case bits: tl 1, tr 2, br 4, bl 8 (bit set = ink). (from, to) pairs keep ink on the left.
_CASES: dict[int, tuple[tuple[int, int], ...]] = {
    1: ((3, 0),),
    2: ((0, 1),),
    4: ((1, 2),),
    8: ((2, 3),),
    14: ((0, 3),),
    13: ((1, 0),),
    11: ((2, 1),),
    7: ((3, 2),),
    3: ((3, 1),),
    6: ((0, 2),),
    12: ((1, 3),),
    9: ((2, 0),),
    # saddles: ink joined through the cell (the paper corners cut off); _SPLIT_SADDLES when it is not
    5: ((1, 0), (3, 2)),
    10: ((0, 3), (2, 1)),
}
_SPLIT_SADDLES = {5: ((3, 0), (1, 2)), 10: ((0, 1), (2, 3))}


@dataclass(frozen=True, slots=True)
class Boundary:
    """A closed boundary: points (N, 2) in image pixels, in order, not repeating the first at the end."""

    points: np.ndarray
    hole: bool

    @property
    def area(self) -> float:
        """Signed area in font orientation (y up): positive for outer boundaries, negative for holes."""
        return -polygon_area(self.points)


def polygon_area(points: np.ndarray) -> float:
    """Shoelace area of a closed polygon in the coordinates given."""
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def trace_boundaries(field: np.ndarray, min_points: int = 3, area: bool = False) -> list[Boundary]:
    """All closed zero-level boundaries of the field (ink where field > 0), outer ones first by size.

    ``area`` places crossings for an anti-aliased (box-filtered) image by the ink between the two pixel
    centres instead of by linear interpolation; the field must then be coverage - 0.5.
    """
    f = np.pad(np.asarray(field, np.float32), 1, constant_values=-1.0)
    h, w = f.shape
    ink = (f > 0).view(np.uint8)
    case = ink[:-1, :-1] + (ink[:-1, 1:] << 1) + (ink[1:, 1:] << 2) + (ink[1:, :-1] << 3)
    cells = np.flatnonzero((case != 0) & (case != 15))  # the cells the boundary crosses, row-major
    kinds = case.ravel()[cells]
    n_h = h * w  # horizontal crossings (r, c)-(r, c+1) get id r*w + c; vertical ones n_h + r*w + c
    src: list[np.ndarray] = []
    dst: list[np.ndarray] = []
    for value, pairs in _CASES.items():
        at = cells[kinds == value]
        if at.size == 0:
            continue
        rr, cc = np.divmod(at, w - 1)
        if value in (5, 10):
            corners = f[rr, cc] + f[rr, cc + 1] + f[rr + 1, cc] + f[rr + 1, cc + 1]
            joined = corners >= 0
            for keep, use in ((joined, pairs), (~joined, _SPLIT_SADDLES[value])):
                for a, b in use:
                    src.append(_edge_id(a, rr[keep], cc[keep], w, n_h))
                    dst.append(_edge_id(b, rr[keep], cc[keep], w, n_h))
            continue
        for a, b in pairs:
            src.append(_edge_id(a, rr, cc, w, n_h))
            dst.append(_edge_id(b, rr, cc, w, n_h))
    if not src:
        return []
    s = np.concatenate(src)
    d = np.concatenate(dst)
    pos = _crossing_positions(f, s, w, n_h, area)
    # successor of each crossing, as a position in s: the crossing whose edge starts where this one ends
    by_id = np.argsort(s, kind="stable")
    succ = by_id[np.searchsorted(s, d, sorter=by_id)].tolist()
    loops: list[Boundary] = []
    seen = bytearray(len(s))
    for start in range(len(s)):
        if seen[start]:
            continue
        chain = []
        e = start
        while not seen[e]:
            seen[e] = 1
            chain.append(e)
            e = succ[e]
        if len(chain) < min_points:
            continue
        pts = pos[chain]
        loops.append(Boundary(pts, polygon_area(pts) > 0))
    loops.sort(key=lambda b: (b.hole, -abs(polygon_area(b.points))))
    return loops


def _edge_id(edge: int, r: np.ndarray, c: np.ndarray, w: int, n_h: int) -> np.ndarray:
    if edge == 0:
        return r * w + c
    if edge == 2:
        return (r + 1) * w + c
    if edge == 3:
        return n_h + r * w + c
    return n_h + r * w + c + 1


def _crossing_positions(f: np.ndarray, ids: np.ndarray, w: int, n_h: int, area: bool) -> np.ndarray:
    """Sub-pixel position of each crossing: linear interpolation of the field between the two centres."""
    vertical = ids >= n_h
    k = np.where(vertical, ids - n_h, ids)
    r, c = k // w, k % w
    r2 = np.where(vertical, r + 1, r)
    c2 = np.where(vertical, c, c + 1)
    fa, fb = f[r, c], f[r2, c2]
    # area: a box-filtered (anti-aliased) step edge. The ink between the two centres, ca + cb with c = f + 0.5
    # around the 0.5 level, puts the edge 0.5 - (fa + fb) from a paper centre exactly, where linear
    # interpolation of the coverage is off by up to a fifth of a pixel.
    sum_ab = fa + fb
    t = np.clip(np.where(fa > 0, 0.5 + sum_ab, 0.5 - sum_ab), 0.0, 1.0) if area else fa / (fa - fb)
    # padded index -> image pixel frame: padded centre (r, c) is image centre (c - 0.5, r - 0.5)
    x = c - 0.5 + t * (c2 - c)
    y = r - 0.5 + t * (r2 - r)
    return np.column_stack([x, y]).astype(float)


def notches(points: np.ndarray, reach: float = 2.0) -> np.ndarray:
    """Indices of one closed boundary's one-pixel notches and bumps: places where the steps along x (or
    along y) reverse direction twice within ``reach`` px.

    Pixel-centre sampling of a smooth outline whose features are wider than a couple of pixels makes
    boundaries that are monotone in x and y between extrema, so a clean binary render has none away from
    its corners; a binary image resampled after it was made binary (rotated, scaled) or a noisy one has
    many. Their edges are quantised twice, so the boundary strays up to about 0.8 px from the edge instead
    of 0.5.
    """
    steps = np.diff(np.vstack([points, points[:1]]), axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    total = float(lengths.sum())
    at = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    found = []
    for axis in (0, 1):
        moving = np.flatnonzero(steps[:, axis] != 0)
        sign = np.sign(steps[moving, axis])
        flips = moving[sign != np.roll(sign, 1)]
        if len(flips) >= 2:
            gaps = np.mod(np.diff(np.concatenate([at[flips], at[flips[:1]] + total])), total)
            found.append(flips[gaps < reach])
    return np.concatenate(found) if found else np.zeros(0, int)
