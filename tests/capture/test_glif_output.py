"""`trace --format glif` writes the .glif core.io.ufo writes: conic arcs kept, cubics for other editors."""

import plistlib
import shutil

import numpy as np
import ufoLib2
from fontTools.ufoLib import glifLib

from core.cli import main
from core.geometry import Bezier, RationalBezier
from core.io.ufo import read_font, write_font
from core.model import Font, SegmentKind


def _cubics(glyph: ufoLib2.objects.Glyph) -> list[Bezier]:
    """The .glif's curves as another editor sees them: every on-curve to on-curve run of points."""
    curves = []
    for contour in glyph.contours:
        pts = list(contour)
        start = next(i for i, p in enumerate(pts) if p.segmentType)
        pts = pts[start:] + pts[: start + 1]
        run = [pts[0]]
        for p in pts[1:]:
            run.append(p)
            if p.segmentType:
                assert p.segmentType == "curve" and len(run) == 4
                curves.append(Bezier(np.array([(q.x, q.y) for q in run], float)))
                run = [p]
    return curves


def test_traced_glif_keeps_conic_arcs_and_draws_them_as_cubics(tmp_path, disc, write_png):
    image = write_png("disc.png", disc(40.0))
    out = tmp_path / "out"
    assert main(["trace", str(image), "--format", "glif", "--out-dir", str(out)]) == 0
    glif = out / "disc.glif"
    assert sorted(p.name for p in out.iterdir()) == ["disc.glif"]

    # the same file the UFO writer makes for that glyph
    inserted = tmp_path / "T.ufo"
    assert main(["trace", str(image), "--font", str(inserted)]) == 0
    assert glif.read_bytes() == (inserted / "glyphs" / "disc.glif").read_bytes()

    # copied into another UFO, it opens with its conic arcs
    ufo = tmp_path / "Copy.ufo"
    write_font(Font(), ufo)
    shutil.copy(glif, ufo / "glyphs" / "disc.glif")
    with open(ufo / "glyphs" / "contents.plist", "wb") as f:
        plistlib.dump({"disc": "disc.glif"}, f)
    warnings: list[str] = []
    (contour,) = read_font(ufo, warnings).glyphs["disc"].contours
    assert warnings == []
    assert all(s.kind == SegmentKind.CONIC for s in contour.segments)
    n = len(contour.nodes)
    arcs = [
        RationalBezier(
            np.array([contour.nodes[i].pos, s.handles[0], contour.nodes[(i + 1) % n].pos], float),
            np.array([1.0, float(s.params["weight"]), 1.0]),
        )
        for i, s in enumerate(contour.segments)
    ]

    # ... and its points, read as plain cubics, lie on those arcs
    plain = ufoLib2.objects.Glyph("disc")
    glifLib.readGlyphFromString(glif.read_text(), plain, plain.getPointPen())
    cubics = _cubics(plain)
    assert len(cubics) >= len(arcs)
    for cubic in cubics:
        for p in cubic.point(np.linspace(0.0, 1.0, 9)):
            assert min(arc.nearest(p)[1] for arc in arcs) < 0.05


def test_a_failing_image_writes_no_glif(tmp_path, write_png):
    blank = write_png("blank.png", np.full((30, 30), 255, np.uint8))
    out = tmp_path / "out"
    out.mkdir()
    assert main(["trace", str(blank), "--format", "glif", "--out-dir", str(out)]) == 1
    assert list(out.iterdir()) == []
