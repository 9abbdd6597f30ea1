"""Every edit is a QUndoCommand on the document's QUndoStack.

Glyph edits store snapshots of the glyph before and after (the model is plain data, cheap to copy), so
one command covers any tool: a drag mutates the glyph live and pushes one GlyphEdit when the mouse is
released. Font-level edits (add, delete, rename glyphs, font info) have their own commands.
"""

from __future__ import annotations

import copy
from dataclasses import fields

from PyQt6.QtGui import QUndoCommand

from app.document import FontDocument
from core.model import FontInfo, Glyph, Layer

GLYPH_FIELDS = [f.name for f in fields(Glyph)]
# Font lib keys (UFO 3 public keys) whose values name glyphs: lists of names, and maps keyed by name.
GLYPH_NAME_LISTS = ("public.skipExportGlyphs",)
GLYPH_NAME_MAPS = ("public.postscriptNames", "public.openTypeCategories")


def assign_glyph(target: Glyph, state: Glyph) -> None:
    """Make ``target`` equal to ``state`` in place, so that views holding ``target`` stay valid."""
    fresh = state.copy()
    for name in GLYPH_FIELDS:
        setattr(target, name, getattr(fresh, name))


class GlyphEdit(QUndoCommand):
    """A change to one glyph, from snapshot ``before`` to its state when the command is made (the edit
    is already done then, so the first redo only announces it)."""

    def __init__(self, doc: FontDocument, glyph: Glyph, before: Glyph, text: str) -> None:
        super().__init__(text)
        self.doc = doc
        self.glyph = glyph
        self.before = before
        self.after = glyph.copy()
        self.done = True

    def _apply(self, state: Glyph) -> None:
        assign_glyph(self.glyph, state)
        self.doc.glyphChanged.emit(self.glyph.name)

    def redo(self) -> None:
        if self.done:
            self.done = False
            self.doc.glyphChanged.emit(self.glyph.name)
            return
        self._apply(self.after)

    def undo(self) -> None:
        self._apply(self.before)


class AddGlyphs(QUndoCommand):
    """Add new glyphs at the end of the glyph order."""

    def __init__(self, doc: FontDocument, glyphs: list[Glyph], text: str = "Add Glyphs") -> None:
        super().__init__(text)
        self.doc = doc
        self.glyphs = glyphs
        for glyph in glyphs:
            if glyph.name in doc.font.glyphs:
                raise ValueError(f"glyph {glyph.name!r} already exists")

    def redo(self) -> None:
        for glyph in self.glyphs:
            self.doc.font.add_glyph(glyph)
        self.doc.glyphListChanged.emit()

    def undo(self) -> None:
        for glyph in self.glyphs:
            del self.doc.font.glyphs[glyph.name]
            self.doc.font.glyph_order.remove(glyph.name)
        self.doc.glyphListChanged.emit()


class DeleteGlyphs(QUndoCommand):
    """Remove glyphs; undo puts them back at their places in the glyph order."""

    def __init__(self, doc: FontDocument, names: list[str]) -> None:
        super().__init__(f"Delete {len(names)} Glyph{'s' if len(names) != 1 else ''}")
        self.doc = doc
        font = doc.font
        self.removed = [
            (name, font.glyphs[name], font.glyph_order.index(name) if name in font.glyph_order else None)
            for name in names
        ]

    def redo(self) -> None:
        font = self.doc.font
        for name, _glyph, _index in self.removed:
            del font.glyphs[name]
            if name in font.glyph_order:
                font.glyph_order.remove(name)
        self.doc.glyphListChanged.emit()

    def undo(self) -> None:
        font = self.doc.font
        for name, glyph, index in sorted(self.removed, key=lambda r: -1 if r[2] is None else r[2]):
            font.glyphs[name] = glyph
            if index is not None:
                font.glyph_order.insert(index, name)
        self.doc.glyphListChanged.emit()


def rename_glyph(doc: FontDocument, old: str, new: str, layers: list[Layer] | None = None) -> list[Layer]:
    """Rename a glyph everywhere the font refers to it: glyph order, components, kerning, groups, the font
    lib's public lists and maps of glyph names (skipExportGlyphs, postscriptNames, openTypeCategories), and
    its namesakes in ``layers`` (by default the other layers that have it and not the new name); return
    those."""
    font = doc.font
    font.glyphs = _renamed(font.glyphs, old, new)
    if layers is None:
        layers = [layer for layer in font.layers if old in layer.glyphs and new not in layer.glyphs]
    for layer in layers:
        layer.glyphs = _renamed(layer.glyphs, old, new)
    font.glyph_order = [new if n == old else n for n in font.glyph_order]
    for glyph in [*font.glyphs.values(), *(g for layer in font.layers for g in layer.glyphs.values())]:
        for component in glyph.components:
            if component.base == old:
                component.base = new
    font.kerning = {(new if a == old else a, new if b == old else b): v for (a, b), v in font.kerning.items()}
    font.groups = {k: [new if n == old else n for n in v] for k, v in font.groups.items()}
    for key, names in list(font.lib.items()):
        if key in GLYPH_NAME_LISTS and isinstance(names, list):
            font.lib[key] = [new if n == old else n for n in names]
        elif key in GLYPH_NAME_MAPS and isinstance(names, dict):
            font.lib[key] = {(new if n == old else n): v for n, v in names.items()}
    doc.glyphListChanged.emit()
    return layers


def _renamed(glyphs: dict[str, Glyph], old: str, new: str) -> dict[str, Glyph]:
    """The glyphs with ``old`` renamed to ``new``, in the same order."""
    out = {(new if name == old else name): glyph for name, glyph in glyphs.items()}
    out[new].name = new
    return out


class RenameGlyph(QUndoCommand):
    def __init__(self, doc: FontDocument, old: str, new: str) -> None:
        super().__init__(f"Rename {old} to {new}")
        if new in doc.font.glyphs:
            raise ValueError(f"glyph {new!r} already exists")
        self.doc, self.old, self.new = doc, old, new
        self.layers: list[Layer] | None = None  # the other layers renamed in, found on the first redo

    def redo(self) -> None:
        self.layers = rename_glyph(self.doc, self.old, self.new, self.layers)

    def undo(self) -> None:
        rename_glyph(self.doc, self.new, self.old, self.layers)


class SetUnicodes(QUndoCommand):
    def __init__(self, doc: FontDocument, name: str, unicodes: list[int]) -> None:
        super().__init__(f"Set Unicode of {name}")
        self.doc, self.name = doc, name
        self.before, self.after = list(doc.font.glyphs[name].unicodes), list(unicodes)

    def _apply(self, codes: list[int]) -> None:
        self.doc.font.glyphs[self.name].unicodes = list(codes)
        self.doc.glyphChanged.emit(self.name)

    def redo(self) -> None:
        self._apply(self.after)

    def undo(self) -> None:
        self._apply(self.before)


class EditFontInfo(QUndoCommand):
    """Replace the font info (names, version, vertical metrics)."""

    def __init__(self, doc: FontDocument, info: FontInfo) -> None:
        super().__init__("Edit Font Info")
        self.doc = doc
        self.before, self.after = copy.deepcopy(doc.font.info), copy.deepcopy(info)

    def _apply(self, info: FontInfo) -> None:
        self.doc.font.info = copy.deepcopy(info)
        self.doc.infoChanged.emit()

    def redo(self) -> None:
        self._apply(self.after)

    def undo(self) -> None:
        self._apply(self.before)
