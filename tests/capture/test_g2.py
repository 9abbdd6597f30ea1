"""G2 harmonisation (``continuity="g2"``, ``trace --g2``): curvature-continuous smooth joins, marked g2."""

import cv2
import numpy as np
import pytest

from core.capture.bezier_fit import distances_to_polyline
from core.capture.binarize import binarize
from core.capture.load import load_image
from core.capture.options import CaptureOptions
from core.capture.trace import G2_MAX_CHANGE, GRADED_TOLERANCE, boundaries_of, trace_contours
from core.cli import main
from core.model import NodeType, SegmentKind
from core.splines import build_contour


def _curve_joins(contour):
    """(node type, curvature in, curvature out) at every smooth join of two curves, from core.splines."""
    curves = build_contour(contour)
    out = []
    for k, node in enumerate(contour.nodes):
        kinds = (contour.segments[k - 1].kind, contour.segments[k].kind)
        if node.type == NodeType.CORNER or SegmentKind.LINE in kinds:
            continue
        into = float(curves[k - 1].curvature(np.array([1.0]))[0])
        out.append((node.type, into, float(curves[k].curvature(np.array([0.0]))[0])))
    return out


@pytest.fixture(scope="module")
def letters():
    """Anti-aliased "ao" (OpenCV's Hershey font): bowls, an inflecting tail, extrema."""
    img = np.full((160, 220), 255, np.uint8)
    cv2.putText(img, "ao", (10, 120), cv2.FONT_HERSHEY_SIMPLEX, 4.0, 0, 12, cv2.LINE_AA)
    return img


@pytest.mark.parametrize(("image", "rational"), [("letters", False), ("ring", True)])
def test_g2_joins_have_one_curvature_and_the_outline_stays_close(request, drawn, image, rational):
    img = request.getfixturevalue(image)
    points = [b.points for b in boundaries_of(binarize(load_image(img)))]
    g1, _ = trace_contours(img, CaptureOptions(rational=rational))
    g2, _ = trace_contours(img, CaptureOptions(rational=rational, continuity="g2"))
    before = [j for c in g1 for j in _curve_joins(c)]
    after = [j for c in g2 for j in _curve_joins(c)]
    assert all(t != NodeType.G2 for t, *_ in before)
    assert max(abs(a - b) / max(abs(a), abs(b)) for _, a, b in before) > 0.02  # the fit alone is only G1
    marked = [(a, b) for t, a, b in after if t == NodeType.G2]
    assert len(marked) >= 0.4 * len(after)
    for a, b in marked:
        assert abs(a - b) <= 1e-9 * max(abs(a), abs(b))
    for plain, harmonised in zip(g1, g2, strict=True):
        own = min(points, key=lambda p: distances_to_polyline(drawn(plain), p).mean())
        fitted = distances_to_polyline(drawn(plain), own).max()
        # each slide moves the pieces either side at most G2_MAX_CHANGE tolerances from the fit
        slack = G2_MAX_CHANGE * GRADED_TOLERANCE + 0.01
        assert distances_to_polyline(drawn(harmonised), own).max() <= fitted + slack


def test_g2_nodes_stay_on_their_extrema_with_axis_aligned_handles(ring):
    g1, _ = trace_contours(ring, CaptureOptions())
    g2, _ = trace_contours(ring, CaptureOptions(continuity="g2"))
    for before, after in zip(g1, g2, strict=True):
        for k, (a, b) in enumerate(zip(before.nodes, after.nodes, strict=True)):
            handle = np.subtract(before.segments[k].handles[0], a.pos)
            if min(abs(handle[0]), abs(handle[1])) > 1e-9:
                continue  # not an extremum
            axis = 1 if abs(handle[0]) < 1e-9 else 0  # the handle's axis: the node may slide along it only
            assert after.nodes[k].pos[1 - axis] == pytest.approx(a.pos[1 - axis], abs=1e-9)
            moved = np.subtract(after.segments[k].handles[0], b.pos)
            assert abs(moved[1 - axis]) < 1e-9


def test_trace_g2_writes_g2_nodes_into_the_glif(tmp_path, ring, write_png):
    from core.io.ufo import read_font, write_font
    from core.model import Font

    image = write_png("ring.png", ring)
    ufo = tmp_path / "T.ufo"
    write_font(Font(), ufo)
    assert main(["trace", str(image), "--font", str(ufo), "--g2"]) == 0
    glyph = read_font(ufo).glyphs["ring"]
    assert any(n.type == NodeType.G2 for c in glyph.contours for n in c.nodes)


def test_unknown_continuity_is_refused(ring):
    with pytest.raises(ValueError, match="continuity"):
        trace_contours(ring, CaptureOptions(continuity="c3"))
