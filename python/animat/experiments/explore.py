"""`animat run explore`: a random walk that measures how much of the arena it covers."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat.config import Protocol, parameter_error
from animat.experiments.common import grid
from animat.experiments.registry import experiment
from animat.plots import panorama_figure, trajectory_figure
from animat.recording import record

__all__ = ["ExploreProtocol", "explore"]


#: The grid (m) of the free area that scales a walk, and of the coverage (coarser in an
#: arena too large for it: `common.grid`).
RESOLUTION = 0.1

#: The default walk's simulated seconds per m² of reachable free space: at 60 s mazes stay
#: near 0.65 covered, at 240 s clutter's longest contact grows towards 10 s
#: (docs/reproduction.md, Generality, "The random walk").
SECONDS_PER_M2 = 120.0


class ExploreProtocol(Protocol):
    """The walk: `steps` steps if given, else `seconds_per_m2` simulated seconds per square
    metre of the free space reachable from the start (a walk scaled with the arena)."""

    steps: int | None = Field(
        None,
        gt=0,
        le=10**9,
        description="simulation steps of the walk; none: seconds_per_m2 times the free area "
        "reachable from the start, over dt",
    )
    seconds_per_m2: float = Field(
        SECONDS_PER_M2,
        gt=0,
        le=10_000,
        description="without steps, the walk's simulated seconds per m² of the free space "
        "reachable from the start",
    )


def free_area(world: Any) -> float:
    """The reachable free space's area (m², on the coverage's grid)."""
    res = grid(world, RESOLUTION)
    return float(world.free_space(resolution=res).sum()) * res**2


def walk_steps(p: ExploreProtocol, area: float, dt: float) -> int:
    """The walk's steps: `p.steps` if given, else scaled with the reachable free `area`
    (m²), at least one."""
    if p.steps is not None:
        # A run folder's config.toml writes the default rate beside a given count.
        if p.seconds_per_m2 != SECONDS_PER_M2:
            raise parameter_error(
                "protocol.seconds_per_m2", "give steps or seconds_per_m2, not both"
            )
        return p.steps
    steps = max(1, int(round(p.seconds_per_m2 * area / dt)))
    if steps > 10**9:
        raise parameter_error(
            "protocol.seconds_per_m2",
            f"{p.seconds_per_m2} s per m² of {area:.2f} m² is {steps} steps, more than 10⁹",
        )
    return steps


def longest_contact(bump: np.ndarray, dt: float) -> float:
    """The longest unbroken contact (s): a run of steps with the bump sensor on, so the
    longest contact with any one obstacle is at most this."""
    best = run = 0
    for b in np.asarray(bump, bool):
        run = run + 1 if b else 0
        best = max(best, run)
    return best * dt


@experiment(
    "explore",
    summary="a random walk that measures how much of the arena's reachable space it covers",
    paper=None,
    protocol=ExploreProtocol,
    brain="RandomWalk",
    arena="open-field",
    needs="nothing: any arena",
)
def explore(run: Any) -> dict[str, Any]:
    """Walks `protocol.steps` steps, or by default 120 simulated seconds per m² of the
    reachable free area. The
    summary: steps, simulated time, distance travelled, the fraction of the reachable free
    space the robot's body swept, the fraction of steps in contact and the longest
    contact, the mean speed."""
    p: ExploreProtocol = run.protocol
    dt = run.config.dt
    world = run.world()
    brain = run.brain()
    area = free_area(world)
    steps = walk_steps(p, area, dt)
    every = run.camera_every(max(1, steps // 60))
    t0 = time.perf_counter()
    trace = run.simulate(world, brain, steps, phase="explore", camera_every=every)
    wall = time.perf_counter() - t0
    pose = trace.pose
    step_len = np.hypot(np.diff(pose[:, 0]), np.diff(pose[:, 1]))
    summary: dict[str, Any] = {
        "experiment": "explore",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "steps": steps,
        "explore.sim_time_s": steps * dt,
        "explore.free_area_m2": area,
        "explore.distance_m": float(step_len.sum()),
        "explore.coverage": world.coverage(pose, resolution=grid(world, RESOLUTION)),
        "explore.contact_fraction": float(np.mean(trace.bump)),
        "explore.longest_contact_s": longest_contact(trace.bump, dt),
        "explore.mean_speed_m_s": float(step_len.sum() / max(1e-9, (steps - 1) * dt)),
        "timing.wall_s": wall,
        "timing.steps_per_s": steps / wall if wall > 0 else float("inf"),
    }
    if run.figures_on:
        run.figure(trajectory_figure(run.arena, trace), "trajectory")
        frames = trace.frames
        image = frames[0] if len(frames) else world.render()
        title = f"{run.arena.name}: panorama at the start"
        run.figure(panorama_figure(image, title=title), "panorama")
    if run.recording:
        record(trace, run.arena, path=run.recording_path, spawn=run.spawn, connect=run.connect)
    return summary
