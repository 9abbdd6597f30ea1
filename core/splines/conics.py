"""Conic segments as rational quadratic Béziers (F_i, U_i, F_{i+1}) with standard weights (1, w, 1).

Sarfraz ch.5 writes the conic (5.2) with middle weight gamma; the standard weight is w = gamma/2 (digest §1).
Every construction here returns the apex U and the weight w; the conic then fixes the node tangents
D_i = 2w(U - F_i) and D_{i+1} = 2w(F_{i+1} - U) per unit parameter, which the neighbouring rational cubics
take as clamped tangents: that is the C1 join (5.13)-(5.14). Circular and elliptic arcs are minor arcs
(less than half the curve, w > 0); a larger arc needs a node in between.
"""

from __future__ import annotations

import math

import numpy as np

_EPS = 1e-12


def _unit(a: np.ndarray, what: str) -> tuple[np.ndarray, float]:
    n = float(np.hypot(*a))
    if n == 0.0 or not math.isfinite(n):
        raise ValueError(f"{what} has zero length")
    return a / n, n


def _left(a: np.ndarray) -> np.ndarray:
    return np.array([-a[1], a[0]])


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def general(f0: np.ndarray, f1: np.ndarray, apex: np.ndarray, weight: float) -> tuple[np.ndarray, float]:
    """A conic by apex and weight: ellipse if w < 1, parabola if w = 1, hyperbola if w > 1 (digest §5.4)."""
    if not weight > 0.0:
        raise ValueError(f"conic weight must be positive, got {weight}")
    _unit(f1 - f0, "conic chord")
    return np.asarray(apex, float), float(weight)


def tangent_arc(f0: np.ndarray, f1: np.ndarray, tangent: np.ndarray) -> tuple[np.ndarray, float]:
    """The circular arc from F_i leaving along ``tangent`` to F_{i+1}, Sarfraz (5.15)-(5.18).

    mu = |c|^2 / (2 c.T), U = F_i + mu T (an isosceles control triangle, (5.17)); phi = angle(c, T) is half
    the central angle and gamma = 2 cos(phi), i.e. w = cos(phi). Needs 0 <= phi < pi/2.
    """
    t, _ = _unit(tangent, "arc start tangent")
    ch, lc = _unit(f1 - f0, "arc chord")
    cos = float(ch @ t)
    if cos <= _EPS:
        raise ValueError("a circular arc by tangent needs a tangent less than 90 degrees off the chord")
    mu = lc / (2.0 * cos)
    return f0 + mu * t, cos


def radius_arc(f0: np.ndarray, f1: np.ndarray, radius: float) -> tuple[np.ndarray, float]:
    """The minor circular arc of the given radius, (5.19); radius > 0 turns left (centre left of chord)."""
    ch, lc = _unit(f1 - f0, "arc chord")
    r = abs(radius)
    if not r > lc / 2.0 * (1.0 + 1e-12):
        raise ValueError(f"an arc of radius {r:g} cannot span a chord of {lc:g} (needs radius > chord/2)")
    b = math.sqrt(r * r - lc * lc / 4.0)
    side = 1.0 if radius > 0 else -1.0
    centre = 0.5 * (f0 + f1) + side * b * _left(ch)
    return centre_arc(f0, f1, centre)


def centre_arc(f0: np.ndarray, f1: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, float]:
    """The minor circular arc about a centre (§5.5.3.2), which turns round the centre on the side it lies.

    The centre is taken on the chord's perpendicular bisector (its projection there), so the arc always
    passes through both nodes; a centre on the chord itself would need a half circle: ValueError.
    """
    ch, lc = _unit(f1 - f0, "arc chord")
    offset = float((np.asarray(centre, float) - 0.5 * (f0 + f1)) @ _left(ch))
    if abs(offset) <= _EPS * lc:
        raise ValueError("the arc's centre lies on its chord: a half circle needs a node in between")
    m = 0.5 * (f0 + f1) + offset * _left(ch)
    # the start tangent is perpendicular to M - F_i, turning the way the centre lies
    t = _left(f0 - m) if offset > 0 else -_left(f0 - m)
    return tangent_arc(f0, f1, t)


def elliptic_arc(
    f0: np.ndarray, f1: np.ndarray, centre: np.ndarray, rx: float, ry: float, angle: float
) -> tuple[np.ndarray, float]:
    """The minor elliptic arc through F_i, F_{i+1} of the ellipse (centre, semi-axes rx, ry, x-axis at
    ``angle``), Sarfraz (5.20)-(5.24) with the digest's corrections.

    1. eccentric angles theta = atan2(((F - M).Y)/ry, ((F - M).X)/rx) (closed form for the Newton step);
    2. S = the ellipse point at the mid angle; U = intersection of the end tangents;
    3. R = line US meets the chord; corrected (5.22)/(5.23): u = c/(1 + c), c = sqrt(|R - F_i|/|R - F_{i+1}|);
    4. corrected (5.24): gamma = [(1-u)^2 (S - F_i) + u^2 (S - F_{i+1})].(U - S) / (u(1-u)|U - S|^2),
       and w = gamma/2.
    For nodes on the ellipse this gives u = 1/2 and gamma = 2 cos(sweep/2) (digest §5.6).
    """
    if not (rx > 0 and ry > 0):
        raise ValueError("an elliptic arc needs positive semi-axes")
    m = np.asarray(centre, float)
    x = np.array([math.cos(angle), math.sin(angle)])
    y = _left(x)

    def eccentric(p: np.ndarray) -> float:
        q = p - m
        return math.atan2(float(q @ y) / ry, float(q @ x) / rx)

    ts, te = eccentric(f0), eccentric(f1)
    sweep = math.remainder(te - ts, 2.0 * math.pi)
    if abs(sweep) >= math.pi * (1.0 - 1e-9) or abs(sweep) <= _EPS:
        raise ValueError("an elliptic arc must sweep between 0 and 180 degrees: put a node in between")

    def tangent(theta: float) -> np.ndarray:
        return math.copysign(1.0, sweep) * (-rx * math.sin(theta) * x + ry * math.cos(theta) * y)

    t0, t1 = tangent(ts), tangent(te)
    det = _cross(t0, t1)
    if abs(det) <= _EPS * float(np.hypot(*t0) * np.hypot(*t1)):
        raise ValueError("the ellipse's tangents at the two nodes are parallel: put a node in between")
    s_par = _cross(f1 - f0, t1) / det
    u_pt = f0 + s_par * t0
    tm = ts + 0.5 * sweep
    s_pt = m + rx * math.cos(tm) * x + ry * math.sin(tm) * y
    # R: line U S meets chord F_i F_{i+1}
    chord = f1 - f0
    dir_us = s_pt - u_pt
    lam = _cross(u_pt - f0, dir_us) / _cross(chord, dir_us)
    r_pt = f0 + lam * chord
    c = math.sqrt(float(np.hypot(*(r_pt - f0))) / float(np.hypot(*(r_pt - f1))))
    u = c / (1.0 + c)
    us = u_pt - s_pt
    gamma = float(((1 - u) ** 2 * (s_pt - f0) + u * u * (s_pt - f1)) @ us) / (u * (1 - u) * float(us @ us))
    if not gamma > 0.0:
        raise ValueError("the nodes lie too far off the ellipse for an arc of it to join them")
    return u_pt, 0.5 * gamma


def through_point(
    f0: np.ndarray, f1: np.ndarray, point: np.ndarray, weight: float, u: float | None = None
) -> tuple[np.ndarray, float]:
    """The conic of weight w through F_i, a point C and F_{i+1}, Sarfraz (5.25) with gamma = 2w.

    u (where the conic meets C) defaults to |F_i - C| / (|F_i - C| + |F_{i+1} - C|);
    U = [((1-u)^2 + u(1-u) gamma + u^2) C - (1-u)^2 F_i - u^2 F_{i+1}] / (u(1-u) gamma).
    """
    if not weight > 0.0:
        raise ValueError(f"conic weight must be positive, got {weight}")
    c = np.asarray(point, float)
    if u is None:
        a, b = float(np.hypot(*(f0 - c))), float(np.hypot(*(f1 - c)))
        if a + b == 0.0:
            raise ValueError("a conic through a point needs distinct end points")
        u = a / (a + b)
    if not 0.0 < u < 1.0:
        raise ValueError("the through point must lie strictly between the segment's ends (0 < u < 1)")
    gamma = 2.0 * weight
    denom = (1 - u) ** 2 + u * (1 - u) * gamma + u * u
    apex = (denom * c - (1 - u) ** 2 * f0 - u * u * f1) / (u * (1 - u) * gamma)
    return apex, float(weight)
