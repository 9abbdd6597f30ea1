"""UFO 3 sources read into the model and written back (ufoLib2), losslessly for us and valid for others.

Every fontinfo attribute is kept (ours in FontInfo's fields, the rest in ``FontInfo.extra`` as plain plist
values), as are glyph order, kerning, groups, features, lib, images, data, every layer (name, colour, lib and
glyphs; the default one is edited, the others are kept as read), and per glyph: unicodes, advances, anchors,
guidelines, components, image reference, note, lib, the identifiers of contours, points, components, anchors
and guidelines, point names and each closed contour's starting point. What UFO cannot say (conic and
rational cubic segments, their parameters, g2 nodes, contour scheme settings) goes into the glyph lib under
``LIB_KEY`` while the .glif points hold the cubic equivalent. On reading, that lib data is used only if it
still draws exactly the points in the file (recognised at once by a fingerprint of the points written with
it, else by drawing it again); otherwise another editor changed the outline, the points win, and a warning
says so. Identifiers, point names and starting points are read from the file's points either way.

Saving is atomic: the whole UFO is written to a temporary sibling directory and swapped in by renames, so an
interrupted save leaves the previous UFO as it was.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import tempfile
from collections.abc import Mapping
from enum import IntEnum
from pathlib import Path
from typing import Any

import ufoLib2
import ufoLib2.errors
import ufoLib2.objects as ufo
from fontTools.misc.transform import Transform
from fontTools.ufoLib import fontInfoAttributesVersion3
from fontTools.ufoLib.errors import UFOLibError
from fontTools.ufoLib.glifLib import writeGlyphToString

from core.errors import GlyphsmithError, deliver_warnings, one_line
from core.model import (
    Anchor,
    Contour,
    Font,
    FontInfo,
    Glyph,
    Guideline,
    ImageRef,
    Layer,
    LayerInfo,
    Node,
    Segment,
)
from core.model.contour import NO_LABEL, NodeType, SegmentKind
from core.model.pens import (
    IMPLIED_NODE,
    SPLINE_KINDS,
    ModelPointPen,
    PenPoint,
    contour_points,
    draw_points,
    label_points,
)

LIB_KEY = "org.glyphsmith.contours"
# A fingerprint of the .glif points written beside LIB_KEY: when the file's points still have it, the lib data
# is known to draw them without re-deriving every conic and rational cubic (large fonts opened slowly).
POINTS_KEY = "org.glyphsmith.pointsDigest"
IMAGE_OPACITY_KEY = "org.glyphsmith.imageOpacity"
GLYPH_ORDER_KEY = "public.glyphOrder"

# fontinfo.plist attribute -> FontInfo field
INFO_FIELDS = {
    "familyName": "family_name",
    "styleName": "style_name",
    "versionMajor": "version_major",
    "versionMinor": "version_minor",
    "unitsPerEm": "units_per_em",
    "ascender": "ascender",
    "descender": "descender",
    "xHeight": "x_height",
    "capHeight": "cap_height",
}

# The top of a UFO 3 as ufoLib writes it, besides its glyphs folders ("glyphs", "glyphs.<layer>").
UFO_ENTRIES = frozenset(
    {
        "metainfo.plist",
        "fontinfo.plist",
        "groups.plist",
        "kerning.plist",
        "features.fea",
        "lib.plist",
        "layercontents.plist",
        "images",
        "data",
    }
)
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# Largest coordinate difference between the file's points and the lib data's drawing still called a match.
POINT_TOLERANCE = 1e-6

# What a failing UFO library call raises on bad input (lxml's XMLSyntaxError is a SyntaxError; plistlib's
# InvalidFileException is a ValueError).
READ_ERRORS = (UFOLibError, ufoLib2.errors.Error, OSError, ValueError, TypeError, KeyError, SyntaxError)


def read_font(path: str | os.PathLike, warnings: list[str] | None = None) -> Font:
    """Read a UFO (3, or 2 converted by ufoLib) into the model.

    Messages about outlines changed outside Glyphsmith are appended to ``warnings`` when given, else
    issued as GlyphsmithWarning. Raises GlyphsmithError naming the file for anything unreadable.
    """
    path = Path(path)
    if not path.exists():
        raise GlyphsmithError(f"{path}: no such file or directory")
    if not path.is_dir():
        raise GlyphsmithError(f"{path}: not a UFO (a UFO is a directory)")
    try:
        source = ufoLib2.Font.open(path, lazy=False, validate=True)
        messages: list[str] = []
        font = _font_from_ufo(source, messages)
    except READ_ERRORS as exc:
        raise GlyphsmithError(f"{path}: not a readable UFO: {one_line(exc)}") from exc
    deliver_warnings([f"{path}: {m}" for m in messages], warnings)
    return font


def write_font(font: Font, path: str | os.PathLike) -> None:
    """Write the font as a UFO 3 at ``path``, replacing what is there only once the new UFO is complete."""
    path = Path(path)
    try:
        source = _font_to_ufo(font)
    except (ValueError, TypeError, AttributeError) as exc:
        raise GlyphsmithError(f"{path}: cannot write this font: {one_line(exc)}") from exc
    if not path.parent.is_dir():
        raise GlyphsmithError(f"{path}: the folder {path.parent} does not exist")
    try:
        _save_atomically(source, path)
    except (OSError, UFOLibError) as exc:
        raise GlyphsmithError(f"{path}: cannot write: {one_line(exc)}") from exc


def glyph_to_glif(glyph: Glyph) -> str:
    """The .glif text that ``write_font`` writes for this glyph (conic arcs in the lib, cubics in the points).

    Copied into a UFO's glyphs folder, it opens here with its design data intact and elsewhere as cubics.
    """
    target = ufo.Glyph(glyph.name)
    try:
        _glyph_to_ufo(glyph, target)
    except (ValueError, TypeError, AttributeError) as exc:
        raise GlyphsmithError(f"glyph {glyph.name!r}: cannot write: {one_line(exc)}") from exc
    return writeGlyphToString(glyph.name, target, target.drawPoints)


def _save_atomically(source: ufoLib2.Font, path: Path) -> None:
    """Save into a temporary sibling, then rename the old UFO away, the new one in, and delete the old.

    Files in the old UFO that are not part of the format (``foreign_entries``) are copied into the new one
    first, so that saving over a UFO deletes nothing that someone else put in its folder.
    """
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".saving", dir=path.parent))
    try:
        new, old = tmp / path.name, tmp / "previous"
        source.save(new, formatVersion=3)
        for entry in foreign_entries(path) if path.is_dir() else []:
            (new / entry).parent.mkdir(exist_ok=True)
            if (path / entry).is_dir():
                shutil.copytree(path / entry, new / entry, symlinks=True)
            else:
                shutil.copy2(path / entry, new / entry, follow_symlinks=False)
        had_old = path.exists() or path.is_symlink()
        if had_old:
            os.rename(path, old)
        try:
            os.rename(new, path)
        except BaseException:
            if had_old:
                os.rename(old, path)
            raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def foreign_entries(ufo_path: Path) -> list[Path]:
    """What a UFO folder holds besides the UFO: entries at its top that the format does not name (a README,
    a version-control folder), and in images/ the folders and files that are not PNG images (which UFO
    readers skip). Paths relative to the UFO."""
    out = [
        Path(e.name)
        for e in os.scandir(ufo_path)
        if e.name not in UFO_ENTRIES and e.name != "glyphs" and not e.name.startswith("glyphs.")
    ]
    images = ufo_path / "images"
    if images.is_dir():
        out += [Path("images", e.name) for e in os.scandir(images) if e.is_dir() or not _is_png(Path(e.path))]
    return out


def _is_png(path: Path) -> bool:
    with open(path, "rb") as f:
        return f.read(len(PNG_SIGNATURE)) == PNG_SIGNATURE


# ---- reading ---------------------------------------------------------------------------------------


def _font_from_ufo(source: ufoLib2.Font, messages: list[str]) -> Font:
    lib = _plain(dict(source.lib))
    order = lib.pop(GLYPH_ORDER_KEY, None)
    default = source.layers.defaultLayer
    glyphs = _glyphs_from_ufo(default, messages)
    layers = [
        Layer(layer.name, layer.color, _plain(dict(layer.lib)), _glyphs_from_ufo(layer, messages))
        for layer in source.layers
        if layer is not default
    ]
    return Font(
        info=_info_from_ufo(source.info),
        glyphs=glyphs,
        glyph_order=list(order) if order is not None else list(glyphs),
        kerning={tuple(pair): value for pair, value in source.kerning.items()},
        groups={name: list(members) for name, members in source.groups.items()},
        features=source.features.text or "",
        lib=lib,
        images={name: bytes(source.images[name]) for name in source.images},
        data={name: bytes(source.data[name]) for name in source.data},
        default_layer=LayerInfo(default.name, default.color, _plain(dict(default.lib))),
        layers=layers,
        default_layer_index=list(source.layers).index(default),
    )


def _glyphs_from_ufo(layer: ufo.Layer, messages: list[str]) -> dict[str, Glyph]:
    """The layer's glyphs; messages about glyphs of a layer other than the default name the layer."""
    if layer.default:
        return {g.name: _glyph_from_ufo(g, messages) for g in layer}
    noted: list[str] = []
    glyphs = {g.name: _glyph_from_ufo(g, noted) for g in layer}
    messages += [f"layer {layer.name!r}, {m}" for m in noted]
    return glyphs


def _info_from_ufo(info: ufo.Info) -> FontInfo:
    model = FontInfo()
    model.defaulted = frozenset(f for a, f in INFO_FIELDS.items() if getattr(info, a, None) is None)
    for attr in sorted(fontInfoAttributesVersion3):
        value = getattr(info, attr, None)
        if value is None:
            continue
        if attr in INFO_FIELDS:
            setattr(model, INFO_FIELDS[attr], value)
        else:
            model.extra[attr] = _plain(value)
    return model


def _plain(value: Any) -> Any:
    """ufoLib2's info records (guidelines, name records, WOFF metadata) as the plain values of the plist."""
    if isinstance(value, IntEnum):
        return int(value)
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def _glyph_from_ufo(source: ufo.Glyph, messages: list[str]) -> Glyph:
    pen = ModelPointPen()
    source.drawPoints(pen)
    lib = _plain(dict(source.lib))
    contours = pen.contours
    stored = lib.pop(LIB_KEY, None)
    digest = lib.pop(POINTS_KEY, None)
    if stored is not None:
        contours = _stored_contours(source, stored, digest, pen, messages)
    opacity = lib.pop(IMAGE_OPACITY_KEY, 1.0)
    image = None
    if source.image.fileName is not None:
        image = ImageRef(
            source.image.fileName, tuple(source.image.transformation), opacity, source.image.color
        )
    return Glyph(
        name=source.name,
        unicodes=list(source.unicodes),
        width=source.width,
        contours=contours,
        components=pen.components,
        anchors=[Anchor(a.name or "", a.x, a.y, a.color, a.identifier) for a in source.anchors],
        guidelines=[_guideline_from_ufo(g) for g in source.guidelines],
        image=image,
        note=source.note,
        lib=lib,
        height=source.height,
    )


def _guideline_from_ufo(g: ufo.Guideline) -> Guideline:
    return Guideline(g.x, g.y, g.angle, g.name, g.color, g.identifier)


def _stored_contours(
    source: ufo.Glyph, stored: Any, digest: Any, from_points: ModelPointPen, messages: list[str]
) -> list[Contour]:
    """The contours from the lib data if they still draw the file's points; else the points, and a warning.

    The lib data says nothing of identifiers, point names and starting points: those come from the file's
    points (``from_points``, the file read by a ModelPointPen), which the lib contours draw one for one.
    """
    in_file = _glif_points(source)
    try:
        contours = [_contour_from_lib(c) for c in stored]
        if len(contours) == len(from_points.contours):
            for contour, read in zip(contours, from_points.contours, strict=True):
                contour.identifier, contour.leading_offcurves = read.identifier, read.leading_offcurves
        if digest is None or digest != _points_digest(in_file):
            drawn = [contour_points(c) for c in contours]
            if not _same_points(drawn, in_file):
                messages.append(
                    f"glyph {source.name!r}: outline was changed by another editor; using the points in the "
                    "file (its conic and rational cubic segments and shape parameters are dropped)"
                )
                return from_points.contours
        for contour, labels in zip(contours, from_points.labels, strict=True):
            if any(label != NO_LABEL for label in labels):
                label_points(contour, labels)
    except (ValueError, TypeError, KeyError, IndexError, AttributeError) as exc:
        messages.append(
            f"glyph {source.name!r}: unreadable {LIB_KEY} data ({one_line(exc)}); "
            "using the points in the file"
        )
        return from_points.contours
    return contours


def _glif_points(glyph: ufo.Glyph) -> list[list[PenPoint]]:
    return [[((p.x, p.y), p.segmentType, p.smooth) for p in c] for c in glyph.contours]


def _points_digest(points: list[list[PenPoint]]) -> str:
    """A fingerprint of a glyph's points, coordinates to 1e-4 units (well inside what a .glif keeps)."""
    text = repr([[(round(x, 4), round(y, 4), t, s) for (x, y), t, s in c] for c in points])
    return hashlib.sha1(text.encode()).hexdigest()


def _same_points(a: list[list[PenPoint]], b: list[list[PenPoint]]) -> bool:
    if len(a) != len(b) or any(len(ca) != len(cb) for ca, cb in zip(a, b, strict=True)):
        return False
    return all(
        ta == tb
        and sa == sb
        and math.isclose(pa[0], pb[0], abs_tol=POINT_TOLERANCE)
        and math.isclose(pa[1], pb[1], abs_tol=POINT_TOLERANCE)
        for ca, cb in zip(a, b, strict=True)
        for (pa, ta, sa), (pb, tb, sb) in zip(ca, cb, strict=True)
    )


def _contour_from_lib(data: Mapping[str, Any]) -> Contour:
    nodes = [Node(_number(x), _number(y), NodeType(t)) for x, y, t in data["nodes"]]
    segments = [
        Segment(
            SegmentKind(s["kind"]),
            [(_number(x), _number(y)) for x, y in s.get("handles", [])],
            _params(s.get("params", {})),
        )
        for s in data["segments"]
    ]
    return Contour(nodes, segments, bool(data["closed"]), _params(data.get("params", {})))


def _number(value: Any) -> float:
    """A coordinate as stored (int or float, so that it is written back the same)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"coordinate {value!r} is not a number")
    return value


def _params(data: Mapping[str, Any]) -> dict[str, Any]:
    """Shape parameters and scheme settings: names to numbers or strings (core.splines.parameters)."""
    for key, value in data.items():
        if not isinstance(key, str) or isinstance(value, bool) or not isinstance(value, int | float | str):
            raise ValueError(f"parameter {key!r}={value!r} is neither a number nor a string")
    return dict(data)


# ---- writing ---------------------------------------------------------------------------------------


def _font_to_ufo(font: Font) -> ufoLib2.Font:
    info = font.default_layer
    default = ufo.Layer(info.name, color=info.color, lib=info.lib, default=True)
    for glyph in font.ordered_glyphs():
        _glyph_to_ufo(glyph, default.newGlyph(glyph.name))
    layers = []
    for layer in font.layers:
        layers.append(ufo.Layer(layer.name, color=layer.color, lib=layer.lib))
        for glyph in layer.glyphs.values():
            _glyph_to_ufo(glyph, layers[-1].newGlyph(glyph.name))
    layers.insert(font.default_layer_index, default)
    target = ufoLib2.Font(layers=ufo.LayerSet.from_iterable(layers))
    _info_to_ufo(font.info, target.info)
    target.lib.update(font.lib)
    target.glyphOrder = list(font.glyph_order)
    target.kerning.update(font.kerning)
    target.groups.update({name: list(members) for name, members in font.groups.items()})
    target.features.text = font.features
    for name, blob in font.images.items():
        target.images[name] = blob
    for name, blob in font.data.items():
        target.data[name] = blob
    return target


def _info_to_ufo(info: FontInfo, target: ufo.Info) -> None:
    for attr, value in info.extra.items():
        setattr(target, attr, value)
    unset = FontInfo()
    for attr, field_name in INFO_FIELDS.items():
        value = getattr(info, field_name)
        if field_name not in info.defaulted or value != getattr(unset, field_name):
            setattr(target, attr, value)


def _glyph_to_ufo(glyph: Glyph, target: ufo.Glyph) -> None:
    target.unicodes = list(glyph.unicodes)
    target.width = glyph.width
    target.height = glyph.height
    draw_points(glyph, target.getPointPen())
    for a in glyph.anchors:
        target.appendAnchor(ufo.Anchor(a.x, a.y, a.name or None, a.color, a.identifier))
    for g in glyph.guidelines:
        target.appendGuideline(ufo.Guideline(g.x, g.y, g.angle, g.name, g.color, g.identifier))
    _drop_repeated_identifiers(target)
    if glyph.image is not None:
        target.image = ufo.Image(glyph.image.file_name, Transform(*glyph.image.transform), glyph.image.color)
    target.note = glyph.note
    target.lib.update(glyph.lib)
    if glyph.image is not None and glyph.image.opacity != 1.0:
        target.lib[IMAGE_OPACITY_KEY] = glyph.image.opacity
    if any(_needs_lib(c) for c in glyph.contours):
        target.lib[LIB_KEY] = [_contour_to_lib(c) for c in glyph.contours]
        target.lib[POINTS_KEY] = _points_digest(_glif_points(target))


def _drop_repeated_identifiers(glyph: ufo.Glyph) -> None:
    """Keep each identifier on its first owner only: a .glif may use one just once, and edits that copy a
    node (breaking a contour makes its node both ends) would otherwise make the glyph unwritable."""
    seen: set[str] = set()
    owners = [*glyph.contours, *(p for c in glyph.contours for p in c), *glyph.components]
    for owner in [*owners, *glyph.anchors, *glyph.guidelines]:
        if owner.identifier is None:
            continue
        if owner.identifier in seen:
            owner.identifier = None
        else:
            seen.add(owner.identifier)


def _needs_lib(contour: Contour) -> bool:
    """Whether the contour holds design data that its .glif points cannot express."""
    return (
        any(k != IMPLIED_NODE for k in contour.params)
        or any(n.type == NodeType.G2 for n in contour.nodes)
        or any(s.kind in SPLINE_KINDS or s.params for s in contour.segments)
    )


def _contour_to_lib(contour: Contour) -> dict[str, Any]:
    return {
        "closed": contour.closed,
        "params": dict(contour.params),
        "nodes": [[n.x, n.y, n.type.value] for n in contour.nodes],
        "segments": [
            {"kind": s.kind.value, "handles": [list(h) for h in s.handles], "params": dict(s.params)}
            for s in contour.segments
        ],
    }
