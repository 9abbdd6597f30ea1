"""Tangent estimation for rational cubic runs: the nine methods of the digest (01-splines §5.2, T1-T9).

Interior methods (``Contour.params["tangents"]``, C1 local scheme) estimate D_i at a node from its two
neighbours, vectorised over many nodes at once, in the book's unit knot spacing (ch.5):

    "distance"          T1, distance-based (5.7): the default; D_i lies on the bisector of the two chord
                        directions, with length d-d+/(d-+d+)|u- + u+|, so a short chord gets a short handle
    "catmull_rom"       T7 with alpha = 0: D_i = (F_{i+1} - F_{i-1})/2
    "cardinal"          T7: D_i = (1 - tension)(F_{i+1} - F_{i-1})/2
    "kochanek_bartels"  T8, the standard form (digest erratum 3): tension, bias and continuity; smooth nodes
                        use continuity 0 so that they stay G1, corner nodes get KB's own in/out tangents
    "conic_marching"    T6: D_{i+1} = gamma_i (F_{i+1} - F_i) - D_i, every segment a conic; not local

End conditions (``Contour.params["ends"]``) at corner nodes and open ends:

    "conic"             T5, conic-compatible (5.9)-(5.11): the default; exact on equally spaced circle points
    "three_point"       T2, the parabola through three points (5.6)
    "natural"           T9, zero second derivative, from corrected (3.26)

T3 (closed contours: cyclic neighbours) is how every method treats a closed run, T4 is the C2 global scheme
(``continuity: "c2"``, see ``core.splines.c2``) and T9's clamped and periodic ends are its fixed-tangent and
cyclic systems.
"""

from __future__ import annotations

import numpy as np

# Below this cosine of the half angle the conic end tangent (5.9) is too long to be useful (it grows like
# 1/cos); the three-point estimate takes over.
_MIN_CONIC_COS = 0.1


def _norm(a: np.ndarray) -> np.ndarray:
    return np.hypot(a[..., 0], a[..., 1])


def distance(prev: np.ndarray, cur: np.ndarray, nxt: np.ndarray) -> np.ndarray:
    """T1, Sarfraz (5.7): D = a(F_i - F_{i-1}) + (1 - a)(F_{i+1} - F_i), a = d+/(d- + d+)."""
    back, ahead = cur - prev, nxt - cur
    dm, dp = _norm(back), _norm(ahead)
    a = dp / (dm + dp)
    return a[:, None] * back + (1.0 - a)[:, None] * ahead


def cardinal(prev: np.ndarray, cur: np.ndarray, nxt: np.ndarray, tension: float = 0.0) -> np.ndarray:
    """T7: D = (1 - tension)(F_{i+1} - F_{i-1})/2; tension 0 is Catmull-Rom."""
    return 0.5 * (1.0 - tension) * (nxt - prev)


def kochanek_bartels(
    prev: np.ndarray,
    cur: np.ndarray,
    nxt: np.ndarray,
    tension: float = 0.0,
    bias: float = 0.0,
    continuity: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """T8 (standard Kochanek-Bartels): the incoming and the outgoing tangent at each node."""
    back, ahead = cur - prev, nxt - cur
    k = 0.5 * (1.0 - tension)
    t_out = k * ((1 + bias) * (1 + continuity) * back + (1 - bias) * (1 - continuity) * ahead)
    t_in = k * ((1 + bias) * (1 - continuity) * back + (1 - bias) * (1 + continuity) * ahead)
    return t_in, t_out


def conic_marching(points: np.ndarray, gamma: np.ndarray, start: np.ndarray) -> np.ndarray:
    """T6: march D_{j+1} = gamma_j (F_{j+1} - F_j) - D_j along a run of points (m+1, 2) from D_0 = start.

    Written as alternating cumulative sums: (-1)^j D_j = D_0 + sum_{k<j} (-1)^(k+1) gamma_k (F_{k+1} - F_k).
    """
    c = gamma[:, None] * np.diff(points, axis=0)
    sign = np.where(np.arange(len(c)) % 2 == 0, -1.0, 1.0)[:, None]
    acc = np.vstack([start[None, :], start[None, :] + np.cumsum(sign * c, axis=0)])
    return acc * np.where(np.arange(len(acc)) % 2 == 0, 1.0, -1.0)[:, None]


def conic_marching_periodic(points: np.ndarray, gamma: np.ndarray) -> np.ndarray:
    """The start tangent that closes a T6 march round a closed run (points repeat F_0 at the end).

    After n steps D_n = (-1)^n D_0 + K, so an odd number of segments has the unique periodic start K/2;
    an even number has none (unless K = 0), which is a ValueError.
    """
    n = len(points) - 1
    if n % 2 == 0:
        raise ValueError(
            "conic-marching tangents close up only round an odd number of segments; make one node a corner"
        )
    zero = np.zeros(2)
    k = conic_marching(points, gamma, zero)[-1]
    return 0.5 * k


def three_point(f1: np.ndarray, f2: np.ndarray, f3: np.ndarray) -> np.ndarray:
    """T2, Sarfraz (5.6): the start tangent of the parabola through F_1, F_2, F_3 (unit spacing)."""
    return 0.5 * (-3.0 * f1 + 4.0 * f2 - f3)


def conic_end(f1: np.ndarray, f2: np.ndarray, f3: np.ndarray) -> np.ndarray:
    """T5, Sarfraz (5.9)-(5.10): F_3's direction mirrored in the chord F_1F_2, apex U, D = 2(U - F_1).

    With c = F_2 - F_1 and cos = (c/|c|).(F_3 - F_1)/|F_3 - F_1| this is D = |c| T / cos, where T is the
    reflected unit direction. Where cos < 0.1 (F_3 nearly at a right angle) or F_3 = F_1 it falls back to
    three_point.
    """
    c, e = f2 - f1, f3 - f1
    lc, le = _norm(c), _norm(e)
    if lc == 0.0:
        raise ValueError("a run end needs two distinct points to estimate its tangent")
    if le == 0.0:
        return three_point(f1, f2, f3)
    ch, eh = c / lc, e / le
    cos = float(ch @ eh)
    if cos < _MIN_CONIC_COS:
        return three_point(f1, f2, f3)
    t = 2.0 * cos * ch - eh
    return lc * t / cos


END_CONDITIONS = ("conic", "three_point", "natural")
TANGENT_METHODS = ("distance", "catmull_rom", "cardinal", "kochanek_bartels", "conic_marching")


def end_estimate(method: str, f1: np.ndarray, f2: np.ndarray, f3: np.ndarray | None) -> np.ndarray:
    """A points-only start tangent at F_1 of a run going on to F_2, F_3 (F_3 None: two points -> chord)."""
    if f3 is None:
        return f2 - f1
    if method == "three_point":
        return three_point(f1, f2, f3)
    return conic_end(f1, f2, f3)


def interior(
    method: str, prev: np.ndarray, cur: np.ndarray, nxt: np.ndarray, settings: dict[str, float]
) -> np.ndarray:
    """The interior tangent of a smooth node by ``method`` (all but conic marching, which is not local)."""
    if method == "distance":
        return distance(prev, cur, nxt)
    if method == "catmull_rom":
        return cardinal(prev, cur, nxt)
    if method == "cardinal":
        return cardinal(prev, cur, nxt, settings.get("tension", 0.0))
    if method == "kochanek_bartels":
        return kochanek_bartels(prev, cur, nxt, settings.get("tension", 0.0), settings.get("bias", 0.0))[1]
    raise ValueError(f"unknown tangent method {method!r}; choose one of {', '.join(TANGENT_METHODS)}")
