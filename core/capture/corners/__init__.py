"""Corner detectors on one interface (Sarfraz ch.11): a boundary in, corner indices and strengths out.

`detect_corners(points, method, closed, **params)` runs the detector registered under `method` in
`DETECTORS`. `BOOK_DETECTORS` names the seven of the book's catalogue, which take the book's parameters
as keyword arguments with the book's defaults (tests/catalogue holds them to the same properties); other
areas may register their own detectors beside them.
"""

import inspect
from collections.abc import Callable
from functools import cache

from core.capture.corners.base import Corners, as_boundary
from core.capture.corners.bt87 import bt87
from core.capture.corners.cs99 import cs99
from core.capture.corners.fd77 import fd77
from core.capture.corners.ms06 import ms06
from core.capture.corners.rj73 import rj73
from core.capture.corners.rw75 import rw75
from core.capture.corners.sam06 import sam06
from core.capture.corners.twoscale import twoscale

DETECTORS: dict[str, Callable[..., Corners]] = {
    "sam06": sam06,
    "ms06": ms06,
    "cs99": cs99,
    "bt87": bt87,
    "fd77": fd77,
    "rw75": rw75,
    "rj73": rj73,
    "twoscale": twoscale,  # capture's own, for sub-pixel boundaries
}


BOOK_DETECTORS = ("sam06", "ms06", "cs99", "bt87", "fd77", "rw75", "rj73")


def detect_corners(points, method: str = "sam06", closed: bool = True, **params) -> Corners:
    """Corners of an ordered boundary ((N, 2) integer chain points or sub-pixel floats).

    Closed boundaries wrap around; ValueError for an unknown method, a malformed boundary or bad parameters.
    """
    try:
        detector = DETECTORS[method]
    except KeyError:
        raise ValueError(f"unknown corner detector {method!r}; choose from {', '.join(DETECTORS)}") from None
    boundary = as_boundary(points)
    if len(boundary) < 3:
        return Corners()
    accepted = _parameters(detector)
    unknown = set(params) - accepted
    if unknown:
        raise ValueError(
            f"{method} has no parameter {', '.join(sorted(unknown))}; it takes {', '.join(sorted(accepted))}"
        )
    return detector(boundary, closed=closed, **params)


@cache
def _parameters(detector: Callable[..., Corners]) -> frozenset[str]:
    """The keyword parameters a detector takes (inspect.signature costs 25 us, and the pipeline asks for
    every boundary of every glyph)."""
    return frozenset(inspect.signature(detector).parameters) - {"points", "closed"}


__all__ = ["BOOK_DETECTORS", "DETECTORS", "Corners", "detect_corners"]
