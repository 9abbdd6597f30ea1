"""Seed catalogue reproduction: our corner detectors and polygonal approximations beside Sarfraz's tables.

Prints markdown (kept in bench/README.md, section "Seed catalogue"): Tables 12.1 and 12.3 method by method,
Tables 12.4 and 12.6 (SAMAPA against its threshold), the optimal programme at every row's point count (a
lower bound for any polygon on the same points), our Teh-Chin beside OpenCV's CHAIN_APPROX_TC89 modes, the
corner detectors on the test shapes and on polygons with known corners, and median run times.
The leaf (Tables 12.2, 12.5) is left out: its chain code in the seed is corrupted (digest §2.4).
"""

from __future__ import annotations

import statistics
import time

import cv2
import numpy as np

from core.capture.corners import BOOK_DETECTORS, detect_corners
from core.capture.measures import approximation_error
from core.capture.polygon import fewest_vertices, optimal_ise_curve, optimal_polygon
from core.capture.polygon.chaincode import shape
from core.capture.polygon.marjisiy import marji_siy
from core.capture.polygon.samapa import samapa
from core.capture.polygon.tehchin import MEASURES, OPENCV_MODES, opencv_teh_chin, teh_chin
from core.capture.polygon.wu import wu

# (method, DP, CR, max error, ISE, FOM) exactly as printed (digest §2.10)
TABLE_12 = {
    "chromosome": [
        ("SAMAPA", 12, 5, 0.79, 5.82, 0.86),
        ("Ansari & Huang", 16, 3.75, 2, 20.3, 0.19),
        ("Teh & Chin", 15, 4.00, 0.74, 7.2, 0.57),
        ("Cronin", 17, 3.53, 0.63, 3.18, 1.11),
        ("Marji & Siy", 11, 5.45, 0.90, 9.96, 0.55),
        ("Ray & Ray", 18, 3.33, 0.71, 5.57, 0.60),
        ("Sarkar", 19, 3.16, 0.55, 3.86, 0.82),
        ("Wu", 17, 3.53, 0.64, 5.01, 0.70),
    ],
    "semicircle": [
        ("SAMAPA", 19, 5.37, 0.74, 12.9, 0.42),
        ("Ansari & Huang", 28, 3.64, 1.26, 17.8, 0.20),
        ("Teh & Chin", 22, 4.64, 1, 20.6, 0.23),
        ("Cronin", 30, 3.40, 0.485, 2.91, 1.17),
        ("Marji & Siy", 18, 5.67, 1, 24.2, 0.23),
        ("Ray & Ray", 29, 3.52, 0.833, 11.8, 0.30),
        ("Sarkar", 19, 5.37, 1.474, 17.4, 0.31),
        ("Wu", 27, 3.78, 0.83, 9.01, 0.42),
    ],
}
# Tables 12.4 / 12.6: epsilon -> (DP, max error, ISE, FOM)
SAMAPA_TABLES = {
    "chromosome": {
        1.0: (11, 0.89, 7.78, 0.70),
        0.9: (11, 0.89, 7.78, 0.70),
        0.8: (12, 0.79, 5.82, 0.86),
        0.7: (12, 0.79, 5.82, 0.86),
        0.6: (13, 0.75, 4.81, 0.96),
        0.5: (14, 0.69, 4.82, 0.89),
        0.4: (15, 0.63, 4.14, 0.97),
        0.3: (16, 0.51, 3.84, 0.98),
        0.25: (19, 0.45, 2.68, 1.18),
    },
    "semicircle": {
        1.0: (17, 0.85, 15.01, 0.40),
        0.9: (17, 0.85, 15.01, 0.40),
        0.8: (17, 0.85, 15.01, 0.40),
        0.7: (19, 0.74, 12.93, 0.42),
        0.6: (19, 0.74, 12.93, 0.42),
        0.55: (21, 0.72, 9.82, 0.49),
        0.5: (24, 0.66, 6.18, 0.69),
        0.43: (26, 0.63, 4.91, 0.80),
        0.4: (29, 0.63, 3.41, 1.03),
    },
}
WU_LABEL = "Wu (K 1..2, no eps)"
OURS = {
    "SAMAPA": [("SAMAPA eps=0.7", lambda p: samapa(p))],
    "Teh & Chin": [(f"Teh-Chin {m}", lambda p, m=m: teh_chin(p, m)) for m in MEASURES],
    "Marji & Siy": [("Marji-Siy", marji_siy)],
    "Wu": [(WU_LABEL, wu)],
}
NOTES = {
    (
        "chromosome",
        "Teh-Chin k-cosine",
    ): "matches; the printed FOM 0.57 is an erratum (4/7.2 = 0.556, digest §2.2)",
    ("chromosome", "Teh-Chin 1-curvature"): "same points as the k-cosine on this shape",
    ("semicircle", "Teh-Chin k-cosine"): "matches (all three measures give the same 22 points here)",
    ("chromosome", "SAMAPA eps=0.7"): "matches; our polygon is also the optimum for 12 points",
    ("semicircle", "SAMAPA eps=0.7"): "matches",
    (
        "chromosome",
        "Marji-Siy",
    ): "count matches, points differ: the book gives no node order (we go strongest first)",
    ("semicircle", "Marji-Siy"): "book 18: node order and rules (d), (e) are underspecified (digest §2.6)",
    (
        "chromosome",
        WU_LABEL,
    ): "the book gives no K_min, K_max, eps; no setting we tried (K 1..4 x 2..11, 7 eps) gives 17",
    ("semicircle", WU_LABEL): "as above; no setting gives 27 (nor the low ISE of the book's row)",
}


def fmt(x, digits=2):
    return "-" if x is None else f"{x:.{digits}f}".rstrip("0").rstrip(".") if isinstance(x, float) else str(x)


def figures(points, vertices):
    e = approximation_error(points, vertices)
    return e.dominant_points, e.compression_ratio, e.max_error, e.ise, e.fom


def row_text(values):
    dp, cr, mx, ise, fom = values
    return f"{dp} / {cr:.2f} / {mx:.2f} / {ise:.2f} / {fom:.2f}"


def optimum(points, count, cache):
    """Least ISE of any polygon of `count` points (the whole curve up to 40 points, computed once)."""
    if "curve" not in cache:
        cache["curve"] = optimal_ise_curve(points, 40)
    return float(cache["curve"][count])


def tables_12_1_and_12_3() -> None:
    print(
        """\
### Tables 12.1 and 12.3: method by method (DP / CR / max error / ISE / FOM)

Max error is the plain distance sqrt(max e_i), as the tables print it (digest §2.2). *Optimal ISE* is the
dynamic programme's least ISE for the same number of points: no polygon on these points does better.
"""
    )
    print("| shape | book method | book | ours | ours: method | optimal ISE at book DP / at our DP | note |")
    print("|---|---|---|---|---|---|---|")
    for name, rows in TABLE_12.items():
        p = shape(name)
        cache: dict = {}
        for method, dp, cr, mx, ise, fom in rows:
            book = f"{dp} / {cr:.2f} / {mx} / {ise} / {fom}"
            best_book = optimum(p, dp, cache)
            if method not in OURS:
                flag = (
                    "; **book ISE below the optimum**" if ise < best_book - 0.005 else "; book ISE >= optimum"
                )
                print(
                    f"| {name} | {method} | {book} | - | not implemented | {best_book:.2f} / - | "
                    f"the seed names it only (digest §2.8){flag} |"
                )
                continue
            for label, run in OURS[method]:
                ours = figures(p, run(p))
                best_ours = optimum(p, ours[0], cache)
                note = NOTES.get((name, label), "")
                print(
                    f"| {name} | {method} | {book} | {row_text(ours)} | {label} | "
                    f"{best_book:.2f} / {best_ours:.2f} | {note} |"
                )
    print()


def tables_12_4_and_12_6() -> None:
    print(
        """\
### Tables 12.4 and 12.6: SAMAPA against its threshold (DP / max error / ISE / FOM)

*literal*: the seed's outer loop read as written (keeps the first pass; our default). *variant B*: eps
tightened to the error achieved while the count holds (digest §2.9). *min-#*: the fewest points any
polygon needs for max squared distance <= eps (optimal programme). (=): the row reproduced exactly.
"""
    )
    print("| shape | eps | book | ours, literal | ours, variant B | min-# at eps | optimal ISE at book DP |")
    print("|---|---|---|---|---|---|---|")
    matched = {}
    for name, rows in SAMAPA_TABLES.items():
        p = shape(name)
        cache: dict = {}
        matched[name] = 0
        for eps, (dp, mx, ise, fom) in rows.items():
            literal = figures(p, samapa(p, eps))
            variant = figures(p, samapa(p, eps, tighten=True))
            same = literal[0] == dp and abs(literal[3] - ise) < 0.006 and abs(literal[2] - mx) < 0.006
            matched[name] += same
            mark = " (=)" if same else ""
            lit = f"{literal[0]} / {literal[2]:.2f} / {literal[3]:.2f} / {literal[4]:.2f}{mark}"
            var = f"{variant[0]} / {variant[2]:.2f} / {variant[3]:.2f} / {variant[4]:.2f}"
            print(
                f"| {name} | {eps} | {dp} / {mx} / {ise} / {fom} | {lit} | {var} | "
                f"{len(fewest_vertices(p, eps))} | {optimum(p, dp, cache):.2f} |"
            )
    total = sum(len(r) for r in SAMAPA_TABLES.values())
    print(
        f"\nRows reproduced exactly (DP, max error and ISE to 2 decimals), literal reading: "
        f"{sum(matched.values())} of {total} ({', '.join(f'{k} {v}' for k, v in matched.items())}).\n"
    )


def opencv_comparison() -> None:
    print(
        """\
### Teh-Chin: ours beside OpenCV's CHAIN_APPROX_TC89_L1 / _KCOS

OpenCV traces the region itself (8-connected: the chain's redundant 4-steps are cut, so N shrinks); both
run on that boundary. *common*: dominant points both choose.
"""
    )
    print("| shape | measure | N | OpenCV DP / ISE | ours DP / ISE | common |")
    print("|---|---|---|---|---|---|")
    for name in TABLE_12:
        for measure in OPENCV_MODES:
            boundary, theirs = opencv_teh_chin(shape(name), measure)
            ours = teh_chin(boundary, measure)
            e_cv, e_us = approximation_error(boundary, theirs), approximation_error(boundary, ours)
            print(
                f"| {name} | {measure} | {len(boundary)} | {len(theirs)} / {e_cv.ise:.2f} | "
                f"{len(ours)} / {e_us.ise:.2f} | {len(set(theirs) & set(ours))} |"
            )
    print()


def sampled(vertices, spacing=1.0):
    """Points every ~spacing along the polygon's edges (sub-pixel floats)."""
    v = np.asarray(vertices, float)
    edges = []
    for a, b in zip(v, np.roll(v, -1, axis=0), strict=True):
        n = int(np.ceil(np.hypot(*(b - a)) / spacing))
        edges.append(a + (np.arange(n) / n)[:, None] * (b - a))
    return np.vstack(edges)


def raster(vertices, size=220):
    img = np.zeros((size, size), np.uint8)
    cv2.fillPoly(img, [np.round(np.asarray(vertices)).astype(np.int32)], 255)
    return cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0][0][:, 0, :].astype(float)


def disc(size=220):
    img = np.zeros((size, size), np.uint8)
    cv2.circle(img, (110, 110), 70, 255, -1)
    return cv2.findContours(img, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0][0][:, 0, :].astype(float)


def corner_tables() -> None:
    a = np.radians(20 + np.array([0, 90, 180, 270]))
    tests = {
        "square": [(50, 50), (170, 50), (170, 170), (50, 170)],
        "triangle": [(30, 190), (190, 190), (110, 40)],
        "tilted square": np.column_stack([110 + 75 * np.cos(a), 110 + 75 * np.sin(a)]),
    }
    shapes = {k: (raster(v), np.asarray(v, float)) for k, v in tests.items()}
    circle = disc()
    print(
        """\
### Corner detectors (book defaults)

The ch.11 tables (11.1-11.4) count corners on the images im1-im8, which the seed does not contain, so they
cannot be reproduced. Instead: corners on the two chain-code shapes; on rasterized polygons, corners found
and true corners hit within 1.5 px ("exact": all hit, none false); false corners on a disc of radius 70;
the median time (ms) on the 480-point square.
"""
    )
    print("| detector | chromosome | semicircle | " + " | ".join(tests) + " | disc | ms |")
    print("|---|---|---|" + "---|" * len(tests) + "---|---|")
    for method in BOOK_DETECTORS:
        cells = [str(len(detect_corners(shape(n), method))) for n in ("chromosome", "semicircle")]
        for boundary, truth in shapes.values():
            found = boundary[detect_corners(boundary, method).indices]
            dist = (
                np.hypot(*(found[:, None, :] - truth[None, :, :]).transpose(2, 0, 1)) if len(found) else None
            )
            hit = 0 if dist is None else int((dist.min(axis=0) <= 1.5).sum())
            exact = " (exact)" if hit == len(truth) == len(found) else ""
            cells.append(f"{len(found)} found, {hit}/{len(truth)}{exact}")
        cells.append(str(len(detect_corners(circle, method))))
        cells.append(f"{median_ms(lambda m=method: detect_corners(shapes['square'][0], m)):.2f}")
        print(f"| {method} | " + " | ".join(cells) + " |")
    print()


def triangle(theta: float, side: float = 120.0, apex=(150.0, 40.0)) -> np.ndarray:
    """An isosceles triangle with the given apex angle (degrees); its other corners are sharper than 75."""
    h = np.radians(theta) / 2
    return np.array(
        [
            apex,
            (apex[0] + side * np.sin(h), apex[1] + side * np.cos(h)),
            (apex[0] - side * np.sin(h), apex[1] + side * np.cos(h)),
        ]
    )


def apex_cell(boundary, vertices, method) -> str:
    found = boundary[detect_corners(boundary, method).indices]
    if not len(found):
        return "no"
    gaps = found[:, None, :] - vertices[None, :, :]
    near = np.hypot(gaps[..., 0], gaps[..., 1]) <= 2.0
    false = int((~near.any(axis=1)).sum())
    return ("yes" if near[:, 0].any() else "no") + (f" +{false}" if false else "")


def corner_angles() -> None:
    angles = [30, 60, 90, 120, 135, 150, 160, 170]
    print(
        """\
### Widest corner each detector sees (book defaults)

Isosceles triangles (equal sides 120 px) by apex angle: is the apex found (within 2 px), rasterized /
sampled sub-pixel every 1 px, and +n false corners (away from all three vertices). The defaults fix how
obtuse a corner may be: SAM06's D = 2.6 px and MS06's rectangles stop near 135 degrees, CS99 at its
alpha_max = 150; RJ73 and RW75 have no limit but answer the staircase of digitized edges too.
"""
    )
    print("| detector | " + " | ".join(f"{a} deg" for a in angles) + " |")
    print("|---|" + "---|" * len(angles))
    for method in BOOK_DETECTORS:
        cells = []
        for theta in angles:
            v = triangle(theta)
            cells.append(f"{apex_cell(raster(v, 300), v, method)} / {apex_cell(sampled(v), v, method)}")
        print(f"| {method} | " + " | ".join(cells) + " |")
    print()


def median_ms(run, repeat=15) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        run()
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def timings() -> None:
    p = shape("semicircle")
    runs = {
        "SAMAPA": lambda: samapa(p),
        "Teh-Chin k-cosine": lambda: teh_chin(p),
        "Marji-Siy": lambda: marji_siy(p),
        "Wu": lambda: wu(p),
        "optimal, 19 points": lambda: optimal_polygon(p, 19),
        "min-# at eps 0.7": lambda: fewest_vertices(p, 0.7),
    }
    print("### Median time per run on the semicircle (102 points)\n")
    print("| method | ms |")
    print("|---|---|")
    for name, run in runs.items():
        print(f"| {name} | {median_ms(run, repeat=5):.1f} |")
    print()


def main() -> None:
    print(
        """\
## Seed catalogue

`python bench/bench_catalogue.py` (Sarfraz ch.11-12, digest 02-outline-capture).
"""
    )
    tables_12_1_and_12_3()
    tables_12_4_and_12_6()
    opencv_comparison()
    corner_tables()
    corner_angles()
    timings()


if __name__ == "__main__":
    main()
