"""Shared pieces of the experiment protocols: arenas by name or path, seeds, run folders."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from animat._animat import Arena, ArenaError, ParameterError, World
from animat.arenas import from_spec

__all__ = [
    "GRID_CELLS",
    "MIN_FEATURE",
    "arena_error",
    "brain_period",
    "geodesic",
    "grid",
    "resolve_arena",
    "split_seed",
]

#: The most cells of one of the world's grids (`MAX_GRID_CELLS` in
#: crates/world/src/bounds.rs; tests/test_world.py checks the two agree).
GRID_CELLS = 4_194_304

#: The thinnest and shortest wall or obstacle the world takes (m): `MIN_FEATURE` in
#: crates/world/src/limits.rs; tests/test_world.py checks the two agree.
MIN_FEATURE = 0.02


def grid(world_or_arena: World | Arena, finest: float) -> float:
    """The grid (m) for the protocols' maps of an arena: `finest`, or in an arena too large
    for it, the finest grid within `GRID_CELLS` (a 300 m square: 0.147 m for 0.1 m)."""
    arena = world_or_arena.arena if isinstance(world_or_arena, World) else world_or_arena
    w, h = arena.size
    return max(finest, 1.001 * float(np.sqrt(w * h / GRID_CELLS)))


def geodesic(world: World, a: tuple[float, float], b: tuple[float, float]) -> float:
    """The shortest free path (m) from `a` to `b` on the protocols' 0.05 m grid (coarser
    in an arena too large for it, `grid`)."""
    return float(world.geodesic_distance(a, b, resolution=grid(world, 0.05)))


def resolve_arena(arena: str | Path | Arena) -> Arena:
    """An `Arena` from a preset name, a TOML path, a generated family or an `Arena`.

    A generated arena is named `generated:KIND:SEED` or `generated:KIND:SEED:key=value,...`
    (`animat.arenas.generate`); a malformed one is a `ParameterError` naming `arena`.
    """
    if isinstance(arena, Arena):
        return arena
    text = str(arena)
    if Path(text).is_dir():
        e = ParameterError(f"arena: {text!r} is a directory, not an arena TOML file")
        e.field = "arena"
        raise e
    if text.startswith("generated:") and not Path(text).is_file():
        return from_spec(text)
    if text.endswith(".toml") or Path(text).is_file():
        return Arena.load(text)
    try:
        return Arena.preset(text)
    except ParameterError as e:
        # The preset's own field is its name; here the field is the arena.
        message = str(e).removeprefix(f"{e.field}: ")
        err = ParameterError(f"arena: {message}")
        err.field = "arena"
        raise err from None


def split_seed(seed: int, n: int = 3) -> list[int]:
    """Independent 64-bit seeds for the world, the brain and the protocol, from one seed."""
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        e = ParameterError(f"seed: must be a non-negative integer, got {seed!r}")
        e.field = "seed"
        raise e
    states = np.random.SeedSequence(int(seed)).spawn(n)
    return [int(s.generate_state(1, np.uint64)[0]) for s in states]


def arena_error(field: str, message: str) -> ArenaError:
    """An `ArenaError` about `field` (what an experiment needs from the arena and it lacks)."""
    e = ArenaError(f"{field}: {message}")
    e.field = field
    return e


def brain_period(
    dt: float,
    params: Any,
    consequence: str,
    *,
    key: str = "period",
    default: float | None = None,
) -> float | None:
    """The period (s) at which a brain iterates, `params[key]` (`key` a dotted path in
    its parameters: `period`, `map.period`), or `default` for a brain without one. A world
    step `dt` longer than it is a `ParameterError` on `dt`: the brain iterates at most once
    a step, so `consequence` (what the protocol would then count wrong)."""
    node = params
    for part in key.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    ok = isinstance(node, (int, float)) and not isinstance(node, bool) and node > 0
    period = float(node) if ok else default
    if period is not None and dt > period:
        e = ParameterError(
            f"dt: the world's step, {dt:g} s, is longer than brain.{key} = {period:g} s: the "
            f"network iterates at most once a step, so {consequence} (give dt <= {period:g})"
        )
        e.field = "dt"
        raise e
    return period
