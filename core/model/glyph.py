"""Glyphs: contours, components, anchors, guidelines and a background image reference.

Components, anchors and guidelines carry the UFO identifier they were read with (None when they had none),
so that data other tools key by identifier (``public.objectLibs`` in the glyph lib) stays attached.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from core.model.contour import Contour

Transform = tuple[float, float, float, float, float, float]
IDENTITY: Transform = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


@dataclass(slots=True)
class Component:
    base: str
    transform: Transform = IDENTITY
    identifier: str | None = None

    def copy(self) -> Component:
        return Component(self.base, self.transform, self.identifier)


@dataclass(slots=True)
class Anchor:
    name: str
    x: float
    y: float
    color: str | None = None  # UFO colour string "r,g,b,a", or None
    identifier: str | None = None

    def copy(self) -> Anchor:
        return Anchor(self.name, self.x, self.y, self.color, self.identifier)


@dataclass(slots=True)
class Guideline:
    """A guideline as UFO states it: x alone is a vertical line, y alone a horizontal one, and all three
    a line through (x, y) at ``angle`` degrees; kept in that form so that it is written back the same."""

    x: float | None = None
    y: float | None = None
    angle: float | None = None
    name: str | None = None
    color: str | None = None  # UFO colour string "r,g,b,a", or None
    identifier: str | None = None

    def copy(self) -> Guideline:
        return Guideline(self.x, self.y, self.angle, self.name, self.color, self.identifier)


@dataclass(slots=True)
class ImageRef:
    """A background image: a file name in the font's images store, placed by an affine transform."""

    file_name: str
    transform: Transform = IDENTITY
    opacity: float = 1.0
    color: str | None = None  # UFO colour string "r,g,b,a" tinting the image, or None

    def copy(self) -> ImageRef:
        return ImageRef(self.file_name, self.transform, self.opacity, self.color)


@dataclass(slots=True)
class Glyph:
    name: str
    unicodes: list[int] = field(default_factory=list)
    width: float = 0.0
    contours: list[Contour] = field(default_factory=list)
    components: list[Component] = field(default_factory=list)
    anchors: list[Anchor] = field(default_factory=list)
    guidelines: list[Guideline] = field(default_factory=list)
    image: ImageRef | None = None
    note: str | None = None
    lib: dict[str, Any] = field(default_factory=dict)
    height: float = 0.0  # vertical advance (UFO glyph height); 0 when the font has no vertical metrics

    def copy(self) -> Glyph:
        """A deep copy of the design data (undo snapshots use this)."""
        import copy as _copy

        return Glyph(
            self.name,
            list(self.unicodes),
            self.width,
            [c.copy() for c in self.contours],
            [c.copy() for c in self.components],
            [a.copy() for a in self.anchors],
            [g.copy() for g in self.guidelines],
            self.image.copy() if self.image else None,
            self.note,
            _copy.deepcopy(self.lib),
            self.height,
        )
