"""Export conversions: the counts the issue asks for and the digest's conversion cases (04 D§13, T33-T38)."""

import numpy as np
import pytest
from fontTools.cu2qu import curve_to_quadratic

from core.geometry import Bezier, RationalBezier, curves_to_cubics, curves_to_quadratics, hausdorff


def arc(radius, start, sweep, centre=(0.0, 0.0)):
    """Circular arc of ``sweep`` (< pi) as a conic with weight cos(sweep/2) (Farin §13.7)."""
    half = sweep / 2
    cx, cy = centre
    ends = [(cx + radius * np.cos(a), cy + radius * np.sin(a)) for a in (start, start + sweep)]
    apex = (
        cx + radius / np.cos(half) * np.cos(start + half),
        cy + radius / np.cos(half) * np.sin(start + half),
    )
    return RationalBezier([ends[0], apex, ends[1]], [1, np.cos(half), 1])


def circle(radius):
    return [arc(radius, k * np.pi / 2, np.pi / 2) for k in range(4)]


def radial_error(pieces, radius, samples=2001):
    t = np.linspace(0, 1, samples)
    return max(np.abs(np.hypot(*Bezier(p).point(t).T) - radius).max() for p in pieces)


def test_circle_of_radius_500_takes_exactly_4_cubics_at_0_2():
    results = curves_to_cubics(circle(500), 0.2)
    assert [len(pieces) for pieces, _ in results] == [1, 1, 1, 1]
    errors = [err for _, err in results]
    # the classical handle (4/3)tan(22.5deg) gives 0.135; the best possible single cubic 0.098 (Farin T33)
    assert 0.098 <= max(errors) <= 0.135
    assert radial_error([p for pieces, _ in results for p in pieces], 500) <= max(errors) * 1.002


def test_circle_below_the_best_single_cubic_error_takes_8():
    results = curves_to_cubics(circle(500), 0.09)
    assert sum(len(pieces) for pieces, _ in results) == 8


@pytest.mark.parametrize("method", ["to_cubics", "to_quadratics"])
def test_counts_never_grow_with_the_tolerance(method):
    conic = RationalBezier([(0, 0), (300, 500), (700, 0)], [1, 0.45, 1])
    counts = [len(getattr(conic, method)(tol)[0]) for tol in (0.01, 0.03, 0.1, 0.3, 1.0, 3.0)]
    assert counts == sorted(counts, reverse=True) and counts[0] > counts[-1]


@pytest.mark.parametrize(("tol", "count"), [(1e-3, 2), (2e-2, 1)])
def test_t33_semicircle(tol, count):
    """Unit semicircle: 2 cubics are within 1e-3 (2.7e-4 with k = 0.552285), one cubic at best 1.32e-2."""
    semi = RationalBezier([(1, 0), (1, 2), (-1, 2), (-1, 0)], [1, 1 / 3, 1 / 3, 1])
    assert np.allclose(np.hypot(*semi.point(np.linspace(0, 1, 101)).T), 1)
    pieces, err = semi.to_cubics(tol)
    assert len(pieces) == count and err <= tol
    assert radial_error(pieces, 1.0) <= err * 1.002


def test_t35_hausdorff_of_the_classical_quarter_circle():
    k = 0.552285
    quarter = arc(1.0, 0.0, np.pi / 2)
    cubic = Bezier([(1, 0), (1, k), (k, 1), (0, 1)])
    assert hausdorff(quarter, cubic, samples=4001) == pytest.approx(2.725e-4, rel=2e-3)


def test_t37_parabola_on_the_conic_polygon():
    conic = RationalBezier([(0, 0), (1, 3), (5, 0)], [1, 0.6, 1])
    assert hausdorff(conic, Bezier(conic.points), samples=4001) == pytest.approx(0.3854, abs=1e-4)
    assert len(conic.to_quadratics(0.39)[0]) == 1  # the tangent-intersection parabola itself
    pieces, err = conic.to_quadratics(0.38)
    assert len(pieces) == 2 and err <= 0.38


@pytest.mark.parametrize(
    ("points", "w", "shoulder_error"),
    [
        ([(0, 0), (1, 3), (5, 0)], 0.6, 2.67e-3),
        ([(0, 0), (1, 3), (5, 0)], 1.8, 6.45e-3),
        ([(0, 0), (4, 4), (5, 0)], 0.3, 9.17e-3),
    ],
)
def test_t38_one_cubic_does_better_than_the_shoulder_construction(points, w, shoulder_error):
    """D§13.4's cubic (handles lambda = 4w/(3(1+w)) of the legs) matches the shoulder point; the fitted
    cubic is one piece with no larger an error."""
    conic = RationalBezier(points, [1, w, 1])
    pieces, err = conic.to_cubics(shoulder_error)
    assert len(pieces) == 1 and err <= shoulder_error
    lam = 4 * w / (3 * (1 + w))
    b = np.asarray(points, dtype=float)
    shoulder = Bezier([b[0], b[0] + lam * (b[1] - b[0]), b[2] + lam * (b[1] - b[2]), b[2]])
    assert hausdorff(conic, shoulder, samples=4001) == pytest.approx(shoulder_error, rel=2e-3)


def test_rational_cubic_with_tension_converts_within_tolerance():
    """A Sarfraz rational cubic (weights 1, v/3, w/3, 1 with v = w = 8: pulled towards its chord)."""
    curve = RationalBezier([(0, 0), (100, 400), (600, 400), (700, 0)], [1, 8 / 3, 8 / 3, 1])
    pieces, err = curve.to_cubics(0.1)
    assert err <= 0.1 and len(pieces) >= 2
    fewer = [np.asarray(p) for p in curves_to_cubics([curve], 0.1)[0][0]]
    assert len(fewer) == len(pieces)


def test_quadratics_for_cubics_never_more_than_cu2qu():
    rng = np.random.default_rng(7)
    cubics = rng.uniform(0, 800, size=(40, 4, 2))
    for tol in (0.25, 1.0):
        ours = curves_to_quadratics([Bezier(c) for c in cubics], tol)
        for c, (pieces, err) in zip(cubics, ours, strict=True):
            assert len(pieces) <= len(curve_to_quadratic(c.tolist(), tol)) - 2
            assert err <= tol


def test_conics_to_quadratics_at_equal_halvings_share_implied_points():
    """D§13.3: a circle within 0.25 units at radius 500 needs few quadratics per quarter, all on-curve
    points exactly on the circle."""
    results = curves_to_quadratics(circle(500), 0.25)
    pieces = [p for ps, _ in results for p in ps]
    ends = np.array([p[0] for p in pieces])
    assert np.allclose(np.hypot(*ends.T), 500)
    assert radial_error(pieces, 500) <= max(e for _, e in results) * 1.002 <= 0.25
