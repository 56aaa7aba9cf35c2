"""The comparison's tasks: each a protocol over the configuration model, registered as an
experiment (`animat run compare-homing --help`), so `animat sweep` and `animat compare`
run it with any brain that has an adapter (`animat.compare.adapters`).

Every task has the same three phases: a walk without reward of `explore_s` simulated
seconds (latent learning for the brains that learn from it); the goal made known
(discovered where the walk ends, or a goal zone of the arena); then trials from starts,
each ending within `goal_radius` of the goal or at the timeout (the one trial runner,
`animat.experiments.trials`). The tasks differ in their arenas, goal and starts:

- `homing` (paper 000, Fig. 11): the goal is where the walk ends; the starts are spread
  over the space the walk visited, at least `min_start_distance` m from the goal;
- `rooms` (paper 001's detour): two- to four-room arenas (`generated:rooms:...`); the goal
  is the arena's goal zone (in the room farthest from the start); the starts at least
  `min_start_distance` m away along the free path, most of them behind a wall;
- `tartarus` (de Cothi et al. 2022): a configuration of the Tartarus maze
  (`generated:tartarus:K`), the goal module, the ten published starts in order, the time
  limit scaled to the module (`animat.compare.tartarus`); the measure is the paper's: the
  proportion of trials reaching the goal, beside the published rats, humans and agents.

The summary's keys are the same for every task: `success_rate` (the fraction of trials
reaching the goal), `path_ratio` (median over successful trials of the path length over
the shortest way into the goal disc, the geodesic distance less `goal_radius`), `spl`
(success weighted by path length, Anderson et al. 2018, "On evaluation of embodied
navigation agents"), `time_to_goal_s` (median over successful trials), `learning_min`
(simulated minutes of the brain's own experience, its walk and the trials before, until
its first success), `memory_kb` (the size of its saved state), `timing.ms_per_sim_s`
(wall-clock milliseconds per simulated second).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from animat.compare import tartarus
from animat.compare.adapters import adapter_class
from animat.config import Protocol, parameter_error
from animat.experiments.common import grid
from animat.experiments.registry import experiment
from animat.experiments.trials import GOAL_RADIUS, draw_starts, resolve_goal, run_trials

__all__ = [
    "TASKS",
    "HomingProtocol",
    "RoomsProtocol",
    "Task",
    "TartarusProtocol",
    "Walked",
    "walk_first",
]


class TaskProtocol(Protocol):
    """What every task has."""

    explore_s: float = Field(
        600.0, ge=0, le=86400, description="the unrewarded walk before the trials (s, simulated)"
    )
    goal_radius: float = Field(
        GOAL_RADIUS, gt=0, le=2, description="a trial succeeds within this distance (m)"
    )


class HomingProtocol(TaskProtocol):
    """Latent learning, then homing to where the walk ended."""

    trials: int = Field(8, gt=0, le=256, description="homing trials")
    timeout_s: float = Field(120.0, gt=0, le=3600, description="longest trial (s, simulated)")
    min_start_distance: float = Field(
        1.5, ge=0, le=50, description="starts are this far from the goal at least (m, geodesic)"
    )


class RoomsProtocol(TaskProtocol):
    """A goal zone behind a wall."""

    trials: int = Field(8, gt=0, le=256, description="trials")
    timeout_s: float = Field(180.0, gt=0, le=3600, description="longest trial (s, simulated)")
    min_start_distance: float = Field(
        3.0, ge=0, le=50, description="starts are this far from the goal at least (m, geodesic)"
    )
    goal: str = Field("goal", description="the goal zone's name or kind")


class TartarusProtocol(TaskProtocol):
    """One configuration of the Tartarus maze, its ten published starts."""

    explore_s: float = Field(
        300.0, ge=0, le=86400, description="the unrewarded walk before the trials (s, simulated)"
    )
    time_limit_s: float | None = Field(
        None,
        gt=0,
        le=3600,
        description="longest trial (s, simulated; default: the paper's 45 s × module / 0.2 m)",
    )


@dataclass(frozen=True)
class Task:
    """One task of the comparison."""

    name: str
    """Its name in `animat compare --tasks`."""
    experiment: str
    """The experiment it is registered as."""
    arenas: tuple[str, ...]
    """The arenas of the small default comparison."""
    full: tuple[str, ...]
    """The arenas of the full suite."""


#: Every task, by name.
TASKS: dict[str, Task] = {}


def _goal_zone(arena: Any, name: str, field: str) -> tuple[tuple[float, float], int]:
    """The centre and index of the zone named (or of the kind) `name`; an `ArenaError` on
    `field`, the task's option that named it, when the arena lacks it or it is out of
    reach."""
    goal = resolve_goal(arena, name, field=field)
    zones = arena.to_dict().get("zones", [])
    index = next(
        i
        for i, z in enumerate(zones)
        if (z.get("name") == name or z["kind"] == name)
        and (float(z["at"][0]), float(z["at"][1])) == goal
    )
    return goal, index


def measures(outcomes: list[Any], radius: float, goal: tuple[float, float]) -> dict[str, Any]:
    """The trials' `success_rate`, `path_ratio`, `spl`, `time_to_goal_s` and
    `blocked_fraction` (starts whose straight line to the goal is blocked)."""
    ok = [o for o in outcomes if o.success]
    # The shortest way into the goal disc is the geodesic less the radius; SPL is success
    # weighted by (shortest / max(path, shortest)), Anderson et al. 2018's navigation measure.
    shortest = [max(o.geodesic_m - radius, 1e-9) for o in outcomes]
    spl = [
        s / max(o.path_m, s) if o.success else 0.0 for o, s in zip(outcomes, shortest, strict=True)
    ]
    ratios = [o.path_m / (o.geodesic_m - radius) for o in ok if o.geodesic_m > 2 * radius]
    blocked = [
        o.geodesic_m > float(np.hypot(o.start[0] - goal[0], o.start[1] - goal[1])) + 0.05
        for o in outcomes
    ]
    return {
        "success_rate": len(ok) / len(outcomes),
        "path_ratio": float(np.median(ratios)) if ratios else None,
        "spl": float(np.mean(spl)),
        "time_to_goal_s": float(np.median([o.time_s for o in ok])) if ok else None,
        "blocked_fraction": float(np.mean(blocked)),
    }


@dataclass
class Walked:
    """A change task's start: the brain's adapter, the world, and the unrewarded walk."""

    adapter: Any
    world: Any
    walked: int
    """Steps walked."""
    walk: np.ndarray | None
    """The walk's positions (N, 2), None without one."""
    end: tuple[float, float]
    """Where the walk ended (`Adapter.walk_end`)."""
    radius: float
    """A trial's success radius for this brain (`Adapter.goal_radius`)."""
    t0: float
    """When the task began (`time.perf_counter()`)."""

    def summary(self, run: Any, task: str, outcomes: list[Any]) -> dict[str, Any]:
        """The keys every task reports but its measures: who ran where, the walk, the
        memory, the timing (`outcomes`: every trial of the task)."""
        wall = time.perf_counter() - self.t0
        dt = self.world.dt
        sim_s = self.walked * dt + sum(o.time_s for o in outcomes)
        memory = self.adapter.memory_bytes()
        return {
            "task": task,
            "brain": run.config.brain["class"],
            "front_end": str(run.config.brain.get("front_end", "")),
            "interface": ",".join(sorted(self.adapter.implements)),
            "arena": run.arena.name,
            "seed": run.config.seed,
            "explore_min": self.walked * dt / 60.0,
            "memory_kb": memory / 1024.0 if memory is not None else None,
            "training_env_steps": self.adapter.training_steps(),
            "timing.wall_s": wall,
            "timing.ms_per_sim_s": 1000.0 * wall / sim_s if sim_s > 0 else None,
        }


def walk_first(run: Any, task: str, **overrides: Any) -> Walked:
    """The brain of the run (with `overrides` over its parameters) through its adapter,
    refused with the reason if it cannot run `task`, after the task's unrewarded walk."""
    name = run.config.brain["class"]
    adapter_type = adapter_class(name)
    reason = adapter_type.unable(task)
    if reason is not None:
        raise parameter_error("brain.class", f"{name} cannot run {task}: {reason}")
    world, adapter = adapter_type.build(run, **overrides)
    t0 = time.perf_counter()
    parts = adapter.explore(world, int(round(run.protocol.explore_s / world.dt)), None)
    walk = adapter.walked(parts)
    radius = adapter.goal_radius(run.protocol.goal_radius)
    end = adapter.walk_end(world)
    return Walked(
        adapter, world, sum(len(t) for t in parts), walk if len(walk) else None, end, radius, t0
    )


def _episode(
    run: Any,
    task: str,
    *,
    zone_goal: str | None,
    starts: Callable[[Any, tuple[float, float], np.ndarray], list[tuple[float, float, float]]],
    timeout_s: float,
    arena: Any = None,
    zone_field: str = "protocol.goal",
) -> dict[str, Any]:
    """The three phases, measured (the body shared by every task), in the run's arena or
    `arena`; `zone_field` is the option that named `zone_goal`, for its errors."""
    p = run.protocol
    name = run.config.brain["class"]
    adapter_type = adapter_class(name)
    reason = adapter_type.unable(task)
    if reason is not None:
        raise parameter_error("brain.class", f"{name} cannot run {task}: {reason}")
    arena = arena if arena is not None else run.arena
    goal, zone = (None, None) if zone_goal is None else _goal_zone(arena, zone_goal, zone_field)
    world, adapter = adapter_type.build(run, arena)
    dt = world.dt
    t0 = time.perf_counter()
    parts = adapter.explore(world, int(round(p.explore_s / dt)), zone)
    walked = sum(len(t) for t in parts)
    if goal is None:  # discovered where the walk ends
        goal = adapter.walk_end(world)
    walk = adapter.walked(parts)
    radius = adapter.goal_radius(p.goal_radius)
    learned_goal = adapter.learned_goal()
    adapter.goal_field = zone_field
    adapter.set_goal(world, goal, zone)
    trial_starts = starts(world, goal, walk)
    outcomes, _ = run_trials(
        run, world, adapter.brain, trial_starts, goal, radius=radius, timeout_s=timeout_s
    )
    wall = time.perf_counter() - t0
    learns = "explore" in adapter.implements
    experience = (walked * dt if learns else 0.0) + adapter.training_s()
    first = None
    for o in outcomes:
        if o.success:
            first = experience
            break
        experience += o.time_s
    sim_s = walked * dt + sum(o.time_s for o in outcomes)
    memory = adapter.memory_bytes()
    summary: dict[str, Any] = {
        "task": task,
        "brain": name,
        "front_end": str(run.config.brain.get("front_end", "")),
        "interface": ",".join(sorted(adapter.implements)),
        "arena": run.arena.name,
        "seed": run.config.seed,
        "goal": [goal[0], goal[1]],
        "goal_learned": bool(learned_goal),
        "trials": len(outcomes),
        "goal_radius": radius,
        **measures(outcomes, radius, goal),
        "learning_min": first / 60.0 if first is not None else None,
        "explore_min": walked * dt / 60.0,
        "explore_coverage": world.coverage(walk, resolution=grid(world, 0.1)) if len(walk) else 0.0,
        "memory_kb": memory / 1024.0 if memory is not None else None,
        "training_env_steps": adapter.training_steps(),
        "outcomes": [o.success for o in outcomes],
        "timing.wall_s": wall,
        "timing.ms_per_sim_s": 1000.0 * wall / sim_s if sim_s > 0 else None,
    }
    return summary


def _register(
    name: str, *, summary: str, protocol: type[Protocol], arena: str, needs: str, arenas, full
):
    TASKS[name] = Task(name, f"compare-{name}", tuple(arenas), tuple(full))
    return experiment(
        f"compare-{name}",
        summary=summary,
        paper=None,
        protocol=protocol,
        brain="TransitionBrain",
        arena=arena,
        needs=needs,
    )


@_register(
    "homing",
    summary="comparison task: latent learning on a walk, then homing to where it ended",
    protocol=HomingProtocol,
    arena="open-field",
    needs="free space reachable from where the walk ends",
    arenas=("open-field",),
    full=("open-field", "generated:clutter:0", "generated:clutter:1", "generated:rooms:0"),
)
def homing(run: Any) -> dict[str, Any]:
    """Walk, goal where the walk ends, homing from starts over the walked space."""
    p: HomingProtocol = run.protocol

    def starts(world: Any, goal: tuple[float, float], walk: np.ndarray) -> list:
        return draw_starts(
            world,
            goal,
            p.trials,
            run.rng,
            min_distance=p.min_start_distance,
            among=walk if len(walk) else None,
        )

    return _episode(run, "homing", zone_goal=None, starts=starts, timeout_s=p.timeout_s)


def _reseeded(spec: str, by: int) -> str:
    """A generated arena's spec with its seed `by` more (`generated:KIND:SEED:...`)."""
    parts = spec.split(":")
    parts[2] = str(int(parts[2]) + by)
    return ":".join(parts)


ROOMS = (
    "generated:rooms:1:rows=1,cols=2,zones=goal",
    "generated:rooms:2:rows=1,cols=3,zones=goal",
    "generated:rooms:3:rows=2,cols=2,zones=goal",
)


@_register(
    "rooms",
    summary="comparison task: a goal zone behind a wall in a two- to four-room arena",
    protocol=RoomsProtocol,
    arena=ROOMS[0],
    needs="a goal zone (protocol.goal: its name or kind)",
    arenas=ROOMS[:1],
    full=ROOMS + tuple(_reseeded(r, 3) for r in ROOMS),
)
def rooms(run: Any) -> dict[str, Any]:
    """Walk, the goal zone, trials from starts far from it along the free path."""
    p: RoomsProtocol = run.protocol

    def starts(world: Any, goal: tuple[float, float], walk: np.ndarray) -> list:
        return draw_starts(world, goal, p.trials, run.rng, min_distance=p.min_start_distance)

    return _episode(run, "rooms", zone_goal=p.goal, starts=starts, timeout_s=p.timeout_s)


@_register(
    "tartarus",
    summary="comparison task: a Tartarus maze configuration (de Cothi et al. 2022), its "
    "published starts, beside the rats', humans' and agents' proportions reaching the goal",
    protocol=TartarusProtocol,
    arena=tartarus.spec(1),
    needs="a Tartarus maze: generated:tartarus:SEED (configuration SEED + 1, 0..24)",
    arenas=tuple(tartarus.spec(k) for k in (1, 13)),
    full=tuple(tartarus.spec(k) for k in tartarus.CONFIGURATIONS),
)
def tartarus_task(run: Any) -> dict[str, Any]:
    """Walk, the goal module, the ten published starts in order."""
    p: TartarusProtocol = run.protocol
    k, module = tartarus.recognise(run.arena)
    arena, _ = tartarus.with_goal(run.arena, module)
    limit = p.time_limit_s if p.time_limit_s is not None else tartarus.time_limit(module)

    def starts(world: Any, goal: tuple[float, float], walk: np.ndarray) -> list:
        return [
            (x, y, float(run.rng.uniform(-np.pi, np.pi))) for x, y in tartarus.starts(k, module)
        ]

    summary = _episode(
        run,
        "tartarus",
        zone_goal="goal",
        starts=starts,
        timeout_s=limit,
        arena=arena,
        zone_field="arena",  # the maze's goal module, not an option
    )
    summary["configuration"] = k
    summary["time_limit_s"] = limit
    for group, value in tartarus.published(k).items():
        summary[f"published.{group}"] = value
    return summary
