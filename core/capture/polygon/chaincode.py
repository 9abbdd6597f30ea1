"""Freeman 8-direction chain codes and the published test shapes of Sarfraz Fig 12.2.

Directions 0..7 run anticlockwise from +x with y up: 0 (1,0), 1 (1,1), 2 (0,1), ... 7 (1,-1). Under this
convention the chromosome (60 points) and the semicircle (102 points) close and run clockwise, as the book
says (digest §2.4). The leaf code of the seed is corrupted (119 digits, does not close) and is left out.
"""

import numpy as np

DIRECTIONS = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)])

CHROMOSOME = "554543201101111121121200665655600101076555455555555543112122"
SEMICIRCLE = (
    "000070077777766766666666576766564544343666656554544443433232222545443423221213222222221221111110010000"
)
SHAPES = {"chromosome": CHROMOSOME, "semicircle": SEMICIRCLE}


def decode(code: str, start=(0, 0)) -> np.ndarray:
    """The N points of a closed chain code (N = number of digits); ValueError if the code does not close."""
    digits = np.array([int(c) for c in code if not c.isspace()], dtype=int)
    if len(digits) == 0 or digits.min() < 0 or digits.max() > 7:
        raise ValueError("a chain code is a non-empty string of digits 0-7")
    steps = DIRECTIONS[digits]
    points = np.asarray(start, dtype=int) + np.vstack([[0, 0], np.cumsum(steps, axis=0)])
    if np.any(points[-1] != points[0]):
        raise ValueError("chain code does not close")
    return points[:-1]


def encode(points: np.ndarray, closed: bool = True) -> np.ndarray:
    """Chain code of an 8-connected integer boundary: code[i] is the direction from point i to point i+1.

    ValueError when two consecutive points are not 8-neighbours (a sub-pixel or resampled boundary).
    """
    points = np.asarray(points)
    nxt = np.roll(points, -1, axis=0) if closed else points[1:]
    steps = nxt - points[: len(nxt)]
    if not np.all(np.isin(steps, (-1, 0, 1))) or np.any(np.all(steps == 0, axis=1)):
        raise ValueError("chain codes need an 8-connected integer boundary")
    lookup = {tuple(d): i for i, d in enumerate(DIRECTIONS)}
    return np.array([lookup[(int(dx), int(dy))] for dx, dy in steps], dtype=int)


def shape(name: str) -> np.ndarray:
    """Boundary points of a Fig 12.2 test shape ("chromosome" or "semicircle"), starting at (0, 0)."""
    return decode(SHAPES[name])
