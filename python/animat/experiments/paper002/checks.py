"""What `animat run follow-person` checks before anything runs: the arena has the
person, the ceiling camera and the sonars, the person stands where the robot can go, and
the protocol's distances and box sizes are ones the arena and the world can hold."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat._animat import World
from animat.config import parameter_error
from animat.experiments.common import MIN_FEATURE, arena_error, grid
from animat.experiments.trials import zone_mask

__all__ = [
    "check_obstacle_size",
    "check_person_reachable",
    "check_reach",
    "check_separation",
    "needs",
]


def needs(world: World, arena: Any) -> None:
    """The arena has the person, the ceiling camera and the robot's sonars."""
    d = arena.to_dict()
    if world.person_pose is None:
        raise arena_error(
            "arena.person",
            f"the arena {arena.name!r} has no [person]; follow-person needs a person to "
            "watch while mapping and to walk to",
        )
    if world.ceiling_image_size is None:
        raise arena_error(
            "arena.ceiling_camera",
            f"the arena {arena.name!r} has no [ceiling_camera]; follow-person's brain sees "
            "the person and the robot only through it",
        )
    # The camera must see where the agents start: else the map is learned blind.
    w, h = world.ceiling_image_size
    for who, (x, y) in (("robot", world.pose[:2]), ("person", world.person_pose[:2])):
        uv = world.ceiling_project(float(x), float(y))
        if uv is None or not (0 <= uv[0] < w and 0 <= uv[1] < h):
            where = "nowhere" if uv is None else f"at ({uv[0]:.0f}, {uv[1]:.0f}) px"
            raise arena_error(
                "arena.ceiling_camera",
                f"the ceiling camera of {arena.name!r} does not see the {who}'s start "
                f"({float(x):g}, {float(y):g}): it falls {where}, outside its {w} × {h} px "
                "image; follow-person's brain learns the room through the camera (check its "
                "position, height and focal length)",
            )
    fans = [r.get("name") for r in d.get("robot", {}).get("range", [])]
    if "sonar" not in fans:
        raise arena_error(
            "arena.robot.range",
            f"the robot of {arena.name!r} has no range fan named 'sonar' (its fans: "
            f"{', '.join(str(f) for f in fans) or 'the default IR ring'}); the sonar "
            "interaction of paper 002 reads it",
        )


def check_person_reachable(world: World) -> None:
    """The person's start is in the free space the robot reaches from its own (within
    their radii of a place the robot's centre can be): else the robot could never walk
    to them, and the person's mapping walk maps a room the robot is not in."""
    d = world.arena.to_dict()
    x, y = (float(v) for v in world.person_pose[:2])
    r = grid(world, 0.05)
    field = world.distance_field(tuple(world.pose[:2]), resolution=r)
    near = float(d["person"]["radius"]) + float(d["robot"]["radius"]) + r
    if not np.isfinite(field[zone_mask({"at": [x, y], "radius": near}, field.shape, r)]).any():
        raise arena_error(
            "arena.person",
            f"the person's start ({x:g}, {y:g}) is not in the free space the robot reaches "
            f"from its start in {world.arena.name!r} (a wall or furniture seals it off): "
            "follow-person's robot walks to the person; put the person's start in the "
            "robot's room, or open a way",
        )


def check_separation(world: World, min_separation: float) -> None:
    """`min_separation_m` no more than the free space the robot reaches can hold: its two
    farthest places along free paths (two sweeps of the distance field: the farthest
    place from the start, then the farthest from that, `far`; no two places are more
    than `2 far` apart)."""
    r = grid(world, 0.1)
    field = world.distance_field(tuple(world.pose[:2]), resolution=r)
    if not np.isfinite(field).any():
        return
    i, j = np.unravel_index(np.argmax(np.where(np.isfinite(field), field, -1)), field.shape)
    again = world.distance_field(((j + 0.5) * r, (i + 0.5) * r), resolution=r)
    far = float(np.max(again[np.isfinite(again)], initial=0.0))
    if min_separation > 2 * far:
        raise parameter_error(
            "protocol.min_separation_m",
            f"{min_separation:g} m between the person and the robot's start is more than the "
            f"free space the robot reaches in {world.arena.name!r} holds: its farthest two "
            f"places are about {far:.1f} m apart along free paths; give less",
        )


def check_obstacle_size(p: Any) -> None:
    """The box no thinner and no shorter than the world's thinnest obstacle."""
    for name in ("obstacle_thickness", "obstacle_length"):
        value = getattr(p, name)
        if value < MIN_FEATURE:
            raise parameter_error(
                f"protocol.{name}",
                f"must be at least {MIN_FEATURE:g} m (the thinnest obstacle the physics "
                f"sub-steps for), got {value:g}",
            )


def check_reach(arena: Any, reach: float) -> None:
    """`reach_m` beyond the robot's and the person's radii (their centres come no closer)."""
    d = arena.to_dict()
    person, robot = float(d["person"]["radius"]), float(d["robot"]["radius"])
    if reach <= person + robot:
        raise parameter_error(
            "protocol.reach_m",
            f"must exceed the person's radius plus the robot's ({person:g} + {robot:g} = "
            f"{person + robot:g} m in {arena.name!r}: their centres come no closer), got "
            f"{reach:g}",
        )
