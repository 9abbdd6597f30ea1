"""Arc-length helpers for closed point loops (sub-pixel boundaries are unevenly spaced)."""

from __future__ import annotations

import numpy as np


def cumulative_length(points: np.ndarray, closed: bool = True) -> tuple[np.ndarray, float]:
    """Arc length at each point (starting at 0) and the total length (closing edge included if closed)."""
    d = np.empty((max(len(points) - (0 if closed else 1), 0), 2))
    np.subtract(points[1:], points[:-1], out=d[: max(len(points) - 1, 0)])
    if closed and len(points):
        np.subtract(points[0], points[-1], out=d[-1])
    s = np.empty(len(d) + 1)
    s[0] = 0.0
    np.cumsum(np.hypot(d[:, 0], d[:, 1]), out=s[1:])
    return s[: len(points)], float(s[-1])


def points_at(points: np.ndarray, s: np.ndarray, total: float, query: np.ndarray) -> np.ndarray:
    """Points of the closed polygon at arc lengths ``query`` (any real values; they wrap)."""
    q = np.mod(query, total)
    ss = np.concatenate([s, [total]])
    x = np.interp(q, ss, np.concatenate([points[:, 0], points[:1, 0]]))
    y = np.interp(q, ss, np.concatenate([points[:, 1], points[:1, 1]]))
    return np.column_stack([x, y])
