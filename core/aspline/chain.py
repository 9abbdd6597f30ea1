"""Polygonal chains for A-spline fitting (Bajaj-Xu III §2): cleaning, Douglas-Peucker simplification with
its two-sided bound, vertex tangents and curvatures, and distances to polylines.

Douglas-Peucker is run with the distance to the *segment*: every chain point between two kept vertices is
within tol of their edge, and since the chain runs from one end of the edge to the other, every point of
the edge is within tol of the chain (the digest's advice, §1: repeated neighbour tests lose the bound).
Tangents are the digest's simple defaults (§1 [suggestion]): the bisector of a vertex's two edges (so
Assumption 5.1 holds), one tangent per side at corners; curvatures from the circle through three vertices.
"""

from __future__ import annotations

import numpy as np

# Turns sharper than this (degrees) are treated as reversals: the bisector tangent is undefined there.
REVERSAL_ANGLE = 170.0


def clean(points, closed: bool) -> np.ndarray:
    pts = np.asarray(points, float)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"a chain is an (N, 2) array of points, got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("chain points must be finite")
    keep = np.ones(len(pts), bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 0
    pts = pts[keep]
    if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) < (3 if closed else 2):
        raise ValueError(
            f"a {'closed' if closed else 'open'} chain needs more distinct points, got {len(pts)}"
        )
    return pts


def segment_distance(q: np.ndarray, a: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Distances of points q (N, 2) from the segment a-z."""
    d = z - a
    dd = float(d @ d)
    s = np.clip((q - a) @ d / dd, 0.0, 1.0) if dd > 0 else np.zeros(len(q))
    return np.hypot(*(q - a - s[:, None] * d).T)


def polyline_distance(q: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distances of points q (N, 2) from the polyline (M, 2), in blocks of points."""
    a, d = line[:-1], np.diff(line, axis=0)
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    out = []
    for block in np.array_split(q, max(1, len(q) * len(a) // 200_000)):
        r = block[:, None, :] - a[None]
        s = np.clip(np.einsum("nmi,mi->nm", r, d) / dd, 0.0, 1.0)
        out.append(np.hypot(*np.moveaxis(r - s[..., None] * d, -1, 0)).min(axis=1))
    return np.concatenate(out)


def douglas_peucker(pts: np.ndarray, tol: float) -> np.ndarray:
    """Indices of the points Douglas-Peucker keeps from an open run (its ends always)."""
    keep = np.zeros(len(pts), bool)
    keep[[0, -1]] = True
    stack = [(0, len(pts) - 1)]
    while stack:
        a, z = stack.pop()
        if z - a < 2:
            continue
        d = segment_distance(pts[a + 1 : z], pts[a], pts[z])
        k = int(np.argmax(d))
        if d[k] > tol:
            keep[a + 1 + k] = True
            stack += [(a, a + 1 + k), (a + 1 + k, z)]
    return np.nonzero(keep)[0]


def simplify(pts: np.ndarray, tol: float, closed: bool, keep=()) -> np.ndarray:
    """Vertex indices of the simplified chain, ``keep`` among them; a closed chain is cut at its kept
    points (or at point 0 and the point farthest from it)."""
    n = len(pts)
    anchors = sorted({int(k) % n for k in keep} | ({0, n - 1} if not closed else set()))
    if closed and len(anchors) < 2:
        first = anchors[0] if anchors else 0
        far = int(np.argmax(np.hypot(*(pts - pts[first]).T)))
        anchors = sorted({first, far})
    runs = list(zip(anchors[:-1], anchors[1:], strict=True))
    if closed:
        runs.append((anchors[-1], anchors[0] + n))
    out = []
    ext = np.vstack([pts, pts]) if closed else pts
    for a, z in runs:
        out += [a + int(i) for i in douglas_peucker(ext[a : z + 1], tol)[:-1]]
    if not closed:
        out.append(n - 1)
    return np.array(sorted(i % n for i in out))


def _mirror(t: np.ndarray, e: np.ndarray) -> np.ndarray:
    """t reflected in the edge direction e (unit): the other end tangent of a symmetric arc."""
    return 2 * (t @ e) * e - t


def tangents(verts: np.ndarray, closed: bool, corners: np.ndarray, corner_angle: float):
    """Unit tangents (t_out, t_in) per vertex, and the corner flags actually used."""
    n = len(verts)
    nxt = np.roll(verts, -1, axis=0) - verts
    e_out = nxt / np.hypot(*nxt.T)[:, None]
    e_in = np.roll(e_out, 1, axis=0)
    sin = e_in[:, 0] * e_out[:, 1] - e_in[:, 1] * e_out[:, 0]
    turn = np.degrees(np.abs(np.arctan2(sin, np.einsum("ij,ij->i", e_in, e_out))))
    corner = corners | (turn > min(corner_angle, REVERSAL_ANGLE))
    if not closed:
        corner[[0, -1]] = True
    t_out, t_in = np.empty_like(e_out), np.empty_like(e_out)
    smooth = ~corner
    bis = e_in[smooth] + e_out[smooth]
    t_out[smooth] = t_in[smooth] = bis / np.hypot(*bis.T)[:, None]
    edges = n if closed else n - 1
    for i in np.nonzero(corner)[0]:
        t_out[i] = e_out[i]
        t_in[i] = e_in[i]
    for i in np.nonzero(corner)[0]:
        j, h = (i + 1) % n, (i - 1) % n
        if i < edges or closed:
            t_out[i] = _mirror(t_in[j], e_out[i]) if smooth[j] else e_out[i]
        if i > 0 or closed:
            t_in[i] = _mirror(t_out[h], e_in[i]) if smooth[h] else e_in[i]
    return t_out, t_in, corner


def densify(chain: np.ndarray, step: float) -> np.ndarray:
    """The polyline with extra points so that no gap exceeds step."""
    out = [chain[:1]]
    for a, z in zip(chain[:-1], chain[1:], strict=True):
        k = max(1, int(np.ceil(np.hypot(*(z - a)) / step)))
        out.append(a + np.outer(np.arange(1, k + 1) / k, z - a))
    return np.vstack(out)


def index_map(raw: np.ndarray, pts: np.ndarray) -> dict[int, int]:
    """Index in the cleaned chain of each raw index (duplicates map to the point they repeat)."""
    out, j = {}, 0
    for i, p in enumerate(raw):
        if j + 1 < len(pts) and np.array_equal(p, pts[j + 1]):
            j += 1
        out[i] = j
    return out


def curvatures(verts: np.ndarray, corner: np.ndarray) -> np.ndarray:
    """Signed curvature (> 0 turning left) of the circle through each vertex and its neighbours; 0 at
    corners and open ends."""
    a, b, c = np.roll(verts, 1, axis=0), verts, np.roll(verts, -1, axis=0)
    ab, bc, ca = b - a, c - b, a - c
    turn = ab[:, 0] * bc[:, 1] - ab[:, 1] * bc[:, 0]
    k = 2 * turn / (np.hypot(*ab.T) * np.hypot(*bc.T) * np.hypot(*ca.T))
    k[corner] = 0.0
    return k
