"""Refit speed of the spline schemes: drag one node of a 200-node closed contour, then update().

Targets (issue 3, must-show 5): C1 local scheme <= 0.2 ms, C2 global scheme <= 1 ms per refit. Prints the
median over many drags of the refit (``update``: new tangents and control points, which segments changed),
of the refit plus making the changed segments' curve objects (reading ``curves``), and how many changed.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from core.model import Contour, Node, NodeType, Segment, SegmentKind
from core.splines import SplineContour

N = 200
DRAGS = 400


def contour(continuity: str) -> Contour:
    rng = np.random.default_rng(0)
    a = np.linspace(0, 2 * np.pi, N, endpoint=False)
    r = 400 + 30 * rng.standard_normal(N)
    nodes = [
        Node(float(x), float(y), NodeType.SMOOTH) for x, y in zip(r * np.cos(a), r * np.sin(a), strict=True)
    ]
    segs = [Segment(SegmentKind.RATIONAL_CUBIC, [], {"v": 3.0, "w": 4.0}) for _ in range(N)]
    return Contour(nodes, segs, True, {"continuity": continuity})


def bench(continuity: str) -> tuple[float, float, float]:
    c = contour(continuity)
    live = SplineContour(c)
    rng = np.random.default_rng(1)
    refit, with_curves, counts = [], [], []
    for _ in range(DRAGS):
        k = int(rng.integers(N))
        c.nodes[k].x += float(rng.normal())
        c.nodes[k].y += float(rng.normal())
        t0 = time.perf_counter()
        changed = live.update([k])
        t1 = time.perf_counter()
        live.curves  # noqa: B018 - makes the changed curve objects
        t2 = time.perf_counter()
        refit.append(t1 - t0)
        with_curves.append(t2 - t0)
        counts.append(len(changed))
    return statistics.median(refit) * 1e3, statistics.median(with_curves) * 1e3, statistics.median(counts)


def main() -> int:
    for continuity, target in (("c1", 0.2), ("c2", 1.0)):
        ms, total, count = bench(continuity)
        print(
            f"{continuity} refit after dragging one node of a {N}-node closed contour: median {ms:.3f} ms "
            f"(target <= {target} ms); with the {count:.0f} changed curve objects made: {total:.3f} ms"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
