"""SVG of traced contours in the image's pixel frame (x right, y down, viewBox = the image size).

Filled black with the nonzero rule: holes run the other way round from their outer contour. SVG has no conic
arcs, so each conic becomes the cubic with handles at k = 4w / (3 (1 + w)) of the way to its apex (exact for
the quarter-circle's usual 0.5523 and within 3e-4 of the radius for arcs up to 90 degrees).
"""

from __future__ import annotations

from core.model import Contour, SegmentKind


def conic_as_cubic(p0, apex, p2, w: float) -> tuple[tuple[float, float], tuple[float, float]]:
    k = 4.0 * w / (3.0 * (1.0 + w))
    return (
        (p0[0] + k * (apex[0] - p0[0]), p0[1] + k * (apex[1] - p0[1])),
        (p2[0] + k * (apex[0] - p2[0]), p2[1] + k * (apex[1] - p2[1])),
    )


def _num(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def path_data(contours: list[Contour]) -> str:
    parts = []
    for c in contours:
        if not c.nodes:
            continue
        n = len(c.nodes)
        first = c.nodes[0]
        cubic_kinds = (SegmentKind.ASPLINE, SegmentKind.RATIONAL_CUBIC)
        cubics = {}
        if any(s.kind in cubic_kinds for s in c.segments):
            from core.model.pens import spline_cubics  # fontTools only for kinds the tracer rarely makes

            cubics = spline_cubics(c)
        d = [f"M{_num(first.x)} {_num(first.y)}"]
        for i, seg in enumerate(c.segments):
            a, b = c.nodes[i], c.nodes[(i + 1) % n]
            end = f"{_num(b.x)} {_num(b.y)}"
            if seg.kind == SegmentKind.LINE:
                d.append(f"L{end}")
            elif seg.kind == SegmentKind.CUBIC:
                (x1, y1), (x2, y2) = seg.handles
                d.append(f"C{_num(x1)} {_num(y1)} {_num(x2)} {_num(y2)} {end}")
            elif seg.kind == SegmentKind.QUADRATIC and len(seg.handles) == 1:
                (x1, y1) = seg.handles[0]
                d.append(f"Q{_num(x1)} {_num(y1)} {end}")
            elif seg.kind == SegmentKind.CONIC:
                h1, h2 = conic_as_cubic(a.pos, seg.handles[0], b.pos, float(seg.params.get("weight", 1.0)))
                d.append(f"C{_num(h1[0])} {_num(h1[1])} {_num(h2[0])} {_num(h2[1])} {end}")
            elif i in cubics:  # a kind SVG has no form for (A-spline, rational cubic): its cubics
                for q in cubics[i]:
                    (x1, y1), (x2, y2), (x3, y3) = q[1], q[2], q[3]
                    d.append(f"C{_num(x1)} {_num(y1)} {_num(x2)} {_num(y2)} {_num(x3)} {_num(y3)}")
            else:
                raise ValueError(f"the SVG writer has no form for a {seg.kind} segment")
        d.append("Z")
        parts.append("".join(d))
    return "".join(parts)


def contours_to_svg(contours: list[Contour], size: tuple[int, int]) -> str:
    w, h = size
    d = path_data(contours)
    body = f'<path d="{d}" fill="#000" fill-rule="nonzero"/>' if d else ""
    head = f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">'
    return f"{head}{body}</svg>\n"
