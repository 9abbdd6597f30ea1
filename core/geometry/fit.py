"""Approximating (rational) Bézier curves by polynomial cubics or quadratics with a measured error.

No library fits rational curves, so this is written here (digest 04 D§13.4-13.5, digest 01 §14):

* a *piece* of a curve over [a, b] is fitted by a polynomial that keeps its end points and end tangent
  directions: a cubic whose two handle lengths are chosen by least squares against samples of the piece,
  with parameter correction (Farin §10.10) so the fit minimises geometric, not parametric, distance; or a
  quadratic whose off-curve point is the intersection of the end tangents (D§13.3);
* the error of a piece is the geometric distance measured both ways: curve samples to the approximant
  and approximant samples to the curve, each foot point refined by Newton steps, the largest of the
  interleaved distances refined by a parabola through its neighbours;
* the number of pieces is searched per curve: starting from one piece, the measured errors predict the
  count (error ~ h^6 for cubics, h^4 for quadratics) and the breakpoints that equalise the errors; the
  result is the smallest count whose equalised partition meets the tolerance, with the count one lower
  tried and failed.

Everything is batched: all pieces of all curves of one degree are fitted and measured together.
"""

import numpy as np

from core.geometry import bernstein

SAMPLES = 16  # interior samples per piece: the error is measured at 2 * SAMPLES + 1 interleaved points,
# the parabola through the largest and its neighbours puts the peak within 0.2% (tests/geometry)
ORDER = {3: 6.0, 2: 4.0}  # how the error of one piece shrinks with its length
MAX_PIECES = 4096
RELATIVE_FLOOR = 1e-9  # a tolerance below this fraction of the curve size is lost in rounding


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Row-wise dot product of 2-vectors (elementwise: much cheaper than a reduction on small arrays)."""
    return u[..., 0] * v[..., 0] + u[..., 1] * v[..., 1]


def _norm(v: np.ndarray) -> np.ndarray:
    return np.hypot(v[..., 0], v[..., 1])


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _directions(d1, d2, chord, span, leaving: bool) -> np.ndarray:
    """Unit tangent directions at piece ends; a vanishing x' falls back to x'' (Farin footnote L1429)."""
    size = np.maximum(_norm(chord), 1e-300)
    use = d1 * span[:, None]
    second = d2 * (span**2)[:, None] * (1.0 if leaving else -1.0)
    weak = _norm(use) <= 1e-9 * size
    use = np.where(weak[:, None], second, use)
    weak = _norm(use) <= 1e-9 * size
    use = np.where(weak[:, None], chord, use)
    length = _norm(use)
    fallback = length <= 0
    use = np.where(fallback[:, None], np.array([1.0, 0.0]), use)
    return use / np.where(fallback, 1.0, length)[:, None]


class Pieces:
    """Pieces [a, b] of curves in a homogeneous stack, with their ends, tangents and samples."""

    def __init__(self, ctrl: np.ndarray, cidx: np.ndarray, a: np.ndarray, b: np.ndarray):
        self.rows, self.a, self.b = ctrl[cidx], a, b
        x, d1, d2 = bernstein.evaluate(self.rows, np.column_stack([a, b]), 2)
        self.p0, self.p1 = x[:, 0], x[:, 1]
        chord = self.p1 - self.p0
        span = b - a
        self.t0 = _directions(d1[:, 0], d2[:, 0], chord, span, leaving=True)
        self.t1 = _directions(d1[:, 1], d2[:, 1], chord, span, leaving=False)
        u = np.arange(1, SAMPLES + 1) / (SAMPLES + 1)
        self.t = a[:, None] + span[:, None] * u
        (self.x,) = bernstein.evaluate(self.rows, self.t, 0)
        poly = np.concatenate([self.p0[:, None], self.x, self.p1[:, None]], axis=1)
        cum = np.cumsum(_norm(np.diff(poly, axis=1)), axis=1)
        self.length = cum[:, -1]
        ok = self.length > 0
        self.s_chord = np.where(ok[:, None], cum[:, :-1] / np.where(ok, self.length, 1.0)[:, None], u)

    def correct(self, cp: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One Newton step of the foot parameters s on the approximants; returns (s, |x - c(s)|)."""
        c, c1, c2 = bernstein.polynomial(cp, s, 2)
        r = c - self.x
        g = _dot(r, c1)
        h = _dot(c1, c1) + _dot(r, c2)
        step = np.where(h > 0, g / np.where(h > 0, h, 1.0), 0.0)
        return np.clip(s - step, 0.0, 1.0), _norm(r)

    def measure(self, cp: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Geometric distance between each piece and its approximant cp, measured both ways."""
        forward = np.full(s.shape, np.inf)
        for _ in range(3):
            s, before = self.correct(cp, s)
            forward = np.minimum(forward, before)
        (c,) = bernstein.polynomial(cp, s, 0)
        forward = np.minimum(forward, _norm(c - self.x))
        p = len(self.a)
        s_ext = np.concatenate([np.zeros((p, 1)), s, np.ones((p, 1))], axis=1)
        t_ext = np.concatenate([self.a[:, None], self.t, self.b[:, None]], axis=1)
        (y,) = bernstein.polynomial(cp, (s_ext[:, 1:] + s_ext[:, :-1]) / 2, 0)
        t = (t_ext[:, 1:] + t_ext[:, :-1]) / 2
        lo, hi = self.a[:, None], self.b[:, None]
        back = np.full(t.shape, np.inf)
        for _ in range(2):
            x, d1, d2 = bernstein.evaluate(self.rows, t, 2)
            r = x - y
            back = np.minimum(back, _norm(r))
            g = _dot(r, d1)
            h = _dot(d1, d1) + _dot(r, d2)
            step = np.where(h > 0, g / np.where(h > 0, h, 1.0), 0.0)
            t = np.clip(t - step, lo, hi)
        (x,) = bernstein.evaluate(self.rows, t, 0)
        back = np.minimum(back, _norm(x - y))
        seq = np.zeros((p, 2 * SAMPLES + 3))
        seq[:, 1:-1:2] = back
        seq[:, 2:-1:2] = forward
        left, mid, right = seq[:, :-2], seq[:, 1:-1], seq[:, 2:]
        bend = 2 * mid - left - right
        peak = (mid >= left) & (mid >= right) & (bend > 0)
        lift = np.where(peak, (right - left) ** 2 / (8 * np.where(peak, bend, 1.0)), 0.0)
        return np.maximum(seq.max(axis=1), (mid + lift).max(axis=1))


def _ends(pc: Pieces, alpha: np.ndarray, beta: np.ndarray) -> np.ndarray:
    return np.stack([pc.p0, pc.p0 + alpha[:, None] * pc.t0, pc.p1 - beta[:, None] * pc.t1, pc.p1], axis=1)


def _solve2(a11, a12, a22, r1, r2, fallback):
    """Solve the symmetric 2x2 systems [[a11, a12], [a12, a22]] x = r row-wise; singular -> fallback."""
    det = a11 * a22 - a12 * a12
    good = det > 1e-12 * a11 * a22
    safe = np.where(good, det, 1.0)
    x1 = np.where(good, (r1 * a22 - a12 * r2) / safe, fallback[0])
    x2 = np.where(good, (a11 * r2 - a12 * r1) / safe, fallback[1])
    return x1, x2


def fit_cubic(pc: Pieces) -> tuple[np.ndarray, np.ndarray]:
    """Cubics with the pieces' end points and tangents, handle lengths fitted to geometric distance.

    A linear least-squares fit at chord-length parameters starts; Gauss-Newton steps on the distances
    along the approximant's normals at the foot points (tangent-distance minimisation, a form of
    Farin §10.10's parameter correction that converges in a few steps) refine the two handle lengths.
    """
    s = pc.s_chord
    limit = 2.0 * pc.length
    third = _norm(pc.p1 - pc.p0) / 3
    b = bernstein.basis(3, s)
    rest = pc.x - (b[..., 0] + b[..., 1])[..., None] * pc.p0[:, None]
    rest -= (b[..., 2] + b[..., 3])[..., None] * pc.p1[:, None]
    alpha, beta = _solve2(
        (b[..., 1] ** 2).sum(axis=1),
        -(b[..., 1] * b[..., 2]).sum(axis=1) * _dot(pc.t0, pc.t1),
        (b[..., 2] ** 2).sum(axis=1),
        (b[..., 1] * _dot(rest, pc.t0[:, None])).sum(axis=1),
        -(b[..., 2] * _dot(rest, pc.t1[:, None])).sum(axis=1),
        (third, third),
    )
    alpha, beta = np.clip(alpha, 0.0, limit), np.clip(beta, 0.0, limit)
    cp = _ends(pc, alpha, beta)
    for _ in range(3):
        s, _ = pc.correct(cp, s)
        c, c1 = bernstein.polynomial(cp, s, 1)
        speed = np.maximum(_norm(c1), 1e-300)
        normal = np.stack([-c1[..., 1], c1[..., 0]], axis=2) / speed[..., None]
        r = _dot(c - pc.x, normal)
        b = bernstein.basis(3, s)
        j1 = b[..., 1] * _dot(normal, pc.t0[:, None])
        j2 = -b[..., 2] * _dot(normal, pc.t1[:, None])
        zero = np.zeros(len(alpha))
        a11, a22 = (j1 * j1).sum(axis=1), (j2 * j2).sum(axis=1)
        damp = 1e-3 * (a11 + a22)
        da, db = _solve2(
            a11 + damp,
            (j1 * j2).sum(axis=1),
            a22 + damp,
            -(j1 * r).sum(axis=1),
            -(j2 * r).sum(axis=1),
            (zero, zero),
        )
        # trust region: on nearly straight pieces the normal distance hardly depends on the handles
        shrink = np.minimum(1.0, 0.2 * pc.length / np.maximum(np.hypot(da, db), 1e-300))
        alpha = np.clip(alpha + shrink * da, 0.0, limit)
        beta = np.clip(beta + shrink * db, 0.0, limit)
        cp = _ends(pc, alpha, beta)
    s, _ = pc.correct(cp, s)
    return cp, pc.measure(cp, s)


def fit_quadratic(pc: Pieces) -> tuple[np.ndarray, np.ndarray]:
    """Quadratics through the pieces' ends with the end tangents' intersection as off-curve point."""
    chord = pc.p1 - pc.p0
    det = _cross(pc.t0, pc.t1)
    size = _norm(chord)
    ok = np.abs(det) > 1e-9
    safe = np.where(ok, det, 1.0)
    alpha = _cross(chord, pc.t1) / safe
    beta = _cross(pc.t0, chord) / safe
    ok &= (alpha > 0) & (beta > 0) & (alpha < 4 * size) & (beta < 4 * size)
    crossing = pc.p0 + alpha[:, None] * pc.t0
    blend = (pc.p0 + pc.t0 * size[:, None] / 2 + pc.p1 - pc.t1 * size[:, None] / 2) / 2
    cp = np.stack([pc.p0, np.where(ok[:, None], crossing, blend), pc.p1], axis=1)
    s = pc.s_chord
    for _ in range(2):
        s, _ = pc.correct(cp, s)
    return cp, pc.measure(cp, s)


FITTERS = {3: fit_cubic, 2: fit_quadratic}


def _equalise(breaks: np.ndarray, errors: np.ndarray, tol: float, order: float, count=None):
    """Breakpoints for ``count`` pieces of (predicted) equal error; ``count`` None: the predicted least.

    Each piece of length h and error e needs (e/tol)^(1/order) pieces of its own; their cumulative sum
    over the parameter is the density the new breakpoints equidistribute.
    """
    need = np.maximum(errors / tol, 1e-6) ** (1.0 / order)
    cum = np.concatenate([[0.0], np.cumsum(need)])
    if count is None:
        count = max(1, int(np.ceil(cum[-1] - 1e-9)))
    new = np.interp(np.linspace(0.0, cum[-1], count + 1), cum, breaks)
    new[0], new[-1] = 0.0, 1.0
    return new


def fit_curves(ctrl: np.ndarray, tol: float, degree: int) -> list[tuple[list[np.ndarray], float]]:
    """Fewest polynomial pieces of ``degree`` (2 or 3) within ``tol`` for each curve of a stack."""
    fitter, order = FITTERS[degree], ORDER[degree]
    m = len(ctrl)
    breaks = [np.array([0.0, 1.0]) for _ in range(m)]
    best: list = [None] * m
    failed = np.zeros(m, dtype=int)
    active = list(range(m))
    while active:
        counts = [len(breaks[i]) - 1 for i in active]
        cidx = np.repeat(active, counts)
        a = np.concatenate([breaks[i][:-1] for i in active])
        b = np.concatenate([breaks[i][1:] for i in active])
        cp, err = fitter(Pieces(ctrl, cidx, a, b))
        starts = np.cumsum(counts) - counts
        worst = np.maximum.reduceat(err, starts)
        still = []
        for i, n, offset, w in zip(active, counts, starts.tolist(), worst.tolist(), strict=True):
            if n == 1 and w <= tol:  # the usual case: one piece is enough
                best[i] = ([cp[offset]], w, 1)
                continue
            e = err[offset : offset + n]
            piece_cp = cp[offset : offset + n]
            if w <= tol:
                best[i] = (list(piece_cp), w, n)
                if n - 1 <= failed[i]:
                    continue
                guess = len(_equalise(breaks[i], e, tol, order)) - 1
                target = max(failed[i] + 1, min(n - 1, guess))
            else:
                failed[i] = n
                guess = len(_equalise(breaks[i], e, tol, order)) - 1
                target = max(n + 1, guess)
                if best[i] is not None and target >= best[i][2]:
                    continue
                if target > MAX_PIECES:
                    raise ValueError(f"max_error {tol:g} needs more than {MAX_PIECES} pieces for one curve")
            breaks[i] = _equalise(breaks[i], e, tol, order, target)
            still.append(i)
        active = still
    return [(pieces, err) for pieces, err, _ in best]
