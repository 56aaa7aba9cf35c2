"""The task's arguments, shared by the single and the vector env: the arena resolved, the
goal and the observations put in the native module's form, the spaces built from the
native bounds, and the episode seeds drawn from an env's `np_random`."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces

from animat._animat import (
    NAVIGATE_SENSES,
    AnimatIOError,
    Arena,
    ArenaError,
    NavigateVector,
    ParameterError,
)
from animat.experiments.common import resolve_arena

__all__ = [
    "DEFAULT_OBSERVATIONS",
    "action_space",
    "episode_seed",
    "error",
    "native",
    "native_kwargs",
    "observation_space",
]

#: What an agent observes unless told otherwise: its range fans and the goal's position.
DEFAULT_OBSERVATIONS: tuple[str, ...] = ("range", "goal_vector")


def error(field: str, message: str) -> ParameterError:
    """A `ParameterError` about the argument `field`, as the native module raises them."""
    e = ParameterError(f"{field}: {message}")
    e.field = field
    return e


def arena_of(arena: str | Path | Arena) -> Arena:
    """The `Arena` of a preset name, a TOML path, `generated:KIND:SEED` or an `Arena`."""
    if not isinstance(arena, (str, Path, Arena)):
        raise error(
            "arena",
            f"must be a preset name, a TOML path, 'generated:KIND:SEED' or an Arena, "
            f"got {type(arena).__name__}",
        )
    try:
        return resolve_arena(arena)
    except ParameterError as e:
        if getattr(e, "field", "") == "arena":
            raise
        raise error("arena", str(e)) from e
    except (ArenaError, AnimatIOError) as e:
        # A file that cannot be read or an arena that does not hold: the argument is bad.
        raise error("arena", str(e)) from e


def goal_of(goal: Any) -> Any:
    """The native form of `goal`: None or "random", a zone name, or a point (x, y)."""
    if goal is None or (isinstance(goal, str) and goal == "random"):
        return "random"
    if isinstance(goal, str):
        return {"zone": goal}
    if isinstance(goal, Sequence | np.ndarray) and len(goal) == 2:
        try:
            x, y = float(goal[0]), float(goal[1])
        except (TypeError, ValueError):
            x = y = math.nan
        if math.isfinite(x) and math.isfinite(y):
            return {"point": [x, y]}
    raise error(
        "goal",
        f"must be None (drawn per episode), a zone name or a point (x, y), got {goal!r}",
    )


def observations_of(observations: Any) -> list[str]:
    """The sense names asked for, checked against the known ones."""
    if isinstance(observations, str):
        observations = (observations,)
    if (
        not isinstance(observations, Sequence)
        or isinstance(observations, bytes)
        or not observations
    ):
        raise error(
            "observations",
            f"must be a non-empty sequence of {', '.join(NAVIGATE_SENSES)}, got {observations!r}",
        )
    names = []
    for k, name in enumerate(observations):
        if name not in NAVIGATE_SENSES:
            raise error(
                f"observations[{k}]",
                f"unknown sense {name!r}; the senses are {', '.join(NAVIGATE_SENSES)}",
            )
        names.append(name)
    return names


def native_kwargs(
    *,
    arena: Any,
    goal: Any,
    observations: Any,
    max_episode_steps: int | None,
    **numbers: Any,
) -> tuple[Arena, dict[str, Any]]:
    """The arena and the keywords of `NavigateVector` (numbers are checked natively)."""
    if max_episode_steps is not None and (
        isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int | np.integer)
    ):
        raise error(
            "max_episode_steps",
            f"must be a positive step count or None, got {max_episode_steps!r}",
        )
    if max_episode_steps is not None and max_episode_steps <= 0:
        raise error(
            "max_episode_steps",
            f"must be a positive step count or None, got {max_episode_steps}",
        )
    kwargs = {
        "goal": goal_of(goal),
        "observations": observations_of(observations),
        "max_episode_steps": None if max_episode_steps is None else int(max_episode_steps),
        **numbers,
    }
    return arena_of(arena), kwargs


#: The envs' default grid (m), on which a goal that fails on a coarser one is tried again.
DEFAULT_RESOLUTION = 0.1


def native(arena: Arena, num_envs: int, threads: int, kwargs: dict[str, Any]) -> NavigateVector:
    """The native worlds; a goal the grid cannot place (on `goal`, `goal_radius` or
    `min_goal_distance`) is named `resolution` when the same task holds on the default
    grid: a 5 m grid leaves a goal of 0.3 m no start outside it, and the cause is the grid."""
    try:
        return NavigateVector(arena, num_envs, threads=threads, **kwargs)
    except ParameterError as e:
        field = getattr(e, "field", None)
        resolution = kwargs.get("resolution")
        if field not in ("goal", "goal_radius", "min_goal_distance") or not (
            isinstance(resolution, int | float | np.floating) and resolution > DEFAULT_RESOLUTION
        ):
            raise
        try:
            NavigateVector(arena, 1, threads=1, **{**kwargs, "resolution": DEFAULT_RESOLUTION})
        except ParameterError:
            raise e from None
        message = str(e).removeprefix(f"{field}: ")
        raise error(
            "resolution",
            f"a {resolution} m grid is too coarse for this goal ({field}: {message}); the "
            f"same task holds on a finer grid, e.g. resolution={DEFAULT_RESOLUTION} (the default)",
        ) from None


def observation_space(bounds: dict[str, tuple[np.ndarray, np.ndarray]]) -> spaces.Dict:
    """The `Dict` space of one world's observation, from the native bounds."""
    parts = {}
    for name, (low, high) in bounds.items():
        if name == "panorama":
            parts[name] = spaces.Box(0, 255, shape=low.shape, dtype=np.uint8)
        else:
            parts[name] = spaces.Box(low=low, high=high, dtype=np.float32)
    return spaces.Dict(parts)


def action_space(limits: tuple[float, float]) -> spaces.Box:
    """(forward m/s, turn rad/s), each within ± the robot's limit."""
    high = np.array(limits, dtype=np.float32)
    return spaces.Box(low=-high, high=high, dtype=np.float32)


def episode_seed(rng: np.random.Generator) -> int:
    """The seed of an episode (its world's noise, its goal and start), from `rng`."""
    return int(rng.integers(0, 2**64, dtype=np.uint64))


def actions(value: Any, field: str) -> np.ndarray:
    """`value` as float32 actions, or a `ParameterError` naming `field`: numbers only
    (not text, not complex), and finite before the cast (1e39 is not "inf")."""
    try:
        complex_ = np.iscomplexobj(value)  # numpy would drop the imaginary part, warning
        a = np.asarray(value, dtype=np.float64) if not complex_ else None
    except (TypeError, ValueError):
        complex_, a = False, None
    if a is None:
        kind = " (real, not complex)" if complex_ else ""
        raise error(field, f"must be numbers{kind} (forward, turn), got {value!r}")
    if not np.all(np.isfinite(a)) or np.any(np.abs(a) > np.finfo(np.float32).max):
        raise error(field, f"must be finite numbers, got {a.tolist()}")
    return np.ascontiguousarray(a, dtype=np.float32)
