"""Fonts: info, glyphs in glyph order, kerning, groups, features, lib and layers, all kept on a round trip."""

from __future__ import annotations

import copy as _copy
from dataclasses import dataclass, field
from typing import Any

from core.model.glyph import Glyph


@dataclass(slots=True)
class FontInfo:
    """The font-wide names and vertical metrics; every other fontinfo.plist attribute stays in ``extra``.

    ``defaulted`` names the fields the source did not set (they hold the defaults here); a UFO gets them
    written only once they differ from the default, so that saving adds no values nobody chose.
    """

    family_name: str = "Untitled"
    style_name: str = "Regular"
    version_major: int = 1
    version_minor: int = 0
    units_per_em: int = 1000
    ascender: float = 800.0
    descender: float = -200.0
    x_height: float = 500.0
    cap_height: float = 700.0
    extra: dict[str, Any] = field(default_factory=dict)
    defaulted: frozenset[str] = frozenset()


@dataclass(slots=True)
class LayerInfo:
    """A UFO layer's name (layercontents.plist) and its layerinfo.plist: colour and lib."""

    name: str = "public.default"
    color: str | None = None  # UFO colour string "r,g,b,a", or None
    lib: dict[str, Any] = field(default_factory=dict)


@dataclass(slots=True)
class Layer(LayerInfo):
    """A layer other than the default (a background, a sketch, another editor's master) with its glyphs.

    Glyphsmith edits and exports only the default layer (``Font.glyphs``); these are kept as read and
    written back, so that opening and saving a font loses none of them.
    """

    glyphs: dict[str, Glyph] = field(default_factory=dict)

    def copy(self) -> Layer:
        glyphs = {name: glyph.copy() for name, glyph in self.glyphs.items()}
        return Layer(self.name, self.color, _copy.deepcopy(self.lib), glyphs)


@dataclass(slots=True)
class Font:
    """A font: ``glyphs`` is the default layer (the one edited and exported), described by
    ``default_layer``; ``layers`` are the others, in their UFO order, with the default layer at
    ``default_layer_index`` among them all (0, first, as most editors write it)."""

    info: FontInfo = field(default_factory=FontInfo)
    glyphs: dict[str, Glyph] = field(default_factory=dict)
    glyph_order: list[str] = field(default_factory=list)
    kerning: dict[tuple[str, str], float] = field(default_factory=dict)
    groups: dict[str, list[str]] = field(default_factory=dict)
    features: str = ""
    lib: dict[str, Any] = field(default_factory=dict)
    images: dict[str, bytes] = field(default_factory=dict)
    data: dict[str, bytes] = field(default_factory=dict)
    default_layer: LayerInfo = field(default_factory=LayerInfo)
    layers: list[Layer] = field(default_factory=list)
    default_layer_index: int = 0

    def ordered_glyphs(self) -> list[Glyph]:
        """Glyphs in glyph order (each once), then any not listed there in insertion order."""
        seen = dict.fromkeys(n for n in self.glyph_order if n in self.glyphs)
        rest = [n for n in self.glyphs if n not in seen]
        return [self.glyphs[n] for n in [*seen, *rest]]

    def add_glyph(self, glyph: Glyph) -> None:
        if glyph.name in self.glyphs:
            raise ValueError(f"glyph {glyph.name!r} already exists")
        self.glyphs[glyph.name] = glyph
        self.glyph_order.append(glyph.name)

    def copy(self) -> Font:
        return Font(
            _copy.deepcopy(self.info),
            {n: g.copy() for n, g in self.glyphs.items()},
            list(self.glyph_order),
            dict(self.kerning),
            {k: list(v) for k, v in self.groups.items()},
            self.features,
            _copy.deepcopy(self.lib),
            dict(self.images),
            dict(self.data),
            _copy.deepcopy(self.default_layer),
            [layer.copy() for layer in self.layers],
            self.default_layer_index,
        )
