import numpy as np
import pytest
from hypothesis import given, note, settings
from hypothesis import strategies as st

from core.model import Contour, Node, NodeType, Segment, SegmentKind
from core.splines import TANGENT_METHODS, SplineContour, build_contour

K = SegmentKind
KINDS = [
    "auto",
    "auto",
    "auto",
    "line",
    "radius",
    "weight",
    "cubic",
    "tangent_arc",
    "hand_rational",
    "centre",
    "through",
]


def star(rng, n, scale=1.0):
    a = np.sort(rng.uniform(0, 2 * np.pi, n)) + np.linspace(0, 0.5, n)
    r = rng.uniform(200, 400, n)
    return scale * np.column_stack([r * np.cos(a), r * np.sin(a)])


def make_segment(kind, rng, f0, f1, c2):
    chord = f1 - f0
    normal = np.array([-chord[1], chord[0]])
    lo = 2.2 if c2 else 0.5
    if kind == "auto":
        return Segment(K.RATIONAL_CUBIC, [], {"v": rng.uniform(lo, 8), "w": rng.uniform(lo, 8)})
    if kind == "line":
        return Segment(K.LINE)
    if kind == "radius":
        return Segment(K.CONIC, [], {"radius": float(np.hypot(*chord) * rng.uniform(0.55, 3))})
    if kind == "weight":
        apex = (f0 + f1) / 2 + rng.uniform(0.1, 0.5) * normal
        return Segment(K.CONIC, [tuple(apex)], {"weight": rng.uniform(0.3, 2)})
    if kind == "centre":
        centre = (f0 + f1) / 2 - rng.uniform(0.2, 2) * normal
        return Segment(K.CONIC, [], {"centre_x": centre[0], "centre_y": centre[1]})
    if kind == "through":
        point = (f0 + f1) / 2 + rng.uniform(0.05, 0.4) * normal
        return Segment(
            K.CONIC, [], {"weight": rng.uniform(0.3, 2), "through_x": point[0], "through_y": point[1]}
        )
    if kind == "tangent_arc":
        return Segment(K.CONIC, [], {"tangent_arc": 1.0})
    handles = [tuple(f0 + chord / 3 + 0.2 * normal), tuple(f1 - chord / 3 + 0.2 * normal)]
    if kind == "cubic":
        return Segment(K.CUBIC, handles)
    return Segment(K.RATIONAL_CUBIC, handles, {"v": 2.0, "w": 4.0})


@st.composite
def contours(draw):
    seed = draw(st.integers(0, 2**31))
    rng = np.random.default_rng(seed)
    n = draw(st.integers(3, 12))
    closed = draw(st.booleans())
    c2 = draw(st.booleans())
    pts = star(rng, n)
    types = [draw(st.sampled_from(list(NodeType))) for _ in range(n)]
    kinds = [draw(st.sampled_from(KINDS)) for _ in range(n if closed else n - 1)]
    segs = [make_segment(k, rng, pts[i], pts[(i + 1) % n], c2) for i, k in enumerate(kinds)]
    params = {
        "continuity": "c2" if c2 else "c1",
        "tangents": draw(st.sampled_from([m for m in TANGENT_METHODS if m != "conic_marching"])),
        "ends": draw(st.sampled_from(["conic", "three_point", "natural"])),
    }
    nodes = [Node(float(x), float(y), t) for (x, y), t in zip(pts, types, strict=True)]
    return Contour(nodes, segs, closed, params)


@settings(max_examples=60, derandomize=True, deadline=None)
@given(contour=contours())
def test_every_scheme_interpolates_and_keeps_its_promises(contour, valid):
    note(repr(contour))
    try:
        curves = build_contour(contour)
    except ValueError as exc:
        # the only refusals for these inputs: g2 nodes whose curvature cannot be matched, arcs by tangent
        # whose inherited tangent points away from the chord
        assert "g2" in str(exc) or "tangent" in str(exc), str(exc)
        return
    valid(contour, curves)


def outline(pts, types, segs, continuity, closed=True):
    nodes = [Node(x, y, t) for (x, y), t in zip(pts, types, strict=True)]
    return Contour(nodes, segs, closed, {"continuity": continuity})


def mixed(continuity):
    """A closed outline with a stem line, a g2 join, an arc by radius, an arc by tangent and a conic."""
    pts = [(0, 0), (300, 0), (450, 120), (400, 300), (200, 350), (50, 200), (-20, 90)]
    t = NodeType
    types = [t.CORNER, t.SMOOTH, t.G2, t.SMOOTH, t.G2, t.SMOOTH, t.G2]
    segs = [
        Segment(K.LINE),
        Segment(K.RATIONAL_CUBIC),
        Segment(K.RATIONAL_CUBIC, [], {"v": 4.0, "w": 5.0}),
        Segment(K.CONIC, [], {"radius": 130.0}),
        Segment(K.CONIC, [], {"tangent_arc": 1.0}),
        Segment(K.RATIONAL_CUBIC),
        Segment(K.RATIONAL_CUBIC),
    ]
    return outline(pts, types, segs, continuity)


@pytest.mark.parametrize("continuity", ["c1", "c2"])
def test_mixed_outline_keeps_g1_and_g2_at_every_node(continuity, valid, joins):
    contour = mixed(continuity)
    curves = build_contour(contour)
    valid(contour, curves)
    # the g2 nodes next to the arcs and inside the run are curvature continuous, not just tangent
    errors = {k: rel for k, _, _, rel in joins(contour, curves)}
    assert errors[2] < 1e-9 and errors[6] < 1e-9


def test_g2_next_to_a_line_makes_zero_curvature(valid):
    pts = [(0, 0), (300, 0), (420, 100), (300, 250), (60, 200)]
    types = [NodeType.CORNER, NodeType.G2, NodeType.SMOOTH, NodeType.SMOOTH, NodeType.SMOOTH]
    segs = [Segment(K.LINE)] + [Segment(K.RATIONAL_CUBIC) for _ in range(4)]
    for continuity in ("c1", "c2"):
        contour = outline(pts, types, segs, continuity)
        curves = build_contour(contour)
        valid(contour, curves)
        assert abs(curves[1].curvature(0.0)) < 1e-12


@settings(max_examples=25, derandomize=True, deadline=None)
@given(st.integers(0, 2**31), st.sampled_from(["c1", "c2"]), st.integers(0, 199))
def test_update_after_a_drag_equals_a_fresh_build(seed, continuity, node):
    rng = np.random.default_rng(seed)
    pts = star(rng, 200)
    nodes = [Node(float(x), float(y), NodeType.SMOOTH) for x, y in pts]
    contour = Contour(nodes, [Segment(K.RATIONAL_CUBIC) for _ in nodes], True, {"continuity": continuity})
    live = SplineContour(contour)
    contour.nodes[node].x += 3.0
    contour.nodes[node].y -= 2.0
    changed = live.update([node])
    fresh = build_contour(contour)
    size = np.ptp(pts, axis=0).max()
    for a, b in zip(live.curves, fresh, strict=True):
        assert np.allclose(a.points, b.points, rtol=0, atol=1e-9 * size)
    if continuity == "c1":
        assert set(changed) <= {(node + k) % 200 for k in (-2, -1, 0, 1)}
        assert {(node - 1) % 200, node} <= set(changed)


def test_collinear_points_give_a_straight_curve(valid):
    pts = [(0, 0), (100, 0), (250, 0), (400, 0)]
    for continuity in ("c1", "c2"):
        contour = Contour(
            [Node(x, y, NodeType.SMOOTH) for x, y in pts],
            [Segment(K.RATIONAL_CUBIC) for _ in pts[:-1]],
            False,
            {"continuity": continuity},
        )
        curves = build_contour(contour)
        valid(contour, curves)
        assert all(np.abs(c.point(np.linspace(0, 1, 9))[:, 1]).max() == 0 for c in curves)


@pytest.mark.parametrize("scale", [1e-9, 1e-3, 1e3, 1e9])
def test_tiny_and_huge_coordinates_scale_the_curve(scale, valid):
    rng = np.random.default_rng(5)
    pts = star(rng, 8)
    types = [NodeType.SMOOTH, NodeType.G2, NodeType.CORNER, NodeType.SMOOTH] * 2
    for continuity in ("c1", "c2"):

        def build(s, continuity=continuity):
            nodes = [Node(float(x) * s, float(y) * s, t) for (x, y), t in zip(pts, types, strict=True)]
            segs = [Segment(K.RATIONAL_CUBIC) for _ in nodes]
            segs[3] = Segment(K.CONIC, [], {"radius": float(s * 400)})
            return Contour(nodes, segs, True, {"continuity": continuity})

        contour = build(scale)
        curves = build_contour(contour)
        valid(contour, curves)
        unit = build_contour(build(1.0))
        for a, b in zip(curves, unit, strict=True):
            assert np.allclose(a.points / scale, b.points, rtol=1e-9, atol=1e-9)


def test_near_collinear_points_are_valid(valid):
    pts = [(0, 0), (100, 1e-9), (200, -1e-9), (300, 2e-9), (400, 0)]
    contour = Contour(
        [Node(x, y, NodeType.G2) for x, y in pts],
        [Segment(K.RATIONAL_CUBIC) for _ in pts],
        True,
        {"continuity": "c2"},
    )
    valid(contour, build_contour(contour))


@pytest.mark.parametrize("continuity", ["c1", "c2"])
@pytest.mark.parametrize(
    "pts, match",
    [
        ([(0, 0), (100, 0), (100, 0), (50, 80)], "coincide"),  # coincident nodes
        ([(0, 0), (100, 0), (0, 0.0), (-50, 80)], "coincide|zero length"),
        ([(0, 0), (100, 0), (200, 0), (100, 0)], "zero length"),  # the contour doubles back: no tangent
    ],
)
def test_degenerate_nodes_are_value_errors(pts, match, continuity):
    contour = Contour(
        [Node(x, y, NodeType.SMOOTH) for x, y in pts],
        [Segment(K.RATIONAL_CUBIC) for _ in pts],
        True,
        {"continuity": continuity},
    )
    with pytest.raises(ValueError, match=match):
        build_contour(contour)


def test_large_tension_reaches_the_chord():
    pts = [(0, 0), (300, 0), (400, 200), (100, 300)]
    segs = [Segment(K.RATIONAL_CUBIC) for _ in pts]
    segs[1] = Segment(K.RATIONAL_CUBIC, [], {"v": 1e8, "w": 1e8})
    for continuity in ("c1", "c2"):
        curves = build_contour(
            Contour([Node(x, y, NodeType.SMOOTH) for x, y in pts], segs, True, {"continuity": continuity})
        )
        p = curves[1].point(np.linspace(0, 1, 101))
        d = np.array([400 - 300, 200]) / np.hypot(100, 200)
        offset = (p - [300, 0]) @ np.array([-d[1], d[0]])
        assert np.abs(offset).max() < 1e-5


@pytest.mark.parametrize(
    "types",
    [
        "gsssggs",  # g2 blocks, one wrapping round node 0
        "ggggggg",  # every node g2: the C1 scheme solves the whole cycle
    ],
)
def test_closed_c1_contour_with_g2_blocks(types, valid):
    rng = np.random.default_rng(11)
    pts = star(rng, len(types))
    kind = {"g": NodeType.G2, "s": NodeType.SMOOTH}
    nodes = [Node(float(x), float(y), kind[t]) for (x, y), t in zip(pts, types, strict=True)]
    contour = Contour(nodes, [Segment(K.RATIONAL_CUBIC) for _ in nodes], True, {"continuity": "c1"})
    curves = build_contour(contour)
    valid(contour, curves)


def test_segments_built_elsewhere_clamp_their_neighbours(monkeypatch, valid):
    """A kind another package builds (A-splines) fixes its end tangents and curvatures like a conic."""
    from core.geometry import RationalBezier
    from core.splines import assembly

    def bulge(start, end, segment):
        mid = (np.asarray(start) + np.asarray(end)) / 2 + np.array([0.0, -60.0])
        return RationalBezier([start, mid, end], [1.0, 0.8, 1.0])

    monkeypatch.setitem(assembly.EXTERNAL_KINDS, "bulge", bulge)
    pts = [(0, 0), (300, 0), (380, 150), (150, 300)]
    types = [NodeType.G2, NodeType.SMOOTH, NodeType.SMOOTH, NodeType.SMOOTH]
    segs = [Segment("bulge")] + [Segment(K.RATIONAL_CUBIC) for _ in range(3)]
    for continuity in ("c1", "c2"):
        contour = outline(pts, types, segs, continuity)
        curves = build_contour(contour)
        assert type(curves[0]) is RationalBezier
        valid(contour, curves)


def test_conic_joins_are_c1_in_the_chord_length_parameter():
    """(5.13)-(5.14) with h: the cubic's derivative over its knot interval equals the conic's over its own."""
    pts = [(0, 0), (300, 0), (420, 160), (200, 330), (-60, 180)]
    segs = [Segment(K.RATIONAL_CUBIC) for _ in pts]
    segs[2] = Segment(K.CONIC, [], {"radius": 260.0})
    contour = outline(pts, [NodeType.SMOOTH] * 5, segs, "c2")
    curves = build_contour(contour)
    chord = [np.hypot(*(c.end - c.start)) for c in curves]
    assert np.allclose(curves[1].derivative(1.0) / chord[1], curves[2].derivative(0.0) / chord[2], atol=1e-12)
    assert np.allclose(curves[2].derivative(1.0) / chord[2], curves[3].derivative(0.0) / chord[3], atol=1e-12)


def test_g2_joins_meet_farins_ratio_condition():
    """Farin (12.5): at a G2 join of two cubics, with d where lines b1b2 and c1c2 meet,
    ratio(b2, b3, c1)^2 = ratio(b1, b2, d) * ratio(d, c1, c2)."""
    pts = [(0, 0), (300, -40), (460, 120), (330, 320), (80, 260)]
    contour = outline(pts, [NodeType.G2] * 5, [Segment(K.RATIONAL_CUBIC) for _ in pts], "c1")
    curves = build_contour(contour)
    for k in range(5):
        b, c = curves[k - 1].points, curves[k].points
        # d = b1 + s (b2 - b1) = c1 + u (c2 - c1)
        s, u = np.linalg.solve(np.column_stack([b[2] - b[1], c[1] - c[2]]), c[1] - b[1])
        d = b[1] + s * (b[2] - b[1])

        def ratio(p, q, r):
            return np.hypot(*(q - p)) / np.hypot(*(r - q))

        assert ratio(b[2], b[3], c[1]) ** 2 == pytest.approx(
            ratio(b[1], b[2], d) * ratio(d, c[1], c[2]), rel=1e-9
        )


@settings(max_examples=40, derandomize=True, deadline=None)
@given(contour=contours(), pick=st.integers(0, 1000), dx=st.floats(-20, 20), dy=st.floats(-20, 20))
def test_update_of_any_outline_equals_a_fresh_build(contour, pick, dx, dy):
    try:
        live = SplineContour(contour)
        node = pick % len(contour.nodes)
        contour.nodes[node].x += dx
        contour.nodes[node].y += dy
        fresh = build_contour(contour)
    except ValueError:
        return
    live.update([node])
    for a, b in zip(live.curves, fresh, strict=True):
        assert np.allclose(a.points, b.points, rtol=0, atol=1e-9 * 800)
