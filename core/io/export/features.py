"""OpenType layout: the font's features.fea plus a kern feature written from its kerning and groups.

The kern feature is generated as feature-file text and compiled with the font's own features by feaLib, so
GPOS comes from one compiler. Pair order follows the UFO kerning specification: glyph-glyph pairs and
glyph-group exceptions (``enum pos``) come before group-group pairs, so exceptions win.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Collection, Mapping

from fontTools.feaLib.builder import addOpenTypeFeaturesFromString
from fontTools.feaLib.error import FeatureLibError

from core.errors import GlyphsmithError

_KERN_FEATURE = re.compile(r"\bfeature\s+kern\b")


def _class_name(group: str, index: int) -> str:
    tail = re.sub(r"[^A-Za-z0-9_.]", "_", group.removeprefix("public."))[:40]
    return f"@k{index}_{tail}"


def kern_feature(
    kerning: Mapping[tuple[str, str], float],
    groups: Mapping[str, list[str]],
    glyph_names: Collection[str],
    warn: Callable[[str], None],
) -> str:
    """Feature-file text for the kerning ("" when there is none); pairs naming unknown glyphs are dropped."""
    names = set(glyph_names)
    classes: dict[str, str] = {}
    definitions: list[str] = []

    def side(name: str) -> str | None:
        if name in names:
            return "\\" + name
        if name not in groups:
            return None
        if name not in classes:
            members = [g for g in groups[name] if g in names]
            if not members:
                return None
            classes[name] = _class_name(name, len(classes))
            definitions.append(f"{classes[name]} = [{' '.join(chr(92) + g for g in members)}];")
        return classes[name]

    ranked: list[tuple[int, str]] = []
    dropped = []
    for (first, second), value in kerning.items():
        left, right = side(first), side(second)
        if left is None or right is None:
            dropped.append(f"{first}/{second}")
            continue
        n_groups = left.startswith("@") + right.startswith("@")
        enum = "enum " if n_groups == 1 else ""
        ranked.append((n_groups, f"    {enum}pos {left} {right} {round(value)};"))
    if dropped:
        shown = ", ".join(dropped[:5]) + (" ..." if len(dropped) > 5 else "")
        warn(f"kerning: {len(dropped)} pairs name missing glyphs or empty groups, dropped: {shown}")
    if not ranked:
        return ""
    ranked.sort(key=lambda item: item[0] == 2)
    body = "\n".join(rule for _, rule in ranked)
    return "\n".join(definitions) + f"\nfeature kern {{\n{body}\n}} kern;\n"


def compile_features(
    tt_font,
    features: str,
    kerning: Mapping[tuple[str, str], float],
    groups: Mapping[str, list[str]],
    warn: Callable[[str], None],
    include_dir: str | os.PathLike | None = None,
) -> None:
    """Add GSUB/GPOS/GDEF compiled from the features text and the kerning to ``tt_font`` (feaLib).

    Relative ``include()`` paths resolve against ``include_dir``: for a UFO, the folder that holds it (the
    UFO specification's rule, which ufo2ft follows too), so a build does not depend on the working directory.
    """
    text = features or ""
    if kerning:
        if _KERN_FEATURE.search(text):
            warn("kerning: features.fea has its own kern feature; the kerning pairs were not added")
        else:
            text = text + "\n" + kern_feature(kerning, groups, tt_font.getGlyphOrder(), warn)
    if not text.strip():
        return
    try:
        name = os.path.join(include_dir, "features.fea") if include_dir is not None else None
        addOpenTypeFeaturesFromString(tt_font, text, filename=name)
    except FeatureLibError as exc:
        raise GlyphsmithError(f"features: {exc}") from exc
