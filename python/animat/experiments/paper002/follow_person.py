"""`animat run follow-person`: paper 002 (Yan, Weber & Wermter), Figs. 3-5.

In an arena with a person, a ceiling camera and the robot's sonars (the preset
`follow-person`: home-lab with a person, an uncalibrated fish-eye ceiling camera,
robot-only sofa and coffee table, two chest sonars) a `FollowPersonBrain`:

1. mapping: the person walks to random way-points for `mapping_s` seconds while the
   robot stands (whatever the arena's `[person] mode`: the experiment moves the person,
   as it does the robot; a `scripted` person's points are not followed); the GNG grows
   from the person's particle cloud (Fig. 3);
2. approach: in each of `trials` trials the person stands at a point of its mapping
   track and the robot starts at least `min_separation_m` away along the shortest free
   path (`trials.draw_starts` over the track) and walks to them on the map; success
   within `reach_m` of the person's centre before `timeout_s` (Fig. 4);
3. obstacle: a low box is put across the middle of the arena (centred on the arena's
   centre, along its shorter side, or at `obstacle_centre`; where it does not fit at
   the arena's centre, as in an L-shaped room, at the nearest place where it does) with
   `World.add_obstacle`, and the same trials are run again; the sonars lower the
   followed links' c_ij and the reflex turns the robot (Fig. 5).

Summary: the map's size and quantization error (px: the root of the mean squared
distance from the person's true positions, projected by the camera, to the nearest
neuron), success rates, the median path ratio (path length over the geodesic
distance, successful trials) and `dnf.heading_error_median`: the median over
approach steps (the field having a bump, no reflex) of the angle between the field's
desired orientation and the true image direction from the robot to the person (a
route round furniture differs from that straight direction by design).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import AnimatError, ArenaError, World
from animat.config import Protocol, parameter_error
from animat.experiments.common import arena_error, grid
from animat.experiments.paper002.checks import (
    check_obstacle_size,
    check_person_reachable,
    check_reach,
    check_separation,
    needs,
)
from animat.experiments.registry import experiment
from animat.experiments.trials import draw_starts, run_trials

__all__ = ["FollowPersonProtocol", "follow_person", "heading_errors"]

#: Tries at drawing a (person, robot) pair before the arena is declared unfit.
PAIR_TRIES = 200


class FollowPersonProtocol(Protocol):
    """Mapping, the approach trials and the obstacle."""

    mapping_s: float = Field(
        400.0, gt=0, le=86_400, description="the mapping phase: the person walks (simulated s)"
    )
    trials: int = Field(16, gt=0, le=10_000, description="approach trials (each phase)")
    timeout_s: float = Field(
        240.0, gt=0, le=86_400, description="the longest approach trial (simulated s)"
    )
    reach_m: float = Field(
        0.5,
        gt=0,
        le=10,
        description=(
            "success: the robot's centre this near the person's (m; more than their radii together)"
        ),
    )
    min_separation_m: float = Field(
        1.5,
        ge=0,
        le=100,
        description="the robot starts at least this far from the person, along free paths (m)",
    )
    obstacle: bool = Field(
        True, description="after the approach trials, add the box and run them again"
    )
    obstacle_centre: tuple[float, float] | None = Field(
        None,
        description=(
            "the box's centre (x, y in m; default: the arena's centre, or the nearest place"
            " to it where the box fits in the free space)"
        ),
    )
    obstacle_length: float = Field(1.6, gt=0, le=100, description="the box's length (m)")
    obstacle_thickness: float = Field(0.3, gt=0, le=10, description="the box's thickness (m)")
    obstacle_height: float = Field(
        0.4, gt=0, le=10, description="the box's height (m; low: the camera sees over it)"
    )


def _mapping(
    run: Any, world: World, brain: Any, steps: int, moments: int
) -> tuple[list[dict[str, Any]], np.ndarray, float]:
    """Runs the mapping phase in 1-s chunks; returns snapshots, the person's track (m)
    and the wall-clock time."""
    chunk = max(1, int(round(1.0 / world.dt)))
    marks = set(int(steps * f) // chunk for f in np.geomspace(0.02, 1.0, moments))
    snaps, track = [], []
    t0 = time.perf_counter()
    done = 0
    with run.progress.phase("mapping", steps) as update:
        while done < steps:
            n = min(chunk, steps - done)
            run.simulate(world, brain, n, phase="")
            done += n
            update(done)
            track.append(world.person_pose[:2])
            if (done // chunk) in marks or done == steps:
                snaps.append(
                    {
                        "t": done * world.dt,
                        "nodes": brain.nodes(),
                        "edges": brain.edges(),
                        "reward": brain.reward(),
                        "person": np.array(world.person_pose[:2]),
                    }
                )
    return snaps, np.array(track), time.perf_counter() - t0


def _pair(
    world: World, rng: np.random.Generator, track: np.ndarray, min_separation: float
) -> dict[str, Any]:
    """A person spot on the mapping track where the robot fits, and a robot start on the
    track at least `min_separation` m from it along free paths."""
    for _ in range(PAIR_TRIES):
        px, py = (float(v) for v in track[rng.integers(len(track))])
        if not world.is_free(px, py):
            continue
        try:
            (start,) = draw_starts(
                world, (px, py), 1, rng, min_distance=min_separation, among=track
            )
        except ArenaError:
            continue
        geo = world.geodesic_distance(start[:2], (px, py), resolution=grid(world, 0.05))
        if np.isfinite(geo) and geo >= min_separation:
            return {"person": [px, py], "start": list(start)}
    span = float(np.hypot(*(track.max(axis=0) - track.min(axis=0)))) if len(track) else 0.0
    if span < min_separation:
        # A track that short cannot hold the pair whatever the arena: the mapping's fault.
        raise arena_error(
            "protocol.mapping_s",
            f"the person's mapping track spans {span:.2f} m, under protocol.min_separation_m "
            f"= {min_separation} m between the person and the robot's start: a longer "
            "mapping walks more of the arena",
        )
    raise arena_error(
        "protocol.min_separation_m",
        f"no two points of the person's track are {min_separation} m apart along free "
        f"paths with room for the robot ({PAIR_TRIES} tries)",
    )


def _trials(
    run: Any,
    world: World,
    brain: Any,
    plan: list[dict[str, Any]],
    p: FollowPersonProtocol,
    track: np.ndarray,
    phase: str,
) -> tuple[list[dict[str, Any]], list[Any]]:
    """Each planned trial through the one trial runner; a pair whose person spot has no
    room (the obstacle covers it) is redrawn."""
    results, traces = [], []
    with run.progress.phase(phase, len(plan), unit="trial") as update:
        for k, pair in enumerate(plan):
            for _ in range(50):
                (px, py), (sx, sy, h) = pair["person"], pair["start"]
                try:
                    world.teleport(sx, sy, h)
                    world.set_person_stand(px, py)
                    break
                except AnimatError:
                    pair.update(_pair(world, run.rng, track, p.min_separation_m))
            (outcome,), (tr,) = run_trials(
                run,
                world,
                brain,
                [(sx, sy, h)],
                (px, py),
                radius=p.reach_m,
                timeout_s=p.timeout_s,
                phase="",
            )
            traces.append(tr)
            results.append(
                {
                    "person": [px, py],
                    "start": [sx, sy, h],
                    "success": outcome.success,
                    "steps": outcome.steps,
                    "path_m": outcome.path_m,
                    "geodesic_m": outcome.geodesic_m,
                    "ratio": outcome.ratio,
                    "reflex_steps": int(np.asarray(tr.channels["reflex"]).sum()),
                }
            )
            update(k + 1)
    return results, traces


def _rates(results: list[dict[str, Any]]) -> tuple[float, float | None]:
    ok = [r for r in results if r["success"]]
    ratios = [r["ratio"] for r in ok if r["ratio"] is not None]
    return len(ok) / len(results), float(np.median(ratios)) if ratios else None


def heading_errors(world: World, trace: Any, person: tuple[float, float]) -> np.ndarray:
    """|desired − true image direction to the person| (rad) on the steps where the field
    has a bump and the reflex is off."""
    desired = np.asarray(trace.channels["desired"])[:, 0]
    reflex = np.asarray(trace.channels["reflex"])[:, 0]
    pu, pv = world.ceiling_project(*person)
    out = []
    for k in np.flatnonzero(np.isfinite(desired) & (reflex == 0)):
        u, v = world.ceiling_project(*trace.pose[k, :2])
        true = np.arctan2(pv - v, pu - u)
        out.append(abs(np.angle(np.exp(1j * (desired[k] - true)))))
    return np.array(out)


def _box(world: World, p: FollowPersonProtocol) -> dict[str, Any]:
    """The obstacle: `obstacle_length` m along the arena's shorter side, centred on
    `obstacle_centre` or by default on the arena's centre, or where a box that long does
    not fit there (an L-shaped outline, furniture in the middle) the nearest place to it
    where it does. All of it lies in the free space the robot reaches (the person
    apart); a box that cannot is a `ParameterError` naming the option to change (an
    `ArenaError` when the options are the defaults)."""
    w, h = world.arena.to_dict()["arena"]["size"]
    given = p.obstacle_centre is not None
    cx, cy = p.obstacle_centre if given else (w / 2, h / 2)
    if not (0 < cx < w and 0 < cy < h):
        raise parameter_error(
            "protocol.obstacle_centre", f"({cx}, {cy}) is outside the arena ({w} × {h} m)"
        )
    half = p.obstacle_length / 2
    axis = np.array([0.0, 1.0] if w >= h else [1.0, 0.0])  # across the long axis
    r = grid(world, 0.05)
    free = np.isfinite(world.distance_field(tuple(world.pose[:2]), resolution=r))
    k = int(np.ceil(half / r))
    steps = np.linspace(-half, half, 2 * k + 1)

    def inside(points: np.ndarray) -> np.ndarray:
        i, j = np.floor(points[:, 1] / r).astype(int), np.floor(points[:, 0] / r).astype(int)
        ok = (i >= 0) & (i < free.shape[0]) & (j >= 0) & (j < free.shape[1])
        out = np.zeros(len(points), bool)
        out[ok] = free[i[ok], j[ok]]
        return out

    centre = np.array([cx, cy])
    along = inside(centre + steps[:, None] * axis)
    if along.all():
        return _box_at(centre, axis, half, p)
    where = f"({cx:g}, {cy:g})"
    side = "y" if axis[1] else "x"
    if given and not along[k]:
        raise parameter_error(
            "protocol.obstacle_centre",
            f"{where} is not in the free space the robot reaches (outside the arena's "
            "outline, in a wall or furniture, or sealed off)",
        )
    fits = 0.0
    if along[k]:  # the longest box centred here: to the nearest blocked sample either way
        nearest = int(np.min(np.abs(np.flatnonzero(~along) - k)))
        fits = 2 * (nearest - 1) * half / k
    room = f"at most {fits:.2f} m fits at {where}" if fits else f"{where} is not in it"
    if given:
        raise parameter_error(
            "protocol.obstacle_length",
            f"a box {p.obstacle_length:g} m long along {side} centred on {where} leaves the "
            f"free space the robot reaches ({room}); shorten it or move "
            "protocol.obstacle_centre",
        )
    # The default place fails: the nearest cell to the arena's centre where the box fits
    # (the cells within `k` of it along the axis all free).
    cells = free if axis[1] else free.T  # rows along the axis
    run = np.cumsum(np.pad(cells, ((k + 1, k), (0, 0))).astype(np.int64), axis=0)
    n = 2 * k + 1
    ok = (run[n:] - run[:-n]) == n
    rows, cols = np.nonzero(ok if axis[1] else ok.T)
    if len(rows):
        xs, ys = (cols + 0.5) * r, (rows + 0.5) * r
        best = int(np.argmin((xs - cx) ** 2 + (ys - cy) ** 2))
        return _box_at(np.array([xs[best], ys[best]]), axis, half, p)
    error = parameter_error if "obstacle_length" in p.model_fields_set else arena_error
    raise error(
        "protocol.obstacle_length",
        f"a box {p.obstacle_length:g} m long along {side} (across the arena's longer side) "
        f"fits nowhere in the free space the robot reaches in {world.arena.name!r} (at the "
        f"arena's centre: {room}); shorten it, or set protocol.obstacle = false",
    )


def _box_at(
    centre: np.ndarray, axis: np.ndarray, half: float, p: FollowPersonProtocol
) -> dict[str, Any]:
    start, end = centre - half * axis, centre + half * axis
    return {
        "start": (float(start[0]), float(start[1])),
        "end": (float(end[0]), float(end[1])),
        "thickness": p.obstacle_thickness,
        "height": p.obstacle_height,
    }


def _add_obstacle(world: World, box: dict[str, Any], track: np.ndarray, reach: float) -> None:
    """Both agents clear of where the box goes, then the box."""
    c = (np.asarray(box["start"]) + np.asarray(box["end"])) / 2
    half = np.hypot(*(np.asarray(box["end"]) - box["start"])) / 2
    clear = [q for q in track if np.hypot(*(q - c)) > half + 0.5 and world.is_free(*q)]
    far = [q for q in clear if clear and np.hypot(*(q - clear[0])) > reach + 0.3]
    if not far:
        # The box is placed already (it fits); what is short is the walk past it.
        raise arena_error(
            "protocol.mapping_s",
            "the person's track has no two places clear of the box, one for the robot and "
            f"one for the person {reach + 0.3:.2f} m from it: a longer mapping walks more of "
            "the arena (or give protocol.obstacle_centre elsewhere)",
        )
    world.teleport(*clear[0], 0.0)
    world.set_person_stand(*far[0])
    world.add_obstacle(
        box["start"], box["end"], thickness=box["thickness"], height=box["height"], color="#e0c020"
    )


def _brain(run: Any, world: World) -> Any:
    """The configured brain on the arena's ceiling image (`brain.image_size` is the
    camera's; another value is refused)."""
    size = list(world.ceiling_image_size)
    given = run.config.brain.get("image_size")
    if given is not None and [float(v) for v in given] not in ([640.0, 480.0], size):
        raise parameter_error(
            "brain.image_size",
            f"is the arena's ceiling camera's ({size[0]} × {size[1]} px), got {list(given)}",
        )
    return run.brain(image_size=size)


@experiment(
    "follow-person",
    summary="paper 002: a map learned by watching a person, then walking to them",
    paper="002",
    protocol=FollowPersonProtocol,
    brain="FollowPersonBrain",
    arena="follow-person",
    needs=(
        "a [person] (it walks to random way-points while mapping and stands where each "
        "trial puts it, whatever its mode in the arena: a scripted person's points are not "
        "followed), a [ceiling_camera] seeing the room, and a robot range fan named 'sonar' "
        "(the chest sonars)"
    ),
    interface=(
        "reset",
        "set_mode",
        "nodes",
        "edges",
        "reward",
        "particles",
        "quantization_error",
        "save",
    ),
)
def follow_person(run: Any) -> dict[str, Any]:
    """Runs the experiment; returns the summary."""
    p: FollowPersonProtocol = run.protocol
    t0 = time.perf_counter()
    world = run.world()
    needs(world, run.arena)
    check_person_reachable(world)
    check_reach(run.arena, p.reach_m)
    check_separation(world, p.min_separation_m)
    if p.obstacle:
        check_obstacle_size(p)
    brain = _brain(run, world)
    box = _box(world, p) if p.obstacle else None  # a box that does not fit: before mapping
    world.set_person_walking()
    map_steps = int(round(p.mapping_s / world.dt))
    snaps, track, map_wall = _mapping(run, world, brain, map_steps, moments=5)
    samples = [world.ceiling_project(x, y) for x, y in track]
    qe = brain.quantization_error([s for s in samples if s is not None])

    brain.set_mode("approach")
    plan = [_pair(world, run.rng, track, p.min_separation_m) for _ in range(p.trials)]
    t1 = time.perf_counter()
    results, traces = _trials(run, world, brain, plan, p, track, "approach")
    errors = [heading_errors(world, tr, r["person"]) for tr, r in zip(traces, results, strict=True)]
    errors_all = np.concatenate(errors) if errors else np.array([])
    rate, ratio = _rates(results)
    o_results: list[dict[str, Any]] = []
    o_traces: list[Any] = []
    if box is not None:
        _add_obstacle(world, box, track, p.reach_m)
        o_plan = [{"person": list(q["person"]), "start": list(q["start"])} for q in plan]
        o_results, o_traces = _trials(run, world, brain, o_plan, p, track, "obstacle")
    trial_wall = time.perf_counter() - t1
    trial_steps = sum(len(t) for t in traces + o_traces)
    summary: dict[str, Any] = {
        "experiment": "follow-person",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "mapping_s": p.mapping_s,
        "gng.nodes": brain.node_count,
        "gng.edges": brain.edge_count,
        "gng.quantization_error": float(np.sqrt(qe)),
        "approach.trials": len(results),
        "approach.success_rate": rate,
        "approach.path_ratio_median": ratio,
        "dnf.heading_error_median": float(np.median(errors_all)) if len(errors_all) else None,
    }
    if box is not None:
        o_rate, o_ratio = _rates(o_results)
        summary["approach_obstacle.success_rate"] = o_rate
        summary["approach_obstacle.path_ratio_median"] = o_ratio
        summary["approach_obstacle.reflex_trials"] = sum(r["reflex_steps"] > 0 for r in o_results)
    summary["timing.total_s"] = time.perf_counter() - t0
    summary["timing.mapping_steps_per_s"] = map_steps / map_wall
    summary["timing.approach_steps_per_s"] = trial_steps / max(trial_wall, 1e-9)
    if run.folder is not None:
        run.folder.write_json("trials.json", {"approach": results, "approach_obstacle": o_results})
        brain.save(run.folder.file("brain.json"))
    from animat.experiments.paper002 import figures

    figures.save_all(run, world, snaps, track, traces, results, o_traces, o_results, box)
    if run.recording:
        from animat.experiments.paper002.recording import record_follow

        ok = [i for i, r in enumerate(results) if r["success"]] or [0]
        shown = max(ok, key=lambda k: results[k]["geodesic_m"])
        record_follow(
            traces[shown],
            run.arena,
            brain,
            path=run.recording_path,
            spawn=run.spawn,
            connect=run.connect,
        )
    return summary
