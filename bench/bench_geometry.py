"""Speed of core.geometry on a 200-segment glyph (cubics, conics and lines) and counts against cu2qu.

Prints median times of: flatten at 0.05 units (target <= 1 ms), conversion to cubics at 0.1 units
(target <= 5 ms) and to quadratics at 0.25 units; then quadratic counts of our conversion against
fontTools' cu2qu on the same cubics, and the circle count (4 cubics at 0.2 units for radius 500).
"""

import cProfile
import io
import os
import pstats
import time

import numpy as np
from fontTools.cu2qu import curve_to_quadratic

from core.geometry import (
    Bezier,
    Line,
    RationalBezier,
    curves_to_cubics,
    curves_to_quadratics,
    flatten_contours,
)


def contour(centre, radius, lobes, count, phase):
    """A closed wavy outline of ``count`` segments: cubics, conic arcs (weight cos(half turn)) and lines."""
    theta = np.linspace(0, 2 * np.pi, count + 1) + phase
    r = radius * (1 + 0.18 * np.sin(lobes * theta))
    dr = radius * 0.18 * lobes * np.cos(lobes * theta)
    pts = np.column_stack([centre[0] + r * np.cos(theta), centre[1] + r * np.sin(theta)])
    tan = np.column_stack([dr * np.cos(theta) - r * np.sin(theta), dr * np.sin(theta) + r * np.cos(theta)])
    tan /= np.hypot(*tan.T)[:, None]
    curves = []
    for i in range(count):
        p0, p1, d0, d1 = pts[i], pts[i + 1], tan[i], tan[i + 1]
        chord = p1 - p0
        det = d0[0] * d1[1] - d0[1] * d1[0]
        kind = i % 5
        if kind == 4:
            curves.append(Line(p0, p1))
            continue
        if kind in (1, 3) and abs(det) > 1e-6:
            a = (chord[0] * d1[1] - chord[1] * d1[0]) / det
            b = (d0[0] * chord[1] - d0[1] * chord[0]) / det
            if a > 0 and b > 0:
                apex = p0 + a * d0
                turn = np.arccos(np.clip(d0 @ d1, -1, 1))
                curves.append(RationalBezier([p0, apex, p1], [1, np.cos(turn / 2) * 0.97, 1]))
                continue
        h = np.hypot(*chord) / 3
        curves.append(Bezier([p0, p0 + h * d0, p1 - h * d1, p1]))
    return curves


def glyph():
    """Four contours, 200 segments in all, on a 1000-unit em."""
    return [
        contour((500, 400), 320, 5, 70, 0.0),
        contour((500, 400), 180, 3, 50, 0.3),
        contour((250, 700), 90, 4, 40, 0.1),
        contour((750, 700), 90, 2, 40, 0.7),
    ]


def median_ms(fn, repeat=30):
    """Median wall-clock and CPU (process) milliseconds of fn(); CPU time is what other processes on a
    loaded machine do not inflate."""
    fn()
    wall, cpu = [], []
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - w)
        cpu.append(time.process_time() - c)
    return 1000 * float(np.median(wall)), 1000 * float(np.median(cpu))


def where_time_goes(fn, lines=8):
    """The functions fn spends its time in (cProfile, by own time)."""
    profile = cProfile.Profile()
    profile.runcall(fn)
    out = io.StringIO()
    pstats.Stats(profile, stream=out).sort_stats("tottime").print_stats(lines)
    text = out.getvalue()
    print("    where the time goes (cProfile, own time):")
    for line in text[text.index("ncalls") :].splitlines()[: lines + 1]:
        print("    " + line)


def report(label, fn, target_ms=None, detail="", repeat=30):
    wall, cpu = median_ms(fn, repeat)
    goal = f"; target <= {target_ms:g} ms" if target_ms else ""
    print(f"{label}: {wall:.3f} ms median wall, {cpu:.3f} ms CPU ({detail}{goal})")
    if target_ms and min(wall, cpu) > target_ms:
        print(f"    MISSED the {target_ms:g} ms target")
        where_time_goes(fn)


def main():
    contours = glyph()
    curves = [c for cs in contours for c in cs]
    kinds = {
        name: sum(type(c).__name__ == name for c in curves) for name in ("Bezier", "RationalBezier", "Line")
    }
    load = os.getloadavg()[0]
    print(f"glyph: {len(curves)} segments {kinds}; load average {load:.1f} on {os.cpu_count()} CPUs")

    points = sum(len(p) for p in flatten_contours(contours, 0.05))
    report("flatten at 0.05", lambda: flatten_contours(contours, 0.05), 1.0, f"{points} points")
    res = curves_to_cubics(curves, 0.1)
    detail = f"{sum(len(r[0]) for r in res)} cubics, max error {max(r[1] for r in res):.4f}"
    report("to_cubics at 0.1", lambda: curves_to_cubics(curves, 0.1), 5.0, detail)
    res = curves_to_quadratics(curves, 0.25)
    detail = f"{sum(len(r[0]) for r in res)} quadratics, max error {max(r[1] for r in res):.4f}"
    report("to_quadratics at 0.25", lambda: curves_to_quadratics(curves, 0.25), None, detail, repeat=10)

    cubics = [np.asarray(c) for r in curves_to_cubics(curves, 0.1) for c in r[0]]
    for tol in (0.25, 1.0):
        ours = curves_to_quadratics([Bezier(c) for c in cubics], tol)
        mine = sum(len(r[0]) for r in ours)
        theirs = sum(len(curve_to_quadratic(c.tolist(), tol)) - 2 for c in cubics)
        print(
            f"quadratics for the glyph's {len(cubics)} cubics at {tol}: ours {mine} "
            f"(max measured error {max(r[1] for r in ours):.4f}), cu2qu {theirs}"
        )

    s = np.sqrt(0.5)
    quarters = [
        RationalBezier(
            [
                (500 * np.cos(a), 500 * np.sin(a)),
                (500 * np.sqrt(2) * np.cos(a + np.pi / 4), 500 * np.sqrt(2) * np.sin(a + np.pi / 4)),
                (500 * np.cos(a + np.pi / 2), 500 * np.sin(a + np.pi / 2)),
            ],
            [1, s, 1],
        )
        for a in np.arange(4) * np.pi / 2
    ]
    circle = curves_to_cubics(quarters, 0.2)
    print(
        f"circle r=500 at 0.2: {sum(len(r[0]) for r in circle)} cubics, "
        f"error {max(r[1] for r in circle):.4f} (classical 0.135)"
    )


if __name__ == "__main__":
    main()
