"""The names of every scheme setting and shape parameter, read and checked in one place.

``Contour.params`` (scheme settings of the contour's rational cubic runs; strings or numbers):

    continuity   "c1" (default): the local scheme, tangents estimated per node (core.splines.tangents)
                 "c2": the global scheme, tangents from the consistency equations Sarfraz (3.27)
    tangents     interior tangent method of the c1 scheme, default "distance" (see tangents.TANGENT_METHODS)
    ends         tangent at corner nodes and open ends, default "conic" (see tangents.END_CONDITIONS)
    knots        knot spacing of the c2 scheme: "chord" (default, h_i = chord length) or "uniform" (h_i = 1);
                 the c1 scheme uses the book's unit spacing
    tension, bias, kb_continuity   numbers for the cardinal and Kochanek-Bartels methods (default 0)

``Segment.params`` and ``Segment.handles`` by ``Segment.kind``:

    line             nothing
    cubic            handles [c1, c2]
    quadratic        handles [c]
    rational_cubic   v, w (default 3, 3; v = w = 3 is the ordinary cubic; larger pulls to the chord);
                     handles [] -> tangents from the contour's scheme; handles [V, W] -> tangents set by hand
    conic, by which keys are present (the first match wins):
      tangent_arc = 1               circular arc along the previous segment's end tangent (5.15)-(5.18)
      radius = r                    circular arc of radius |r|, turning left if r > 0 (5.19)
      centre_x, centre_y, rx, ry, angle   elliptic arc of that ellipse (5.20)-(5.24)
      centre_x, centre_y            circular arc about that centre
      weight, through_x, through_y [, u]  conic of that weight through a point (5.25)
      weight + handles [apex]       general conic by weight (the model's default form)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from core.model import Contour, Segment, SegmentKind
from core.splines.tangents import END_CONDITIONS, TANGENT_METHODS


@dataclass(frozen=True, slots=True)
class Settings:
    """A contour's scheme settings, validated."""

    continuity: str = "c1"
    tangents: str = "distance"
    ends: str = "conic"
    knots: str = "chord"
    numbers: dict[str, float] = field(default_factory=dict)


def _number(params: dict, key: str, default: float | None = None) -> float:
    if key not in params:
        if default is None:
            raise ValueError(f"segment parameter {key!r} is missing")
        return default
    try:
        value = float(params[key])
    except (TypeError, ValueError) as exc:
        raise ValueError(f"parameter {key}={params[key]!r} is not a number") from exc
    if not math.isfinite(value):
        raise ValueError(f"parameter {key}={value} is not finite")
    return value


def settings(contour: Contour) -> Settings:
    """Read ``contour.params``; unknown values are a ValueError naming the choices."""
    p = contour.params
    continuity = str(p.get("continuity", "c1"))
    tangents = str(p.get("tangents", "distance"))
    ends = str(p.get("ends", "conic"))
    knots = str(p.get("knots", "chord"))
    for name, value, choices in (
        ("continuity", continuity, ("c1", "c2")),
        ("tangents", tangents, TANGENT_METHODS),
        ("ends", ends, END_CONDITIONS),
        ("knots", knots, ("chord", "uniform")),
    ):
        if value not in choices:
            raise ValueError(f"contour {name}={value!r}; choose one of {', '.join(choices)}")
    numbers = {
        "tension": _number(p, "tension", 0.0),
        "bias": _number(p, "bias", 0.0),
        "continuity": _number(p, "kb_continuity", 0.0),
    }
    return Settings(continuity, tangents, ends, knots, numbers)


def is_auto(segment: Segment) -> bool:
    """A rational cubic whose tangents come from the contour's scheme."""
    return segment.kind == SegmentKind.RATIONAL_CUBIC and not segment.handles


def shape(segment: Segment) -> tuple[float, float]:
    """The rational cubic's (v, w); they must be positive (the segment's weights, digest §2.2)."""
    v = _number(segment.params, "v", 3.0)
    w = _number(segment.params, "w", 3.0)
    if not (v > 0 and w > 0):
        raise ValueError(f"rational cubic shape parameters must be positive, got v={v}, w={w}")
    return v, w


@dataclass(frozen=True, slots=True)
class ConicSpec:
    """Which conic construction a segment asks for, and its numbers."""

    form: str  # "tangent_arc" | "radius" | "ellipse" | "centre" | "through" | "general"
    values: dict[str, float]
    apex: np.ndarray | None = None


def conic_spec(segment: Segment) -> ConicSpec:
    p = segment.params
    if "tangent_arc" in p:
        return ConicSpec("tangent_arc", {})
    if "radius" in p:
        return ConicSpec("radius", {"radius": _number(p, "radius")})
    if "centre_x" in p and "rx" in p:
        keys = ("centre_x", "centre_y", "rx", "ry")
        values = {k: _number(p, k) for k in keys}
        values["angle"] = _number(p, "angle", 0.0)
        return ConicSpec("ellipse", values)
    if "centre_x" in p:
        return ConicSpec("centre", {k: _number(p, k) for k in ("centre_x", "centre_y")})
    if "through_x" in p:
        values = {k: _number(p, k) for k in ("weight", "through_x", "through_y")}
        if "u" in p:
            values["u"] = _number(p, "u")
        return ConicSpec("through", values)
    if len(segment.handles) != 1:
        raise ValueError(f"a conic by weight needs its apex as one handle, has {len(segment.handles)}")
    return ConicSpec("general", {"weight": _number(p, "weight")}, np.asarray(segment.handles[0], float))
