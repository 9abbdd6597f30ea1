"""How far a built font's outlines lie from the model's: symmetric Hausdorff distance per code point.

Both outlines are sampled densely along each segment; the distance from each sample of one outline to the
other outline is measured exactly to its fine polyline near the nearest sample, and the largest such
distance both ways is the glyph's deviation. Glyphs are
paired by code point, as a user sees them, not by name or order. The model side is drawn with overlaps
removed (pathops, in floating point) when the build removed them, since then the filled area's boundary is
the outline both should share.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont
from scipy.spatial import cKDTree

from core.io.export.outlines import ModelGlyphSet, remove_overlaps, split_contours
from core.io.export.segments import SegmentPen, sample_segments
from core.model import Font

# Rings are sampled REFINE times finer than ``spacing``: the coarse vertices (every REFINE-th, and every
# segment end, where deviations from moved nodes peak) ask for their distance to the other outline's fine
# ring.
REFINE = 4


@dataclass(slots=True)
class Rings:
    """An outline as closed polylines: vertices, each vertex's ring index range, and the coarse mask."""

    vertices: np.ndarray
    first: np.ndarray
    last: np.ndarray
    coarse: np.ndarray


def sample_outline(draw, spacing: float) -> Rings:
    """The outline drawn by ``draw(pen)`` as rings with vertices ``spacing / REFINE`` apart."""
    pen = SegmentPen()
    draw(pen)
    segments = pen.segments
    if not segments:
        empty = np.empty(0, int)
        return Rings(np.empty((0, 2)), empty, empty, np.empty(0, bool))
    contour_of = np.repeat(np.arange(len(pen.contours)), [len(c) for c in pen.contours])
    points, owner = sample_segments(segments, spacing / REFINE)
    ring = contour_of[owner]
    # Each join once: drop a segment's first point, except on a ring's first segment.
    keep = np.r_[True, (owner[1:] == owner[:-1]) | (ring[1:] != ring[:-1])]
    ends = np.r_[owner[1:] != owner[:-1], True]
    starts_ring = np.r_[True, ring[1:] != ring[:-1]]
    points, ring, ends, starts_ring = points[keep], ring[keep], ends[keep], starts_ring[keep]
    # A closed ring's last point repeats its first: drop it.
    last_of_ring = np.r_[ring[1:] != ring[:-1], True]
    first_index = np.flatnonzero(starts_ring)
    first_of = first_index[np.searchsorted(first_index, np.arange(len(points)), side="right") - 1]
    repeat = last_of_ring & np.all(points == points[first_of], axis=1) & (first_of != np.arange(len(points)))
    points, ring, ends = points[~repeat], ring[~repeat], ends[~repeat]
    sizes = np.bincount(ring, minlength=len(pen.contours))
    starts = np.cumsum(sizes) - sizes
    first = starts[ring]
    last = first + sizes[ring] - 1
    coarse = ends | ((np.arange(len(points)) - first) % REFINE == 0)
    return Rings(points, first, last, coarse)


def _directed(a: Rings, b: Rings) -> float:
    """Largest distance from a coarse vertex of ``a`` to the fine rings of ``b``: to the nearest fine
    vertex, refined exactly on its two ring edges (exact up to the fine chords' sag)."""
    queries = a.vertices[a.coarse]
    _, idx = cKDTree(b.vertices, balanced_tree=False, compact_nodes=False).query(queries)
    best = np.hypot(*(queries - b.vertices[idx]).T)
    before = np.where(idx > b.first[idx], idx - 1, b.last[idx])
    after = np.where(idx < b.last[idx], idx + 1, b.first[idx])
    for other in (before, after):
        p0, d = b.vertices[idx], b.vertices[other] - b.vertices[idx]
        rel = queries - p0
        t = np.clip(np.einsum("ij,ij->i", rel, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0, 1)
        best = np.minimum(best, np.hypot(*(rel - t[:, None] * d).T))
    return float(best.max())


def outline_distance(draw_a, draw_b, spacing: float = 0.5) -> float:
    """Symmetric Hausdorff distance between two outlines given as ``draw(pen)`` callables (font units).

    Two empty outlines are 0 apart; an empty and a non-empty one are infinitely far.
    """
    a, b = sample_outline(draw_a, spacing), sample_outline(draw_b, spacing)
    if not len(a.vertices) or not len(b.vertices):
        return 0.0 if not len(a.vertices) and not len(b.vertices) else math.inf
    return max(_directed(a, b), _directed(b, a))


def font_deviation(
    font: Font, built: TTFont, *, overlaps_removed: bool = True, spacing: float | None = None
) -> dict:
    """Code point -> distance between the model glyph and the built font's glyph for it (font units).

    ``spacing`` defaults to two units per 1000 units per em: the distance to the other outline is exact on
    polyline edges, and deviations from cu2qu and rounding vary over far longer stretches than that.
    """
    if spacing is None:
        spacing = 2 * font.info.units_per_em / 1000
    model_cmap = {}
    for glyph in font.ordered_glyphs():
        for u in glyph.unicodes:
            model_cmap.setdefault(u, glyph.name)
    built_cmap = built.getBestCmap()
    glyph_set = built.getGlyphSet()
    model_set = ModelGlyphSet(font.glyphs)
    out = {}
    for u, name in model_cmap.items():
        if u not in built_cmap:
            out[u] = math.inf
            continue
        built_rec = DecomposingRecordingPen(glyph_set)
        glyph_set[built_cmap[u]].draw(built_rec)
        out[u] = outline_distance(
            _model_drawing(model_set, name, overlaps_removed), built_rec.replay, spacing
        )
    return out


def _model_drawing(model_set: Mapping, name: str, overlaps_removed: bool):
    rec = DecomposingRecordingPen(model_set, skipMissingComponents=True)
    model_set[name].draw(rec)
    if not overlaps_removed:
        return rec.replay
    contours = remove_overlaps(split_contours(rec.value), clockwise=False)

    def draw(pen) -> None:
        for ops in contours:
            for op, args in ops:
                getattr(pen, op)(*args)

    return draw
