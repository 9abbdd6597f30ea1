import numpy as np
import pytest

from core.model import NodeType, SegmentKind


def join_errors(contour, curves):
    """Per interior join: (node, type, tangent angle in rad, relative curvature difference)."""
    n = len(contour.nodes)
    pts = np.array([nd.pos for nd in contour.nodes])
    size = float(np.ptp(pts, axis=0).max())
    out = []
    for k in range(n) if contour.closed else range(1, n - 1):
        a, b = curves[k - 1], curves[k]
        d1, d2 = a.derivative(1.0), b.derivative(0.0)
        angle = abs(np.arctan2(d1[0] * d2[1] - d1[1] * d2[0], d1 @ d2))
        k1, k2 = a.curvature(1.0), b.curvature(0.0)
        rel = abs(k1 - k2) / max(abs(k1), abs(k2), 1.0 / size)
        out.append((k, contour.nodes[k].type, angle, rel))
    return out


def scheme_joins(contour):
    """Nodes where a scheme has freedom to keep the promise: a scheme-driven rational cubic on one side, or a
    circular arc by tangent leaving it (G1 only). Joins of two self-determined segments are the designer's."""
    segs = contour.segments
    m = len(segs)

    def auto(i):
        return segs[i % m].kind == SegmentKind.RATIONAL_CUBIC and not segs[i % m].handles

    g1, g2 = set(), set()
    for k in range(len(contour.nodes)):
        if auto(k - 1) or auto(k):
            g1.add(k)
            g2.add(k)
        elif "tangent_arc" in segs[k % m].params:
            g1.add(k)
    return g1, g2


def assert_valid(contour, curves):
    """Every node interpolated, nothing infinite, and each join keeps the continuity its node promises."""
    n = len(contour.nodes)
    assert len(curves) == len(contour.segments)
    pts = np.array([nd.pos for nd in contour.nodes])
    scale = float(np.abs(pts).max()) + 1e-300
    t = np.linspace(0.0, 1.0, 17)
    for i, c in enumerate(curves):
        assert np.allclose(c.start, pts[i], rtol=0, atol=1e-12 * scale)
        assert np.allclose(c.end, pts[(i + 1) % n], rtol=0, atol=1e-12 * scale)
        assert np.all(np.isfinite(c.point(t)))
        assert np.all(np.isfinite(c.derivative(t)))
        assert np.all(np.isfinite(c.curvature(t)))
    g1, g2 = scheme_joins(contour)
    for k, kind, angle, rel in join_errors(contour, curves):
        if kind != NodeType.CORNER and k in g1:
            assert angle < 1e-9, f"node {k}: tangent angle {angle}"
        if kind == NodeType.G2 and k in g2:
            assert rel < 1e-6, f"node {k}: curvature differs by {rel}"


@pytest.fixture(scope="session")
def valid():
    return assert_valid


@pytest.fixture(scope="session")
def joins():
    return join_errors
