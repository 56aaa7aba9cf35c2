"""`animat run perac`: paper 001's PerAc homing with two motivated goals (Section 4, eq 2).

Two goals A and B (`protocol.goals`: points or zone names; by default the free places
nearest to 22 % and 78 % of the arena's size) at least `goal_separation` apart. Teaching
("turn back and look"): the robot is put at `brain.perac.places` points
`brain.perac.radius` m around each goal and learns a place there, associated with the
direction toward that goal and with the goal's motivation. Homing: `trials` starts drawn
over the free space reachable from the active goal, at least `min_start_distance` away
along the shortest free path (the paper's "> 3 m"), the motivation alternating between A
and B (the active goal's at 1, the other's at `other_level`); a trial ends within
`goal_radius` of the active goal or after `timeout_s`. Then, with `obstacle`, the same in
a new world with a wall put across the way between the goals (the places taught again).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import Arena, ArenaError, ParameterError, World
from animat.config import Protocol, parameter_error
from animat.experiments.common import MIN_FEATURE, brain_period, grid
from animat.experiments.registry import experiment
from animat.experiments.trials import (
    GOAL_RADIUS,
    Outcome,
    draw_starts,
    require_landmarks,
    resolve_goal,
    run_trials,
)

__all__ = ["PerAcProtocol", "default_goals", "perac", "teach", "with_obstacle"]

#: The obstacle wall's thickness (m), and the fractions of its length tried in turn (it is
#: shortened where it would cut the goals apart).
THICKNESS = 0.1
_SCALES = (1.0, 0.8, 0.6, 0.4)


def obstacle_separation(arena: Arena) -> float:
    """How far apart the goals must be for the obstacle (m): the robot, put at A, clears
    the wall midway, and the shortest wall tried (16 % of |AB|) is one the world takes."""
    radius = float(arena.to_dict()["robot"]["radius"])
    return max(2 * radius + THICKNESS, MIN_FEATURE / (0.4 * _SCALES[-1]))


class PerAcProtocol(Protocol):
    """Teaching around two goals, then homing trials in the open and past an obstacle."""

    trials: int = Field(16, gt=0, le=10_000, description="homing trials per world (count)")
    goals: list[list[float] | str] | None = Field(
        None,
        min_length=2,
        max_length=2,
        description="the goals A and B: two points [x, y] (m) or zone names (default: the free "
        "places nearest to 0.22 and 0.78 of the arena's size)",
    )
    goal_separation: float = Field(
        3.0, ge=0, le=1000, description="the least distance between A and B (m)"
    )
    min_start_distance: float = Field(
        3.0,
        ge=0,
        le=1000,
        description="starts are at least this far from the active goal along the shortest "
        "free path (m)",
    )
    other_level: float = Field(
        0.3, ge=0, lt=1, description="the inactive goal's motivation during a trial (0-1)"
    )
    timeout_s: float = Field(240.0, gt=0, le=10**6, description="the longest trial (s)")
    goal_radius: float = Field(
        GOAL_RADIUS, gt=0, le=10, description="a trial succeeds within this of the goal (m)"
    )
    obstacle: bool = Field(True, description="repeat the trials with a wall between the goals")


def _nearest_free(world: World, p: tuple[float, float], field: str) -> tuple[float, float]:
    """The free place nearest to `p` on a 0.1 m grid (`p` itself when free)."""
    if world.is_free(*p):
        return p
    w, h = world.arena.size
    xs, ys = np.meshgrid(np.arange(0.05, w, 0.1), np.arange(0.05, h, 0.1))
    order = np.argsort(np.hypot(xs - p[0], ys - p[1]), axis=None)
    for k in order:
        x, y = float(xs.flat[k]), float(ys.flat[k])
        if world.is_free(x, y):
            return (x, y)
    e = ArenaError(f"{field}: the arena {world.arena.name!r} has no free place")
    e.field = field
    raise e


def default_goals(world: World) -> list[tuple[float, float]]:
    """The free places nearest to 22 % and 78 % of the arena's width and height."""
    w, h = world.arena.size
    return [
        _nearest_free(world, (0.22 * w, 0.22 * h), "protocol.goals"),
        _nearest_free(world, (0.78 * w, 0.78 * h), "protocol.goals"),
    ]


def _inside(d: dict[str, Any], x: float, y: float, margin: float) -> bool:
    """Whether (x, y) lies in the room (its outline, or its rectangle) `margin` m from its
    edge, and `margin` m clear of every pillar."""
    w, h = d["arena"]["size"]
    outline = d["arena"].get("outline")
    poly = np.asarray(outline if outline else [[0, 0], [w, 0], [w, h], [0, h]], float)
    a, b = poly, np.roll(poly, -1, axis=0)
    crosses = ((a[:, 1] > y) != (b[:, 1] > y)) & (
        x
        < a[:, 0]
        + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / np.where(b[:, 1] == a[:, 1], 1, b[:, 1] - a[:, 1])
    )
    if crosses.sum() % 2 == 0:
        return False
    ab = b - a
    t = np.clip(((x - a[:, 0]) * ab[:, 0] + (y - a[:, 1]) * ab[:, 1]) / (ab**2).sum(1), 0, 1)
    edge = np.hypot(a[:, 0] + t * ab[:, 0] - x, a[:, 1] + t * ab[:, 1] - y).min()
    if edge < margin:
        return False
    return all(
        np.hypot(x - lm["at"][0], y - lm["at"][1]) >= lm.get("radius", 0.1) + margin
        for lm in d.get("landmarks", [])
        if lm.get("kind", "pillar") == "pillar"
    )


def with_obstacle(arena: Arena, a: tuple[float, float], b: tuple[float, float]) -> Arena:
    """`arena` with a wall across the segment a–b at its middle, 40 % of |ab| long; the
    robot starts at a. In a room too narrow for it, each half of the wall stops short of
    the outer wall and of the pillars (ours: the paper's room is open)."""
    d = arena.to_dict()
    mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
    vx, vy = b[0] - a[0], b[1] - a[1]
    n = float(np.hypot(vx, vy))
    px, py = -vy / n, vx / n
    thickness, step = THICKNESS, 0.02
    if not _inside(d, mx, my, thickness):
        raise parameter_error(
            "protocol.obstacle",
            f"the wall would stand at ({mx:.2f}, {my:.2f}), midway between the goals, which "
            "is not clear of the arena's walls and pillars (give obstacle = false, or other "
            "goals)",
        )
    half = 0.2 * n
    reach = []
    for sign in (-1.0, 1.0):
        reach.append(0.0)
        for r in [*np.arange(step, half, step), half]:
            if not _inside(d, mx + sign * r * px, my + sign * r * py, thickness):
                break
            reach[-1] = float(r)
    d["robot"] = {**d["robot"], "start": [float(a[0]), float(a[1]), 0.0]}
    d["arena"] = {**d["arena"], "name": f"{d['arena'].get('name', 'arena')}+obstacle"}
    walls = list(d.get("walls", []))
    # A wall that cuts the goals apart (across a corridor) is shortened until it does not.
    for scale in _SCALES:
        lo, hi = -scale * reach[0], scale * reach[1]
        if hi - lo < MIN_FEATURE:
            continue
        wall = {
            "from": [mx + lo * px, my + lo * py],
            "to": [mx + hi * px, my + hi * py],
            "color": "#7a4a2a",
            "thickness": thickness,
        }
        out = Arena.from_dict({**d, "walls": [*walls, wall]})
        if np.isfinite(World(out).geodesic_distance(a, b, resolution=grid(out, 0.05))):
            return out
    raise parameter_error(
        "protocol.obstacle",
        f"every wall across the way at ({mx:.2f}, {my:.2f}) cuts the goals apart in this "
        "arena (give obstacle = false, or other goals)",
    )


def teach(
    world: World, brain: Any, goals: list[tuple[float, float]], radius: float, places: int
) -> list[tuple[float, float]]:
    """Learns `places` places `radius` m around each goal (motivation = goal index),
    evenly spread in angle, skipping points that are not free; returns where they were
    learned. A goal around which no point is free is an `ArenaError`."""
    where = []
    for m, (gx, gy) in enumerate(goals):
        learned = 0
        for k in range(places):
            a = np.pi / 2 + 2 * np.pi * k / places
            x, y = gx + radius * np.cos(a), gy + radius * np.sin(a)
            if not world.is_free(x, y):
                continue
            world.teleport(x, y, float(a + np.pi))
            try:
                brain.learn_place(world, m, (gx, gy))
            except ParameterError as e:
                if getattr(e, "field", None) != "world":
                    raise
                why = str(e).removeprefix("world: ")
                err = ArenaError(f"protocol.goals[{m}]: at the goal ({gx:.2f}, {gy:.2f}), {why}")
                err.field = f"protocol.goals[{m}]"
                raise err from None
            where.append((float(x), float(y)))
            learned += 1
        if not learned:
            e = ArenaError(
                f"protocol.goals: no free place {radius} m around the goal ({gx:.2f}, {gy:.2f})"
            )
            e.field = "protocol.goals"
            raise e
    return where


def _goals(run: Any, world: World) -> list[tuple[float, float]]:
    p: PerAcProtocol = run.protocol
    if p.goals is None:
        goals = default_goals(world)
    else:
        goals = [
            resolve_goal(run.arena, g, field=f"protocol.goals[{k}]") for k, g in enumerate(p.goals)
        ]
    (ax, ay), (bx, by) = goals
    apart = float(np.hypot(ax - bx, ay - by))
    need = obstacle_separation(run.arena)
    if p.obstacle and apart < need:
        raise parameter_error(
            "protocol.goals",
            f"A and B are {apart:.3g} m apart ({goals}): the obstacle (a wall midway between "
            f"them, {THICKNESS:g} m thick, which the robot put at A must clear) needs them at "
            f"least {need:.3g} m apart (give goals farther apart, or obstacle = false)",
        )
    if apart < p.goal_separation:
        raise parameter_error(
            "protocol.goals",
            f"A and B must be at least protocol.goal_separation = {p.goal_separation} m apart, "
            f"got {goals}",
        )
    return goals


def _world_trials(
    run: Any, world: World, brain: Any, goals: list[tuple[float, float]], tag: str
) -> tuple[list[dict[str, Any]], list[Any], list[Outcome]]:
    """The trials of one world: starts per goal (A, B alternating), outcomes as dicts."""
    p: PerAcProtocol = run.protocol
    n = [len(range(k, p.trials, 2)) for k in range(2)]
    rows: list[tuple[int, dict[str, Any], Any, Outcome]] = []
    for active, g in enumerate(goals):
        if not n[active]:
            continue
        starts = draw_starts(world, g, n[active], run.rng, min_distance=p.min_start_distance)

        def motivate(b: Any, _w: World, _k: int, active: int = active) -> None:
            for m in range(2):
                b.motivate(m, 1.0 if m == active else p.other_level)

        outcomes, traces = run_trials(
            run,
            world,
            brain,
            starts,
            g,
            radius=p.goal_radius,
            timeout_s=p.timeout_s,
            before=motivate,
            phase=f"{tag} trials to {'AB'[active]}",
        )
        for k, (o, tr) in enumerate(zip(outcomes, traces, strict=True)):
            straight = float(np.hypot(o.start[0] - g[0], o.start[1] - g[1]))
            row = {
                "goal": "AB"[active],
                **o.to_dict(),
                # The straight line to the goal is blocked (the way round is longer).
                "blocked": bool(o.geodesic_m > straight + 0.05),
            }
            rows.append((2 * k + active, row, tr, o))
    rows.sort(key=lambda r: r[0])
    return [r[1] for r in rows], [r[2] for r in rows], [r[3] for r in rows]


def _rates(rows: list[dict[str, Any]]) -> tuple[float | None, float | None]:
    if not rows:
        return None, None
    ok = [r for r in rows if r["success"]]
    ratios = [r["ratio"] for r in ok if r["ratio"] is not None]
    return len(ok) / len(rows), float(np.median(ratios)) if ratios else None


def _check_brain(brain: Any) -> tuple[float, int]:
    params = getattr(brain, "params", {}) or {}
    if int(params.get("motivations", 2)) < 2:
        raise parameter_error("brain.motivations", "perac needs two motivations (A and B)")
    pe = params.get("perac", {})
    return float(pe.get("radius", 0.35)), int(pe.get("places", 3))


@experiment(
    "perac",
    summary="PerAc homing to two motivated goals, in the open and past an obstacle",
    paper="001",
    protocol=PerAcProtocol,
    brain="PerAcBrain",
    arena="open-field",
    needs="two free goal places (points or zone names) at least goal_separation apart, "
    "landmarks seen from them, free space at least min_start_distance from each",
    interface=("learn_place", "motivate", "reset", "evaluate"),
)
def perac(run: Any) -> dict[str, Any]:
    """Teaches, runs the trials (and those past the obstacle); the summary: success
    rates and path ratios per world, the number of place cells."""
    from animat.experiments.paper001 import figures, recording

    p: PerAcProtocol = run.protocol
    t0 = time.perf_counter()
    brain_period(
        run.config.dt,
        run.config.brain,
        "the brain would iterate less often in a trial than at its period",
    )
    world = run.world()
    goals = _goals(run, world)
    brain = run.brain()
    require_landmarks(run.arena, (getattr(brain, "params", {}) or {}).get("front_end"))
    radius, places = _check_brain(brain)
    learned_at = teach(world, brain, goals, radius, places)
    rows, traces, _ = _world_trials(run, world, brain, goals, "open")
    success, ratio = _rates(rows)
    front_end = (getattr(brain, "params", {}) or {}).get("front_end")
    summary: dict[str, Any] = {
        "experiment": "perac",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "front_end": front_end,
        "goals": [list(g) for g in goals],
        "place_cells": getattr(brain, "place_count", None),
        "perac.trials": len(rows),
        "perac.success_rate": success,
        "perac.path_ratio_median": ratio,
    }
    obs: dict[str, Any] = {}
    if p.obstacle:
        obs_arena = with_obstacle(run.arena, goals[0], goals[1])
        obs_world = run.world(obs_arena)
        obs_brain = run.brain()
        teach(obs_world, obs_brain, goals, radius, places)
        obs_rows, obs_traces, _ = _world_trials(run, obs_world, obs_brain, goals, "obstacle")
        o_success, o_ratio = _rates(obs_rows)
        blocked = [r for r in obs_rows if r["blocked"]]
        summary["perac.obstacle_trials"] = len(obs_rows)
        summary["perac.obstacle_success_rate"] = o_success
        summary["perac.obstacle_path_ratio_median"] = o_ratio
        summary["perac.obstacle_blocked_trials"] = len(blocked)
        summary["perac.obstacle_blocked_success_rate"] = _rates(blocked)[0]
        obs = {"world": obs_world, "brain": obs_brain, "rows": obs_rows, "traces": obs_traces}
    summary["timing.total_s"] = time.perf_counter() - t0
    if run.folder is not None:
        run.folder.write_json("trials.json", {"open": rows, "obstacle": obs.get("rows", [])})
        if hasattr(brain, "save"):
            brain.save(run.folder.file("brain.json"))
    figures.perac_figures(run, world, brain, goals, learned_at, rows, traces, "open")
    if obs:
        figures.perac_figures(
            run,
            obs["world"],
            obs["brain"],
            goals,
            learned_at,
            obs["rows"],
            obs["traces"],
            "obstacle",
        )
    if run.recording:
        recording.record_perac(run, traces, goals, learned_at)
    return summary
