"""The one trial runner of the navigation protocols: goals given as a point or a zone's
name, starts drawn from the space reachable from the goal (a minimum geodesic distance
away, spread out), and trials that end on reaching the goal or on a timeout, each with
its outcome measured once, here, for the summary and the figures alike."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from animat._animat import Arena, ArenaError, Trace, World
from animat.config import parameter_error
from animat.experiments.common import grid

__all__ = [
    "GOAL_RADIUS",
    "Outcome",
    "draw_starts",
    "resolve_goal",
    "run_trials",
    "summarize",
    "zone_mask",
    "zone_reachable",
]

#: A goal counts as reached when the robot's centre is this close to it (m), unless the
#: protocol says otherwise.
GOAL_RADIUS = 0.3


def _arena_error(field: str, message: str) -> ArenaError:
    e = ArenaError(f"{field}: {message}")
    e.field = field
    return e


def resolve_goal(arena: Arena, goal: Sequence[float] | str | None, *, field: str = "protocol.goal"):
    """The goal point: `(x, y)` as given, the centre of the zone named `goal` (its name,
    or its kind: `"goal"` takes the arena's first goal zone), or None when `goal` is None.
    A name the arena lacks is an `ArenaError` saying what it has."""
    if goal is None:
        return None
    if isinstance(goal, str):
        zones = arena.to_dict().get("zones", [])
        chosen = [z for z in zones if z.get("name") == goal] or [
            z for z in zones if z["kind"] == goal
        ]
        if chosen:
            z = chosen[0]
            if not zone_reachable(arena, z):
                raise _arena_error(
                    field,
                    f"the zone {goal!r} at ({z['at'][0]:g}, {z['at'][1]:g}) covers no free space "
                    "the robot can reach from its start",
                )
            return _zone_point(arena, z)
        have = sorted({z.get("name") or z["kind"] for z in zones}) or ["no zones"]
        raise _arena_error(
            field, f"the arena {arena.name!r} has no zone {goal!r} (it has: {', '.join(have)})"
        )
    try:
        x, y = (float(v) for v in goal)
    except (TypeError, ValueError):
        raise parameter_error(
            field, f"must be (x, y) in metres or a zone's name, got {goal!r}"
        ) from None
    if not (np.isfinite(x) and np.isfinite(y)):
        raise parameter_error(field, f"must be finite, got {goal!r}")
    if not World(arena).is_free(x, y):
        raise parameter_error(field, f"({x}, {y}) is not free space for the robot")
    return (x, y)


def _zone_point(arena: Arena, zone: dict, finest: float = 0.05) -> tuple[float, float]:
    """The zone's centre, or, where the robot cannot stand there (a zone in a corner),
    the reachable free cell centre in the zone nearest to it."""
    x, y = float(zone["at"][0]), float(zone["at"][1])
    world = World(arena)
    if world.is_free(x, y):
        return (x, y)
    resolution = grid(arena, finest)
    free = world.free_space(resolution=resolution)
    inside = free & zone_mask(zone, free.shape, resolution)
    iy, ix = np.nonzero(inside)
    cx, cy = (ix + 0.5) * resolution, (iy + 0.5) * resolution
    k = int(np.argmin((cx - x) ** 2 + (cy - y) ** 2))
    return (float(cx[k]), float(cy[k]))


def zone_reachable(arena: Arena, zone: dict, finest: float = 0.05) -> bool:
    """Whether some free space reachable from the robot's start lies in `zone` (a disc of
    `radius` or a rectangle of `size`, centred at `at`), on a grid of `finest` m or, in a
    large arena, as fine as the world's grid bound allows."""
    resolution = grid(arena, finest)
    free = World(arena).free_space(resolution=resolution)
    return bool(np.any(free & zone_mask(zone, free.shape, resolution)))


def zone_mask(zone: dict, shape: tuple[int, int], resolution: float) -> np.ndarray:
    """The cells of a grid (`shape`, laid out as `World.distance_field`) whose centres lie
    in `zone` (a disc of `radius` or a rectangle of `size` centred at `at`); a zone smaller
    than a cell has the cell under its centre."""
    ny, nx = shape
    xs = (np.arange(nx) + 0.5) * resolution - zone["at"][0]
    ys = (np.arange(ny) + 0.5) * resolution - zone["at"][1]
    dx, dy = np.meshgrid(xs, ys)
    if "radius" in zone:
        inside = dx * dx + dy * dy <= zone["radius"] ** 2
    else:
        inside = (np.abs(dx) <= zone["size"][0] / 2) & (np.abs(dy) <= zone["size"][1] / 2)
    i = min(max(int(zone["at"][1] / resolution), 0), ny - 1)
    j = min(max(int(zone["at"][0] / resolution), 0), nx - 1)
    inside[i, j] = True
    return inside


def require_landmarks(arena: Arena, front_end: str | None, option: str = "brain.front_end") -> None:
    """Landmarks to see (cards or pillars) for a front end that reads them: `landmarks`
    (the landmark sensor) and `visual` (the views of cue cards and pillars), given as
    `option`. An arena without any is an `ArenaError` on `arena`, before anything runs."""
    kinds = [lm["kind"] for lm in arena.to_dict().get("landmarks", [])]
    if kinds.count("card") + kinds.count("pillar") > 0:
        return
    what = {
        "landmarks": f"the landmark front end ({option} = landmarks) reads the landmark sensor",
        "visual": f"the visual front end ({option} = visual) learns its places from the "
        "views of cue cards and pillars",
    }.get(front_end or "")
    if what is None:
        return
    e = ArenaError(f"arena: {what}, but the arena {arena.name!r} has no cards and no pillars")
    e.field = "arena"
    raise e


def draw_starts(
    world: World,
    goal: tuple[float, float],
    n: int,
    rng: np.random.Generator,
    *,
    min_distance: float = 1.0,
    among: np.ndarray | None = None,
    resolution: float | None = None,
    field: str = "protocol.min_start_distance",
) -> list[tuple[float, float, float]]:
    """`n` start poses spread over the free space reachable from `goal` (farthest-point
    sampling), at least `min_distance` m from it along the shortest free path, with
    uniform random headings. With `among` (an (N, ≥2) array of positions, e.g. the
    explored walk), only the reachable cells those positions visit are candidates. An
    arena with no such place is an `ArenaError` on `field`, the option that gave
    `min_distance`. The grid: `resolution`, by default 0.1 m (coarser in an arena too large
    for it)."""
    resolution = resolution or grid(world, 0.1)
    to_goal = world.distance_field(goal, resolution=resolution)
    rows, cols = to_goal.shape
    ok = np.isfinite(to_goal) & (to_goal >= min_distance)
    if among is not None and len(among):
        seen = np.zeros_like(ok)
        ix = np.clip((among[:, 0] / resolution).astype(int), 0, cols - 1)
        iy = np.clip((among[:, 1] / resolution).astype(int), 0, rows - 1)
        seen[iy, ix] = True
        if (ok & seen).any():
            ok &= seen
    iy, ix = np.nonzero(ok)
    pts = np.column_stack([(ix + 0.5) * resolution, (iy + 0.5) * resolution])
    pts = np.array([p for p in pts if world.is_free(p[0], p[1])]).reshape(-1, 2)
    if len(pts) == 0:
        raise _arena_error(
            field,
            f"no free place is reachable at least {min_distance} m from the goal {goal}",
        )
    chosen = [pts[rng.integers(len(pts))]]
    dist = np.hypot(*(pts - chosen[0]).T)
    while len(chosen) < min(n, len(pts)):
        k = int(np.argmax(dist))
        chosen.append(pts[k])
        dist = np.minimum(dist, np.hypot(*(pts - pts[k]).T))
    while len(chosen) < n:  # fewer cells than trials: repeat places, new headings
        chosen.append(chosen[len(chosen) % len(pts)])
    return [(float(x), float(y), float(rng.uniform(-np.pi, np.pi))) for x, y in chosen]


@dataclass(frozen=True)
class Outcome:
    """One trial, measured."""

    start: tuple[float, float, float]
    """Start pose: x, y (m), heading (rad)."""
    success: bool
    """Whether the robot's centre came within the goal radius."""
    steps: int
    """Steps run."""
    time_s: float
    """Simulated time (s)."""
    path_m: float
    """Length of the path driven (m)."""
    geodesic_m: float
    """Shortest free path from the start to the goal (m)."""
    end: tuple[float, float, float]
    """Where the trial ended."""

    @property
    def ratio(self) -> float | None:
        """Path length over the shortest path to the goal's centre, for successful trials
        (below 1 for a short trial: it ends at the goal radius; the comparison's
        `measures` divides by the geodesic less the radius)."""
        ok = self.success and self.geodesic_m > 0 and np.isfinite(self.geodesic_m)
        return self.path_m / self.geodesic_m if ok else None

    def to_dict(self) -> dict[str, Any]:
        """As plain data (for `trials.json`)."""
        return {**asdict(self), "ratio": self.ratio}


def run_trials(
    run: Any,
    world: World,
    brain: Any,
    starts: Sequence[tuple[float, float, float]],
    goal: tuple[float, float],
    *,
    radius: float = GOAL_RADIUS,
    timeout_s: float,
    before: Callable[[Any, World, int], None] | None = None,
    phase: str = "trials",
) -> tuple[list[Outcome], list[Trace]]:
    """One trial from each start: the robot is put there, the brain reset (and
    `before(brain, world, k)` called), then run until its centre is within `radius` of
    `goal` or `timeout_s` has passed. Returns the outcomes and the traces."""
    gx, gy = goal
    steps = max(1, int(round(timeout_s / world.dt)))
    outcomes: list[Outcome] = []
    traces: list[Trace] = []
    bar = run.progress.phase(phase, len(starts), unit="trial") if phase else None
    with bar if bar is not None else contextlib.nullcontext(lambda done: None) as update:
        for k, (x, y, h) in enumerate(starts):
            world.teleport(x, y, h)
            if hasattr(brain, "reset"):
                brain.reset()
            if before is not None:
                before(brain, world, k)
            tr = run.simulate(world, brain, steps, phase="", stop_at=(gx, gy, radius))
            end = world.pose
            pose = np.vstack([tr.pose[:, :2], np.asarray(end[:2])[None]])
            outcomes.append(
                Outcome(
                    start=(x, y, h),
                    success=bool(np.hypot(end[0] - gx, end[1] - gy) <= radius),
                    steps=len(tr),
                    time_s=len(tr) * world.dt,
                    path_m=float(np.hypot(*np.diff(pose, axis=0).T).sum()),
                    geodesic_m=world.geodesic_distance(
                        (x, y), (gx, gy), resolution=grid(world, 0.05)
                    ),
                    end=tuple(float(v) for v in end),
                )
            )
            traces.append(tr)
            update(k + 1)
    return outcomes, traces


def summarize(outcomes: Sequence[Outcome], prefix: str) -> dict[str, Any]:
    """`PREFIX.trials`, `.success_rate`, `.path_ratio_median`, `.steps_median` and
    `.time_median_s` of a list of outcomes."""
    ok = [o for o in outcomes if o.success]
    ratios = [o.ratio for o in ok if o.ratio is not None]
    n = len(outcomes)
    return {
        f"{prefix}.trials": n,
        f"{prefix}.success_rate": len(ok) / n if n else None,
        f"{prefix}.path_ratio_median": float(np.median(ratios)) if ratios else None,
        f"{prefix}.steps_median": float(np.median([o.steps for o in ok])) if ok else None,
        f"{prefix}.time_median_s": float(np.median([o.time_s for o in ok])) if ok else None,
    }
