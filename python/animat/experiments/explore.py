"""`animat run explore`: a random walk that measures how much of the arena it covers."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat.config import Protocol
from animat.experiments.registry import experiment
from animat.plots import panorama_figure, trajectory_figure
from animat.recording import record

__all__ = ["ExploreProtocol", "explore"]


class ExploreProtocol(Protocol):
    """The walk."""

    steps: int = Field(6000, gt=0, le=10**9, description="simulation steps of the walk")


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
    """Walks for `protocol.steps` steps. The summary: steps, simulated time, distance
    travelled, the fraction of the reachable free space the robot's body swept, the
    fraction of steps in contact, the mean speed."""
    p: ExploreProtocol = run.protocol
    dt = run.config.dt
    world = run.world()
    brain = run.brain()
    every = run.camera_every(max(1, p.steps // 60))
    t0 = time.perf_counter()
    trace = run.simulate(world, brain, p.steps, phase="explore", camera_every=every)
    wall = time.perf_counter() - t0
    pose = trace.pose
    step_len = np.hypot(np.diff(pose[:, 0]), np.diff(pose[:, 1]))
    summary: dict[str, Any] = {
        "experiment": "explore",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "steps": p.steps,
        "explore.sim_time_s": p.steps * dt,
        "explore.distance_m": float(step_len.sum()),
        "explore.coverage": world.coverage(pose, resolution=0.1),
        "explore.contact_fraction": float(np.mean(trace.bump)),
        "explore.mean_speed_m_s": float(step_len.sum() / max(1e-9, (p.steps - 1) * dt)),
        "timing.wall_s": wall,
        "timing.steps_per_s": p.steps / wall if wall > 0 else float("inf"),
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
