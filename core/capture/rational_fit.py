"""Least-squares fit of one Sarfraz rational cubic between two nodes (Sarfraz (3.1)/(3.4), digest 01 §2.1).

The segment is the rational Bézier with control points F0, V, W, F1 and weights (1, v/3, w/3, 1), exactly
what core.splines draws for a ``rational_cubic`` segment with handles [V, W] and params {"v", "w"}
(v = w = 3 is the ordinary cubic). At a smooth node the handle keeps the node's tangent direction, so only
its length is solved and G1 holds; at a corner the handle point is free. With the end weights at 1 the two
inner weights are true shape freedoms (the Möbius reparameterisation that could trade them needs end
weights other than 1, digest §2.1), so a G1 rational cubic has four degrees of freedom where a G1 cubic has
two: it follows a span that a cubic covers only in two or more pieces.

The fit starts from the least-squares cubic of the same points (bezier_fit) with v = w = 3. Each round
reparameterises the points by Newton steps on (Q(t) - p) . Q'(t) = 0 (Sarfraz §13.6, for the rational
curve) and takes a Levenberg-Marquardt step on (handle lengths or points, log v, log w) that minimises the
squared distances along the curve normals (tangent-distance minimisation; outside source: Wang, Pottmann
and Liu 2006 compare it with plain point distances, which converge slowly because shape and parameters
fight). A fit is kept only if the points are within the tolerance of the curve and the curve within the
tolerance of the points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.capture.bezier_fit import CubicFit, distances_to_polyline

# The shape parameters a fit may return: inside this range the segment stays editable (dragging tension
# from here is gradual) and far from the degenerate limits (v, w -> 0: a handle loses its pull; -> inf: the
# curve collapses onto its control polygon, Sarfraz (3.12)).
SHAPE_RANGE = (0.3, 30.0)
# A fit still farther than HOPELESS tolerances from some point after HOPELESS_ROUND rounds is abandoned.
HOPELESS, HOPELESS_ROUND = 3.0, 3


@dataclass(frozen=True, slots=True)
class RationalFit:
    control: np.ndarray  # (4, 2): F0, V, W, F1
    v: float
    w: float
    error: float  # max distance (px) of the points to the curve and of the curve to the points' polyline


def weights(v: float, w: float) -> np.ndarray:
    """Standard rational Bézier weights of the Sarfraz segment, (1, v/3, w/3, 1)."""
    return np.array([1.0, v / 3.0, w / 3.0, 1.0])


def _bases(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Bernstein basis (4, n) at t and its first and second derivatives."""
    s = 1.0 - t
    b = np.array([s**3, 3 * s * s * t, 3 * s * t * t, t**3])
    d1 = np.array([-3 * s * s, 3 * s * s - 6 * s * t, 6 * s * t - 3 * t * t, 3 * t * t])
    d2 = np.array([6 * s, 6 * t - 12 * s, 6 * s - 12 * t, 6 * t])
    return b, d1, d2


def rational_points(control: np.ndarray, v: float, w: float, t: np.ndarray) -> np.ndarray:
    """Points (n, 2) of the segment at parameters t."""
    b = _bases(np.asarray(t, float))[0] * weights(v, w)[:, None]
    return (b.T @ control) / b.sum(axis=0)[:, None]


def _curve(control, v, w, bases):
    """Q, Q', Q'' (each (n, 2)) and the denominator D (n,) at the parameters of ``bases``."""
    wt = weights(v, w)[:, None]
    b, d1, d2 = (x * wt for x in bases)
    den, den1, den2 = b.sum(axis=0), d1.sum(axis=0), d2.sum(axis=0)
    q = (b.T @ control) / den[:, None]
    q1 = (d1.T @ control - den1[:, None] * q) / den[:, None]
    q2 = (d2.T @ control - 2 * den1[:, None] * q1 - den2[:, None] * q) / den[:, None]
    return q, q1, q2, den


class _Shape:
    """The unknowns: each handle as a length along a fixed direction or as a free point, then log v, log w."""

    def __init__(self, p0, p3, d0, d3) -> None:
        self.p0, self.p3 = np.asarray(p0, float), np.asarray(p3, float)
        self.e0 = np.eye(2) if d0 is None else np.asarray(d0, float)[None, :]
        self.e1 = np.eye(2) if d3 is None else -np.asarray(d3, float)[None, :]
        self.k0, self.k1 = len(self.e0), len(self.e1)

    def pack(self, control: np.ndarray, v: float, w: float) -> np.ndarray:
        x0 = self.e0 @ (control[1] - self.p0)
        x1 = self.e1 @ (control[2] - self.p3)
        return np.concatenate([x0, x1, [np.log(v), np.log(w)]])

    def unpack(self, x: np.ndarray) -> tuple[np.ndarray, float, float]:
        k0, k1 = self.k0, self.k1
        handle0 = self.p0 + x[:k0] @ self.e0
        handle1 = self.p3 + x[k0 : k0 + k1] @ self.e1
        v, w = np.exp(np.clip(x[-2:], -8.0, 8.0))  # far outside SHAPE_RANGE, but finite
        return np.array([self.p0, handle0, handle1, self.p3]), float(v), float(w)

    def jacobian(self, control, v, w, q, den, b) -> np.ndarray:
        """d Q(t_i) / d x, as (2n, m): rows x then y."""
        cols = []
        for k, e in ((1, self.e0), (2, self.e1)):
            weight = (v if k == 1 else w) / 3.0
            g = weight * b[k] / den
            cols += [np.concatenate([g * ej[0], g * ej[1]]) for ej in e]
        for k, weight in ((1, v / 3.0), (2, w / 3.0)):  # d/d log v = v d/dv
            g = weight * b[k] / den
            cols.append(np.concatenate([g * (control[k, 0] - q[:, 0]), g * (control[k, 1] - q[:, 1])]))
        return np.column_stack(cols)


def _project(control, v, w, pts, t, steps: int) -> np.ndarray:
    """Parameters of the points' foot points: Newton steps on (Q(t) - p) . Q'(t) = 0, kept in order."""
    for _ in range(steps):
        q, q1, q2, _ = _curve(control, v, w, _bases(t))
        r = q - pts
        num = np.einsum("ij,ij->i", r, q1)
        den = np.einsum("ij,ij->i", q1, q1) + np.einsum("ij,ij->i", r, q2)
        t = np.maximum.accumulate(np.clip(t - num / np.where(np.abs(den) > 1e-12, den, np.inf), 0.0, 1.0))
    return t


def _residuals(control, v, w, pts, t):
    """Offsets of the points' foot points along the curve normal and tangent, the normal, the tangent."""
    bases = _bases(t)
    q, q1, _, den = _curve(control, v, w, bases)
    tangent = q1 / np.maximum(np.hypot(q1[:, 0], q1[:, 1]), 1e-12)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    r = q - pts
    return r, normal, tangent, q, den, bases[0]


def fit_rational(
    points: np.ndarray, start: CubicFit, d0, d3, rounds: int = 8, tolerance: float = 0.0
) -> RationalFit | None:
    """The rational cubic nearest the points from start.control[0] to start.control[3], or None when the
    least-squares optimum leaves the editable shape range or turns a handle backwards (a loop or a cusp,
    not a shape a font wants).

    Each round projects the points onto the curve and takes a damped Gauss-Newton step on the squared
    distances along the normals (the tangent distance of Wang, Pottmann and Liu 2006, with a small share of
    the tangential offset for stability): points are free to slide along the curve, so shape and
    parameters do not fight each other as in plain point-distance minimisation.
    """
    pts = np.asarray(points, float)
    if len(pts) < 6:
        return None
    shape = _Shape(start.control[0], start.control[3], d0, d3)
    x = shape.pack(start.control, 3.0, 3.0)
    control, v, w = shape.unpack(x)
    t = _project(control, v, w, pts, np.asarray(start.t, float), 3)
    damping = 1e-3
    slide = 0.1  # weight of the tangential offset

    def cost_of(r, normal, tangent):
        along_normal = np.einsum("ij,ij->i", r, normal)
        along_tangent = np.einsum("ij,ij->i", r, tangent)
        return float((along_normal**2).sum() + slide**2 * (along_tangent**2).sum())

    for k in range(rounds):
        r, normal, tangent, q, den, b = _residuals(control, v, w, pts, t)
        worst = float(np.hypot(r[:, 0], r[:, 1]).max())
        if worst <= tolerance:
            break  # the distance at the points' own parameters bounds the true one: within tolerance
        if k >= HOPELESS_ROUND and worst > HOPELESS * tolerance:
            return None  # far off after several rounds: the caller splits instead
        cost = cost_of(r, normal, tangent)
        jac = shape.jacobian(control, v, w, q, den, b)
        n_pts = len(pts)
        jn = jac[:n_pts] * normal[:, :1] + jac[n_pts:] * normal[:, 1:]
        jt = (jac[:n_pts] * tangent[:, :1] + jac[n_pts:] * tangent[:, 1:]) * slide
        big = np.vstack([jn, jt])
        res = np.concatenate([np.einsum("ij,ij->i", r, normal), slide * np.einsum("ij,ij->i", r, tangent)])
        grad, normal_eq = big.T @ res, big.T @ big
        for _ in range(6):  # Levenberg-Marquardt: damp until the step lowers the cost
            step = np.linalg.solve(normal_eq + damping * np.diag(np.diag(normal_eq) + 1e-9), -grad)
            c2, v2, w2 = shape.unpack(x + step)
            t2 = _project(c2, v2, w2, pts, t, 1)
            r2, n2, tg2, *_ = _residuals(c2, v2, w2, pts, t2)
            cost2 = cost_of(r2, n2, tg2)
            if cost2 < cost:
                x, damping, t = x + step, max(damping / 4.0, 1e-6), t2
                control, v, w = c2, v2, w2
                break
            damping *= 8.0
        else:
            break  # no step lowers the cost: converged
        if cost2 > 0.999 * cost:
            break  # stalled
    lo, hi = SHAPE_RANGE
    forward = all(float(xk) > 0 for xk, k in ((x[0], shape.k0), (x[shape.k0], shape.k1)) if k == 1)
    if not (lo <= v <= hi and lo <= w <= hi and forward):
        return None
    m = int(np.clip(len(pts), 48, 128))
    poly = rational_points(control, v, w, np.linspace(0.0, 1.0, m + 1))
    # both ways: a high weight pulls the curve towards its handle points, where there may be no points
    chain = np.vstack([control[0], pts, control[3]])
    error = max(distances_to_polyline(poly, pts).max(), distances_to_polyline(chain, poly).max())
    return RationalFit(control, v, w, float(error))
