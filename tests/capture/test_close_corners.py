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


def _corner_nodes(contours) -> np.ndarray:
    return np.array([(n.x, n.y) for c in contours for n in c.nodes if n.type == "corner"])


def test_stem_bar_junctions_stay_where_the_edges_meet():
    nodes = _corner_nodes(trace_contours(_cross())[0])
    for x, y in [(16, 20), (22, 20), (22, 23), (16, 23), (13, 20), (13, 23)]:
        assert np.hypot(*(nodes - (x, y)).T).min() < 0.5, (x, y)
