"""The comparison's `new-obstacle` task (paper 002, Fig. 5: a new obstacle across a
learned route, in any arena): after a walk without reward the goal is where the walk ends
and `trials_before` trials go there from one start; then a wall `obstacle_length` m long
is added square across the shortest way from that start to the goal (at the place
nearest its middle where the wall leaves the two connected and makes the way longer,
`across_the_way`), and `trials_after` trials go from the same start around it.

Measured after the obstacle: `success_rate`, `path_ratio` (against the geodesic around
the obstacle), `spl`, `time_to_goal_s`, `learning_min` (simulated minutes of trials before
the first success); before it, `success_before`; and `detour_m`, how much longer the
shortest way became.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import AnimatError, World
from animat.compare.goal_moved import _relearning_min
from animat.compare.tasks import TaskProtocol, _register, measures, walk_first
from animat.config import parameter_error
from animat.experiments.common import arena_error, geodesic, grid
from animat.experiments.trials import draw_starts, run_trials

__all__ = ["NewObstacleProtocol", "across_the_way"]

#: The distance field's cell side (m) for finding the shortest way.
RESOLUTION = 0.05
#: The added wall's thickness (m).
THICKNESS = 0.1
#: The share of a wall's lengthening of the way when centred on a straight way that it
#: must bring where it is put (`_needed_detour`).
DETOUR_SHARE = 0.5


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


def _way(world: Any, start: tuple[float, float], goal: tuple[float, float]) -> np.ndarray | None:
    """The shortest way from `start` to `goal` as a polyline, or None when the two are
    not connected: the cells down the distance field (a staircase of 8-neighbour steps,
    which can stray a cell or more from the true shortest path and bends where it does
    not), pulled taut wherever the straight segment over the free grid is clear, so it
    runs, and measures, as the shortest path does to within about a cell."""
    res = grid(world, RESOLUTION)
    field = world.distance_field(goal, resolution=res)
    free = np.array(world.free_space(resolution=res), dtype=bool)
    ny, nx = field.shape
    i, j = min(int(start[1] / res), ny - 1), min(int(start[0] / res), nx - 1)
    points = [(start[0], start[1])]
    free[i, j] = True  # the robot stands there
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
    if field[i, j] != 0.0:  # stopped short of the goal's cell: not connected
        return None
    gi, gj = min(int(goal[1] / res), ny - 1), min(int(goal[0] / res), nx - 1)
    free[gi, gj] = True
    points.append((goal[0], goal[1]))
    return _taut(np.asarray(points, dtype=float), free, res)


def _clear(free: np.ndarray, res: float, p: np.ndarray, q: np.ndarray) -> bool:
    """Whether every sample (a quarter cell apart) of the segment p–q is on a free cell."""
    n = int(np.ceil(np.hypot(*(q - p)) / (0.25 * res))) + 1
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    xy = p + t * (q - p)
    ix = np.clip((xy[:, 0] / res).astype(int), 0, free.shape[1] - 1)
    iy = np.clip((xy[:, 1] / res).astype(int), 0, free.shape[0] - 1)
    return bool(free[iy, ix].all())


def _taut(points: np.ndarray, free: np.ndarray, res: float) -> np.ndarray:
    """`points` pulled taut: from each kept point on, the farthest point reached by
    clear segments to every point before it is the next kept one."""
    kept, k = [points[0]], 0
    while k < len(points) - 1:
        m = k + 1
        while m + 1 < len(points) and _clear(free, res, points[k], points[m + 1]):
            m += 1
        kept.append(points[m])
        k = m
    return np.asarray(kept)


def _length(way: np.ndarray) -> float:
    return float(np.hypot(*np.diff(way, axis=0).T).sum())


def across_the_way(
    world: Any, start: tuple[float, float], goal: tuple[float, float], length: float
) -> tuple[tuple[float, float], tuple[float, float]]:
    """Adds a wall of `length` m square across the shortest way from `start` to `goal` (in
    a world with no obstacle added yet), centred on the way at the place nearest its
    middle (trying every `2 * RESOLUTION` m along it; slid along itself into the arena's
    frame where it sticks out, `_inside`) where the wall stays clear of the robot (and the
    person), leaves the goal free and the two connected, and lengthens the way by
    `_needed_detour` at least; returns its ends. When no place does, a `ParameterError` on
    `protocol.obstacle_length` says what kept the wall from the places tried, the most
    frequent reason first."""
    way = _way(world, start, goal)
    if way is None:
        raise arena_error("arena", f"no free way from {_xy(start)} to the goal {_xy(goal)}")
    before = _length(way)
    need = _needed_detour(before, length)
    res = grid(world, RESOLUTION)
    rejected: Counter[str] = Counter()
    for centre, direction in _places(way, 2 * res):
        normal = np.array([-direction[1], direction[0]]) * length / 2
        centre = _inside(centre, normal, world.arena.size)
        if centre is None:
            rejected["sticks out of the arena"] += 1
            continue
        a, b = tuple(float(v) for v in centre - normal), tuple(float(v) for v in centre + normal)
        probe = _copy(world)
        try:
            probe.add_obstacle(a, b, thickness=THICKNESS)
        except AnimatError as e:
            rejected[_why(e)] += 1
            continue
        if world.is_free(*goal) and not probe.is_free(*goal):
            rejected["covers the goal"] += 1
            continue
        after = _way(probe, start, goal)
        if after is None:
            rejected["cuts the start off from the goal"] += 1
        elif _length(after) - before < need:
            rejected[f"lengthens the way by less than {need:.2f} m"] += 1
        else:
            world.add_obstacle(a, b, thickness=THICKNESS)
            return a, b
    tried = sum(rejected.values())
    why = (
        ", ".join(f"{reason} at {n}" for reason, n in rejected.most_common())
        if tried
        else f"the way ({before:.2f} m) is too short to put a wall across"
    )
    raise parameter_error(
        "protocol.obstacle_length",
        f"no wall of {length:g} m fits across the way from {_xy(start)} to the goal "
        f"{_xy(goal)} ({before:.2f} m) that leaves them connected and lengthens the way by "
        f"{need:.2f} m at least; of the {tried} places tried along it, the wall {why}",
    )


def _needed_detour(way: float, length: float) -> float:
    """How much a wall of `length` m must lengthen a way of `way` m to count as across
    it: half of what it adds when its middle is on a straight way of this length halfway
    along (`2·hypot(way/2, length/2) − way`), so that the way meets the wall well inside
    its length, not by one end (on a straight way, within about 30 % of its half-length
    of its middle), and one grid cell (`RESOLUTION`) at least, below which a lengthening
    is not told from the grid's rounding of the way."""
    centred = 2.0 * float(np.hypot(way / 2, length / 2)) - way
    return max(RESOLUTION, DETOUR_SHARE * centred)


def _places(way: np.ndarray, step: float):
    """Points every `step` m along `way` (not its ends), each with the unit direction of
    the way there, the nearest to the way's middle first."""
    seg = np.diff(way, axis=0)
    lens = np.hypot(*seg.T)
    seg, lens = seg[lens > 1e-9], lens[lens > 1e-9]
    if not len(lens):
        return
    starts = np.concatenate([[0.0], np.cumsum(lens)[:-1]])
    origins = way[0] + np.concatenate([[[0.0, 0.0]], np.cumsum(seg, axis=0)[:-1]])
    total = float(lens.sum())
    s = np.arange(step, total - step / 2, step)
    for si in s[np.argsort(np.abs(s - total / 2), kind="stable")]:
        k = min(int(np.searchsorted(starts, si, side="right")) - 1, len(lens) - 1)
        u = seg[k] / lens[k]
        yield origins[k] + (si - starts[k]) * u, u


def _inside(centre: np.ndarray, normal: np.ndarray, size: tuple[float, float]):
    """The wall's middle: `centre`, or where a wall with ends at `centre ± normal` that
    sticks out of the arena's frame goes when slid along itself the least that brings both
    ends in (the way then meets it off its middle, and the arena's wall closes the short
    side); None when that takes a slide of half its length or more."""
    half = float(np.hypot(*normal))
    u = normal / half
    lo, hi = -half, half
    eps = 1e-6
    for axis in (0, 1):
        for end in (centre - normal, centre + normal):
            p = float(end[axis])
            if abs(u[axis]) < 1e-12:
                if not eps <= p <= size[axis] - eps:
                    return None
                continue
            t = sorted(((eps - p) / u[axis], (size[axis] - eps - p) / u[axis]))
            lo, hi = max(lo, t[0]), min(hi, t[1])
    if not lo < hi:
        return None
    return centre + float(np.clip(0.0, lo, hi)) * u


def _why(e: AnimatError) -> str:
    """What an obstacle the world refused was in the way of, in a few words."""
    text = str(e)
    for key, reason in (
        ("outside the arena", "sticks out of the arena"),
        ("overlaps the robot", "overlaps the robot at the start"),
        ("overlaps the person", "overlaps the person"),
    ):
        if key in text:
            return reason
    return text


def _xy(p: tuple[float, ...]) -> str:
    return f"({p[0]:.2f}, {p[1]:.2f})"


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
