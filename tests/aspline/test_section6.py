"""Bajaj-Xu III Section 6 examples (L480-504) as golden values, from the seed digest 03 §9."""

from math import comb

import numpy as np
import pytest

from core.aspline import bernstein, handles, rational, rectangle
from core.aspline.cell import EdgeData, cross, normal
from core.aspline.curve import ImplicitArc, curve_of
from core.aspline.families import Family, build, interval

# Two unit circles centred (0, 1) and (0, -1) traced as an "S"; r2[4] corrected to (0, 1) (digest §10 #9).
V = np.array([(1, 1), (0, 2), (-1, 1), (1, -1), (0, -2), (-1, -1)], float)
R1 = np.array([(0, 1), (-1, 0), (0, -1), (0, -1), (-1, 0), (0, 1)], float)
R2 = np.array([(-1, 0), (0, -1), (1, 0), (-1, 0), (0, 1), (1, 0)], float)
SQ = np.sqrt(0.5)


def monomial(b: np.ndarray) -> np.ndarray:
    """Monomial coefficients c[p, q] of u^p v^q of a tensor Bernstein net (digest §2.2)."""

    def to_power(k: int) -> np.ndarray:
        return np.array(
            [
                [comb(k, i) * comb(k - i, p - i) * (-1) ** (p - i) if p >= i else 0 for p in range(k + 1)]
                for i in range(k + 1)
            ],
            float,
        )

    return to_power(b.shape[0] - 1).T @ b @ to_power(b.shape[1] - 1)


def edge(i: int) -> EdgeData:
    k = [float(R2[j] @ normal(R1[j] / np.linalg.norm(R1[j]))) for j in (i, i + 1)]
    return EdgeData.make(V[i], R1[i], V[i + 1], R1[i + 1], *k)


def test_edge_classes():
    assert [edge(i).convex() for i in range(5)] == [True, True, False, True, True]


def test_thm41_lambda_2_on_e0():
    piece = build(Family.G1_CONVEX_D4, edge(0), 2.0)
    np.testing.assert_allclose(piece.cell.p2, (2, 3))
    np.testing.assert_allclose(piece.cell.p3, (-1, 0))
    np.testing.assert_allclose(piece.b, [[0, -0.5], [1, 0]])
    points, weights = rational.rational_form(piece.b, piece.cell)
    np.testing.assert_allclose(points, [(1, 1), (1, 2), (0, 2)], atol=1e-12)
    np.testing.assert_allclose(weights, [1, 3 / (2 * np.sqrt(2)), 1])
    # the farthest point from the chord is k h' with k = w / (1 + w), h' = 1/sqrt(2)
    t = np.linspace(0, 1, 20001)
    deviation = np.abs((curve_of(piece).point(t) - V[0]) @ normal((V[1] - V[0]) / np.sqrt(2))).max()
    assert deviation == pytest.approx(0.36396, abs=1e-5)


def test_thm41_family_excludes_the_circle():
    """The circle's midpoint lies outside E1: the handle cannot put the curve through it (§3.1)."""
    piece = build(Family.G1_CONVEX_D4, edge(0), 2.0)
    assert np.isnan(handles._raw_value(piece, np.array([SQ, 1 + SQ])))


def test_thm42_on_e2():
    piece = build(Family.G1_NONCONVEX_D4, edge(2), -1.0, SQ)
    np.testing.assert_allclose(piece.cell.p2, (-1, 0), atol=1e-12)
    np.testing.assert_allclose(piece.cell.p3, (1, 0), atol=1e-12)
    np.testing.assert_allclose(piece.b, [[0, 0, -1], [1, 0, 0]], atol=1e-15)
    curve = curve_of(piece)
    for v, expected in ((0.25, (-0.8, 0.65)), (0.5, (0.0, 0.0)), (0.75, (0.8, -0.65))):
        c0, c1 = piece.b @ bernstein.bernstein(2, v)  # u(v) = C0 / (C0 - C1), digest §5.1
        u = c0 / (c0 - c1)
        np.testing.assert_allclose(piece.cell.to_xy(u, v), expected, atol=1e-12)
        assert curve.nearest(expected)[1] < 1e-9


@pytest.mark.parametrize("i", [0, 1, 3, 4])
def test_thm43_b20_1_is_the_exact_circle(i):
    piece = build(Family.G2_CONVEX_D4, edge(i), 1.0)
    assert piece.b[1, 0] == pytest.approx(1) and piece.b[2, 1] == pytest.approx(1)
    assert piece.b[1, 1] == pytest.approx(1)
    arc = ImplicitArc(piece)
    t = np.linspace(0, 1, 101)
    centre = (0, 1) if i < 3 else (0, -1)
    np.testing.assert_allclose(np.hypot(*(arc.point(t) - centre).T), 1, atol=1e-12)
    np.testing.assert_allclose(np.abs(arc.curvature(t)), 1, atol=1e-8)


def test_thm44_on_e2():
    piece = build(Family.G2_NONCONVEX_D4, edge(2), 1.0, SQ)
    np.testing.assert_allclose(piece.b, [[0, 0, -1], [2, 0, -2], [1, 0, 0]], atol=1e-12)
    assert abs(piece.implicit(np.zeros(2))) < 1e-14


def test_thm51_on_e0():
    alpha, beta, cell = rectangle.slopes(edge(0), 1.0)
    np.testing.assert_allclose(cell.p1, (1 - SQ, 1 - SQ), atol=1e-12)
    np.testing.assert_allclose(cell.p2, (1 + SQ, 1 + SQ), atol=1e-12)
    np.testing.assert_allclose(cell.p3, (-SQ, 2 - SQ), atol=1e-12)
    assert (alpha, beta) == pytest.approx((SQ, -SQ))
    # corrected (5.3): the printed conic term would give -0.79289
    assert interval(Family.G1_CONVEX_D3, edge(0), 1.0)[1] == pytest.approx(SQ - 1)
    alpha, beta, _ = rectangle.slopes(edge(0), 0.2)
    assert alpha == pytest.approx(5 * SQ)
    assert interval(Family.G1_CONVEX_D3, edge(0), 0.2)[1] == pytest.approx(1.0)


def test_thm51_conic_member_is_a_conic():
    """At the corrected b11* conic term the u^2 v coefficient vanishes and the piece is a conic."""
    alpha, beta, _ = rectangle.slopes(edge(0), 1.0)
    conic = alpha * (1 + 1 / (2 * beta)) - 0.5
    assert abs(monomial(rectangle.thm51_net(alpha, beta, conic))[2, 1]) < 1e-12
    cell = rectangle.slopes(edge(0), 1.0)[2]
    assert len(rational.rational_form(rectangle.thm51_net(alpha, beta, conic), cell)[1]) == 3


def test_thm52_on_e2():
    alpha, beta, _ = rectangle.slopes(edge(2), 1.0)
    assert (alpha, beta) == pytest.approx((np.sqrt(2), np.sqrt(2)))
    assert rectangle.thm52_lower(alpha, beta) == pytest.approx(-2 * np.sqrt(2) / 3)
    piece = build(Family.G1_NONCONVEX_D3, edge(2), 0.0, 1.0)
    np.testing.assert_allclose(piece.b, [[1, -1], [1.88562, 0], [0, -1.88562], [1, -1]], atol=1e-5)
    np.testing.assert_allclose(bernstein.gradient(piece.b, 0.5, 0.5), (-1.41421, -1.91421), atol=1e-5)
    # the (3,1) piece is a rational cubic once the vanishing top coefficient is removed (5.6)
    assert len(rational.rational_form(piece.b, piece.cell)[1]) == 4
    alpha, beta, _ = rectangle.slopes(edge(2), 0.2)
    assert rectangle.thm52_lower(alpha, beta) == pytest.approx(-2.95483, abs=1e-5)


def test_thm52_members_share_the_common_point():
    for b20 in (-0.9, 0.0, 1.0, 10.0):
        curve = curve_of(build(Family.G1_NONCONVEX_D3, edge(2), b20, 1.0))
        assert curve.nearest((0.0, 0.0))[1] < 1e-9


def chain(kind: str, eps: float | None = None):
    """The Fig. 6.1 chains (a)-(d) with the digest's parameters."""
    out = []
    for i in range(5):
        e, convex = edge(i), edge(i).convex()
        if kind == "G1D4":
            piece = build(Family.G1_CONVEX_D4, e, 2.0) if convex else build(Family("4.2"), e, -1.0, SQ)
        elif kind == "G2D4":
            piece = build(Family.G2_CONVEX_D4, e, 0.5) if convex else build(Family("4.4"), e, 1.0, SQ)
        else:
            f = Family.G1_CONVEX_D3 if convex else Family.G1_NONCONVEX_D3
            lo, hi = interval(f, e, eps)
            piece = build(f, e, hi - 0.5 if convex else lo + 0.5, eps)
        out.append(piece)
    return [curve_of(p) for p in out]


@pytest.mark.parametrize(("kind", "eps"), [("G1D4", None), ("G2D4", None), ("G1D3", 1.0), ("G1D3", 0.2)])
def test_fig61_chains_join(kind, eps):
    curves = chain(kind, eps)
    for a, b in zip(curves[:-1], curves[1:], strict=True):
        np.testing.assert_allclose(a.end, b.start, atol=1e-12)
        ta, tb = a.derivative(1.0), b.derivative(0.0)
        assert abs(cross(ta, tb)) / (np.linalg.norm(ta) * np.linalg.norm(tb)) < 1e-9
        assert ta @ tb > 0
        if kind == "G2D4":
            assert a.curvature(1.0) == pytest.approx(b.curvature(0.0), abs=1e-7)


def test_thm52_family_ends_at_lo_not_b20_star():
    """Between b20* and lo the D3 curve has 3 inflections (digest §10 #13), so the interval stops at lo."""
    alpha, beta, cell = rectangle.slopes(edge(2), 1.0)
    lo = rectangle.thm52_lower(alpha, beta)
    u = np.linspace(0, 1, 20001)

    def turns(b20):
        p = cell.to_xy(u, rectangle.graph(rectangle.thm52_net(alpha, beta, b20), u))
        d = np.diff(p, axis=0)
        turn = d[:-1, 0] * d[1:, 1] - d[:-1, 1] * d[1:, 0]
        s = np.sign(turn[np.abs(turn) > 1e-9 * np.abs(turn).max()])
        return int(np.sum(s[1:] != s[:-1]))

    assert turns(lo - 0.05) == 3
    assert turns(lo + 0.05) == 1
