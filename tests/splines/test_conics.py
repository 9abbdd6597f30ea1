import math

import numpy as np
import pytest

from core.geometry import RationalBezier
from core.splines import conics


def arc(apex_weight, f0, f1):
    apex, w = apex_weight
    return RationalBezier([f0, apex, f1], [1.0, w, 1.0])


CENTRE = np.array([0.3, -0.2])


def on_circle(a, r=2.0):
    return CENTRE + r * np.array([math.cos(a), math.sin(a)])


def radius_error(curve, r=2.0):
    t = np.linspace(0, 1, 201)
    return np.abs(np.hypot(*(curve.point(t) - CENTRE).T) - r).max()


def test_arc_by_tangent_is_an_exact_circle():
    """T-5.4: centre (0.3, -0.2), R = 2, from 0.4 to 1.9 rad, exact tangent: weight cos(0.75)."""
    f0, f1 = on_circle(0.4), on_circle(1.9)
    tangent = np.array([-math.sin(0.4), math.cos(0.4)])
    apex, w = conics.tangent_arc(f0, f1, tangent)
    assert w == pytest.approx(math.cos(0.75), abs=1e-15)
    assert radius_error(arc((apex, w), f0, f1)) < 1e-12


def test_arcs_by_radius_and_by_centre_agree_with_the_tangent_arc():
    f0, f1 = on_circle(0.4), on_circle(1.9)
    by_tangent = conics.tangent_arc(f0, f1, np.array([-math.sin(0.4), math.cos(0.4)]))
    for apex, w in (conics.radius_arc(f0, f1, 2.0), conics.centre_arc(f0, f1, CENTRE)):
        assert np.allclose(apex, by_tangent[0], atol=1e-12) and w == pytest.approx(by_tangent[1], abs=1e-13)
    # negative radius: the mirror arc, turning right
    apex, w = conics.radius_arc(f0, f1, -2.0)
    mid = (f0 + f1) / 2
    assert np.allclose(apex - mid, -(by_tangent[0] - mid), atol=1e-12)


def test_weight_cos_half_angle_is_a_circle():
    """Conic weight cos(half angle) on an isosceles triangle = exact circle (radius error < 1e-9)."""
    for sweep in (0.1, 1.0, math.pi / 2, 2.5, 3.0):
        f0, f1 = on_circle(0.0), on_circle(sweep)
        apex = CENTRE + 2.0 / math.cos(sweep / 2) * np.array([math.cos(sweep / 2), math.sin(sweep / 2)])
        assert radius_error(arc(conics.general(f0, f1, apex, math.cos(sweep / 2)), f0, f1)) < 1e-9


def test_fig_5_16_ellipse():
    """T-5.7: a = 20, b = 1 with the printed end points, in the ellipse's plane (X, Y are M + axis)."""
    m = np.array([0.0, 0.0, 2.0])
    x = np.array([0.990033, -0.099335, 2.099833]) - m
    y = np.array([0.109252, 0.989038, 1.900665]) - m
    fi = np.array([18.967819, -2.184863, 3.943775]) - m
    fj = np.array([-7.476452, 1.674027, 1.144135]) - m
    f0, f1 = np.array([fi @ x, fi @ y]), np.array([fj @ x, fj @ y])
    apex, w = conics.elliptic_arc(f0, f1, np.zeros(2), 20.0, 1.0, 0.0)
    assert 2 * w == pytest.approx(0.86318, abs=5e-5)
    assert 2 * w == pytest.approx(2 * math.cos(math.radians(128.8633) / 2), abs=5e-5)
    curve = arc((apex, w), f0, f1)
    p = curve.point(np.linspace(0, 1, 101))
    assert np.abs((p[:, 0] / 20) ** 2 + p[:, 1] ** 2 - 1).max() < 2e-5
    mid = math.radians((-16.3632 + 112.5001) / 2)  # u = 1/2 meets the ellipse at the mid eccentric angle
    assert np.allclose(curve.point(0.5), [20 * math.cos(mid), math.sin(mid)], atol=1e-4)


def test_elliptic_arc_on_the_ellipse_is_exact():
    angle, rx, ry, c = 0.3, 50.0, 12.0, np.array([5.0, -3.0])
    ax, ay = np.array([math.cos(angle), math.sin(angle)]), np.array([-math.sin(angle), math.cos(angle)])

    def at(t):
        return c + rx * math.cos(t) * ax + ry * math.sin(t) * ay

    f0, f1 = at(2.0), at(-0.4)  # clockwise, 2.4 rad
    curve = arc(conics.elliptic_arc(f0, f1, c, rx, ry, angle), f0, f1)
    q = curve.point(np.linspace(0, 1, 101)) - c
    assert np.abs(((q @ ax) / rx) ** 2 + ((q @ ay) / ry) ** 2 - 1).max() < 1e-12


def test_conic_through_a_point():
    """T-5.10: F = (0,0), (4,0), C = (1,1.5), gamma = 2 (weight 1): Q(u) = C exactly."""
    f0, f1, c = np.array([0.0, 0.0]), np.array([4.0, 0.0]), np.array([1.0, 1.5])
    curve = arc(conics.through_point(f0, f1, c, 1.0), f0, f1)
    u = np.hypot(*c) / (np.hypot(*c) + np.hypot(*(f1 - c)))
    assert np.allclose(curve.point(u), c, atol=1e-14)


@pytest.mark.parametrize(
    "make",
    [
        lambda f0, f1: conics.radius_arc(f0, f1, 0.4),  # radius below half the chord
        lambda f0, f1: conics.centre_arc(f0, f1, (f0 + f1) / 2),  # a half circle
        lambda f0, f1: conics.tangent_arc(f0, f1, np.array([0.0, -1.0])),  # tangent at 90 degrees
        lambda f0, f1: conics.elliptic_arc(f0, f1, np.array([0.5, 0.0]), 0.5, 0.2, 0.0),  # 180 degrees
        lambda f0, f1: conics.general(f0, f1, np.array([0.5, 1.0]), 0.0),
        lambda f0, f1: conics.through_point(f0, f1, np.array([2.0, 1.0]), 0.7, 1.2),
    ],
)
def test_impossible_arcs_are_value_errors(make):
    with pytest.raises(ValueError):
        make(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
