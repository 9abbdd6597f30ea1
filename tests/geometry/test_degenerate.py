"""Degenerate and hostile input: a valid result or a clear ValueError, never NaN or inf."""

import numpy as np
import pytest

from core.geometry import Bezier, Line, RationalBezier, arc_length, curves_to_cubics, hausdorff

QUARTER_W = [1, np.sqrt(0.5), 1]


def finite_everything(curve):
    """Every protocol operation gives finite numbers."""
    t = np.linspace(0, 1, 11)
    values = [curve.point(t), curve.derivative(t), curve.derivative(t, 2), curve.curvature(t)]
    values += [np.array(curve.bounds()), curve.extrema(), np.array(curve.nearest((3.0, -2.0)))]
    values += [curve.flatten(0.1), np.array(curve.split(0.3)[0].points)]
    cubics, e1 = curve.to_cubics(0.1)
    quads, e2 = curve.to_quadratics(0.1)
    values += [np.array(cubics), np.array(quads), np.array([e1, e2, arc_length(curve)])]
    for v in values:
        assert np.all(np.isfinite(v))
    assert e1 <= 0.1 and e2 <= 0.1


@pytest.mark.parametrize(
    "curve",
    [
        Bezier([(5, 5)] * 4),  # a point
        Line((2, 2), (2, 2)),
        RationalBezier([(1, 1)] * 3, [1, 3, 1]),
        Bezier([(0, 0), (0, 0), (100, 50), (200, 0)]),  # coincident handle at the start
        Bezier([(0, 0), (100, 50), (200, 0), (200, 0)]),  # ... and at the end
        Bezier([(0, 0), (0, 0), (200, 0), (200, 0)]),  # straight with both handles retracted
        Bezier([(0, 0), (300, 0), (100, 0), (400, 0)]),  # collinear, doubling back
        Bezier([(1, 0), (-1, 1), (1, 1), (-1, 0)]),  # cusp (Farin T5)
        RationalBezier([(0, 0), (100, 100), (200, 0)], [1, 1e-6, 1]),  # almost the chord
        RationalBezier([(0, 0), (100, 100), (200, 0)], [1, 1e6, 1]),  # almost the polygon
        RationalBezier([(0, 0), (0, 0), (200, 0)], [1, 0.5, 1]),
    ],
    ids=repr,
)
def test_degenerate_curves_give_finite_results(curve):
    finite_everything(curve)


@pytest.mark.parametrize("scale", [1e-7, 1e7])
def test_tiny_and_huge_coordinates(scale):
    arc = RationalBezier(np.array([(1, 0), (1, 1), (0, 1)]) * scale + scale, QUARTER_W)
    finite_everything(arc)
    assert np.allclose(arc.curvature(np.linspace(0, 1, 5)), 1 / scale, rtol=1e-9)
    cubics, err = arc.to_cubics(0.1)
    # a quarter circle of radius r needs err ~ r * 1.96e-4 per cubic (Farin T33/T35): about 15 at 1e7
    assert (len(cubics) == 1) == (scale < 1) and err <= 0.1
    poly = arc.flatten(0.05)
    assert np.all(np.isfinite(poly)) and np.allclose(poly[[0, -1]], [arc.start, arc.end])


@pytest.mark.parametrize(
    "make",
    [
        lambda: Bezier([(0, 0), (np.nan, 1), (2, 0)]),
        lambda: Bezier([(0, 0), (np.inf, 1), (2, 0)]),
        lambda: Bezier([(0, 0)]),
        lambda: Bezier([(0, 0, 0), (1, 1, 1)]),
        lambda: Bezier([(0, 0), (1e13, 0)]),
        lambda: Line((0, 0), (np.nan, 0)),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, 0, 1]),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, -0.5, 1]),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, np.nan, 1]),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, np.inf, 1]),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, 1]),
        lambda: RationalBezier([(0, 0), (1, 1), (2, 0)], [1, 1e-13, 1]),
    ],
)
def test_bad_construction_is_a_value_error(make):
    with pytest.raises(ValueError):
        make()


CUBIC = Bezier([(0, 0), (10, 20), (30, 20), (40, 0)])
CONIC = RationalBezier([(0, 0), (10, 20), (40, 0)], [1, 0.7, 1])


@pytest.mark.parametrize(
    "call",
    [
        lambda: CUBIC.point(1.5),
        lambda: CUBIC.point(-0.1),
        lambda: CUBIC.point(np.nan),
        lambda: CUBIC.derivative(0.5, 0),
        lambda: CUBIC.split(0.0),
        lambda: CUBIC.split(1.0),
        lambda: CUBIC.nearest((np.nan, 0)),
        lambda: CUBIC.nearest((1, 2, 3)),
        lambda: CUBIC.flatten(0),
        lambda: CUBIC.flatten(-1),
        lambda: CUBIC.flatten(np.nan),
        lambda: CUBIC.flatten(1e-12),  # too many points
        lambda: CONIC.to_cubics(0),
        lambda: CONIC.to_cubics(np.inf),
        lambda: CONIC.to_cubics(1e-14),  # below rounding at this size
        lambda: CONIC.to_quadratics(1e-14),
        lambda: CUBIC.to_quadratics(1e-14),
        lambda: CUBIC.segment(0.5, 0.5),
        lambda: hausdorff(CUBIC, CONIC, samples=1),
    ],
)
def test_bad_arguments_are_value_errors(call):
    with pytest.raises(ValueError):
        call()


def test_exact_kinds_ignore_a_tiny_tolerance():
    """A line, quadratic or cubic converts exactly, whatever the tolerance."""
    [(cubics, err)] = curves_to_cubics([CUBIC], 1e-14)
    assert err == 0 and np.array_equal(cubics[0], CUBIC.points)
    line = Line((0, 0), (3, 6))
    assert np.allclose(line.to_cubics(1e-14)[0][0], [(0, 0), (1, 2), (2, 4), (3, 6)])
    assert np.allclose(line.to_quadratics(1e-14)[0][0], [(0, 0), (1.5, 3), (3, 6)])
