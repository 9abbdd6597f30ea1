"""Arc-length helpers for closed point loops (sub-pixel boundaries are unevenly spaced)."""

from __future__ import annotations

import numpy as np

from core.capture import _arclength


def cumulative_length(points: np.ndarray, closed: bool = True) -> tuple[np.ndarray, float]:
    """Arc length at each point (starting at 0) and the total length (closing edge included if closed)."""
    pts = np.ascontiguousarray(points, float)
    s = np.empty(len(pts))
    total = _arclength.cumulative_length(pts, len(pts), closed, s)
    return s, total


def points_at(points: np.ndarray, s: np.ndarray, total: float, query: np.ndarray) -> np.ndarray:
    """Points of the closed polygon at arc lengths ``query`` (any real values; they wrap)."""
    q = np.mod(query, total)
    ss = np.concatenate([s, [total]])
    x = np.interp(q, ss, np.concatenate([points[:, 0], points[:1, 0]]))
    y = np.interp(q, ss, np.concatenate([points[:, 1], points[:1, 1]]))
    return np.column_stack([x, y])
