"""From a contour to per-segment control data, digest §5.9: fixed segments, arcs by tangent, then runs.

Lines, hand-set cubics and conics are built from their own data and fix the tangents at their end nodes. A
*run* is a maximal chain of scheme-driven rational cubics between corner nodes, fixed segments and open ends;
its tangents come from the contour's scheme (``core.splines.runs``) with the fixed tangents as clamped ends.
Circular arcs by tangent continue the previous segment's end tangent; where that segment belongs to a run,
the run's points-only end estimate is used, so no cycle of dependencies can arise. Where both neighbours of a
node are self-determined (lines, hand-set handles, arcs by radius or centre), its type is the designer's
promise and is kept by whoever sets those handles, not here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.geometry import quadratic_spline
from core.model import Contour, NodeType, SegmentKind
from core.splines import conics
from core.splines.parameters import ConicSpec, Settings, conic_spec, is_auto, settings, shape
from core.splines.runs import RunPlan, end_tangent, fit_run, plan_run, points_only_end

Controls = tuple[np.ndarray, np.ndarray | None]  # control points, weights (None: polynomial)


def _aspline_curve(start, end, segment):
    """An A-spline piece (core.aspline, Bajaj-Xu) as a curve: RationalBezier or ImplicitArc."""
    from core.aspline.curve import curve_of
    from core.aspline.segment import piece_of

    return curve_of(piece_of(start, end, segment))


# Segment kinds whose curve another package builds from the segment's own data: kind -> function of
# (start, end, segment) returning a curve of the core.geometry protocol. The schemes treat them like any
# self-determined segment: their end tangents (and curvatures, at g2 nodes) clamp the neighbouring runs.
EXTERNAL_KINDS = {"aspline": _aspline_curve}


@dataclass(slots=True)
class Plan:
    """What does not change while nodes move: settings, segment roles, runs."""

    settings: Settings
    closed: bool
    n: int
    nseg: int
    fixed: list[int]
    arcs: list[int]  # circular arcs by tangent, each after its predecessor
    runs: list[RunPlan]
    conic_specs: dict[int, ConicSpec]
    run_of: dict[int, tuple[int, int]]  # segment -> (run, index in run)


def plan(contour: Contour) -> Plan:
    contour.validate()
    s = settings(contour)
    n, nseg = len(contour.nodes), len(contour.segments)
    if n < 2 and not (_is_spline_loop(contour) or contour.is_lone_point):
        raise ValueError("a contour needs at least two nodes (or one, as a closed lone point)")
    v, w = np.full(nseg, 3.0), np.full(nseg, 3.0)
    fixed, arcs, specs = [], [], {}
    for i, seg in enumerate(contour.segments):
        if seg.kind == SegmentKind.RATIONAL_CUBIC:
            v[i], w[i] = shape(seg)
        if is_auto(seg):
            continue
        if seg.kind == SegmentKind.CONIC:
            specs[i] = conic_spec(seg)
            if specs[i].form == "tangent_arc":
                arcs.append(i)
                continue
        fixed.append(i)
    types = [nd.type for nd in contour.nodes]
    runs = [plan_run(segs, cyclic, n, contour.closed, types, v, w, s) for segs, cyclic in _chains(contour)]
    if s.continuity == "c2":
        low = [int(i) for r in runs for i in r.segments if not (v[i] > 2.0 and w[i] > 2.0)]
        if low:
            raise ValueError(f"the C2 scheme needs v, w > 2 (Sarfraz (3.28)); segment {low[0]} has less")
    run_of = {int(i): (k, j) for k, r in enumerate(runs) for j, i in enumerate(r.segments)}
    return Plan(
        s, contour.closed, n, nseg, fixed, _arc_order(arcs, nseg, contour.closed), runs, specs, run_of
    )


def _is_spline_loop(contour: Contour) -> bool:
    """A closed one-node contour of one quadratic run, as a TrueType all-off-curve contour is imported
    (core.model.pens): a curve, although it has a single node."""
    seg = contour.segments[0] if contour.segments else None
    return contour.closed and seg is not None and seg.kind == SegmentKind.QUADRATIC and len(seg.handles) > 1


def _chains(contour: Contour) -> list[tuple[list[int], bool]]:
    """Maximal chains of scheme-driven segments: (segment indices, cyclic)."""
    n, nseg = len(contour.nodes), len(contour.segments)
    auto = [is_auto(s) for s in contour.segments]

    def breaks_at(node: int) -> bool:
        if contour.nodes[node].type == NodeType.CORNER:
            return True
        if not contour.closed and node in (0, n - 1):
            return True
        return not (auto[(node - 1) % nseg] and auto[node % nseg])

    if not any(auto):
        return []
    if contour.closed and all(auto) and not any(breaks_at(k) for k in range(n)):
        return [(list(range(n)), True)]
    chains = []
    for k in range(nseg):
        if not auto[k] or not (breaks_at(k) or (not contour.closed and k == 0)):
            continue
        segs = [k]
        while True:
            nxt = (segs[-1] + 1) % n
            if (not contour.closed and nxt >= nseg) or nxt == k or breaks_at(nxt):
                break
            segs.append(nxt)
        chains.append((segs, False))
    return chains


def _arc_order(arcs: list[int], nseg: int, closed: bool) -> list[int]:
    """Arcs by tangent in an order where each one's predecessor comes first (chains follow the contour)."""
    found = set(arcs)
    if found and len(found) == nseg and closed:
        raise ValueError("a contour made only of circular arcs by tangent has no tangent to start from")
    order: list[int] = []
    for i in sorted(found):
        if (i > 0 or closed) and (i - 1) % nseg in found:
            continue
        j = i
        while j in found and j not in order:
            order.append(j)
            j = (j + 1) % nseg
    return order


@dataclass(slots=True)
class Fit:
    """Control data: per fixed segment and arc, and per run as arrays (m, 4, 2) and (m, 4)."""

    controls: list[Controls | None]  # None for run segments
    run_points: list[np.ndarray]
    run_weights: list[np.ndarray]


def segment_controls(p: Plan, data: Fit, i: int) -> Controls:
    """The control data of segment i; rational cubics with unit weights (v = w = 3) come out polynomial."""
    if i not in p.run_of:
        return data.controls[i]
    k, j = p.run_of[i]
    wts = data.run_weights[k][j]
    return data.run_points[k][j], None if (wts == 1.0).all() else wts


def fit(contour: Contour, p: Plan, f: np.ndarray) -> Fit:
    """Every segment's control data for node positions f (n, 2)."""
    controls: list[Controls | None] = [None] * p.nseg
    for i in p.fixed:
        controls[i] = _checked(i, lambda i=i: _fixed_controls(contour, f, i, p.conic_specs.get(i)))
    for i in p.arcs:
        if i == 0 and not p.closed:
            raise ValueError("segment 0: a circular arc by tangent needs a segment before it")
        prev = (i - 1) % p.nseg
        if controls[prev] is not None:
            t, _ = end_tangent(controls[prev], True)
        else:
            k, _ = p.run_of[prev]
            t = points_only_end(p.runs[k], f)
        f0, f1 = f[i], f[(i + 1) % p.n]
        controls[i] = _checked(
            i, lambda f0=f0, f1=f1, t=t: _conic_controls(conics.tangent_arc(f0, f1, t), f0, f1)
        )
    run_points, run_weights = [], []
    for rp in p.runs:
        pts, wts = fit_run(rp, f, controls)
        run_points.append(pts)
        run_weights.append(wts)
    return Fit(controls, run_points, run_weights)


def _checked(i: int, make):
    try:
        return make()
    except ValueError as exc:
        raise ValueError(f"segment {i}: {exc}") from None


def _conic_controls(apex_weight: tuple[np.ndarray, float], f0: np.ndarray, f1: np.ndarray) -> Controls:
    apex, weight = apex_weight
    return np.vstack([f0, apex, f1]), np.array([1.0, weight, 1.0])


def _fixed_controls(contour: Contour, f: np.ndarray, i: int, spec: ConicSpec | None):
    seg = contour.segments[i]
    f0, f1 = f[i], f[(i + 1) % len(f)]
    kind = seg.kind
    if kind == SegmentKind.LINE:
        return np.array([f0, f1]), None
    if kind == SegmentKind.CUBIC and len(seg.handles) != 2:
        raise ValueError(f"a cubic segment needs 2 handles, has {len(seg.handles)}")
    if kind == SegmentKind.QUADRATIC and not seg.handles:
        raise ValueError("a quadratic segment needs at least 1 handle, has 0")
    if kind == SegmentKind.QUADRATIC and len(seg.handles) > 1:
        return quadratic_spline(f0, seg.handles, f1)  # TrueType run: implied on-curve points between
    if kind in (SegmentKind.CUBIC, SegmentKind.QUADRATIC):
        return np.vstack([f0, np.asarray(seg.handles, float), f1]), None
    if kind == SegmentKind.RATIONAL_CUBIC:
        if len(seg.handles) != 2:
            raise ValueError(f"a rational cubic takes 0 or 2 handles, has {len(seg.handles)}")
        v, w = shape(seg)
        return np.vstack([f0, np.asarray(seg.handles, float), f1]), np.array([1.0, v / 3, w / 3, 1.0])
    if kind in EXTERNAL_KINDS:
        return EXTERNAL_KINDS[kind](tuple(f0), tuple(f1), seg)
    if kind != SegmentKind.CONIC:
        raise ValueError(f"unknown segment kind {kind!r}")
    val = spec.values
    if spec.form == "radius":
        made = conics.radius_arc(f0, f1, val["radius"])
    elif spec.form == "centre":
        made = conics.centre_arc(f0, f1, np.array([val["centre_x"], val["centre_y"]]))
    elif spec.form == "ellipse":
        centre = np.array([val["centre_x"], val["centre_y"]])
        made = conics.elliptic_arc(f0, f1, centre, val["rx"], val["ry"], val["angle"])
    elif spec.form == "through":
        point = np.array([val["through_x"], val["through_y"]])
        made = conics.through_point(f0, f1, point, val["weight"], val.get("u"))
    else:
        made = conics.general(f0, f1, spec.apex, val["weight"])
    return _conic_controls(made, f0, f1)
