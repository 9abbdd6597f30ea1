"""Error-bounded fitting of polygonal chains by G1 A-splines (Bajaj-Xu III §2): the fitted outline lies
within epsilon of the chain both ways, interpolates its nodes, joins G1 at smooth nodes, and degenerate
chains give a clear error or a valid fallback."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.aspline.chain import polyline_distance
from core.aspline.fit import fit_chain
from core.model import NodeType, SegmentKind
from core.splines import build_contour

SETTINGS = settings(max_examples=8, derandomize=True, deadline=None)


def symmetric_distance(result, chain: np.ndarray, closed: bool) -> float:
    """Hausdorff distance between the chain and the fitted curves, from dense samples of the curves."""
    curves = build_contour(result.contour)
    samples = np.vstack([c.point(np.linspace(0, 1, 100)) for c in curves])
    line = np.vstack([chain, chain[:1]]) if closed else chain
    return max(polyline_distance(samples, line).max(), polyline_distance(chain, samples).max())


@st.composite
def blobs(draw):
    """A closed star-shaped chain: a radius with a few random harmonics, sampled like a pixel boundary."""
    n = draw(st.integers(60, 400))
    radius = draw(st.floats(20, 300))
    th = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.full(n, radius)
    for k in range(2, 6):
        r += radius * draw(st.floats(-0.08, 0.08)) * np.cos(k * th + draw(st.floats(0, 6.3)))
    return np.c_[r * np.cos(th), r * np.sin(th)]


@SETTINGS
@given(blobs(), st.sampled_from([0.3, 1.0, 2.5]))
def test_fitted_outline_is_within_epsilon_of_the_chain(chain, eps):
    result = fit_chain(chain, eps)
    assert result.bound == eps
    assert result.error <= eps
    assert symmetric_distance(result, chain, True) <= eps * (1 + 1e-6)


@SETTINGS
@given(blobs())
def test_fitted_outline_interpolates_its_nodes_and_joins_g1(chain):
    result = fit_chain(chain, 1.0)
    contour = result.contour
    np.testing.assert_allclose([(n.x, n.y) for n in contour.nodes], chain[result.vertices])
    curves = build_contour(contour)
    n = len(curves)
    for i, node in enumerate(contour.nodes):
        before, after = curves[i - 1], curves[i]
        np.testing.assert_allclose(before.end, node.pos, atol=1e-9)
        np.testing.assert_allclose(after.start, node.pos, atol=1e-9)
        if node.type is NodeType.SMOOTH:
            a, b = before.derivative(1.0), after.derivative(0.0)
            assert abs(a[0] * b[1] - a[1] * b[0]) / (np.linalg.norm(a) * np.linalg.norm(b)) < 1e-9
    assert n == len(result.vertices)


def test_collinear_chain_becomes_one_line():
    chain = np.c_[np.linspace(0, 50, 26), np.linspace(0, 20, 26)]
    result = fit_chain(chain, 0.5, closed=False)
    assert [s.kind for s in result.contour.segments] == [SegmentKind.LINE]
    assert result.error < 1e-9


def test_square_keeps_straight_sides_and_corners():
    side = np.linspace(0, 40, 41)[:-1]
    chain = np.vstack(
        [
            np.c_[side, 0 * side],
            np.c_[0 * side + 40, side],
            np.c_[40 - side, 0 * side + 40],
            np.c_[0 * side, 40 - side],
        ]
    )
    result = fit_chain(chain, 0.5)
    assert [s.kind for s in result.contour.segments] == [SegmentKind.LINE] * 4
    assert all(n.type is NodeType.CORNER for n in result.contour.nodes)


def test_very_short_edges_and_repeated_points_are_harmless():
    th = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    chain = np.c_[30 * np.cos(th), 30 * np.sin(th)]
    chain = np.insert(chain, [5, 5, 90], chain[[5, 5, 90]] + 1e-9, axis=0)  # near-duplicates
    chain = np.insert(chain, 40, chain[40], axis=0)  # an exact duplicate
    result = fit_chain(chain, 0.4)
    assert result.error <= 0.4
    assert symmetric_distance(result, chain, True) <= 0.4 * (1 + 1e-6)


def test_a_reversal_becomes_a_corner():
    out = np.c_[np.linspace(0, 30, 31), 0.2 * np.sin(np.linspace(0, 3, 31))]
    chain = np.vstack([out, out[-2::-1] + (0, 3.0)])  # out and back: a hairpin at x = 30
    result = fit_chain(chain, 0.5, closed=False)
    tip = np.argmin(np.abs(chain[result.vertices, 0] - 30))
    assert result.contour.nodes[tip].type is NodeType.CORNER
    assert symmetric_distance(result, chain, False) <= 0.5 * (1 + 1e-6)


def test_listed_corners_are_kept_as_corner_nodes():
    th = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    chain = np.c_[50 * np.cos(th), 30 * np.sin(th)]
    result = fit_chain(chain, 1.0, corners=[0, 60])
    kept = dict(zip(result.vertices.tolist(), result.contour.nodes, strict=True))
    assert kept[0].type is NodeType.CORNER and kept[60].type is NodeType.CORNER


@pytest.mark.parametrize(
    ("chain", "message"),
    [
        (np.array([[0.0, 0.0], [np.nan, 1.0], [2.0, 0.0]]), "finite"),
        (np.array([[1.0, 1.0], [1.0, 1.0], [1.0, 1.0]]), "more distinct points"),
        (np.zeros((4, 3)), "shape"),
    ],
)
def test_bad_chains_are_a_clear_error(chain, message):
    with pytest.raises(ValueError, match=message):
        fit_chain(chain, 1.0)


def test_bad_epsilon_is_a_clear_error():
    with pytest.raises(ValueError, match="epsilon"):
        fit_chain(np.eye(3)[:, :2], 0.0)


@settings(max_examples=4, derandomize=True, deadline=None)
@given(blobs(), st.sampled_from([0.5, 2.0]))
def test_g2_fit_is_within_epsilon_and_joins_g2(chain, eps):
    result = fit_chain(chain, eps, continuity=2)
    assert result.error <= eps
    assert symmetric_distance(result, chain, True) <= eps * (1 + 1e-6)
    curves = build_contour(result.contour)
    g2 = [i for i, node in enumerate(result.contour.nodes) if node.type is NodeType.G2]
    assert g2, "a smooth blob should have curvature-continuous nodes"
    for i in g2:
        before, after = curves[i - 1], curves[i]
        a, b = before.derivative(1.0), after.derivative(0.0)
        assert abs(a[0] * b[1] - a[1] * b[0]) / (np.linalg.norm(a) * np.linalg.norm(b)) < 1e-9
        k0, k1 = before.curvature(1.0), after.curvature(0.0)
        assert abs(k0 - k1) <= 1e-6 * max(abs(k0), abs(k1))
