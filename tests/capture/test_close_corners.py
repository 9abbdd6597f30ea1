"""Corners a few pixels apart (serif feet, bar ends, stem-bar junctions at small sizes) each get their own
node where the outline's straight edges meet."""

import numpy as np

from core.capture.trace import trace_contours


def _cross() -> np.ndarray:
    """A 't'-like shape at text size: a 6 px stem crossed by a 3 px bar that sticks out 3 px on the left and
    9 px on the right."""
    img = np.full((60, 50), 255, np.uint8)
    img[8:52, 16:22] = 0  # stem
    img[20:23, 13:31] = 0  # bar
    return img


def _render(polygon: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Black polygon on white, a pixel inked where its centre is inside (as a font rasteriser does)."""
    h, w = size
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    inside = np.zeros((h, w), bool)
    for (x0, y0), (x1, y1) in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        if y0 != y1:
            crosses = (ys >= min(y0, y1)) & (ys < max(y0, y1))
            inside ^= crosses & (xs < x0 + (ys - y0) * (x1 - x0) / (y1 - y0))
    return np.where(inside, 0, 255).astype(np.uint8)


def _corner_nodes(contours) -> np.ndarray:
    return np.array([(n.x, n.y) for c in contours for n in c.nodes if n.type == "corner"])


def test_stem_bar_junctions_stay_where_the_edges_meet():
    nodes = _corner_nodes(trace_contours(_cross())[0])
    for x, y in [(16, 20), (22, 20), (22, 23), (16, 23), (13, 20), (13, 23)]:
        assert np.hypot(*(nodes - (x, y)).T).min() < 0.5, (x, y)


def test_a_bar_end_three_pixels_tall_keeps_both_corners():
    nodes = _corner_nodes(trace_contours(_cross())[0])
    for x, y in [(31, 20), (31, 23)]:
        assert np.hypot(*(nodes - (x, y)).T).min() < 0.5, (x, y)


def test_slanted_stem_on_a_thin_foot_serif_keeps_all_its_corners():
    """An italic stem standing on a foot serif 2.5 px tall: the foot's ends are corner pairs 2.5 px apart."""
    outline = np.array(
        [(26, 8.2), (32, 8.2), (25, 40.2), (33, 40.2), (32.5, 42.8), (12.5, 42.8), (13, 40.2), (19, 40.2)],
        float,
    )
    nodes = _corner_nodes(trace_contours(_render(outline, (60, 50)))[0])
    for x, y in outline:
        assert np.hypot(*(nodes - (x, y)).T).min() < 0.75, (x, y)


def test_a_sharp_crotch_is_one_corner():
    """Where a bowl meets a stem at a sharp angle (the crotch of a 'b' at 150 px per em) the pixels thin out
    before the tip: one corner node there, not a second at the last inked pixel."""
    h, w = 140, 110
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    r = np.hypot(xs - 60.0, ys - 90.0)
    ink = ((xs >= 20) & (xs < 32) & (ys >= 10) & (ys < 122)) | ((r <= 32) & (r >= 20))
    nodes = _corner_nodes(trace_contours(np.where(ink, 0, 255).astype(np.uint8))[0])
    tip = (32.0, 90.0 - np.sqrt(32.0**2 - 28.0**2))
    assert np.sum(np.hypot(*(nodes - tip).T) < 2.5) == 1
