"""Generated arena families: seeded, deterministic, valid by construction.

`generate(kind, seed, **size)` builds one arena of a family; the same kind, seed and
keywords give the same arena, bit for bit in `to_toml()`. Each keyword is checked (an
unknown one, a wrong type or a value out of range is a `ParameterError` naming it).

The families and their keywords are in `generate`'s docstring. The command line and the
protocols name one as `generated:KIND:SEED[:key=value,...]` (`from_spec`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from animat._animat import Arena, World
from animat.arenas import _clutter, _maze, _rooms
from animat.arenas._parts import Param, Plan, check_params, error

__all__ = ["FAMILIES", "ZONE_KINDS", "from_spec", "generate"]

#: The families: kind → (layout function, its keywords).
FAMILIES = {
    "rooms": (_rooms.layout, _rooms.PARAMS),
    "clutter": (_clutter.layout, _clutter.PARAMS),
    "maze": (_maze.layout, _maze.PARAMS),
}
#: Keywords every family takes.
COMMON = {
    "robot_radius": Param(0.15, 0.05, 0.5),
    "zone_radius": Param(0.3, 0.05, 2.0),
}
ZONE_KINDS = ("food", "water", "nest", "danger", "goal", "platform")
#: Grid step (m) of the free space the zones are placed in.
ZONE_RESOLUTION = 0.1


def _zone_list(zones: Any) -> list[str]:
    """`zones` as a list of kinds, one per zone."""
    if zones is None:
        return []
    if isinstance(zones, str):
        zones = (zones,)
    if isinstance(zones, Mapping):
        out = []
        for kind, n in zones.items():
            if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 0 <= n <= 16:
                raise error(f"zones.{kind}", f"must be a count in 0..16, got {n!r}")
            out += [kind] * int(n)
    elif isinstance(zones, (list, tuple)):
        out = list(zones)
    else:
        raise error("zones", f"must be a kind, a sequence of kinds or a dict, got {zones!r}")
    for kind in out:
        if kind not in ZONE_KINDS:
            raise error("zones", f"unknown zone kind {kind!r}; use {', '.join(ZONE_KINDS)}")
    if len(out) > 16:
        raise error("zones", f"at most 16 zones, got {len(out)}")
    return out


def _erode(free: np.ndarray, k: int) -> np.ndarray:
    """Cells whose whole (2k + 1)² neighbourhood is free."""
    if k <= 0:
        return free
    pad = np.pad(free, k, constant_values=False)
    out = np.ones_like(free)
    ny, nx = free.shape
    for dy in range(2 * k + 1):
        for dx in range(2 * k + 1):
            out &= pad[dy : dy + ny, dx : dx + nx]
    return out


def _place_zones(
    arena: Arena, plan: Plan, kinds: list[str], radius: float, robot_radius: float, rng
) -> list[tuple[str, float, float]]:
    """Zone centres: farthest-point sampling over geodesic distance from the start."""
    world = World(arena, seed=0)
    res = ZONE_RESOLUTION
    free = world.free_space(resolution=res)
    ny, nx = free.shape
    xs, ys = np.meshgrid((np.arange(nx) + 0.5) * res, (np.arange(ny) + 0.5) * res)
    # The whole disc lies in the open: its centre keeps `radius` from every obstacle.
    roomy = _erode(free, math.ceil(max(0.0, radius - robot_radius) / res - 1e-9))
    score = world.distance_field(plan.start[:2], resolution=res)
    region = plan.region(xs, ys) if plan.region is not None else np.zeros_like(xs, dtype=int)
    used: set[int] = set()
    placed: list[tuple[str, float, float]] = []
    for kind in kinds:
        reach = np.isfinite(score)
        for _, x, y in placed:  # discs apart, even across a wall
            reach &= np.hypot(xs - x, ys - y) >= 2 * radius
        fresh = reach & ~np.isin(region, list(used))
        if (fresh & roomy).any():
            reach = fresh
        ok = reach & roomy
        if not ok.any():
            raise error("zones", f"no room for {len(kinds)} zones of radius {radius:g} m here")
        # The region of the farthest free point (the farthest room), then among its cells
        # roomy enough and at least 85 % as far, one at random.
        s = np.where(reach & np.isin(region, np.unique(region[ok])), score, -np.inf)
        best = region[np.unravel_index(int(np.argmax(s)), s.shape)]
        s = np.where(ok & (region == best), score, -np.inf)
        pick = s >= 0.85 * s.max()
        iy, ix = np.argwhere(pick)[int(rng.integers(int(pick.sum())))]
        x, y = float(xs[iy, ix]), float(ys[iy, ix])
        placed.append((kind, x, y))
        used.add(int(region[iy, ix]))
        score = np.minimum(score, world.distance_field((x, y), resolution=res))
    return placed


def generate(kind: str, seed: int, **size: Any) -> Arena:
    """One arena of the family `kind` (`rooms`, `clutter`, `maze`, and `tartarus`, the
    published Tartarus maze's 25 configurations, seed k naming configuration k mod 25 + 1:
    `animat.compare.tartarus`) from `seed`.

    Same kind, seed and keywords, same arena (bit for bit in `to_toml()`); every one passes
    `Arena.from_dict`, starts the robot in free space and has its free space connected (but
    for the pockets behind `clutter`'s corner pillars, which the robot cannot enter).

    Keywords (lengths in metres; [bounds]):

    `rooms`: a grid of rooms joined by doors, every room reachable.

        rows=2, cols=2         rooms down and across [1, 8]
        room_width=3.5         room size along x (m) [2, 15]
        room_height=3.5        room size along y (m) [2, 15]
        wall_thickness=0.1     interior walls (m) [0.02, 0.5]
        door=0.9               door width (m), at least 2.5 robot radii
        door_at="random"       where a door sits on its wall: "random", "middle", or
                               "alternate" (the high end of even walls along a row or a
                               column of rooms, the low end of odd ones: a zigzag)
        loops=0                doors beyond a random spanning tree of the rooms
        cards=1                cue cards on each wall face of a room [1, 4]
        pillars=None           rooms with a pillar landmark [0, rooms]; None: 2 (1 when
                               there is one room)

    `clutter`: one room with pillars and boxes, some gaps narrower than the robot.

        width=6.0, height=5.0  the room (m) [2, 20]
        pillars=6              pillars (radius 0.08–0.15 m), a passage of a robot diameter
                               + 0.25 m from everything else [0, 60]
        boxes=4                boxes: thick walls 0.4–1.5 × 0.2–0.6 m, some flush against
                               the outer wall [0, 30]
        narrow=3               pillars (radius 0.1–0.14 m) 0.55–0.9 robot diameters from a
                               wall face, a box's long face or both faces of a corner [0, 20]
        cards=10               cue cards on the outer wall; each box at least 0.7 m long also
                               carries one [0, 80]

    `maze`: corridors between square cells, a perfect maze.

        rows=6, cols=6         cells down and across [2, 20]
        cell=1.0               cell side (m); corridors are cell − wall_thickness wide [0.5, 3]
        wall_thickness=0.1     (m) [0.02, 0.3]
        loops=0                walls removed beyond the perfect maze
        algorithm="dfs"        "dfs" (randomized depth-first backtracker: long corridors) or
                               "prim" (randomized Prim: many short dead ends)
        region=2               cue regions of region × region cells [1, 20]
        cards=3                cue cards per region, on distinct cells first, at most one per
                               wall face [1, 8]
        pillars=3              pillar landmarks in cell corners between two walls

    Every family:

        robot_radius=0.15      the robot's `[robot] radius` (m) [0.05, 0.5]
        zones=()               floor zones: a kind, a sequence of kinds (`("food", "water",
                               "nest")`) or a dict kind → count; discs in the reachable free
                               space, each as far as can be from the start and the zones before
                               it, in distinct rooms or maze regions while there are any (a
                               single goal in `rooms` lands in the farthest room)
        zone_radius=0.3        (m) [0.05, 2]

    Returns:
        The arena; its name spells the kind, the seed and the keywords given
        (`rooms-3-rows=1`).

    Raises:
        ParameterError: Naming the keyword, for a count that does not fit (more loops
            than walls, more obstacles than the room holds), an unknown keyword or a
            value out of its bounds.
    """
    if not isinstance(kind, str) or kind not in FAMILIES:
        raise error("kind", f"unknown arena family {kind!r}; use {', '.join(FAMILIES)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise error("seed", f"must be an integer in [0, 2^64), as the world's, got {seed!r}")
    layout, params = FAMILIES[kind]
    zones = _zone_list(size.pop("zones", None))
    p = check_params({**params, **COMMON}, size)
    rng = np.random.default_rng(int(seed))
    # The name spells the seed and the keywords given, as checked: `rooms-3-rows=1`.
    words = [f"{k}={p[k]}" for k in sorted(size)] + ([f"zones={'+'.join(zones)}"] if zones else [])
    name = "-".join([kind, str(int(seed)), *words])
    plan = layout(rng, p, name, p["robot_radius"])
    x, y, heading = plan.start
    plan.builder.robot(start=(x, y, heading), radius=p["robot_radius"])
    arena = plan.builder.build()
    if not zones:
        return arena
    for i, (zone, zx, zy) in enumerate(
        _place_zones(arena, plan, zones, p["zone_radius"], p["robot_radius"], rng)
    ):
        plan.builder.zone(zone, (zx, zy), radius=p["zone_radius"], name=f"{zone}-{i}")
    return plan.builder.build()


def _value(text: str) -> Any:
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def from_spec(spec: str) -> Arena:
    """The arena named `generated:KIND:SEED` or `generated:KIND:SEED:key=value,key=value`.

    Values are numbers or words (`door_at=alternate`); `zones` lists kinds joined by `+`
    (`zones=food+water+nest`, a kind repeated for several zones).
    """
    form = "generated:KIND:SEED or generated:KIND:SEED:key=value,key=value"
    parts = spec.split(":")
    if parts[0] != "generated" or len(parts) not in (3, 4):
        raise error("arena", f"{spec!r} is not of the form {form}")
    kind, seed = parts[1], parts[2]
    if not (seed.isascii() and seed.isdigit()):
        raise error("arena", f"the seed in {spec!r} must be a non-negative integer ({form})")
    keywords: dict[str, Any] = {}
    for item in parts[3].split(",") if len(parts) == 4 else []:
        key, eq, value = item.partition("=")
        if not eq or not key.strip() or not value.strip():
            raise error("arena", f"{item!r} in {spec!r} is not key=value ({form})")
        key, value = key.strip(), value.strip()
        if key in keywords:
            raise error("arena", f"{key!r} is given twice in {spec!r}")
        keywords[key] = value.split("+") if key == "zones" else _value(value)
    return generate(kind, int(seed), **keywords)
