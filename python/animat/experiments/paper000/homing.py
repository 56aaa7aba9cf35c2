"""`animat run homing`: paper 000's experiment (Giovannangeli & Gaussier, Section IV).

A random walk with latent learning (place cells, transitions, the cognitive map,
movements): `protocol.iterations` brain iterations, or by default 267 per m² of the free
space reachable from the start (240 s per m² at the default period) and at least the
paper's 3,000 (45 minutes). The goal is discovered where the walk ends
(`protocol.goal` unset, as in the paper), or, for a goal given as a point or a zone's
name, the first time the robot passes within `protocol.discovery_radius` of it (the walk
goes on afterwards, and is extended if it has not passed there). Then the drive is
switched on and the robot is put at `protocol.trials` starts spread over the explored,
reachable free space, at least `protocol.min_start_distance` from the goal along the
shortest free path, for one homing trial each (`animat.experiments.trials`).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import Arena
from animat.config import Protocol, parameter_error
from animat.experiments.common import brain_period, grid
from animat.experiments.registry import experiment
from animat.experiments.traces import concat_traces
from animat.experiments.trials import (
    GOAL_RADIUS,
    draw_starts,
    require_landmarks,
    resolve_goal,
    run_trials,
    summarize,
)

__all__ = [
    "DEFAULT_PERIOD",
    "ITERATIONS_PER_M2",
    "PAPER_ITERATIONS",
    "HomingProtocol",
    "check_arena",
    "discovery_radius",
    "homing",
    "walk_iterations",
    "walk_steps",
]

#: A brain without a `period` parameter is taken to iterate this often (s): the paper's
#: 3,000 iterations in 45 minutes.
DEFAULT_PERIOD = 0.9
#: The paper's walk (iterations), the shortest default walk.
PAPER_ITERATIONS = 3000
#: The default walk's iterations per m² of reachable free space: 240 simulated seconds per
#: m² at the default period, the detour's exploration (paper 001: 480 iterations of 0.5 s).
#: The paper's 3,000 in its 7 x 7 m room are 68 per m²: that walk covers 0.84 of the room
#: and 0.77-0.86 of generated mazes (docs/reproduction.md, Generality).
ITERATIONS_PER_M2 = 267.0


class HomingProtocol(Protocol):
    """The walk, the goal and the homing trials."""

    iterations: int | None = Field(
        None,
        gt=0,
        le=10**7,
        description="brain iterations of the exploration walk (one every brain.period s); "
        "none: iterations_per_m2 times the free area reachable from the start, and at least "
        "the paper's 3,000 (45 minutes at 0.9 s)",
    )
    iterations_per_m2: float = Field(
        ITERATIONS_PER_M2,
        ge=0,
        le=10**5,
        description="without iterations, the walk's iterations per square metre of the free "
        "space reachable from the start (267 x 0.9 s = 240 s per m^2, the detour's "
        "exploration), at least 3,000; 0: the paper's 3,000 whatever the area",
    )
    trials: int = Field(16, gt=0, le=10**4, description="homing trials, one from each start")
    timeout: float = Field(
        240.0, gt=0, le=86400, description="the longest homing trial (s of simulated time)"
    )
    goal: tuple[float, float] | str | None = Field(
        None,
        description="the goal: x,y (m), a zone's name or kind (its centre), or none: "
        "where the walk ends",
    )
    goal_radius: float = Field(
        GOAL_RADIUS,
        gt=0,
        le=10,
        description="a trial succeeds when the robot's centre comes this close to the goal (m)",
    )
    discovery_radius: float | None = Field(
        None,
        gt=0,
        le=10,
        description="a given goal is discovered the first time the robot's centre passes "
        "this close to it during the walk (m; none: the goal zone's radius, or 0.15 m "
        "for a point)",
    )
    goal_search: float = Field(
        2.0,
        ge=0,
        le=100,
        description="a walk that has not passed the given goal goes on for at most this "
        "many times its length",
    )
    min_start_distance: float = Field(
        1.0,
        ge=0,
        le=1000,
        description="starts are at least this far from the goal along the shortest free path (m)",
    )


#: The longest walk (world steps), as `explore` bounds its `protocol.steps`.
MAX_WALK_STEPS = 10**9


def walk_iterations(p: HomingProtocol, world: Any) -> int:
    """The walk's brain iterations: `p.iterations` if given, else `p.iterations_per_m2`
    times the free area reachable from the robot's pose in `world`, and at least the
    paper's 3,000."""
    if p.iterations is not None:
        # A run folder's config.toml writes the default rate beside a given count; 0 (the
        # rate of configurations written before the walk was scaled) means the same.
        if p.iterations_per_m2 not in (0.0, ITERATIONS_PER_M2):
            raise parameter_error(
                "protocol.iterations_per_m2", "give iterations or iterations_per_m2, not both"
            )
        return p.iterations
    x, y, _ = world.pose
    res = grid(world, 0.1)
    reach = np.isfinite(world.distance_field((x, y), resolution=res))
    area = float(reach.sum()) * res * res
    return max(PAPER_ITERATIONS, int(np.ceil(p.iterations_per_m2 * area)))


def walk_steps(run: Any, brain: Any, world: Any) -> tuple[int, int]:
    """The exploration's length: (iterations, world steps). `protocol.iterations` if given,
    else `protocol.iterations_per_m2` times the free area reachable from the start, and at
    least the paper's 3,000."""
    p: HomingProtocol = run.protocol
    period = brain_period(
        run.config.dt,
        getattr(brain, "params", None),
        "the walk would run fewer iterations than protocol.iterations",
        default=DEFAULT_PERIOD,
    )
    iterations = walk_iterations(p, world)
    steps = iterations * period / run.config.dt
    if not steps <= MAX_WALK_STEPS:
        # Past a float's integers (brain.period = 1e30) the count is no count at all.
        raise parameter_error(
            "brain.period",
            f"{iterations} iterations of {period:g} s at dt = {run.config.dt:g} s make "
            f"{steps:.3g} world steps, more than {MAX_WALK_STEPS:.0e}: a shorter period or "
            "fewer protocol.iterations",
        )
    return iterations, max(1, int(round(steps)))


#: What homing needs from an arena for a front end: landmarks to see, for the landmark and
#: the visual front ends (the check the protocols share).
check_arena = require_landmarks


#: A goal given as a point is discovered within this distance of it (m).
POINT_DISCOVERY = 0.15


def discovery_radius(arena: Arena, p: HomingProtocol) -> float:
    """How near the walk must pass a given goal to discover it: the protocol's, else the
    radius of the zone it names (half the smaller side of a rectangle), else 0.15 m."""
    if p.discovery_radius is not None:
        return p.discovery_radius
    if isinstance(p.goal, str):
        zones = arena.to_dict().get("zones", [])
        named = [z for z in zones if z.get("name") == p.goal] or [
            z for z in zones if z["kind"] == p.goal
        ]
        if named:
            z = named[0]
            return float(z["radius"]) if z.get("radius") is not None else min(z["size"]) / 2
    return POINT_DISCOVERY


def _walk(run: Any, world: Any, brain: Any, steps: int, goal: tuple[float, float] | None):
    """The exploration walk; the goal discovered (a given one on the way, else at the
    end). Returns the walk's traces and the goal point."""
    p: HomingProtocol = run.protocol
    every = run.camera_every(max(1, steps // 60))
    if goal is None:
        walk = run.simulate(world, brain, steps, phase="explore", camera_every=every)
        brain.discover_goal(world)
        x, y, _ = world.pose
        return [walk], (float(x), float(y))
    gx, gy = goal
    radius = discovery_radius(run.arena, p)
    near = (gx, gy, radius)

    def at_goal() -> bool:
        x, y, _ = world.pose
        return bool(np.hypot(x - gx, y - gy) <= radius)

    parts = [run.simulate(world, brain, steps, phase="explore", camera_every=every, stop_at=near)]
    if at_goal():
        brain.discover_goal(world)
        left = steps - len(parts[0])
        if left > 0:
            parts.append(run.simulate(world, brain, left, phase="explore", camera_every=every))
        return parts, goal
    extra = int(round(p.goal_search * steps))
    if extra > 0:
        parts.append(
            run.simulate(world, brain, extra, phase="goal search", camera_every=every, stop_at=near)
        )
    if not at_goal():
        raise parameter_error(
            "protocol.goal",
            f"the walk never came within {radius:g} m of ({gx:g}, {gy:g}) "
            f"(in {steps + extra} steps; see protocol.goal_search)",
        )
    brain.discover_goal(world)
    return parts, goal


def _count(brain: Any, name: str) -> int | None:
    v = getattr(brain, name, None)
    return int(v) if isinstance(v, (int, np.integer)) else None


@experiment(
    "homing",
    summary="latent learning of a cognitive map of transitions, then planned homing",
    paper="000",
    protocol=HomingProtocol,
    brain="TransitionBrain",
    arena="open-field",
    needs="landmarks to see (cue cards or pillars) for the landmark and visual front ends; "
    "the zone protocol.goal names, or free space at the point it gives",
    interface=("discover_goal", "motivate", "reset"),
)
def homing(run: Any) -> dict[str, Any]:
    """The walk, the goal's discovery, the homing trials. The summary: the learned sizes
    (`place_cells`, `transitions`, `synapses`, `landmarks`), `explore.coverage`,
    `homing.trials`, `.success_rate`, `.path_ratio_median`, `.steps_median`,
    `.time_median_s`, and timings; `trials.json` holds every trial's outcome."""
    p: HomingProtocol = run.protocol
    brain = run.brain()
    front_end = getattr(brain, "front_end", None)
    front_end = front_end if isinstance(front_end, str) else None
    check_arena(run.arena, front_end)
    goal = resolve_goal(run.arena, p.goal)
    world = run.world()
    iterations, steps = walk_steps(run, brain, world)

    t0 = time.perf_counter()
    parts, goal = _walk(run, world, brain, steps, goal)
    explore_s = time.perf_counter() - t0
    walk = parts[0] if len(parts) == 1 else concat_traces(parts)
    learned = {
        "place_cells": _count(brain, "place_count"),
        "transitions": _count(brain, "transition_count"),
        "synapses": _count(brain, "synapse_count"),
        "landmarks": _count(brain, "landmark_count"),
    }
    coverage = world.coverage(walk.pose, resolution=grid(world, 0.1))

    brain.motivate(0, 1.0)
    starts = draw_starts(
        world, goal, p.trials, run.rng, min_distance=p.min_start_distance, among=walk.pose
    )
    t1 = time.perf_counter()
    outcomes, trials = run_trials(
        run, world, brain, starts, goal, radius=p.goal_radius, timeout_s=p.timeout
    )
    homing_s = time.perf_counter() - t1
    summary: dict[str, Any] = {
        "experiment": "homing",
        "arena": run.arena.name,
        "front_end": front_end,
        "seed": run.config.seed,
        "iterations": iterations,
        "steps": steps,
        "goal": [float(goal[0]), float(goal[1])],
        **learned,
        "explore.coverage": coverage,
        **summarize(outcomes, "homing"),
        "timing.explore_s": explore_s,
        "timing.homing_s": homing_s,
    }
    if run.folder is not None:
        from animat.experiments.paper000 import figures

        run.folder.write_json("trials.json", [o.to_dict() for o in outcomes])
        if hasattr(brain, "save"):
            brain.save(run.folder.file("brain.json"))
        figures.save_all(run, world, brain, walk, outcomes, trials, goal)
    if run.recording:
        from animat.experiments.paper000.recording import record_homing

        record_homing(run, concat_traces([*parts, *trials]), brain, goal)
    return summary
