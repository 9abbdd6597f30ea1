"""The filled outline the font grid and preview draw: every contour the font has, whatever its node count."""

from PyQt6.QtCore import QPointF

from app.outline import glyph_path
from core.model import Contour, Font, Glyph, Node, Segment, SegmentKind


def test_a_one_node_truetype_loop_is_filled():
    # A closed quadratic run through its one on-curve point, as TrueType stores small rings (DejaVu uni0563).
    loop = Contour(
        [Node(0, 0)],
        [Segment(SegmentKind.QUADRATIC, [(0, -100), (200, -100), (200, 100), (0, 100)])],
    )
    font = Font()
    font.add_glyph(Glyph("ring", width=300, contours=[loop]))
    path = glyph_path(font, "ring")
    assert path.contains(QPointF(100, 0))
    assert path.boundingRect().width() > 100
