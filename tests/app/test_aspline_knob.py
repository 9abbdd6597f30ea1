"""The A-spline knob on the canvas: one per A-spline segment, a drag sets the family's free parameter
through core.aspline.handles (held inside the admissible range) and is one undo step."""

from __future__ import annotations

import numpy as np

from app.canvas.shape_handles import ASPLINE_KNOB
from core.aspline import families
from core.aspline.curve import curve_of
from core.aspline.segment import piece_of


def test_dragging_an_aspline_knob_sets_its_parameter_within_range(glyph_window_factory, ui, lens_font):
    window = glyph_window_factory("o", lens_font)
    canvas = window.canvas
    contour = canvas.glyph.contours[0]
    knobs = [k for k in canvas.shape_handles() if k.param == ASPLINE_KNOB]
    assert [k.segment for k in knobs] == [0, 1]
    before = dict(contour.segments[0].params)
    knob = knobs[0]
    ui.drag(canvas, (knob.x, knob.y), (knob.x, knob.y + 400))  # far beyond the rectangle
    seg = contour.segments[0]
    assert seg.params["b11"] != before["b11"]
    piece = piece_of(contour.nodes[0].pos, contour.nodes[1].pos, seg)
    assert seg.params["b11"] < families.interval(piece.family, piece.edge, seg.params["eps"])[1]
    uv = piece.cell.to_uv(curve_of(piece).point(np.linspace(0, 1, 200)))
    assert uv.min() > -1e-9 and uv.max() < 1 + 1e-9
    assert window.doc.undo_stack.count() == 1
    ui.undo(window)
    assert canvas.glyph.contours[0].segments[0].params == before
