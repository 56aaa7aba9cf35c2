"""Paper 002's `FollowPersonBrain` in the comparison: a person who walks the arena first.

The brain learns its map (a growing neural gas, GNG) by watching a person walk under a
ceiling camera, and it walks to where the person is: the reward spreads from the
person's GNG winner (eqs 6–7). A task's arena has neither a person nor a ceiling camera,
so for this brain the task's arena is given what paper 002's lab has (`with_person`):

- a person of the robot's size (so that it walks the space the robot can reach) at a
  start drawn (seeded) from the free space reachable from the robot's start, walking to
  random way-points drawn by the world over the space it can reach (the `[person]`
  table's `waypoints` mode, seeded by the world's seed): nothing depends on the arena's
  layout, presets and generated arenas alike;
- a ceiling camera over the arena's centre with home-lab's scale at its centre (focal
  length over height = 200 px / 3 m), 3 m up or the arena's half-diagonal if that is
  higher (so its edges are imaged at half the centre's scale or more), its image just
  large enough to see the whole arena, with home-lab's noise (2 px) and misses (10 %);
- the robot's two chest sonars (the `sonar` fan of eqs 21–22), beside its own fans.

The task's unrewarded walk is the person's (`protocol.explore_s`; the robot stands, the
mapping phase); it is the brain's learning time. The goal is given in the paper's terms:
the person stands on it (where the person's walk ended for the tasks whose goal is where
the walk ends; the goal zone's centre otherwise; the new goal when the goal moves) and
the brain, in its approach phase, walks to the person. The person's body covers the goal,
so a trial succeeds when the robot's centre comes within `goal_radius` of the person's
body (of its centre: `goal_radius` plus the person's radius).
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from animat._animat import AnimatError, Arena, Trace, World
from animat.compare.adapters import Adapter, register
from animat.config import parameter_error
from animat.experiments.common import arena_error, grid

__all__ = ["FollowPersonAdapter", "ceiling_camera", "person_start", "with_person"]

#: Home-lab's ceiling camera (the preset `follow-person`): its height (m) and focal
#: length (px per radian), so its scale under the lens (px per m), its noise and misses.
HOME_LAB_HEIGHT, HOME_LAB_FOCAL = 3.0, 200.0
NOISE_PX, MISS_PROBABILITY = 2.0, 0.1
#: The image's margin round the arena (px).
MARGIN_PX = 16
#: The chest sonars of the preset `follow-person` (paper 002's Nao).
SONAR = {"name": "sonar", "angles": [20.0, -20.0], "max_range": 0.8}
#: The person's start keeps this much more room round it than its body needs (m): its
#: walker plans with a clearance of 0.05 m.
START_ROOM = 0.1
#: Grid of the start's draw (m), and how many drawn starts are tried.
START_RESOLUTION, START_TRIES = 0.05, 32
#: The person's track is sampled every this many steps while it walks.
TRACK_EVERY = 4


def ceiling_camera(size: tuple[float, float]) -> dict[str, Any]:
    """A `[ceiling_camera]` table that sees the whole arena of `size` (m) (see the module's
    docstring)."""
    w, h = (float(v) for v in size)
    height = max(HOME_LAB_HEIGHT, float(np.hypot(w, h)) / 2)
    focal = HOME_LAB_FOCAL / HOME_LAB_HEIGHT * height
    # The equidistant fish-eye images a point ρ off the axis at focal · atan(ρ / height)
    # px: the image's half-sides are those of the arena's half-sides.
    half = [focal * np.arctan(s / 2 / height) for s in (w, h)]
    return {
        "height": height,
        "image_size": [int(np.ceil(2 * (v + MARGIN_PX))) for v in half],
        "focal": focal,
        "centre_offset": [0.0, 0.0],
        "rotation": 0.0,
        "noise_px": NOISE_PX,
        "miss_probability": MISS_PROBABILITY,
    }


def person_start(arena: Arena, rng: np.random.Generator) -> list[tuple[float, float]]:
    """Candidate starts of the person, in a random order drawn from `rng`: points of the
    free space reachable from the robot's start with `START_ROOM` m to spare round a
    robot-sized body, clear of the robot's start."""
    world = World(arena)
    x, y, _ = world.pose
    res = grid(world, START_RESOLUTION)
    field = world.distance_field((x, y), resolution=res)
    free = np.isfinite(field)
    # Erode by START_ROOM: every cell within that distance free too.
    k = int(np.ceil(START_ROOM / res))
    room = free.copy()
    for di in range(-k, k + 1):
        for dj in range(-k, k + 1):
            if di * di + dj * dj <= k * k:
                room &= np.roll(np.roll(free, di, axis=0), dj, axis=1)
    room[:k], room[-k:], room[:, :k], room[:, -k:] = False, False, False, False
    radius = float(arena.to_dict()["robot"]["radius"])
    room &= field > 2 * radius + START_ROOM
    iy, ix = np.nonzero(room)
    if len(iy) == 0:
        raise arena_error(
            "arena",
            f"{arena.name!r} has no room for a person of the robot's size in the free "
            "space reachable from the robot's start",
        )
    order = rng.permutation(len(iy))[:START_TRIES]
    return [((ix[i] + 0.5) * res, (iy[i] + 0.5) * res) for i in order]


def with_person(arena: Arena, rng: np.random.Generator) -> Arena:
    """`arena` with a walking person, a ceiling camera and the chest sonars, each unless
    it has one (see the module's docstring); the person's start is drawn from `rng`."""
    d = arena.to_dict()
    robot = d["robot"]
    if not any(r.get("name") == "sonar" for r in robot.get("range", [])):
        robot["range"] = [*robot.get("range", []), dict(SONAR)]
    if d.get("ceiling_camera") is None:
        d["ceiling_camera"] = ceiling_camera(arena.size)
    if d.get("person") is not None:
        return Arena.from_dict(d)
    bare = Arena.from_dict(d)
    error: Exception | None = None
    for start in person_start(bare, rng):
        d["person"] = {
            "start": [float(start[0]), float(start[1])],
            "mode": "waypoints",
            "radius": float(robot["radius"]),
        }
        try:
            out = Arena.from_dict(d)
            World(out)
        except AnimatError as e:
            error = e
            continue
        return out
    raise arena_error("arena", f"no start found for the person in {arena.name!r} ({error})")


def densify(track: np.ndarray, every: int) -> np.ndarray:
    """The track's points with `every` − 1 points interpolated between neighbours."""
    if len(track) < 2 or every <= 1:
        return track
    t = np.linspace(0.0, 1.0, every, endpoint=False)
    a, b = track[:-1], track[1:]
    mid = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 2)
    return np.vstack([mid, track[-1:]])


class FollowPersonAdapter(Adapter):
    """Paper 002: the person walks the arena first while the robot stands and the brain
    maps the person's movements (the mapping phase); the goal is where the person
    stands, the brain walks to them (the approach phase)."""

    implements = frozenset({"explore", "goal", "reset"})
    #: The world gets its person from a stream of its own (the run's world seed).
    STREAM: ClassVar[int] = 0x002

    def __init__(self, run: Any, brain: Any) -> None:
        super().__init__(run, brain)
        self.track = np.zeros((0, 2))
        self.person_radius = 0.0

    @classmethod
    def unable(cls, task: str) -> str | None:
        if task == "two-needs":
            return (
                "walks to the one person it watches (the reward spreads from the person's "
                "GNG winner, eqs 6–7): it has no motivations to choose between two goals"
            )
        return None

    @classmethod
    def build(cls, run: Any, arena: Arena | None = None, **overrides: Any) -> tuple[World, Any]:
        rng = np.random.default_rng([int(run.world_seed), cls.STREAM])
        world = run.world(with_person(arena if arena is not None else run.arena, rng))
        size = [float(v) for v in world.ceiling_image_size]
        given = run.config.brain.get("image_size")
        if given is not None and [float(v) for v in given] not in ([640.0, 480.0], size):
            raise parameter_error(
                "brain.image_size",
                f"is the ceiling camera's ({size[0]:.0f} × {size[1]:.0f} px, sized to the "
                f"arena), got {list(given)}",
            )
        adapter = cls(run, run.brain(**overrides, image_size=size))
        adapter.person_radius = float(world.arena.to_dict()["person"]["radius"])
        return world, adapter

    def explore(self, world: World, steps: int, zone: int | None) -> list[Trace]:
        """The person walks for `steps` steps while the robot stands (mapping)."""
        if steps <= 0:
            return []
        self.brain.set_mode("mapping")
        world.set_person_walking()
        parts, track = [], [world.person_pose[:2]]
        done = 0
        with self.run.progress.phase("the person walks", steps) as update:
            while done < steps:
                n = min(TRACK_EVERY, steps - done)
                parts.append(self.run.simulate(world, self.brain, n, phase=""))
                track.append(world.person_pose[:2])
                done += n
                if done % 1000 < TRACK_EVERY:
                    update(done)
        self.track = densify(np.asarray(track, dtype=float), TRACK_EVERY)
        return parts

    def walked(self, parts: list[Trace]) -> np.ndarray:
        return self.track

    def walk_end(self, world: World) -> tuple[float, float]:
        x, y, _ = world.person_pose
        return (float(x), float(y))

    def goal_radius(self, radius: float) -> float:
        return radius + self.person_radius

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        _stand(world, goal, self.person_radius)
        self.brain.set_mode("approach")

    def move_goal(self, world: World, goal: tuple[float, float]) -> None:
        self.set_goal(world, goal, None)


def _stand(world: World, goal: tuple[float, float], radius: float) -> None:
    """The person (of `radius` m) stands on the goal; the robot is moved out of the way
    first if it stands there (each trial puts it on its start anyway)."""
    x, y, _ = world.pose
    reach = radius + float(world.arena.to_dict()["robot"]["radius"]) + 0.05
    if np.hypot(x - goal[0], y - goal[1]) < reach:
        res = grid(world, 0.1)
        field = world.distance_field(goal, resolution=res)
        iy, ix = np.nonzero(np.isfinite(field) & (field >= reach + 0.5))
        for i in np.argsort(field[iy, ix]):
            cx, cy = (ix[i] + 0.5) * res, (iy[i] + 0.5) * res
            if world.is_free(cx, cy):
                world.teleport(cx, cy, 0.0)
                break
    try:
        world.set_person_stand(*goal)
    except AnimatError as e:
        raise arena_error(
            "protocol.goal", f"the person cannot stand on the goal {goal}: {e}"
        ) from None


register("FollowPersonBrain", FollowPersonAdapter)
