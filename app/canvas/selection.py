"""What is selected in a glyph: nodes (contour, node) and handles (contour, segment, handle)."""

from __future__ import annotations

from dataclasses import dataclass, field

from core.model import Glyph


@dataclass
class Selection:
    nodes: set[tuple[int, int]] = field(default_factory=set)
    handles: set[tuple[int, int, int]] = field(default_factory=set)

    def clear(self) -> None:
        self.nodes.clear()
        self.handles.clear()

    def __bool__(self) -> bool:
        return bool(self.nodes or self.handles)

    def nodes_by_contour(self) -> dict[int, set[int]]:
        out: dict[int, set[int]] = {}
        for ci, ni in self.nodes:
            out.setdefault(ci, set()).add(ni)
        return out

    def prune(self, glyph: Glyph) -> None:
        """Forget what no longer exists (after undo or a structural edit)."""
        contours = glyph.contours
        self.nodes = {(c, n) for c, n in self.nodes if c < len(contours) and n < len(contours[c].nodes)}
        self.handles = {
            (c, s, h)
            for c, s, h in self.handles
            if c < len(contours)
            and s < len(contours[c].segments)
            and h < len(contours[c].segments[s].handles)
        }
