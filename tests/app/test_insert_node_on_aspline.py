"""A node inserted on an A-spline segment keeps the drawn outline: rational pieces split exactly into
rational halves, implicit (2,2) pieces into cubics within ASPLINE_SPLIT_ERROR; one undo step."""

import math

import numpy as np
import pytest
from PyQt6.QtCore import Qt

from app.editing import ASPLINE_SPLIT_ERROR
from core.aspline.segment import make_segment
from core.model import Contour, Font, Glyph, Node, NodeType, Segment, SegmentKind


def outline_points(canvas, ci: int = 0) -> np.ndarray:
    """Dense samples of a drawn contour (well under 0.02 units apart on these glyphs)."""
    t = np.linspace(0.0, 1.0, 40000)
    segments = canvas.glyph.contours[ci].segments
    return np.vstack([canvas.scene.curve(ci, si).point(t) for si in range(len(segments))])


def distance(a: np.ndarray, b: np.ndarray) -> float:
    """Symmetric distance between two dense samplings of outlines."""
    from scipy.spatial import cKDTree

    return float(max(cKDTree(a).query(b)[0].max(), cKDTree(b).query(a)[0].max()))


@pytest.fixture
def g2_font() -> Font:
    """One implicit piece (Thm 4.3, G2 on a parallelogram cell) closed by a line."""
    dome = make_segment((0, 0), (300, 50), (1, 1), (1, -1), 2, "parallelogram", curvatures=(-0.01, -0.01))
    contour = Contour([Node(0, 0, NodeType.CORNER), Node(300, 50, NodeType.CORNER)], [dome, Segment()])
    font = Font()
    font.add_glyph(Glyph("d", [0x64], 400.0, [contour]))
    return font


@pytest.mark.parametrize(("font", "name", "exact"), [("lens_font", "o", True), ("g2_font", "d", False)])
def test_pen_click_on_an_aspline_inserts_a_node_keeping_the_outline(
    qtbot, request, glyph_window_factory, ui, font, name, exact
):
    window = glyph_window_factory(name, request.getfixturevalue(font))
    canvas = window.canvas
    before = outline_points(canvas)
    x, y = canvas.scene.curve(0, 0).point(0.3)  # away from the knob near the middle
    ui.activate(window)
    qtbot.keyClick(canvas, Qt.Key.Key_P)
    ui.click(canvas, x, y)
    contour = canvas.glyph.contours[0]
    assert len(contour.nodes) > 2 and any(math.dist(n.pos, (x, y)) < 2 / canvas.scale for n in contour.nodes)
    kinds = {s.kind for s in contour.segments[:-1]}
    if exact:
        assert kinds <= {SegmentKind.RATIONAL_CUBIC, SegmentKind.CONIC, SegmentKind.ASPLINE}
    assert distance(outline_points(canvas), before) <= (0.0 if exact else ASPLINE_SPLIT_ERROR) + 0.02
    ui.undo(window)
    assert canvas.glyph.contours[0].segments[0].kind == SegmentKind.ASPLINE


def test_a_glyph_with_an_implicit_piece_draws_in_the_font_window_outline(g2_font):
    """Glyphs traced with --fitter aspline-g2 carry (2,2) pieces, which are no Bernstein curves."""
    from app.outline import glyph_path

    box = glyph_path(g2_font, "d").boundingRect()
    assert box.left() == pytest.approx(0.0, abs=0.5) and box.right() == pytest.approx(300.0, abs=0.5)
    assert box.height() > 50.0  # the dome rises above the chord from (0, 0) to (300, 50)
