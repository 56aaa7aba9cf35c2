"""`VectorNavigate`: many worlds of `animat/Navigate-v0` stepped together in Rust, across
cores with the GIL released, as a `gymnasium.vector.VectorEnv`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from animat._animat import Arena, World
from animat.gym import _task
from animat.gym.env import check_render, render_world
from animat.gym.render import TopView, check_top

__all__ = ["VectorNavigate"]


class VectorNavigate(VectorEnv):
    """`num_envs` worlds of the navigation task of `NavigateEnv` (same keywords, same
    observations, rewards and seeding), stepped natively on `threads` threads (0: all
    cores). The results do not depend on the thread count.

    **Autoreset** (`autoreset_mode`, also in ``metadata["autoreset_mode"]``), as
    Gymnasium 1.x defines it: ``NEXT_STEP`` (the default) resets a world at the step
    after the one that ended its episode (terminated or truncated), instead of stepping
    it: that step returns the new episode's first observation, a reward of 0 and both
    flags False, and that world's action is ignored. ``SAME_STEP`` resets it within the
    step that ended the episode: the step returns the new episode's first observation,
    the last step's reward and flags, and the episode's last observation and info in
    ``info["final_obs"]`` (an object array, None for the other worlds) and
    ``info["final_info"]``, with their ``_final_obs`` and ``_final_info`` masks.
    ``DISABLED`` never resets: the caller resets ended worlds with
    ``reset(options={"reset_mask": mask})`` before stepping again. Episodes are
    truncated natively at `max_episode_steps` (None: never).

    **Seeding**: ``reset(seed=s)`` seeds world `i`'s generator with ``s + i`` (a list
    seeds each), as `SyncVectorEnv` does; each episode's seed is drawn from its world's
    generator, so world `i` goes through the same episodes as a `NavigateEnv` reset
    with seed ``s + i``.

    **Buffers**: the observations, rewards and flags returned are arrays the env made
    once and overwrites at every `step` and `reset` (no allocation per step); copy what
    you keep, or pass ``copy=True``. `info` holds ``goal`` (each goal's centre),
    ``goal_distance`` (geodesic, m), ``bump`` and ``episode_steps``, with their ``_key``
    masks. `worlds` are the `World` objects being stepped.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"]}

    def __init__(
        self,
        num_envs: int = 16,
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
        max_episode_steps: int | None = 1000,
        threads: int = 0,
        copy: bool = False,
        autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP,
        render_mode: str | None = None,
        render_view: str = "top",
        render_scale: float = 64.0,
    ) -> None:
        check_render(render_mode, render_view, render_scale)
        if isinstance(num_envs, bool) or not isinstance(num_envs, int | np.integer):
            raise _task.error("num_envs", f"must be a positive integer, got {num_envs!r}")
        if isinstance(threads, bool) or not isinstance(threads, int | np.integer):
            raise _task.error("threads", f"must be 0 (all cores) or a count, got {threads!r}")
        try:
            self.autoreset_mode = AutoresetMode(autoreset_mode)
        except ValueError:
            modes = ", ".join(repr(m.value) for m in AutoresetMode)
            raise _task.error(
                "autoreset_mode", f"must be one of {modes}, got {autoreset_mode!r}"
            ) from None
        arena_, kwargs = _task.native_kwargs(
            arena=arena,
            goal=goal,
            observations=observations,
            max_episode_steps=max_episode_steps,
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
        self._native = _task.native(arena_, int(num_envs), int(threads), kwargs)
        self.num_envs = int(num_envs)
        self.copy = bool(copy)
        self.single_observation_space = _task.observation_space(self._native.observation_bounds)
        self.single_action_space = _task.action_space(self._native.action_limits)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.metadata = {
            **self.metadata,
            "render_fps": round(1.0 / dt),
            "autoreset_mode": self.autoreset_mode,
        }
        self.render_mode, self.render_view, self.render_scale = (
            render_mode,
            render_view,
            render_scale,
        )
        n = self.num_envs
        self._obs = self._native.observations
        self._seeds = np.zeros(n, dtype=np.uint64)
        self._autoreset = np.zeros(n, dtype=bool)
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._rng_seeds: list[int | None] = [None] * n
        self._started = False
        self._mask = np.ones(n, dtype=bool)
        self._tops: dict[int, TopView] = {}
        native = self._native
        self._info_arrays = {
            "goal": native.goals,
            "goal_distance": native.goal_distance,
            "bump": native.bump,
            "episode_steps": native.episode_steps,
        }

    @property
    def worlds(self) -> list[World]:
        """The worlds, one per sub-environment (each rebuilt in place at its resets)."""
        return self._native.worlds

    @property
    def threads(self) -> int:
        """The threads the worlds are stepped on."""
        return self._native.threads

    @property
    def np_random(self) -> tuple[np.random.Generator, ...]:
        """Each world's generator (a fresh, randomly seeded one until the first reset)."""
        return tuple(self._rng(i) for i in range(self.num_envs))

    @property
    def np_random_seed(self) -> tuple[int, ...]:
        """Each world's generator's seed."""
        self.np_random  # noqa: B018 - makes the generators
        return tuple(int(s) for s in self._rng_seeds)  # type: ignore[arg-type]

    def _rng(self, i: int) -> np.random.Generator:
        if self._rngs[i] is None:
            self._rngs[i], self._rng_seeds[i] = seeding.np_random()
        return self._rngs[i]  # type: ignore[return-value]

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        n = self.num_envs
        if seed is None:
            seeds: list[int | None] = [None] * n
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(n)]
        elif isinstance(seed, list | tuple) and len(seed) == n:
            seeds = list(seed)
        else:
            raise _task.error("seed", f"must be None, an integer or a list of {n} seeds")
        for i, s in enumerate(seeds):
            ok = s is None or (isinstance(s, int | np.integer) and not isinstance(s, bool))
            if not ok or (s is not None and s < 0):
                raise _task.error(
                    f"seed[{i}]", f"must be None or a non-negative integer, got {s!r}"
                )
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise _task.error("options", f"takes only reset_mask, got {sorted(options)}")
        if mask is None:
            mask = self._mask
        elif not (
            isinstance(mask, np.ndarray)
            and mask.dtype == np.bool_
            and mask.shape == (n,)
            and mask.any()
        ):
            raise _task.error(
                "options.reset_mask", f"must be a bool array of shape ({n},) with a True"
            )
        if not self._started and not mask.all():
            raise _task.error("options.reset_mask", "the first reset must reset every world")
        for i in np.flatnonzero(mask):
            if seeds[i] is not None:
                self._rngs[i], self._rng_seeds[i] = seeding.np_random(seeds[i])
        self._draw_seeds(mask)
        self._native.reset(self._seeds, np.ascontiguousarray(mask))
        self._autoreset[mask] = False
        self._started = True
        return self._observations(), self._info()

    def step(
        self, actions: Any
    ) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        if not self._started:
            raise _task.error("reset", "call reset() before step()")
        a = actions
        if not (isinstance(a, np.ndarray) and a.dtype == np.float32 and a.flags.c_contiguous):
            a = _task.actions(a, "actions")
        if a.shape != (self.num_envs, 2):
            raise _task.error("actions", f"must have shape ({self.num_envs}, 2), got {a.shape}")
        mode, native = self.autoreset_mode, self._native
        if self._autoreset.any():
            if mode is not AutoresetMode.NEXT_STEP:
                ended = np.flatnonzero(self._autoreset).tolist()
                raise _task.error(
                    "options.reset_mask",
                    f"worlds {ended} ended their episodes: with autoreset_mode DISABLED, "
                    "reset them with reset(options={'reset_mask': ...}) before stepping",
                )
            self._draw_seeds(self._autoreset)
        native.step(a, self._autoreset, self._seeds)
        rewards, terminated, truncated = native.rewards, native.terminated, native.truncated
        np.logical_or(terminated, truncated, out=self._autoreset)
        if mode is AutoresetMode.SAME_STEP and self._autoreset.any():
            return self._reset_ended()
        if self.copy:
            rewards, terminated, truncated = rewards.copy(), terminated.copy(), truncated.copy()
        return self._observations(), rewards, terminated, truncated, self._info()

    def _draw_seeds(self, mask: np.ndarray) -> None:
        for i in np.flatnonzero(mask):
            self._seeds[i] = _task.episode_seed(self._rng(i))

    def _reset_ended(
        self,
    ) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """SAME_STEP: the ended worlds' last observations and infos go into `info`, then
        those worlds are reset within this step (the outcomes are the step's, copied
        before the reset clears them)."""
        native, ended = self._native, self._autoreset.copy()
        rewards = native.rewards.copy()
        terminated, truncated = native.terminated.copy(), native.truncated.copy()
        final_obs = np.full(self.num_envs, None, dtype=object)
        for i in np.flatnonzero(ended):
            final_obs[i] = {k: v[i].copy() for k, v in self._obs.items()}
        final_info = {}
        for key, value in self._info_arrays.items():
            final_info[key], final_info[f"_{key}"] = value.copy(), ended
        self._draw_seeds(ended)
        native.reset(self._seeds, ended)
        self._autoreset[:] = False
        info = self._info()
        info.update(final_obs=final_obs, _final_obs=ended, final_info=final_info, _final_info=ended)
        return self._observations(), rewards, terminated, truncated, info

    def render(self) -> tuple[np.ndarray, ...] | None:
        if self.render_mode is None:
            return None
        return tuple(render_world(self, i) for i in range(self.num_envs))

    def _observations(self) -> dict[str, np.ndarray]:
        if self.copy:
            return {k: v.copy() for k, v in self._obs.items()}
        return dict(self._obs)

    def _info(self) -> dict[str, Any]:
        info: dict[str, Any] = {}
        for key, value in self._info_arrays.items():
            info[key] = value.copy() if self.copy else value
            info[f"_{key}"] = self._mask
        return info
