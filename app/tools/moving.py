"""Moving selected nodes and handles: a node carries its attached handles, a lone handle at a smooth
node turns the opposite handle with it, and the curve handle of a smooth node next to a line stays on the
line's extension (turned when the line moves, slid along it when dragged). Positions are set from where
the drag started, so rounding (snapping) never accumulates. ``move_by`` reports what the scene must
refit: the nodes that moved and the end nodes of segments whose handles moved (SplineContour.update reads
hand-set handles afresh)."""

from __future__ import annotations

from app.canvas.selection import Selection
from app.editing import align_to_line, attached_handles, keep_smooth, line_tangent, opposite_handle
from core.model import Glyph


class PointMover:
    def __init__(self, glyph: Glyph, selection: Selection) -> None:
        self.glyph = glyph
        handles = set(selection.handles)
        for ci, ni in selection.nodes:
            handles |= {(ci, si, hi) for si, hi in attached_handles(glyph.contours[ci], ni)}
        self.nodes = {(ci, ni): glyph.contours[ci].nodes[ni].pos for ci, ni in selection.nodes}
        self.handles = {(ci, si, hi): glyph.contours[ci].segments[si].handles[hi] for ci, si, hi in handles}
        self.lone_handle = (
            next(iter(selection.handles)) if not selection.nodes and len(handles) == 1 else None
        )
        self.changed: dict[int, set[int]] = {}
        for ci, ni in self.nodes:
            self.changed.setdefault(ci, set()).add(ni)
        for ci, si, hi in self.handles:
            self._segment_changed(ci, si)
            if self.lone_handle == (ci, si, hi):
                found = opposite_handle(glyph.contours[ci], si, hi)
                if found is not None:
                    self._segment_changed(ci, found[1])
        self.tangents = self._line_tangents(selection)

    def _line_tangents(self, selection: Selection) -> list[tuple[int, int, bool]]:
        """(contour, node, dragged) for each smooth node next to a line whose line or handle moves; dragged
        when its handle is the lone handle being dragged (slid onto the line rather than turned)."""
        out = []
        for ci, nodes in self.changed.items():
            contour = self.glyph.contours[ci]
            for ni in range(len(contour.nodes)):
                found = line_tangent(contour, ni)
                if found is None:
                    continue
                (si, hi), far, _ = found
                if {ni, far} & nodes or (ci, si, hi) in self.handles:
                    out.append((ci, ni, self.lone_handle == (ci, si, hi)))
                    self._segment_changed(ci, si)
        return out

    def _segment_changed(self, ci: int, si: int) -> None:
        n = len(self.glyph.contours[ci].nodes)
        self.changed.setdefault(ci, set()).update({si, (si + 1) % n})

    def move_by(self, dx: float, dy: float) -> dict[int, set[int]]:
        """Put everything at its start position plus (dx, dy). Returns {contour: nodes to refit at}."""
        contours = self.glyph.contours
        for (ci, ni), (x, y) in self.nodes.items():
            node = contours[ci].nodes[ni]
            node.x, node.y = x + dx, y + dy
        for (ci, si, hi), (x, y) in self.handles.items():
            contours[ci].segments[si].handles[hi] = (x + dx, y + dy)
        if self.lone_handle is not None:
            ci, si, hi = self.lone_handle
            keep_smooth(contours[ci], si, hi)
        for ci, ni, dragged in self.tangents:
            align_to_line(contours[ci], ni, project=dragged)
        return self.changed
