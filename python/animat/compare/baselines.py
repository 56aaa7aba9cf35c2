"""The comparison's baselines besides `RandomWalk` (the floor, a native brain): the
`Oracle`, the ceiling, which knows the true map and its own pose and follows the shortest
free path to the goal.

The reinforcement-learning baseline, PPO from stable-baselines3 trained through the
Gymnasium env, is `animat.compare.rl.PPOPolicy` (the `rl` extra; run by
`benchmarks/compare_ppo.py`, not by the tests).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from animat.config import parameter_error

__all__ = ["Oracle"]

#: The 8 neighbours of a grid cell.
_NEIGHBOURS = [(dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)]


class Oracle:
    """Follows the gradient of the true geodesic distance to the goal.

    It reads its true pose (`needs = ("position",)`) and a distance field of the arena's
    free space (`World.distance_field`, given by `set_goal`); each step it walks the
    field's steepest descent `lookahead` m ahead of its cell and steers to that point:
    turn = `gain` × heading error (rad/s), forward = `speed` × cos(error) (m/s, none when
    facing away).
    """

    name = "oracle"
    needs = ("position",)

    def __init__(
        self,
        *,
        seed: int | None = None,
        speed: float = 0.3,
        lookahead: float = 0.4,
        gain: float = 3.0,
    ) -> None:
        for field, v in (("speed", speed), ("lookahead", lookahead), ("gain", gain)):
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or not np.isfinite(v)
                or v <= 0
            ):
                raise parameter_error(field, f"must be a positive number, got {v!r}")
        self.seed = seed
        self.params = {"speed": float(speed), "lookahead": float(lookahead), "gain": float(gain)}
        self._field: np.ndarray | None = None
        self._resolution = 0.05
        self._goal: tuple[float, float] | None = None

    def set_goal(self, goal: tuple[float, float], field: np.ndarray, resolution: float) -> None:
        """The goal (m) and the distance field to it (`World.distance_field(goal,
        resolution=resolution)`)."""
        self._goal = (float(goal[0]), float(goal[1]))
        self._field = np.asarray(field, dtype=float)
        self._resolution = float(resolution)

    @property
    def memory_bytes(self) -> int:
        """The size of what it knows: the distance field."""
        return 0 if self._field is None else int(self._field.nbytes)

    def reset(self) -> None:
        """Nothing to forget between trials."""

    def _target(self, x: float, y: float) -> tuple[float, float]:
        f = self._field
        assert f is not None and self._goal is not None
        res = self._resolution
        rows, cols = f.shape
        iy = int(np.clip(y / res, 0, rows - 1))
        ix = int(np.clip(x / res, 0, cols - 1))
        if not np.isfinite(f[iy, ix]):  # a cell the field calls blocked: its best neighbour
            near = [
                (f[iy + dy, ix + dx], iy + dy, ix + dx)
                for dy, dx in _NEIGHBOURS
                if 0 <= iy + dy < rows and 0 <= ix + dx < cols and np.isfinite(f[iy + dy, ix + dx])
            ]
            if not near:
                return self._goal
            _, iy, ix = min(near)
        for _ in range(max(1, int(self.params["lookahead"] / res))):
            best = (f[iy, ix], iy, ix)
            for dy, dx in _NEIGHBOURS:
                j, i = iy + dy, ix + dx
                if 0 <= j < rows and 0 <= i < cols and f[j, i] < best[0]:
                    best = (f[j, i], j, i)
            if best[1:] == (iy, ix):
                break
            _, iy, ix = best
        if f[iy, ix] <= res:
            return self._goal
        return ((ix + 0.5) * res, (iy + 0.5) * res)

    def step(self, senses: Any) -> tuple[float, float]:
        """Steers toward the field's descent ahead of the robot."""
        if self._field is None:
            return (0.0, 0.0)
        x, y, heading = senses.position
        tx, ty = self._target(x, y)
        error = float(np.angle(np.exp(1j * (np.arctan2(ty - y, tx - x) - heading))))
        forward = self.params["speed"] * max(0.0, float(np.cos(error)))
        return (forward, self.params["gain"] * error)
