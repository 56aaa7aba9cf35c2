"""The static arena: walls, landmarks (pillars and cue cards) and zones, logged once."""

from __future__ import annotations

from typing import Any

import numpy as np
import rerun as rr

from animat.arenas.outline import outer_ring
from animat.recording._common import _Z_LANDMARKS, _Z_WALLS, _Z_ZONES
from animat.recording._inputs import _rgb, _Scene

_ZONE_COLORS: dict[str, tuple[int, int, int]] = {
    "food": (44, 160, 44),
    "water": (31, 119, 180),
    "nest": (140, 86, 75),
    "danger": (214, 39, 40),
    "goal": (255, 191, 0),
    "platform": (148, 103, 189),
    "arm": (160, 160, 160),
}
_ZONE_FILL_ALPHA = 60
_ZONE_LINE_ALPHA = 200

_CARD_RADIUS = 0.04  # half the drawn thickness of a card (m)


def _room(scene: _Scene) -> dict[str, Any]:
    """The `[arena]` table's geometry, as `outer_ring` reads it."""
    return {"size": [scene.width, scene.height], "outline": scene.outline}


def _nearest_face(scene: _Scene, at: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The wall face nearest to ``at``: (foot point on the face, direction along, normal out)."""
    # Outer wall (rectangle or outline, counter-clockwise): inner faces, with the normal
    # pointing into the room (on the left of each face).
    ring = outer_ring(_room(scene))
    faces: list[tuple[np.ndarray, np.ndarray, np.ndarray, float]] = []
    for a, b in zip(ring, np.roll(ring, -1, axis=0), strict=True):
        d = (b - a) / np.hypot(*(b - a))
        faces.append((a, b, np.array([-d[1], d[0]]), 0.0))
    for wall in scene.walls:
        try:
            a = np.asarray(wall["from"], dtype=np.float64)
            b = np.asarray(wall["to"], dtype=np.float64)
        except (KeyError, TypeError, ValueError):
            continue
        t = float(wall.get("thickness", 0.1))
        faces.append((a, b, np.zeros(2), t / 2.0))  # normal: the side `at` is on
    best: tuple[float, np.ndarray, np.ndarray, np.ndarray] | None = None
    for a, b, normal, half in faces:
        ab = b - a
        length = float(np.hypot(*ab))
        if length == 0.0:
            continue
        d = ab / length
        u = float(np.clip(np.dot(at - a, d), 0.0, length))
        foot = a + u * d
        off = at - foot
        if half > 0.0 or not normal.any():
            nrm = np.array([-d[1], d[0]])
            side = 1.0 if np.dot(off, nrm) >= 0.0 else -1.0
            normal = side * nrm
            foot = foot + normal * half
        dist = float(np.hypot(*(at - foot)))
        if best is None or dist < best[0]:
            best = (dist, foot, d, normal)
    assert best is not None  # the outer wall always gives three faces or more
    return best[1], best[2], best[3]


def _log_arena(rec: rr.RecordingStream, scene: _Scene) -> None:
    h, t = scene.height, scene.wall_thickness
    # Display only: the 2-D view draws y down, so the view maps y -> h - y (north up); every
    # entity below keeps the arena's own coordinates.
    rec.log(
        "arena",
        rr.Transform3D(translation=[0.0, h, 0.0], mat3x3=[[1, 0, 0], [0, -1, 0], [0, 0, 1]]),
        static=True,
    )
    # Outer wall: a closed ring through the middle of the wall, outside the inner faces.
    ring = outer_ring(_room(scene), t / 2.0)
    strips = [scene.points(np.vstack([ring, ring[:1]]))]
    radii = [t / 2.0]
    colors = [scene.wall_color]
    for wall in scene.walls:
        strips.append(scene.points([wall["from"], wall["to"]]))
        radii.append(float(wall.get("thickness", 0.1)) / 2.0)
        colors.append(_rgb(wall.get("color"), (128, 128, 128)))
    rec.log(
        "arena/walls",
        rr.LineStrips2D(strips, radii=radii, colors=colors, draw_order=_Z_WALLS),
        static=True,
    )

    pillars = [lm for lm in scene.landmarks if lm.get("kind", "pillar") != "card"]
    cards = [lm for lm in scene.landmarks if lm.get("kind") == "card"]
    if pillars:
        rec.log(
            "arena/landmarks/pillars",
            rr.Points2D(
                scene.points([lm["at"] for lm in pillars]),
                radii=[float(lm.get("radius", 0.1)) for lm in pillars],
                colors=[_rgb(lm.get("color"), (128, 128, 128)) for lm in pillars],
                labels=[str(lm.get("name") or f"pillar {i}") for i, lm in enumerate(pillars)],
                draw_order=_Z_LANDMARKS,
            ),
            static=True,
        )
    if cards:
        card_strips = []
        for lm in cards:
            at = np.asarray(lm["at"], dtype=np.float64)
            foot, along, normal = _nearest_face(scene, at)
            centre = foot + normal * _CARD_RADIUS
            half = float(lm.get("width", 0.5)) / 2.0
            card_strips.append(scene.points([centre - along * half, centre + along * half]))
        rec.log(
            "arena/landmarks/cards",
            rr.LineStrips2D(
                card_strips,
                radii=_CARD_RADIUS,
                colors=[_rgb(lm.get("color"), (128, 128, 128)) for lm in cards],
                labels=[str(lm.get("name") or f"card {i}") for i, lm in enumerate(cards)],
                draw_order=_Z_LANDMARKS,
            ),
            static=True,
        )

    discs = [z for z in scene.zones if z.get("size") is None]
    rects = [z for z in scene.zones if z.get("size") is not None]
    parts: list[Any] = []

    def kind_rgb(z: dict[str, Any]) -> tuple[int, int, int]:
        return _ZONE_COLORS.get(str(z.get("kind")), (127, 127, 127))

    def label(z: dict[str, Any]) -> str:
        return str(z.get("name") or z.get("kind") or "zone")

    if discs:
        centres = scene.points([z["at"] for z in discs])
        r = np.array([float(z.get("radius") or 0.25) for z in discs], dtype=np.float32)
        parts.append(
            rr.Points2D(
                centres,
                radii=r,
                colors=[(*kind_rgb(z), _ZONE_FILL_ALPHA) for z in discs],
                labels=[label(z) for z in discs],
                draw_order=_Z_ZONES,
            )
        )
        parts.append(
            rr.Ellipses2D(
                centers=centres,
                half_sizes=np.stack([r, r], axis=1),
                colors=[(*kind_rgb(z), _ZONE_LINE_ALPHA) for z in discs],
                line_radii=rr.components.Radius.ui_points(1.0),
                draw_order=_Z_ZONES,
            )
        )
    if rects:
        parts.append(
            rr.Boxes2D(
                centers=scene.points([z["at"] for z in rects]),
                sizes=[[float(s) for s in z["size"]] for z in rects],
                colors=[(*kind_rgb(z), _ZONE_LINE_ALPHA) for z in rects],
                labels=[label(z) for z in rects],
                draw_order=_Z_ZONES,
            )
        )
    if parts:
        rec.log("arena/zones", *parts, static=True)
