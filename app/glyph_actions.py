"""The edits a glyph window offers from its menus, shortcuts and context menu, on the canvas selection.

Each is one undo step; an edit the geometry does not allow (an A-spline on end tangents no family
fits) is refused with a status-bar message and changes nothing. "Selected segments" are those whose
two end nodes are selected (as in Glyphs and RoboFont), or the segment under the mouse for a context
menu.
"""

from __future__ import annotations

from app import editing
from app.canvas.canvas import GlyphCanvas
from core.aspline.cell import DegenerateEdge
from core.model import NodeType, SegmentKind

SEGMENT_LABELS = {
    SegmentKind.LINE: "Line",
    SegmentKind.CUBIC: "Cubic Bézier",
    SegmentKind.QUADRATIC: "Quadratic Bézier",
    SegmentKind.CONIC: "Conic Arc",
    SegmentKind.RATIONAL_CUBIC: "Rational Cubic",
    SegmentKind.ASPLINE: "A-spline",
}
NODE_LABELS = {NodeType.CORNER: "Corner", NodeType.SMOOTH: "Smooth", NodeType.G2: "G2 (Curvature)"}


def selected_segments(canvas: GlyphCanvas) -> list[tuple[int, int]]:
    nodes = canvas.selection.nodes
    out = []
    for ci, contour in enumerate(canvas.glyph.contours):
        n = len(contour.nodes)
        out += [
            (ci, si)
            for si in range(len(contour.segments))
            if (ci, si) in nodes and (ci, (si + 1) % n) in nodes
        ]
    return out


def set_node_type(canvas: GlyphCanvas, node_type: NodeType) -> None:
    with canvas.edit(f"Set Node Type {NODE_LABELS[node_type]}"):
        for ci, ni in canvas.selection.nodes:
            contour = canvas.glyph.contours[ci]
            was_corner = contour.nodes[ni].type == NodeType.CORNER
            contour.nodes[ni].type = node_type
            if was_corner and node_type != NodeType.CORNER:
                editing.make_smooth(contour, ni)


def set_segment_kind(
    canvas: GlyphCanvas, kind: SegmentKind, segments: list[tuple[int, int]] | None = None
) -> None:
    segments = selected_segments(canvas) if segments is None else segments
    curves = {key: canvas.scene.curve(*key) for key in segments}
    try:
        with canvas.edit(f"Make {SEGMENT_LABELS[kind]}"):
            for (ci, si), curve in curves.items():
                editing.convert_segment(canvas.glyph.contours[ci], si, kind, curve)
    except DegenerateEdge as error:  # canvas.edit has put the glyph back
        canvas.statusMessage.emit(f"cannot make {SEGMENT_LABELS[kind]}: {error}")
        return
    canvas.selection.handles.clear()


def delete_selection(canvas: GlyphCanvas) -> None:
    """Delete the selected nodes; the segments around each deleted node merge into one."""
    if not canvas.selection.nodes:
        return
    with canvas.edit("Delete Nodes"):
        editing.delete_nodes(canvas.glyph, canvas.selection.nodes_by_contour())
    canvas.selection.clear()
    canvas.selectionChanged.emit()


def insert_node(canvas: GlyphCanvas, ci: int, si: int, t: float) -> None:
    curve = canvas.scene.curve(ci, si)
    with canvas.edit("Insert Node"):
        ni = editing.insert_node(canvas.glyph.contours[ci], si, t, curve)
    canvas.selection.clear()
    canvas.selection.nodes.add((ci, ni))
    canvas.selectionChanged.emit()


def break_at_selection(canvas: GlyphCanvas) -> None:
    """Open (or cut) the contour at the one selected node."""
    if len(canvas.selection.nodes) != 1:
        return
    ci, ni = next(iter(canvas.selection.nodes))
    with canvas.edit("Break Contour"):
        editing.break_contour(canvas.glyph, ci, ni)
    canvas.selection.clear()
    canvas.selectionChanged.emit()


def join_selection(canvas: GlyphCanvas) -> None:
    """Join the two selected end nodes of open contours (close one contour, or make two into one)."""
    ends = sorted(canvas.selection.nodes)
    if len(ends) != 2:
        return
    contours = canvas.glyph.contours
    for ci, ni in ends:
        if contours[ci].closed or ni not in (0, len(contours[ci].nodes) - 1):
            return
    with canvas.edit("Join Contours"):
        editing.join_contours(canvas.glyph, ends[0], ends[1])
    canvas.selection.clear()
    canvas.selectionChanged.emit()


def reverse_contours(canvas: GlyphCanvas) -> None:
    """Reverse the contours that have a selected node, or all of them when nothing is selected."""
    chosen = {ci for ci, _ni in canvas.selection.nodes} or set(range(len(canvas.glyph.contours)))
    with canvas.edit("Reverse Contour Direction"):
        for ci in chosen:
            canvas.glyph.contours[ci] = canvas.glyph.contours[ci].reversed()
    canvas.selection.clear()
    canvas.selectionChanged.emit()


def select_all(canvas: GlyphCanvas) -> None:
    for ci, contour in enumerate(canvas.glyph.contours):
        canvas.selection.nodes |= {(ci, ni) for ni in range(len(contour.nodes))}
    canvas.selectionChanged.emit()
    canvas.update()
