"""`animat run t-maze`: choosing between goals in a T maze (paper 001, Sec. 6.2, Figs. 14–15).

By default the `t-maze` preset: the nest A at the bottom of the stem, water alone at the
end of one arm, water and food at the end of the other, equally far. A `SurvivalBrain`
(eq 4's hunger, thirst and rest driving the cognitive map of places) explores briefly with
its needs held (`explore_s`, not long enough to know both arms), then lives `hours`: its
needs send it to the sources it knows, its sated goals repel it into the rest of the maze,
and the links of the routes it uses are reinforced (eq 3, once per transition) while the
others are forgotten.

The arms are read from the arena: the arm "with both" ends at the food zone, the other at
the water zone farthest from the food along the free space; the arm whose end lies further
west is "left". A point is in an arm when it is nearer to that arm's end, along the shortest
free path, than `arm_fraction` of half the free path between the two ends (0.8: the corridor
faces of the junction on the preset). A crossing is an entry into an arm; a choice is an arm
entry that reached a food or water source of that arm. `tmaze.both_arm_fraction_last_quarter`
is the fraction of the choices of the last quarter of the life made in the arm with both
(Fig. 15: the animat ends up almost always taking it).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import Arena, ArenaError, World
from animat.config import Protocol
from animat.experiments.paper001 import figures
from animat.experiments.paper001.life import NEEDS, animat, live, require, thresholds
from animat.experiments.registry import experiment
from animat.experiments.trials import zone_mask

__all__ = ["Arms", "TMazeProtocol", "arms", "crossings", "tmaze"]

RESOLUTION = 0.1


class TMazeProtocol(Protocol):
    """A short protected exploration, then a life of `hours`."""

    hours: float = Field(3.0, gt=0, le=1000, description="the life after the exploration (h)")
    explore_s: float = Field(
        200.0,
        ge=0,
        le=10**6,
        description="the first exploration with the needs held (s of simulated time)",
    )
    arm_fraction: float = Field(
        0.8,
        gt=0,
        lt=1,
        description="a point is in an arm within this fraction of half the free path between "
        "the two arms' ends (0-1)",
    )


@dataclass(frozen=True)
class Arms:
    """The two arms of a T maze, read from its zones."""

    ends: dict[str, tuple[float, float]]
    """Each arm's end ('left', 'right'): its source's centre (m)."""
    both: str
    """The arm with food and water."""
    fields: dict[str, np.ndarray]
    """The shortest free path from each end (m) on a `RESOLUTION` grid."""
    reach: float
    """A point is in an arm nearer than this to its end (m)."""

    def arm_of(self, x: float, y: float) -> str | None:
        """'left', 'right' or None (the stem or the junction)."""
        for arm, f in self.fields.items():
            rows, cols = f.shape
            i = min(max(int(y / RESOLUTION), 0), rows - 1)
            j = min(max(int(x / RESOLUTION), 0), cols - 1)
            if f[i, j] < self.reach:
                return arm
        return None


def arms(arena: Arena, fraction: float = 0.8) -> Arms:
    """The arms of `arena`: the one with both ends at the food zone, the other at the water
    zone farthest from it along the free space. An arena without food, or without a water
    zone apart from the food, is an `ArenaError`."""
    kinds = require(arena, ("nest", "food", "water"), "t-maze")
    zones = arena.to_dict()["zones"]
    world = World(arena)
    food = tuple(zones[kinds["food"][0]]["at"])
    from_food = world.distance_field(food, resolution=RESOLUTION)

    def far(i: int) -> float:
        # The zone's nearest reachable cell: its centre may lie too near a wall for the body.
        v = from_food[zone_mask(zones[i], from_food.shape, RESOLUTION)]
        v = v[np.isfinite(v)]
        return float(v.min()) if len(v) else -1.0

    other_i = max(kinds["water"], key=far)
    other = tuple(zones[other_i]["at"])
    gap = far(other_i)
    if gap < 0:
        e = ArenaError(
            f"arena: t-maze needs a water zone the robot can reach; in {arena.name!r} no "
            "water zone covers free space reachable from the food"
        )
        e.field = "arena"
        raise e
    if gap <= 1.0:
        e = ArenaError(
            "arena: t-maze needs a water zone in the other arm, away from the food; the "
            f"arena {arena.name!r} has its water zones within {max(gap, 0):.2f} m of the food"
        )
        e.field = "arena"
        raise e
    both = "left" if food[0] < other[0] else "right"
    ends = {both: food, ("right" if both == "left" else "left"): other}
    fields = {a: world.distance_field(p, resolution=RESOLUTION) for a, p in ends.items()}
    return Arms(ends=ends, both=both, fields=fields, reach=fraction * gap / 2)


def crossings(xy: np.ndarray, maze: Arms) -> list[tuple[int, str]]:
    """(step, arm) of every entry into an arm."""
    out: list[tuple[int, str]] = []
    before: str | None = None
    for k, (x, y) in enumerate(xy):
        arm = maze.arm_of(float(x), float(y))
        if arm is not None and arm != before:
            out.append((k, arm))
        before = arm
    return out


def _fraction(entries: list[str], arm: str) -> float | None:
    return sum(a == arm for a in entries) / len(entries) if entries else None


@experiment(
    "t-maze",
    summary="a life in a T maze: the arm with food and water wins the choices",
    paper="001",
    protocol=TMazeProtocol,
    brain="SurvivalBrain",
    arena="t-maze",
    needs="zones of kind nest, food and water: the food (with water) at one arm's end, "
    "water alone farther along the free space, landmarks seen from them",
    interface=("set_living",),
)
def tmaze(run: Any) -> dict[str, Any]:
    """Explores briefly, lives; the summary: the choices per arm by quarter of the life,
    the motivated and water-only choices, crossings, comfort, deaths."""
    p: TMazeProtocol = run.protocol
    maze = arms(run.arena, p.arm_fraction)
    kinds = require(run.arena, ("nest", "food", "water"), "t-maze")
    zones = run.arena.to_dict()["zones"]
    t0 = time.perf_counter()
    world = run.world()
    brain = animat(run, kinds, danger=False)
    life = live(run, world, brain, hours=p.hours, explore_s=p.explore_s, explore_max_s=p.explore_s)
    alive = int(life.alive.sum())
    cross = crossings(life.pose[:alive, :2], maze)
    # The choices: the arm entries that reached a food or water source of that arm
    # before the animat left it (trips to a source, not wandering).
    arm_of_zone = {i: maze.arm_of(*zones[i]["at"]) for i in kinds["food"] + kinds["water"]}
    visits = [
        (k, arm_of_zone[int(v)])
        for k, name, v in life.events
        if name == "zone.enter" and int(v) in arm_of_zone and k < alive
    ]
    ends = [k for k, _ in cross[1:]] + ([alive] if cross else [])
    chosen = [
        (k, a)
        for (k, a), end in zip(cross, ends, strict=True)
        if any(k <= s < end and va == a for s, va in visits)
    ]
    # The choices made with a food or water need on (Sec. 6.2's motivated choices), and
    # those with water alone on (both arms satisfy it: the route's reinforcement decides).
    need_on = life.motivation[:alive, :2] > 0
    motivated = [a for k, a in chosen if need_on[k].any()]
    water_only = [a for k, a in chosen if need_on[k, 1] and not need_on[k, 0]]
    q = alive / 4
    quarters = [[a for k, a in chosen if i * q <= k < (i + 1) * q] for i in range(4)]
    every = [[a for k, a in cross if i * q <= k < (i + 1) * q] for i in range(4)]
    lt, ht, _ = thresholds(brain)
    comfort = life.comfort(lt, ht)
    both = maze.both
    summary: dict[str, Any] = {
        "experiment": "t-maze",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "tmaze.hours": p.hours,
        "tmaze.both_arm": both,
        "tmaze.both_arm_fraction_last_quarter": _fraction(quarters[3], both),
        "tmaze.both_arm_fraction_quarters": [_fraction(x, both) for x in quarters],
        "tmaze.choices": len(chosen),
        "tmaze.choices_with_need": len(motivated),
        "tmaze.choices_with_need_both_arm_fraction": _fraction(motivated, both),
        "tmaze.water_only_choices": len(water_only),
        "tmaze.water_only_both_arm_fraction": _fraction(water_only, both),
        "tmaze.need_on_fraction": float(need_on.any(axis=1).mean()) if alive else 0.0,
        "tmaze.all_crossings_both_arm_fraction_quarters": [_fraction(x, both) for x in every],
        "tmaze.crossings_left": sum(a == "left" for _, a in cross),
        "tmaze.crossings_right": sum(a == "right" for _, a in cross),
        "tmaze.time_alive_s": life.time_alive_s,
        "tmaze.deaths": int(life.died),
        **{f"tmaze.comfort_fraction.{n}": comfort[n] for n in NEEDS},
        "tmaze.goals": {n: len(g) for n, g in zip(NEEDS, brain.goals, strict=True)},
        "tmaze.map_places": brain.place_count,
        "tmaze.map_links": brain.link_count,
    }
    summary["timing.total_s"] = time.perf_counter() - t0
    if run.folder is not None:
        run.folder.write_json("crossings.json", [{"step": k, "arm": a} for k, a in cross])
        brain.save(run.folder.file("brain.json"))
    figures.tmaze_figure(run, life.pose[:alive, :2], cross, both, life.dt)
    return summary
