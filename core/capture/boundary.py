"""Stage 3: closed boundaries of the ink, sub-pixel, with holes, oriented as fonts want them.

Marching squares on the level field (Lorensen & Cline's cell cases in 2-D): every boundary vertex lies on the
segment between two neighbouring pixel centres where the field changes sign, placed by linear interpolation
of the field. On a gray (anti-aliased) image that is the iso-contour at the threshold, good to about a
tenth of a pixel; on a binary image it is the midpoint between an ink and a paper centre, the best a binary
pixel can say.
Diagonal (saddle) cells join the ink, as 8-connected ink does in findContours, unless their four corners
sum below the level.

Coordinates are the image's pixel frame: x right, y down, pixel (i, j) is the square [j, j+1] x [i, i+1]
(its centre at (j + 0.5, i + 0.5)). Orientation: ink lies on the left of the direction of travel, so outer
boundaries run counter-clockwise as seen on screen and holes clockwise; after flipping y into font space
(y up) outer contours are counter-clockwise (positive area), the PostScript/CFF convention.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.capture import _boundary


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
    x1, y1 = np.concatenate((x[1:], x[:1])), np.concatenate((y[1:], y[:1]))  # the next point's (np.roll's)
    return 0.5 * float(np.dot(x, y1) - np.dot(x1, y))


def trace_boundaries(field: np.ndarray, min_points: int = 3, area: bool = False) -> list[Boundary]:
    """All closed zero-level boundaries of the field (ink where field > 0), outer ones first by size.

    ``area`` places crossings for an anti-aliased (box-filtered) image by the ink between the two pixel
    centres instead of by linear interpolation; the field must then be coverage - 0.5. The cell cases, the
    crossings and the walk round each loop run in C (core/capture/_boundary.c).
    """
    f = np.pad(np.asarray(field, np.float32), 1, constant_values=-1.0)
    data, lengths = _boundary.loops(f, f.shape[0], f.shape[1], area)
    pos = np.frombuffer(data, float).reshape(-1, 2)
    loops: list[tuple[Boundary, float]] = []
    for end, count in zip(np.cumsum(lengths).tolist(), lengths, strict=True):
        if count >= min_points:
            pts = pos[end - count : end]
            area = polygon_area(pts)
            loops.append((Boundary(pts, area > 0), area))
    loops.sort(key=lambda loop: (loop[0].hole, -abs(loop[1])))
    return [b for b, _ in loops]


def notches(points: np.ndarray, reach: float = 2.0) -> np.ndarray:
    """Indices of one closed boundary's one-pixel notches and bumps: places where the steps along x (or
    along y) reverse direction twice within ``reach`` px.

    Pixel-centre sampling of a smooth outline whose features are wider than a couple of pixels makes
    boundaries that are monotone in x and y between extrema, so a clean binary render has none away from
    its corners; a binary image resampled after it was made binary (rotated, scaled) or a noisy one has
    many. Their edges are quantised twice, so the boundary strays up to about 0.8 px from the edge instead
    of 0.5.
    """
    pts = np.ascontiguousarray(points, float)
    out = np.empty(2 * len(pts), np.int64)
    return out[: _boundary.notches(pts, len(pts), reach, out)]
