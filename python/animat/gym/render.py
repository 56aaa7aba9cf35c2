"""Pictures of an episode for `render_mode="rgb_array"`: the robot's panorama, or a top-down
view of the arena (walls, pillars, cards, zones, the goal and the robot) drawn with numpy."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat._animat import World
from animat.config import parameter_error
from animat.experiments.common import grid

__all__ = ["TopView", "VIEWS"]

#: What `render()` can show.
VIEWS = ("top", "panorama")

_GOAL = np.array([40, 200, 90], dtype=np.float32)
_ROBOT_EDGE = np.array([20, 20, 20], dtype=np.uint8)
_HEADING = np.array([255, 255, 255], dtype=np.uint8)
_BLOCKED = 0.75  # how bright the floor is where the robot's centre cannot go


def _rgb(color: str) -> np.ndarray:
    return np.array([int(color[k : k + 2], 16) for k in (1, 3, 5)], dtype=np.uint8)


#: The most pixels of a top-down frame (4096 × 4096): a 1,000 m arena at the default
#: 64 px/m would be 4 GB of grids.
MAX_PIXELS = 4096 * 4096


def check_top(arena: Any, scale: float) -> None:
    """Refuses a top-down frame of more than `MAX_PIXELS` for `arena` at `scale` px/m, as
    a `ParameterError` naming `render_scale` and the largest scale that fits."""
    room = arena.to_dict()["arena"]
    (w, h), t = room["size"], room.get("wall_thickness", 0.1)
    pixels = (w + 2 * t) * scale * (h + 2 * t) * scale
    if pixels > MAX_PIXELS:
        most = (MAX_PIXELS / ((w + 2 * t) * (h + 2 * t))) ** 0.5
        raise parameter_error(
            "render_scale",
            f"{scale:g} px/m draws this {w:g} x {h:g} m arena in {pixels:,.0f} pixels, more "
            f"than {MAX_PIXELS:,}; give at most {most:.3g}",
        )


class TopView:
    """The arena seen from above at `scale` pixels per metre (north up): the floor, darker
    where the robot's centre cannot go, the walls and landmarks in their colours, zones
    tinted; `draw` adds the goal and the robot."""

    def __init__(self, world: World, *, scale: float) -> None:
        check_top(world.arena, scale)
        d = world.arena.to_dict()
        room = d["arena"]
        w, h = room["size"]
        t = room.get("wall_thickness", 0.1)
        self.scale, self.margin = float(scale), t
        self.width = int(round((w + 2 * t) * scale))
        self.height = int(round((h + 2 * t) * scale))
        xs = (np.arange(self.width) + 0.5) / scale - t
        ys = h + t - (np.arange(self.height) + 0.5) / scale
        self._x, self._y = np.meshgrid(xs, ys)
        img = np.empty((self.height, self.width, 3), dtype=np.uint8)
        img[:] = _rgb(room["wall_color"])
        inside = (self._x >= 0) & (self._x <= w) & (self._y >= 0) & (self._y <= h)
        img[inside] = _rgb(room["floor_color"])
        res = grid(world, max(0.02, 1.0 / scale))
        free = world.free_space(resolution=res)
        ix = np.clip((self._x / res).astype(int), 0, free.shape[1] - 1)
        iy = np.clip((self._y / res).astype(int), 0, free.shape[0] - 1)
        blocked = inside & ~free[iy, ix]
        img[blocked] = (img[blocked] * _BLOCKED).astype(np.uint8)
        for z in d.get("zones", []):
            self._tint(img, self._zone_mask(z), np.array([120, 120, 200], np.float32), 0.3)
        for wall in d.get("walls", []):
            mask = self._segment(wall["from"], wall["to"]) <= wall.get("thickness", 0.1) / 2
            img[mask] = _rgb(wall["color"])
        for lm in d.get("landmarks", []):
            if lm["kind"] == "pillar":
                mask = np.hypot(self._x - lm["at"][0], self._y - lm["at"][1]) <= lm["radius"]
            else:
                half = max(0.06, 1.5 / scale)
                mask = (np.abs(self._x - lm["at"][0]) <= half) & (
                    np.abs(self._y - lm["at"][1]) <= half
                )
            img[mask] = _rgb(lm["color"])
        self._background = img
        self._radius = d["robot"]["radius"]
        self._robot = _rgb(d["robot"]["color"])

    def _segment(self, a: list[float], b: list[float]) -> np.ndarray:
        """Each pixel's distance to the segment a–b (m)."""
        p, q = np.asarray(a, float), np.asarray(b, float)
        u = q - p
        length2 = max(float(u @ u), 1e-12)
        s = np.clip(((self._x - p[0]) * u[0] + (self._y - p[1]) * u[1]) / length2, 0, 1)
        return np.hypot(self._x - (p[0] + s * u[0]), self._y - (p[1] + s * u[1]))

    def _zone_mask(self, z: dict[str, Any]) -> np.ndarray:
        dx, dy = self._x - z["at"][0], self._y - z["at"][1]
        if z.get("radius") is not None:
            return np.hypot(dx, dy) <= z["radius"]
        sw, sh = z["size"]
        return (np.abs(dx) <= sw / 2) & (np.abs(dy) <= sh / 2)

    @staticmethod
    def _tint(img: np.ndarray, mask: np.ndarray, color: np.ndarray, alpha: float) -> None:
        img[mask] = ((1 - alpha) * img[mask] + alpha * color).astype(np.uint8)

    def draw(self, pose: tuple[float, float, float], goal: dict[str, Any]) -> np.ndarray:
        """The view with `goal` (a zone dict: `at` and `radius` or `size`) and the robot
        at `pose` (x, y, heading)."""
        img = self._background.copy()
        self._tint(img, self._zone_mask(goal), _GOAL, 0.55)
        x, y, heading = pose
        r = np.hypot(self._x - x, self._y - y)
        img[r <= self._radius] = self._robot
        img[(r <= self._radius) & (r >= self._radius - 1.5 / self.scale)] = _ROBOT_EDGE
        end = (x + self._radius * np.cos(heading), y + self._radius * np.sin(heading))
        img[self._segment([x, y], list(end)) <= 1.0 / self.scale] = _HEADING
        return img
