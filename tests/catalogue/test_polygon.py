"""Polygonal approximation against Sarfraz Tables 12.1-12.6, and the optimal programme as a lower bound."""

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.capture.measures import approximation_error, squared_deviations
from core.capture.polygon import HEURISTICS, fewest_vertices, optimal_ise_curve, optimal_polygon
from core.capture.polygon.chaincode import SHAPES, decode, encode, shape
from core.capture.polygon.marjisiy import marji_siy
from core.capture.polygon.samapa import samapa
from core.capture.polygon.tehchin import MEASURES, opencv_teh_chin, teh_chin
from core.capture.polygon.wu import wu


def figures(points, vertices):
    e = approximation_error(points, vertices)
    return e.dominant_points, round(e.max_error, 2), round(e.ise, 2)


def test_test_shapes_decode_closed_and_clockwise():
    for name, n, area in [("chromosome", 60, -109.0), ("semicircle", 102, -757.0)]:
        p = shape(name)
        x, y = p.T.astype(float)
        assert len(p) == n
        assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == area
        assert "".join(map(str, encode(p))) == SHAPES[name]


def test_chain_code_errors():
    with pytest.raises(ValueError, match="does not close"):
        decode("0012")
    with pytest.raises(ValueError, match="8-connected"):
        encode(np.array([[0, 0], [2, 0], [2, 2]]))


def test_measures_follow_their_definitions():
    p = shape("chromosome")
    v = [0, 10, 20, 30, 40, 50]
    e = approximation_error(p, v)
    assert e.compression_ratio == 10.0
    assert e.fom == pytest.approx(e.compression_ratio / e.ise)
    assert e.max_error**2 == pytest.approx(squared_deviations(p, v).max())
    square = np.array(
        [(x, 0) for x in range(5)] + [(4, y) for y in range(1, 5)] + [(x, 4) for x in range(3, -1, -1)]
    )
    square = np.vstack([square, [(0, y) for y in range(3, 0, -1)]])
    assert approximation_error(square, [0, 4, 8, 12]).ise == 0.0


# Table 12.1 / 12.3 rows (DP, max error, ISE) that our implementations reproduce exactly.
def test_teh_chin_k_cosine_reproduces_the_published_rows():
    assert figures(shape("chromosome"), teh_chin(shape("chromosome"))) == (15, 0.74, 7.2)
    assert figures(shape("semicircle"), teh_chin(shape("semicircle"))) == (22, 1.0, 20.61)


# Table 12.4 (chromosome) and 12.6 (semicircle): book (DP, max error, ISE) and ours where they differ.
SAMAPA_ROWS = {
    "chromosome": {
        1.0: (11, 0.89, 7.78),
        0.9: (11, 0.89, 7.78),
        0.8: ((12, 0.79, 5.82), (11, 0.89, 7.78)),
        0.7: (12, 0.79, 5.82),
        0.6: (13, 0.75, 4.81),
        0.5: (14, 0.69, 4.82),
        0.4: (15, 0.63, 4.14),
        0.3: (16, 0.51, 3.84),
        0.25: (19, 0.45, 2.68),
    },
    "semicircle": {
        1.0: ((17, 0.85, 15.01), (17, 0.85, 15.05)),
        0.9: ((17, 0.85, 15.01), (17, 0.85, 15.05)),
        0.8: ((17, 0.85, 15.01), (17, 0.85, 15.05)),
        0.7: (19, 0.74, 12.93),
        0.6: (19, 0.74, 12.93),
        0.55: (21, 0.72, 9.82),
        0.5: (24, 0.66, 6.18),
        0.43: (26, 0.63, 4.91),
        0.4: ((29, 0.63, 3.41), (28, 0.63, 3.91)),
    },
}


@pytest.mark.parametrize("name", sorted(SAMAPA_ROWS))
def test_samapa_reproduces_tables_12_4_and_12_6(name):
    p = shape(name)
    for eps, row in SAMAPA_ROWS[name].items():
        ours = row[1] if isinstance(row[0], tuple) else row
        assert figures(p, samapa(p, eps)) == ours, f"{name} eps={eps}"


def test_samapa_stays_within_its_threshold():
    for name in SAMAPA_ROWS:
        p = shape(name)
        for eps in SAMAPA_ROWS[name]:
            assert squared_deviations(p, samapa(p, eps)).max() < eps + 1e-9


# Marji-Siy and Wu are underspecified (digest §2.6, §2.7): pinned to what our reading gives.
def test_marji_siy_and_wu_pinned():
    assert figures(shape("chromosome"), marji_siy(shape("chromosome"))) == (11, 1.24, 8.81)
    assert figures(shape("semicircle"), marji_siy(shape("semicircle"))) == (22, 1.15, 11.3)
    assert figures(shape("chromosome"), wu(shape("chromosome"))) == (12, 2.3, 40.88)
    assert figures(shape("semicircle"), wu(shape("semicircle"))) == (22, 1.0, 20.61)


def test_teh_chin_matches_opencv_on_a_rectangle():
    img = np.zeros((60, 80), np.uint8)
    cv2.rectangle(img, (10, 10), (60, 40), 255, -1)
    chain = cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0][0][:, 0, :]
    for measure in ("k-cosine", "1-curvature"):
        boundary, theirs = opencv_teh_chin(chain, measure)
        assert teh_chin(boundary, measure).tolist() == theirs.tolist()
        assert len(theirs) == 4


def random_blob(seed: int) -> np.ndarray:
    """An 8-connected closed chain: the outline of a random star-shaped polygon, 50-100 points."""
    rng = np.random.default_rng(seed)
    k = rng.integers(5, 10)
    angle = np.sort(rng.uniform(0, 2 * np.pi, k))
    radius = rng.uniform(8, 16, k)
    poly = (
        np.column_stack([40 + radius * np.cos(angle), 40 + radius * np.sin(angle)]).round().astype(np.int32)
    )
    img = np.zeros((80, 80), np.uint8)
    cv2.fillPoly(img, [poly], 255)
    return cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0][0][:, 0, :].astype(float)


def heuristic_results(points):
    yield "samapa", samapa(points)
    yield "marji-siy", marji_siy(points)
    yield "wu", wu(points)
    for measure in MEASURES:
        yield f"teh-chin {measure}", teh_chin(points, measure)


def assert_optimal_is_a_lower_bound(points, results):
    results = [(name, v) for name, v in results if len(v) >= 3]
    curve = optimal_ise_curve(points, max(len(v) for _, v in results))
    for name, vertices in results:
        assert curve[len(vertices)] <= approximation_error(points, vertices).ise + 1e-9, name


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_optimal_programme_bounds_every_heuristic_on_the_test_shapes(name):
    p = shape(name)
    by_eps = [(f"samapa {eps}", samapa(p, eps)) for eps in SAMAPA_ROWS[name]]
    assert_optimal_is_a_lower_bound(p, [*heuristic_results(p), *by_eps])
    for eps in (1.0, 0.7, 0.4):
        fewest = fewest_vertices(p, eps)
        assert len(fewest) <= len(samapa(p, eps))
        assert squared_deviations(p, fewest).max() <= eps


def test_the_optimal_curve_agrees_with_single_counts():
    p = shape("chromosome")
    curve = optimal_ise_curve(p, 14)
    for m in (3, 8, 14):
        vertices, ise = optimal_polygon(p, m)
        assert len(vertices) == m
        assert curve[m] == pytest.approx(ise)
        assert approximation_error(p, vertices).ise == pytest.approx(ise)


@settings(max_examples=10, derandomize=True, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_optimal_programme_bounds_every_heuristic_on_random_curves(seed):
    points = random_blob(seed)
    assert_optimal_is_a_lower_bound(points, list(heuristic_results(points)))


def test_optimal_polygon_is_exact_on_a_polygon_and_keeps_open_ends():
    img = np.zeros((60, 60), np.uint8)
    cv2.fillPoly(img, [np.array([(10, 10), (50, 10), (30, 45)], np.int32)], 255)
    chain = cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0][0][:, 0, :].astype(float)
    vertices, ise = optimal_polygon(chain, 3)
    assert ise == pytest.approx(approximation_error(chain, vertices).ise)
    arc = chain[5:70]
    vertices, ise = optimal_polygon(arc, 4, closed=False)
    assert vertices[0] == 0 and vertices[-1] == len(arc) - 1
    assert ise == pytest.approx(approximation_error(arc, vertices, closed=False).ise)


def test_polygon_bad_input():
    with pytest.raises(ValueError, match="vertices"):
        optimal_polygon(shape("chromosome"), 61)
    with pytest.raises(ValueError, match="3 to 1000 points"):
        fewest_vertices(np.zeros((1001, 2)), 1.0)
    broken = np.array([[0, 0], [1, np.nan], [2, 0], [1, 1]])
    with pytest.raises(ValueError, match="NaN"):
        optimal_polygon(broken, 3)
    for method in HEURISTICS.values():
        with pytest.raises(ValueError, match="NaN|8-connected"):
            method(broken)
    with pytest.raises(ValueError, match="8-connected"):
        teh_chin(np.array([[0, 0], [3, 0], [3, 3], [0, 3]]))
    with pytest.raises(ValueError, match="epsilon"):
        samapa(shape("chromosome"), 0)
    assert set(HEURISTICS) == {"teh-chin", "marji-siy", "wu", "samapa"}
