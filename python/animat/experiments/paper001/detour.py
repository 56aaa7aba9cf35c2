"""`animat run detour`: PerAc homing against the cognitive map of places (paper 001, Sec. 5).

The goal (`protocol.goal`: a point, or a zone's name or kind; by default the arena's goal
zone) is put where it cannot be reached in a straight line: the starts are drawn over the
free space reachable from the goal, at least `min_start_distance` away along the shortest
free path, and (with `blocked_only`) only where a wall stands on the straight line to it.
(a) PerAc alone (the contrast, `protocol.contrast`): places taught around the goal ("turn
back and look", as `animat run perac`), then homing from those starts. (b) The cognitive
map (the configured brain, a `MapBrain`): it explores (no motivation: random headings, a
new one on entering another place) for `explore_iterations` iterations (by default
`explore_per_m2` per square metre of the reachable free space), the place recognised at
the goal is made the goal, PerAc's places are taught around the goal as in (a), then
homing from the same starts by goal diffusion and sub-goals, the PerAc places taking over
in the goal's place. A trial ends within `goal_radius` of the goal or after `timeout_s`.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import ArenaError, ParameterError, World
from animat.config import Protocol, parameter_error
from animat.experiments.common import brain_period, grid
from animat.experiments.paper001.perac import teach
from animat.experiments.registry import experiment
from animat.experiments.trials import (
    GOAL_RADIUS,
    draw_starts,
    require_landmarks,
    resolve_goal,
    run_trials,
    summarize,
)

__all__ = ["DetourProtocol", "blocked_cells", "detour", "place_positions"]


class DetourProtocol(Protocol):
    """Exploration, then homing trials behind a wall for PerAc alone and for the map."""

    trials: int = Field(16, gt=0, le=10_000, description="homing trials per brain (count)")
    goal: list[float] | str = Field(
        "goal", description="the goal: a point [x, y] (m), or a zone's name or kind"
    )
    min_start_distance: float = Field(
        3.0,
        ge=0,
        le=1000,
        description="starts are at least this far from the goal along the shortest free path (m)",
    )
    blocked_only: bool = Field(
        True,
        description="start only where a wall stands on the straight line to the goal (the "
        "shortest free path at least 1.15 times the straight line + 0.2 m)",
    )
    explore_iterations: int | None = Field(
        None,
        gt=0,
        le=10**7,
        description="the map's exploration in brain iterations (0.5 s each; default: "
        "explore_per_m2 per m² of reachable free space)",
    )
    explore_per_m2: float = Field(
        480.0,
        gt=0,
        le=10**5,
        description="exploration iterations per m² of reachable free space, when "
        "explore_iterations is not given (about 16,300 on two-rooms: 33.9 m²)",
    )
    timeout_s: float = Field(400.0, gt=0, le=10**6, description="the longest trial (s)")
    goal_radius: float = Field(
        GOAL_RADIUS, gt=0, le=10, description="a trial succeeds within this of the goal (m)"
    )
    contrast: str = Field(
        "PerAcBrain", description="the brain of (a), taught around the goal (a brain's name)"
    )


def blocked_cells(
    world: World, goal: tuple[float, float], min_distance: float, resolution: float | None = None
) -> np.ndarray:
    """Centres (N, 2) of the reachable cells at least `min_distance` from `goal` along
    the shortest free path, from which that path is at least 15 % + 0.2 m longer than
    the straight line (a wall stands between them and the goal). The grid: `resolution`,
    by default 0.1 m (coarser in an arena too large for it)."""
    resolution = resolution or grid(world, 0.1)
    field = world.distance_field(goal, resolution=resolution)
    iy, ix = np.nonzero(np.isfinite(field) & (field >= min_distance))
    xy = np.column_stack([(ix + 0.5) * resolution, (iy + 0.5) * resolution])
    straight = np.hypot(xy[:, 0] - goal[0], xy[:, 1] - goal[1])
    return xy[field[iy, ix] > 1.15 * straight + 0.2]


def place_positions(trace: Any, channel: str = "map.places") -> np.ndarray:
    """Where each place was recruited: the pose at the step its count rose."""
    counts = np.asarray(trace.channels[channel])[:, 0]
    steps = trace.channel_steps(channel)
    pose_at = {int(s): p for s, p in zip(trace.step, trace.pose, strict=True)}
    out = []
    prev = 0
    for s, c in zip(steps, counts, strict=True):
        while prev < int(c):
            out.append(pose_at[int(s)][:2])
            prev += 1
    return np.array(out).reshape(-1, 2)


def _starts(run: Any, world: World, goal: tuple[float, float]) -> list[tuple[float, float, float]]:
    p: DetourProtocol = run.protocol
    among = None
    if p.blocked_only:
        among = blocked_cells(world, goal, p.min_start_distance)
        if not len(among):
            e = ArenaError(
                f"protocol.blocked_only: no place of the arena {run.arena.name!r} at least "
                f"{p.min_start_distance} m from the goal {goal} has a wall on the straight "
                "line to it (give blocked_only = false, or another goal)"
            )
            e.field = "protocol.blocked_only"
            raise e
    return draw_starts(
        world, goal, p.trials, run.rng, min_distance=p.min_start_distance, among=among
    )


#: What the contrast is asked to do: PerAc's "turn back and look" places round the goal.
CONTRAST_INTERFACE = ("learn_place", "motivate", "reset")


def _contrast(run: Any, same: dict[str, Any]) -> Any:
    """The contrast brain, built as `protocol.contrast` names it; a brain that cannot be
    taught places round the goal is a `ParameterError` naming `protocol.contrast`."""
    p: DetourProtocol = run.protocol
    why = "it is taught places round the goal as PerAcBrain is"
    try:
        contrast = run.build(p.contrast, **same)
    except ParameterError as e:
        raise parameter_error(
            "protocol.contrast", f"{p.contrast!r} cannot be the contrast ({e}); {why}"
        ) from None
    missing = [m for m in CONTRAST_INTERFACE if not callable(getattr(contrast, m, None))]
    if missing:
        raise parameter_error(
            "protocol.contrast",
            f"{p.contrast!r} has no {', '.join(missing)}; {why}",
        )
    return contrast


def _goal_place(brain: Any, world: World, goal: tuple[float, float], radius: float, places: int):
    world.teleport(goal[0], goal[1], 0.0)
    place, recognition = brain.recognise(world)
    # The winner of activities all zero is no recognition (the cells' argmax says place 0).
    if place is None or not recognition > 0:
        e = ArenaError(
            f"protocol.goal: the map recognises no place at the goal {goal} (no landmark seen "
            "there, or the exploration never came near it: see protocol.explore_iterations)"
        )
        e.field = "protocol.goal"
        raise e
    brain.set_goal(place, 0)
    # PerAc's goal places, taught as in (a): the local homing near the goal.
    for k in range(places):
        a = np.pi / 2 + 2 * np.pi * k / places
        x, y = goal[0] + radius * np.cos(a), goal[1] + radius * np.sin(a)
        if world.is_free(x, y):
            world.teleport(x, y, float(a + np.pi))
            brain.learn_goal_place(world, 0, goal)
    brain.motivate(0, 1.0)
    return place, recognition


@experiment(
    "detour",
    summary="PerAc alone against the cognitive map of places, to a goal behind a wall",
    paper="001",
    protocol=DetourProtocol,
    brain="MapBrain",
    arena="two-rooms",
    needs="a goal (a point, or a zone: by default of kind goal) with landmarks seen from it, "
    "and reachable free space at least min_start_distance from it with a wall on the "
    "straight line to it",
    interface=("recognise", "set_goal", "learn_goal_place", "motivate", "reset"),
)
def detour(run: Any) -> dict[str, Any]:
    """Runs (a) and (b); the summary: each brain's success rate and path ratio, the
    exploration's length and coverage, the map's size."""
    from animat.experiments.paper001 import figures

    p: DetourProtocol = run.protocol
    t0 = time.perf_counter()
    require_landmarks(run.arena, run.config.brain.get("front_end") or "landmarks")
    brain_period(
        run.config.dt,
        run.config.brain,
        "the exploration would run fewer iterations than it reports",
    )
    world = run.world()
    goal = resolve_goal(run.arena, p.goal)
    starts = _starts(run, world, goal)

    # (a) PerAc alone.
    same = {"motivations": 1}
    if run.config.brain.get("front_end") is not None:
        same["front_end"] = run.config.brain["front_end"]
    contrast = _contrast(run, same)
    pe = contrast.params.get("perac", {})
    radius, places = float(pe.get("radius", 0.35)), int(pe.get("places", 3))
    learned_at = teach(world, contrast, [goal], radius, places)
    contrast.motivate(0, 1.0)
    a_out, a_traces = run_trials(
        run,
        world,
        contrast,
        starts,
        goal,
        radius=p.goal_radius,
        timeout_s=p.timeout_s,
        phase="PerAc trials",
    )

    # (b) The cognitive map: explore, set the goal, home.
    mworld = run.world()
    brain = run.brain()
    if int(brain.params.get("motivations", 1)) < 1:
        raise parameter_error("brain.motivations", "detour needs a motivation")
    res = grid(mworld, 0.1)
    area = float(mworld.free_space(resolution=res).sum()) * res * res
    iterations = p.explore_iterations or max(1, int(round(p.explore_per_m2 * area)))
    period = float(brain.params["period"])
    exploration = run.simulate(
        mworld, brain, int(round(iterations * period / run.config.dt)), phase="explore"
    )
    coverage = mworld.coverage(exploration.pose, resolution=res)
    field = mworld.distance_field(goal, resolution=res)
    rows, cols = field.shape
    ix = np.clip((exploration.pose[:, 0] / res).astype(int), 0, cols - 1)
    iy = np.clip((exploration.pose[:, 1] / res).astype(int), 0, rows - 1)
    near = float(np.mean(field[iy, ix] < p.min_start_distance))
    goal_place, recognition = _goal_place(brain, mworld, goal, radius, places)
    b_out, b_traces = run_trials(
        run,
        mworld,
        brain,
        starts,
        goal,
        radius=p.goal_radius,
        timeout_s=p.timeout_s,
        phase="map trials",
    )

    a = summarize(a_out, "a")
    b = summarize(b_out, "b")
    summary: dict[str, Any] = {
        "experiment": "detour",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "goal": list(goal),
        "detour.trials": p.trials,
        "detour.front_end": brain.params.get("front_end"),
        "detour.perac_success_rate": a["a.success_rate"],
        "detour.perac_path_ratio_median": a["a.path_ratio_median"],
        "detour.map_success_rate": b["b.success_rate"],
        "detour.map_path_ratio_median": b["b.path_ratio_median"],
        "detour.explore_iterations": iterations,
        "detour.explore_area_m2": area,
        "detour.explore_coverage": coverage,
        "detour.explore_near_goal_fraction": near,
        "detour.map_places": brain.place_count,
        "detour.map_links": brain.link_count,
        "detour.goal_place": goal_place,
        "detour.goal_recognition": recognition,
        "detour.map_beats_perac": b["b.success_rate"] > a["a.success_rate"],
        "timing.total_s": time.perf_counter() - t0,
    }
    if run.folder is not None:
        run.folder.write_json(
            "trials.json",
            {"perac": [o.to_dict() for o in a_out], "map": [o.to_dict() for o in b_out]},
        )
        brain.save(run.folder.file("brain.json"))
        if hasattr(contrast, "save"):
            contrast.save(run.folder.file("perac_brain.json"))
    figures.detour_figures(
        run,
        goal,
        p.goal_radius,
        learned_at,
        {"PerAc alone": (a_out, a_traces), "cognitive map": (b_out, b_traces)},
        brain,
        place_positions(exploration),
        goal_place,
    )
    return summary
