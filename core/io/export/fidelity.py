"""How far a built font's outlines lie from the model's: symmetric Hausdorff distance per code point.

Both outlines are sampled densely (every ``spacing`` font units along each segment); the distance from each
sample of one outline to the other outline is measured to its polyline (nearest vertex, refined on the two
polyline edges at that vertex), and the largest such distance both ways is the glyph's deviation. Glyphs are
paired by code point, as a user sees them, not by name or order. The model side is drawn with overlaps
removed (pathops, in floating point) when the build removed them, since then the filled area's boundary is
the outline both should share.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont
from scipy.spatial import cKDTree

from core.io.export.outlines import ModelGlyphSet, remove_overlaps, split_contours
from core.io.export.segments import SegmentPen, polyline
from core.model import Font


def sample_polylines(draw, spacing: float) -> list[np.ndarray]:
    """Each segment drawn by ``draw(pen)`` as a polyline with vertices about ``spacing`` apart."""
    pen = SegmentPen()
    draw(pen)
    return [polyline(ctrl, spacing) for ctrl in pen.segments]


def _directed(samples: np.ndarray, polylines: list[np.ndarray]) -> float:
    """Largest distance from a sample to the polylines (exact on the two edges at the nearest vertex)."""
    vertices = np.concatenate(polylines)
    ends = np.cumsum([len(p) for p in polylines])
    starts = ends - np.array([len(p) for p in polylines])
    owner = np.repeat(np.arange(len(polylines)), [len(p) for p in polylines])
    _, idx = cKDTree(vertices).query(samples)
    best = np.linalg.norm(samples - vertices[idx], axis=1)
    for step in (-1, 1):
        other = idx + step
        valid = (other >= starts[owner[idx]]) & (other < ends[owner[idx]])
        a, b = vertices[idx[valid]], vertices[other[valid]]
        p = samples[valid]
        ab = b - a
        t = np.clip(
            np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1
        )
        d = np.linalg.norm(p - (a + t[:, None] * ab), axis=1)
        best[valid] = np.minimum(best[valid], d)
    return float(best.max())


def outline_distance(draw_a, draw_b, spacing: float = 0.5) -> float:
    """Symmetric Hausdorff distance between two outlines given as ``draw(pen)`` callables (font units).

    Two empty outlines are 0 apart; an empty and a non-empty one are infinitely far.
    """
    a, b = sample_polylines(draw_a, spacing), sample_polylines(draw_b, spacing)
    if not a or not b:
        return 0.0 if not a and not b else math.inf
    return max(_directed(np.concatenate(a), b), _directed(np.concatenate(b), a))


def font_deviation(font: Font, built: TTFont, *, overlaps_removed: bool = True, spacing: float = 0.5) -> dict:
    """Code point -> distance between the model glyph and the built font's glyph for it (font units)."""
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
    rec = DecomposingRecordingPen(model_set)
    model_set[name].draw(rec)
    if not overlaps_removed:
        return rec.replay
    contours = remove_overlaps(split_contours(rec.value), clockwise=False)

    def draw(pen) -> None:
        for ops in contours:
            for op, args in ops:
                getattr(pen, op)(*args)

    return draw
