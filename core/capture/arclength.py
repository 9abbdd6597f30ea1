"""Arc-length helpers for closed point loops (sub-pixel boundaries are unevenly spaced)."""

from __future__ import annotations

import numpy as np


def cumulative_length(points: np.ndarray, closed: bool = True) -> tuple[np.ndarray, float]:
    """Arc length at each point (starting at 0) and the total length (closing edge included if closed)."""
    nxt = np.roll(points, -1, axis=0) if closed else points[1:]
    steps = np.hypot(*(nxt - points[: len(nxt)]).T)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    return s[: len(points)], float(s[-1])


def points_at(points: np.ndarray, s: np.ndarray, total: float, query: np.ndarray) -> np.ndarray:
    """Points of the closed polygon at arc lengths ``query`` (any real values; they wrap)."""
    q = np.mod(query, total)
    ss = np.concatenate([s, [total]])
    x = np.interp(q, ss, np.concatenate([points[:, 0], points[:1, 0]]))
    y = np.interp(q, ss, np.concatenate([points[:, 1], points[:1, 1]]))
    return np.column_stack([x, y])
