"""Stage 5, alternative fitter: a boundary as a regular algebraic spline (Bajaj-Xu III §2 (c), L79-81;
core.aspline.fit), chosen with ``CaptureOptions.fitter`` = "aspline-g1" or "aspline-g2".

The boundary is prepared as for the default fitter (corners moved to where their straight arms meet, the
pixel staircase smoothed between corners, both from core.capture) and then fitted within ``epsilon`` =
ASPLINE_BAND times the fitting tolerance of that chain: G1 pieces on rectangles (Thms 5.1/5.2) or G2
pieces on parallelograms (Thms 4.3/4.4), interpolating the simplified chain with a bound by construction.
"""

from __future__ import annotations

import numpy as np

from core.aspline.fit import fit_chain
from core.capture.arclength import cumulative_length
from core.capture.fit import FitSettings, Piece, corner_meet, place_corner
from core.capture.smooth import smooth_boundary
from core.model import NodeType

# The chain-to-spline bound in units of the fitting tolerance, half for simplifying the chain and half for
# the cells' half-width. Chosen on the trace bench (DejaVu Sans 150 ppem, 12 glyphs): from 1.5 to 3 the
# segments fall by a third while the distance to the true outline stays the same (the free parameters are
# fitted to the boundary, so the pieces sit well inside their cells); beyond 3 it grows.
ASPLINE_BAND = 3.0
ASPLINE_SIMPLIFY_SHARE = 0.5


def fit_boundary_aspline(
    points: np.ndarray, corners: np.ndarray, settings: FitSettings, continuity: int
) -> list[Piece]:
    """Pieces ("aspline" or "line") of one closed boundary, given its corner indices."""
    raw = np.asarray(points, float)
    chain = smooth_boundary(raw, corners, settings.smooth_passes)
    s, total = cumulative_length(raw)
    for i in corners:
        chain[int(i)] = place_corner(raw, corner_meet(raw, s, total, int(i), settings), settings)
    result = fit_chain(
        chain,
        ASPLINE_BAND * settings.tolerance,
        corners=corners,
        continuity=continuity,
        simplify_share=ASPLINE_SIMPLIFY_SHARE,
    )
    contour = result.contour
    return [
        Piece(
            seg.kind.value,
            np.array(node.pos),
            [np.array(h) for h in seg.handles],
            dict(seg.params),
            node.type is not NodeType.CORNER,
        )
        for node, seg in zip(contour.nodes, contour.segments, strict=True)
    ]
