"""The comparison's `new-obstacle` task (paper 002, Fig. 5: a new obstacle across a
learned route, in any arena): after a walk without reward the goal is where the walk ends
and `trials_before` trials go there from one start; then a wall `obstacle_length` m long
is added across the middle of the shortest way from that start to the goal (the first
place along it where the wall leaves the two connected), and `trials_after` trials go
from the same start around it.

Measured after the obstacle: `success_rate`, `path_ratio` (against the geodesic around
the obstacle), `spl`, `time_to_goal_s`, `learning_min` (simulated minutes of trials before
the first success); before it, `success_before`; and `detour_m`, how much longer the
shortest way became.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import AnimatError, ParameterError, World
from animat.compare.goal_moved import _relearning_min
from animat.compare.tasks import TaskProtocol, _register, measures, walk_first
from animat.experiments.common import geodesic, grid
from animat.experiments.trials import draw_starts, run_trials

__all__ = ["NewObstacleProtocol", "across_the_way"]

#: The distance field's cell side (m) for finding the shortest way.
RESOLUTION = 0.05
#: The added wall's thickness (m).
THICKNESS = 0.1


class NewObstacleProtocol(TaskProtocol):
    """Homing from one start, then around a wall put across the way."""

    trials_before: int = Field(4, gt=0, le=256, description="trials before the obstacle")
    trials_after: int = Field(4, gt=0, le=256, description="trials around the obstacle")
    timeout_s: float = Field(180.0, gt=0, le=3600, description="longest trial (s, simulated)")
    min_start_distance: float = Field(
        3.0, ge=0, le=50, description="the start is this far from the goal at least (m, geodesic)"
    )
    obstacle_length: float = Field(
        1.2, gt=0, le=20, description="the length of the wall put across the way (m)"
    )


def _way(world: Any, start: tuple[float, float], goal: tuple[float, float]) -> np.ndarray:
    """The shortest way from `start` to `goal`: the cells down the distance field."""
    res = grid(world, RESOLUTION)
    field = world.distance_field(goal, resolution=res)
    ny, nx = field.shape
    i, j = int(start[1] / res), int(start[0] / res)
    points = [(start[0], start[1])]
    for _ in range(nx * ny):
        best = (field[i, j], i, j)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                a, b = i + di, j + dj
                if 0 <= a < ny and 0 <= b < nx and field[a, b] < best[0]:
                    best = (field[a, b], a, b)
        if best[1:] == (i, j):
            break
        i, j = best[1], best[2]
        points.append(((j + 0.5) * res, (i + 0.5) * res))
    return np.asarray(points)


def across_the_way(
    world: Any, start: tuple[float, float], goal: tuple[float, float], length: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """Adds a wall of `length` m across the shortest way from `start` to `goal` (in a
    world with no obstacle added yet), at the first point from the way's middle on (then
    from its middle back) where it stands without cutting the two apart or touching the
    robot; returns its ends, or None."""
    way = _way(world, start, goal)
    if len(way) < 5:
        return None
    steps = np.hypot(*np.diff(way, axis=0).T)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    middle = int(np.searchsorted(along, along[-1] / 2))
    order = [*range(middle, len(way) - 2), *range(middle - 1, 1, -1)]
    for k in order:
        d = way[k + 1] - way[k - 1]
        d = d / max(np.hypot(*d), 1e-12)
        normal = np.array([-d[1], d[0]]) * length / 2
        a, b = tuple(way[k] - normal), tuple(way[k] + normal)
        probe = _copy(world)
        try:
            probe.add_obstacle(a, b, thickness=THICKNESS)
        except Exception:
            continue
        if np.isfinite(geodesic(probe, start, goal)):
            world.add_obstacle(a, b, thickness=THICKNESS)
            return (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))
    return None


def _copy(world: Any) -> Any:
    """A world of the same arena (no obstacle added yet) with the robot where it is, and
    the person, if any, standing where it is."""
    w = World(world.arena, dt=world.dt)
    x, y, h = world.pose
    person = world.person_pose
    if person is not None:
        try:
            w.set_person_stand(person[0], person[1])
        except AnimatError:  # the copy's robot, at its start, is in the way: move it first
            w.teleport(x, y, h)
            w.set_person_stand(person[0], person[1])
    w.teleport(x, y, h)
    return w


@_register(
    "new-obstacle",
    summary="comparison task: homing from one start, then around a wall put across the way",
    protocol=NewObstacleProtocol,
    arena="open-field",
    needs="free space reachable from where the walk ends, a start protocol."
    "min_start_distance away, and room for a wall across the way between them",
    arenas=("open-field",),
    full=("open-field", "generated:clutter:1", "generated:rooms:0"),
)
def new_obstacle(run: Any) -> dict[str, Any]:
    """Walk, the goal where it ends, trials from one start; a wall across the way, trials."""
    p: NewObstacleProtocol = run.protocol
    w = walk_first(run, "new-obstacle")
    adapter, world, walk = w.adapter, w.world, w.walk
    goal = w.end
    adapter.set_goal(world, goal, None)
    start = draw_starts(world, goal, 1, run.rng, min_distance=p.min_start_distance, among=walk)[0]
    before_geodesic = geodesic(world, start[:2], goal)
    before, _ = run_trials(
        run,
        world,
        adapter.brain,
        [start] * p.trials_before,
        goal,
        radius=w.radius,
        timeout_s=p.timeout_s,
        phase="trials on the learned way",
    )
    world.teleport(*start)
    wall = across_the_way(world, start[:2], goal, p.obstacle_length)
    if wall is None:
        raise ParameterError(
            "protocol.obstacle_length: no wall of this length fits across the way from "
            f"{start[:2]} to {goal} without cutting them apart"
        )
    adapter.world_changed(world, [(*wall, THICKNESS)])
    after, _ = run_trials(
        run,
        world,
        adapter.brain,
        [start] * p.trials_after,
        goal,
        radius=w.radius,
        timeout_s=p.timeout_s,
        phase="trials around the obstacle",
    )
    return {
        **w.summary(run, "new-obstacle", [*before, *after]),
        "goal": [goal[0], goal[1]],
        "start": [float(v) for v in start],
        "obstacle": [list(wall[0]), list(wall[1])],
        "detour_m": float(geodesic(world, start[:2], goal) - before_geodesic),
        "trials": len(after),
        "success_before": float(np.mean([o.success for o in before])),
        **measures(after, w.radius, goal),
        "learning_min": _relearning_min(after),
        "outcomes": [o.success for o in after],
    }
