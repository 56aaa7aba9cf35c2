"""The outer wall of an arena as a ring of points: its rectangle, or its polygon
`arena.outline` (counter-clockwise), moved outwards by an offset (half the wall's
thickness draws the wall through its middle)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = ["outer_ring"]


def outer_ring(room: Mapping[str, Any], offset: float = 0.0) -> np.ndarray:
    """The inner faces of the outer wall moved `offset` m outwards, as an (N, 2) array of
    counter-clockwise vertices (not closed).

    Args:
        room: The `[arena]` table (`Arena.to_dict()["arena"]`).
        offset: How far outwards (m); 0 gives the faces themselves.
    """
    w, h = (float(v) for v in room["size"])
    outline = room.get("outline")
    p = np.asarray(outline if outline else [[0, 0], [w, 0], [w, h], [0, h]], dtype=np.float64)
    x, y = p[:, 0], p[:, 1]
    if np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) < 0:
        p = p[::-1]
    if offset == 0.0:
        return p.copy()
    d_in = p - np.roll(p, 1, axis=0)  # the edge arriving at each vertex
    d_out = np.roll(p, -1, axis=0) - p  # the edge leaving it
    d_in /= np.linalg.norm(d_in, axis=1, keepdims=True)
    d_out /= np.linalg.norm(d_out, axis=1, keepdims=True)
    # Outward normals (the room lies on the left of a counter-clockwise edge).
    n_in = np.stack([d_in[:, 1], -d_in[:, 0]], axis=1)
    n_out = np.stack([d_out[:, 1], -d_out[:, 0]], axis=1)
    # The mitre: the point at `offset` from both edges' lines.
    cos = np.clip(np.sum(n_in * n_out, axis=1), -0.9, 1.0)
    return p + offset * (n_in + n_out) / (1.0 + cos)[:, None]
