"""CurveChain and TrueType quadratic splines keep the curve protocol: the chain is its pieces, joined."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.geometry import (
    Bezier,
    CurveChain,
    Line,
    RationalBezier,
    curves_to_cubics,
    flatten_contour,
    quadratic_spline,
)

coordinate = st.floats(-1000, 1000, allow_nan=False).map(lambda v: round(v, 3))
point = st.tuples(coordinate, coordinate)
splines = st.builds(quadratic_spline, point, st.lists(point, min_size=1, max_size=6), point)
inside = st.floats(0.01, 0.99)
S = np.linspace(0.0, 1.0, 41)


def piece_points(spline) -> list[list]:
    """The quadratics of a TrueType run [on, off..., on], with the implied on-curve midpoints."""
    on, *offs, end = np.asarray(spline, float)
    out = []
    for i, off in enumerate(offs):
        nxt = end if i == len(offs) - 1 else (off + offs[i + 1]) / 2
        out.append([on, off, nxt])
        on = nxt
    return out


def polyline_distance(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Distance of each point to the polyline."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    rel = points[:, None, :] - a[None]
    u = np.clip((rel * ab).sum(axis=2) / np.maximum((ab * ab).sum(axis=1), 1e-300), 0, 1)
    return np.hypot(*(rel - u[..., None] * ab).transpose(2, 0, 1)).min(axis=1)


def test_spline_pieces_meet_at_the_implied_midpoints():
    run = [(0, 0), (100, 200), (300, 200), (400, 0), (500, -100)]
    chain = quadratic_spline(run[0], run[1:-1], run[-1])
    assert [c.points.tolist() for c in chain.curves] == [
        [[0, 0], [100, 200], [200, 200]],
        [[200, 200], [300, 200], [350, 100]],
        [[350, 100], [400, 0], [500, -100]],
    ]
    # piece j covers t in [j/3, (j+1)/3]
    np.testing.assert_allclose(chain.point(0.5), chain.curves[1].point(0.5))
    np.testing.assert_allclose(chain.point(np.array([0.0, 1 / 3, 1.0])), [(0, 0), (200, 200), (500, -100)])


@settings(max_examples=40, derandomize=True, deadline=None)
@given(splines)
def test_spline_is_c1_and_its_derivatives_are_the_pieces_scaled(chain):
    """A TrueType run is a uniform quadratic B-spline: with uniform breaks the derivative is continuous."""
    k = len(chain.curves)
    joins = np.arange(1, k) / k
    left = np.array([c.derivative(1.0) for c in chain.curves[:-1]]) * k
    np.testing.assert_allclose(chain.derivative(joins).reshape(-1, 2), left.reshape(-1, 2), atol=1e-9)
    j = np.minimum((S * k).astype(int), k - 1)
    at = list(zip(j, S * k - j, strict=True))
    for order in (1, 2):
        expected = [chain.curves[a].derivative(b, order) * k**order for a, b in at]
        np.testing.assert_allclose(chain.derivative(S, order), expected, rtol=1e-12, atol=1e-9)
    expected_kappa = np.array([chain.curves[a].curvature(b) for a, b in at])
    speed = np.hypot(*chain.derivative(S).T)
    regular = speed > 1e-3 * max(speed.max(), 1e-300)  # curvature near a cusp is ill-conditioned
    np.testing.assert_allclose(chain.curvature(S)[regular], expected_kappa[regular], rtol=1e-9, atol=1e-12)
    assert isinstance(chain.curvature(0.3), float) and chain.point(0.3).shape == (2,)


@settings(max_examples=60, derandomize=True, deadline=None)
@given(splines, inside)
def test_split_halves_are_the_chain_over_each_part(chain, t):
    a, b = chain.split(t)
    np.testing.assert_allclose(a.point(S), chain.point(S * t), atol=1e-9)
    np.testing.assert_allclose(b.point(S), chain.point(t + S * (1 - t)), atol=1e-9)
    np.testing.assert_allclose(a.derivative(S), chain.derivative(S * t) * t, rtol=1e-9, atol=1e-6)
    np.testing.assert_array_equal(a.end, b.start)
    assert len(a.curves) + len(b.curves) in (len(chain.curves), len(chain.curves) + 1)


def test_split_on_a_join_keeps_the_pieces():
    chain = quadratic_spline((0, 0), [(0, 100), (100, 100), (100, 0)], (200, 0))
    a, b = chain.split(1 / 3)
    assert a.curves == chain.curves[:1] and b.curves == chain.curves[1:]
    c, d = b.split(0.25)  # halfway through b's first piece, of two
    np.testing.assert_allclose(c.point(S), b.point(S * 0.25), atol=1e-12)
    np.testing.assert_allclose(d.breaks, [0, 1 / 3, 1])


@settings(max_examples=40, derandomize=True, deadline=None)
@given(splines)
def test_bounds_are_tight_and_extrema_are_where_a_coordinate_turns(chain):
    x0, y0, x1, y1 = chain.bounds()
    pts = chain.point(np.linspace(0, 1, 2001))
    eps = 1e-9 * (1 + np.abs(pts).max())
    assert np.all(pts >= (x0 - eps, y0 - eps)) and np.all(pts <= (x1 + eps, y1 + eps))
    np.testing.assert_allclose([x0, y0], pts.min(axis=0), atol=1e-2)
    np.testing.assert_allclose([x1, y1], pts.max(axis=0), atol=1e-2)
    t = chain.extrema()
    assert np.all(np.diff(t) >= 0) and np.all((t > 0) & (t < 1))
    if len(t):
        d = chain.derivative(t).reshape(-1, 2)
        assert np.all(np.abs(d).min(axis=1) <= 1e-6 * (1 + np.abs(chain.derivative(S)).max()))


@settings(max_examples=40, derandomize=True, deadline=None)
@given(splines, point)
def test_nearest_is_the_best_of_the_pieces_at_its_chain_parameter(chain, p):
    t, d = chain.nearest(p)
    assert np.isclose(np.hypot(*(chain.point(t) - p)), d, rtol=1e-9, atol=1e-9)
    assert d == min(c.nearest(p)[1] for c in chain.curves)


def test_nearest_on_the_chain_finds_a_point_on_it():
    chain = quadratic_spline((0, 0), [(0, 100), (100, 100), (100, 0)], (200, 0))
    q = chain.point(0.8)
    t, d = chain.nearest(q)
    assert d < 1e-9 and abs(t - 0.8) < 1e-9


@settings(max_examples=40, derandomize=True, deadline=None)
@given(splines)
def test_flatten_is_within_tolerance_of_the_whole_chain(chain):
    poly = chain.flatten(0.1)
    np.testing.assert_array_equal(poly[0], chain.start)
    np.testing.assert_array_equal(poly[-1], chain.end)
    assert polyline_distance(chain.point(np.linspace(0, 1, 601)), poly).max() <= 0.1
    # the same polyline as the pieces flattened as a contour
    np.testing.assert_array_equal(poly, flatten_contour(list(chain.curves), 0.1))


@settings(max_examples=40, derandomize=True, deadline=None)
@given(st.lists(point, min_size=3, max_size=8))
def test_quadratic_run_converts_exactly(run):
    chain = quadratic_spline(run[0], run[1:-1], run[-1])
    quads, error = chain.to_quadratics(1e-6)
    assert error == 0.0
    np.testing.assert_allclose(np.array(quads), piece_points(run), atol=1e-12)
    cubics, error = chain.to_cubics(1e-6)
    assert error == 0.0 and len(cubics) == len(quads)
    np.testing.assert_allclose(np.array([Bezier(q).elevate().points for q in quads]), cubics, atol=1e-9)


def test_a_mixed_chain_converts_piece_by_piece_with_the_largest_error():
    conic = RationalBezier([(100, 0), (200, 0), (200, 100)], [1, 0.3, 1])
    pieces = [Line((0, 0), (100, 0)), conic, Bezier([(200, 100), (200, 200), (100, 200)])]
    chain = CurveChain(pieces)
    cubics, error = chain.to_cubics(0.01)
    alone = curves_to_cubics(pieces, 0.01)
    assert len(cubics) == sum(len(c) for c, _ in alone)
    assert error == max(e for _, e in alone) and 0 < error <= 0.01
    np.testing.assert_allclose(cubics[0], Line((0, 0), (100, 0)).to_cubics(1)[0][0])
    # a chain inside a chain opens up too
    nested = CurveChain([CurveChain(pieces[:2]), pieces[2]])
    assert np.array_equal(np.vstack(nested.to_cubics(0.01)[0]), np.vstack(cubics))


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: CurveChain([]), "at least one curve"),
        (lambda: CurveChain([Line((0, 0), (1, 0)), Line((2, 0), (3, 0))]), "does not start"),
        (lambda: CurveChain([Line((0, 0), (1, 0))], [0, 0.5]), "breaks"),
        (lambda: quadratic_spline((0, 0), [], (1, 0)), "off-curve"),
        (lambda: quadratic_spline((0, 0), [(np.nan, 1)], (1, 0)), "finite"),
        (lambda: quadratic_spline((0, 0), [(0, 1)], (1, 0)).split(1.0), "inside"),
        (lambda: quadratic_spline((0, 0), [(0, 1)], (1, 0)).point(1.5), "within"),
    ],
)
def test_bad_input_is_a_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        make()
