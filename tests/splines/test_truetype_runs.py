"""Imported TrueType outlines through the spline engine: a quadratic segment of several handles is its
TrueType run (on-curve points implied between off-curve ones), point for point as fontTools draws it."""

from pathlib import Path

import numpy as np
import pytest
from fontTools.fontBuilder import FontBuilder
from fontTools.misc.bezierTools import segmentPointAtT
from fontTools.pens.basePen import decomposeQuadraticSegment
from fontTools.pens.recordingPen import RecordingPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont

from core.geometry import Bezier, CurveChain, RationalBezier, flatten_contour
from core.io.binary import import_font
from core.model import Contour, Glyph, Node, NodeType, Segment, SegmentKind
from core.model.pens import draw_glyph
from core.splines import SplineContour, build_contour

DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
# Glyphs whose contours mix lines, single quadratics and runs of several off-curve points.
GLYPHS = ["S", "g", "at", "ampersand", "Q", "eight"]


@pytest.fixture(scope="module")
def dejavu():
    if not DEJAVU.exists():
        pytest.skip(f"{DEJAVU} missing (Debian package fonts-dejavu-core)")
    return import_font(DEJAVU, []), TTFont(DEJAVU).getGlyphSet()


def reference_contours(glyph_set, name: str) -> list[list[list]]:
    """fontTools' own drawing of the glyph: per contour, per segment its Bézier pieces (control points)."""
    pen = RecordingPen()
    glyph_set[name].draw(pen)
    contours, segments, start, current = [], [], None, None
    for op, args in pen.value:
        if op == "moveTo":
            segments, start, current = [], args[0], args[0]
        elif op == "lineTo":
            segments.append([[current, args[0]]])
            current = args[0]
        elif op == "qCurveTo":
            if args[-1] is None:  # all off-curve: from and to the point implied between last and first
                offs = args[:-1]
                start = current = tuple((a + b) / 2 for a, b in zip(offs[-1], offs[0], strict=True))
                args = (*offs, start)
            pieces = []
            for off, on in decomposeQuadraticSegment(list(args)):
                pieces.append([current, off, on])
                current = on
            segments.append(pieces)
        elif op == "closePath" and current != start:
            segments.append([[current, start]])
        if op in ("closePath", "endPath"):
            contours.append(segments)
    return contours


def assert_drawn_like(contour: Contour, reference: list[list]) -> None:
    """Each segment's curve passes through fontTools' points (piece j of k over t in [j/k, (j+1)/k]), and the
    flattened contour's vertices lie on fontTools' outline."""
    curves = build_contour(contour)
    assert len(curves) == len(reference)
    t = np.linspace(0.0, 1.0, 33)
    for curve, pieces in zip(curves, reference, strict=True):
        k = len(pieces)
        j = np.minimum((t * k).astype(int), k - 1)
        expected = [segmentPointAtT(pieces[a], b) for a, b in zip(j, t * k - j, strict=True)]
        np.testing.assert_allclose(curve.point(t), expected, rtol=0, atol=1e-6)
    outline = [Bezier(p) for pieces in reference for p in pieces]
    polyline = flatten_contour(curves, 0.05)
    distance = np.min([c.foot_points(polyline)[1] for c in outline], axis=0)
    assert distance.max() < 1e-6


@pytest.mark.parametrize("name", GLYPHS)
def test_imported_truetype_glyph_builds_as_fonttools_draws_it(dejavu, name):
    font, glyph_set = dejavu
    contours = font.glyphs[name].contours
    assert any(s.kind == SegmentKind.QUADRATIC and len(s.handles) > 1 for c in contours for s in c.segments)
    for contour, reference in zip(contours, reference_contours(glyph_set, name), strict=True):
        assert_drawn_like(contour, reference)


def test_runs_become_chains_and_single_handles_stay_beziers(dejavu):
    font, _ = dejavu
    (contour,) = font.glyphs["S"].contours
    for seg, curve in zip(contour.segments, build_contour(contour), strict=True):
        if seg.kind == SegmentKind.QUADRATIC:
            assert isinstance(curve, CurveChain if len(seg.handles) > 1 else Bezier)
            assert len(curve.curves) == len(seg.handles) if len(seg.handles) > 1 else curve.degree == 2


def all_off_curve_font(path: Path) -> Path:
    """A TrueType font whose 'o' is one contour of off-curve points only, and a square hole inside it."""
    pen = TTGlyphPen(None)
    pen.qCurveTo((100, 400), (400, 700), (700, 400), (400, 100), None)
    pen.closePath()
    for p, op in [((300, 300), pen.moveTo), ((300, 500), pen.lineTo), ((500, 500), pen.lineTo)]:
        op(p)
    pen.lineTo((500, 300))
    pen.closePath()
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder([".notdef", "o"])
    fb.setupCharacterMap({ord("o"): "o"})
    fb.setupGlyf({".notdef": TTGlyphPen(None).glyph(), "o": pen.glyph()})
    fb.setupHorizontalMetrics({".notdef": (500, 0), "o": (800, 100)})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "Ring", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    fb.save(str(path))
    return path


def test_all_off_curve_contour_is_one_closed_run(tmp_path):
    path = all_off_curve_font(tmp_path / "ring.ttf")
    glyph = import_font(path, []).glyphs["o"]
    ring = glyph.contours[0]
    assert len(ring.nodes) == 1 and len(ring.segments[0].handles) == 4
    reference = reference_contours(TTFont(path).getGlyphSet(), "o")
    for contour, pieces in zip(glyph.contours, reference, strict=True):
        assert_drawn_like(contour, pieces)
    (curve,) = build_contour(ring)
    np.testing.assert_array_equal(curve.start, curve.end)
    quads, error = curve.to_quadratics(0.01)
    assert error == 0.0 and len(quads) == 4  # exported to TrueType as the same four quadratics


def test_run_mixed_with_conics_draws_into_pens():
    """A contour with a TrueType run next to a conic and a rational cubic goes through the spline engine
    (conic and rational cubic as cubics); the run reaches the pen unchanged."""
    nodes = [Node(0, 0, NodeType.CORNER), Node(400, 0, NodeType.SMOOTH), Node(400, 400), Node(0, 400)]
    segments = [
        Segment(SegmentKind.QUADRATIC, [(100, -100), (300, -100)]),
        Segment(SegmentKind.CONIC, [(500, 200)], {"weight": 0.7}),
        Segment(SegmentKind.RATIONAL_CUBIC, [(300, 500), (100, 500)], {"v": 4.0, "w": 2.0}),
        Segment(SegmentKind.LINE),
    ]
    contour = Contour(nodes, segments)
    curves = build_contour(contour)
    assert isinstance(curves[0], CurveChain) and isinstance(curves[1], RationalBezier)
    pen = RecordingPen()
    draw_glyph(Glyph("x", contours=[contour]), pen)
    assert pen.value[1] == ("qCurveTo", ((100, -100), (300, -100), (400, 0)))


def test_run_clamps_the_neighbouring_scheme_segments():
    """A scheme-driven rational cubic next to a run takes the run's end tangent at a smooth node (G1)."""
    nodes = [Node(0, 0, NodeType.CORNER), Node(400, 0, NodeType.SMOOTH), Node(300, 300), Node(50, 250)]
    segments = [
        Segment(SegmentKind.QUADRATIC, [(100, -100), (300, -120), (380, -60)]),
        Segment(SegmentKind.RATIONAL_CUBIC),
        Segment(SegmentKind.RATIONAL_CUBIC),
        Segment(SegmentKind.LINE),
    ]
    contour = Contour(nodes, segments)
    live = SplineContour(contour)
    run, after = live.curves[0], live.curves[1]
    d1, d2 = run.derivative(1.0), after.derivative(0.0)
    assert abs(d1[0] * d2[1] - d1[1] * d2[0]) < 1e-9 * np.hypot(*d1) * np.hypot(*d2) and d1 @ d2 > 0
    contour.nodes[1].x = 420.0
    assert 0 in live.update([1])
    np.testing.assert_allclose(live.curves[0].end, (420.0, 0.0))


def test_moving_a_node_refits_only_the_runs_that_touch_it(dejavu):
    """A drag on an imported glyph rebuilds the TrueType runs at the moved node, not every run of the
    contour; a run whose handle moves is rebuilt and drawn through its new handle."""
    font, _ = dejavu
    contour = max(font.glyphs["g"].contours, key=lambda c: len(c.nodes))
    n = len(contour.nodes)
    live = SplineContour(contour)
    runs = [i for i, s in enumerate(contour.segments) if len(s.handles) > 1]
    k = next(
        i for i in runs if (i + 3) % n not in runs and (i - 2) % n not in runs
    )  # a run away from node k+3
    far = (k + 3) % n
    contour.nodes[far].x += 7.0
    changed = live.update([far])
    assert set(changed) <= {(far - 1) % n, far} and k not in changed
    (hx, hy) = contour.segments[k].handles[0]
    contour.segments[k].handles[0] = (hx + 30.0, hy)
    assert k in live.update([k, (k + 1) % n])
    expected = build_contour(contour)[k]
    np.testing.assert_allclose(
        live.curves[k].point(np.linspace(0, 1, 9)), expected.point(np.linspace(0, 1, 9))
    )
