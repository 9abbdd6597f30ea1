"""The glyph model: plain data for what the designer means; all geometry is derived elsewhere."""

from core.model.contour import Contour, Node, NodeType, Segment, SegmentKind
from core.model.font import Font, FontInfo, Layer, LayerInfo
from core.model.glyph import Anchor, Component, Glyph, Guideline, ImageRef

__all__ = [
    "Anchor",
    "Component",
    "Contour",
    "Font",
    "FontInfo",
    "Glyph",
    "Guideline",
    "ImageRef",
    "Layer",
    "LayerInfo",
    "Node",
    "NodeType",
    "Segment",
    "SegmentKind",
]
