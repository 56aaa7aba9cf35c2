"""`NavigateEnv`: the robot in an arena must reach a goal, as a Gymnasium environment
(registered as ``animat/Navigate-v0``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from animat._animat import Arena, World
from animat.gym import _task
from animat.gym.render import VIEWS, TopView, check_top

__all__ = ["NavigateEnv"]


class NavigateEnv(gym.Env):
    """Reach a goal in an animat arena, with the senses asked for as observations.

    **Arena**: `arena` is a preset name, an arena TOML file, ``generated:KIND:SEED`` or an
    `Arena`. **Goal**: `goal=None` draws one per episode over the reachable free space;
    a zone name (or kind) or a point ``(x, y)`` fixes it (a point's goal is a disc of
    `goal_radius` m). Starts are drawn over the reachable free space at least
    `min_goal_distance` m of geodesic distance from the goal, headings uniformly.

    **Observations**: a `Dict` with the keys of `observations`, any of ``panorama``
    (uint8, rows × columns × 3), ``depth`` (per column, m; the camera's range where
    nothing is hit), ``range`` (every range fan's readings, fans in the arena's order),
    ``compass`` (rad), ``landmarks`` (per landmark id: seen 0/1, azimuth rad, distance
    m), ``odometry`` (last step's forward, leftward m and rotation rad, then the
    integrated pose estimate x, y, heading), ``position`` (the true pose x, y, heading,
    for ideal agents) and ``goal_vector`` (the goal's centre in the robot's frame:
    ahead, leftward, m). All but the panorama are float32.

    **Action**: ``(forward m/s, turn rad/s)`` in a `Box` of ± the robot's limits (the
    world clamps beyond them).

    **Reward**: `goal_reward` (1) on arriving in the goal, which terminates the episode;
    plus `shaping` × the decrease of the geodesic distance to the goal over the step (m;
    the distance field is computed once per goal); minus `contact_penalty` when the step
    ends touching an obstacle; minus `time_cost` per step. ``gymnasium.make`` truncates
    at `max_episode_steps` (1000 by default).

    **Seeding**: ``reset(seed=...)`` seeds the env's `np_random`; each reset draws an
    episode seed from it, which seeds the fresh world's noise and the goal and start
    draws, so an episode depends on nothing before it.

    `env.unwrapped.world` is the `World` being stepped (for `BrainPolicy` and probes).
    ``render_mode="rgb_array"`` renders `render_view`: ``"top"`` (a top-down view at
    `render_scale` px/m) or ``"panorama"`` (the robot's camera, without noise).
    `info` holds ``is_success``, ``goal`` (its centre), ``goal_distance`` (geodesic, m)
    and ``bump``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        *,
        arena: str | Path | Arena = "open-field",
        goal: Any = None,
        observations: Any = _task.DEFAULT_OBSERVATIONS,
        goal_radius: float = 0.3,
        min_goal_distance: float = 1.0,
        goal_reward: float = 1.0,
        shaping: float = 0.0,
        contact_penalty: float = 0.0,
        time_cost: float = 0.0,
        dt: float = 0.05,
        resolution: float = 0.1,
        render_mode: str | None = None,
        render_view: str = "top",
        render_scale: float = 64.0,
    ) -> None:
        check_render(render_mode, render_view, render_scale)
        arena_, kwargs = _task.native_kwargs(
            arena=arena,
            goal=goal,
            observations=observations,
            max_episode_steps=None,
            goal_radius=goal_radius,
            min_goal_distance=min_goal_distance,
            goal_reward=goal_reward,
            shaping=shaping,
            contact_penalty=contact_penalty,
            time_cost=time_cost,
            dt=dt,
            resolution=resolution,
        )
        if render_mode is not None and render_view == "top":
            check_top(arena_, render_scale)
        # One world, stepped on the calling thread; the time limit is gymnasium's.
        self._native = _task.native(arena_, 1, 1, kwargs)
        self.observation_space = _task.observation_space(self._native.observation_bounds)
        self.action_space = _task.action_space(self._native.action_limits)
        self.metadata = {**self.metadata, "render_fps": round(1.0 / dt)}
        self.render_mode, self.render_view, self.render_scale = (
            render_mode,
            render_view,
            render_scale,
        )
        self._obs = self._native.observations
        self._actions = np.zeros((1, 2), dtype=np.float32)
        self._seeds = np.zeros(1, dtype=np.uint64)
        self._all, self._none = np.ones(1, dtype=bool), np.zeros(1, dtype=bool)
        self._tops: dict[int, TopView] = {}
        #: Episodes begun (each `reset` begins one).
        self.episode = 0

    @property
    def world(self) -> World:
        """The world being stepped (the same object across episodes; rebuilt in place)."""
        return self._native.worlds[0]

    @property
    def goal(self) -> dict[str, Any] | None:
        """This episode's goal zone: `kind`, `at`, and `radius` or `size`."""
        return self._native.goal_zone(0)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        if options:
            raise _task.error("options", f"takes no options, got {sorted(options)}")
        self._seeds[0] = _task.episode_seed(self.np_random)
        self._native.reset(self._seeds, self._all)
        self.episode += 1
        return self._observation(), self._info()

    def step(self, action: Any) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        a = _task.actions(action, "action")
        if a.shape != (2,):
            raise _task.error("action", f"must be (forward, turn), got shape {a.shape}")
        self._actions[0] = a
        self._native.step(self._actions, self._none, self._seeds)
        n = self._native
        reward = float(n.rewards[0])
        return self._observation(), reward, bool(n.terminated[0]), False, self._info()

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn('render() needs render_mode="rgb_array" at construction')
            return None
        return render_world(self, 0)

    def _observation(self) -> dict[str, np.ndarray]:
        return {k: v[0].copy() for k, v in self._obs.items()}

    def _info(self) -> dict[str, Any]:
        n = self._native
        return {
            "is_success": bool(n.terminated[0]),
            "goal": n.goals[0].copy(),
            "goal_distance": float(n.goal_distance[0]),
            "bump": bool(n.bump[0]),
        }


def check_render(mode: str | None, view: str, scale: float) -> None:
    """Checks the render arguments."""
    if mode is not None and mode != "rgb_array":
        raise _task.error("render_mode", f'must be None or "rgb_array", got {mode!r}')
    if view not in VIEWS:
        raise _task.error("render_view", f"must be one of {', '.join(VIEWS)}, got {view!r}")
    if not isinstance(scale, int | float) or not 1 <= scale <= 1000:
        raise _task.error("render_scale", f"must be in [1, 1000] pixels per metre, got {scale!r}")


def render_world(env: Any, index: int) -> np.ndarray:
    """The frame of world `index` of `env` (a `NavigateEnv` or a `VectorNavigate`)."""
    world = env._native.worlds[index]
    if env.render_view == "panorama":
        return world.render()
    tops = env._tops
    if index not in tops:
        tops[index] = TopView(world, scale=env.render_scale)
    goal = env._native.goal_zone(index)
    if goal is None:
        goal = {"at": [0.0, 0.0], "radius": 0.0}
    return tops[index].draw(world.pose, goal)
