"""The plus maze as paper 003's experiment reads it from an arena: the arms are the
arena's `arm` zones (each an arm's starting place, at its end), the intersection is
their centroid, the hidden platform is the arena's first `platform` zone and is moved
from arm to arm. `plus_maze(...)` builds such a maze of any size (the preset
`plus-maze-front` is one with 2.5-m arms)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from animat._animat import Arena
from animat.builder import ArenaBuilder
from animat.experiments.common import arena_error

__all__ = ["Arm", "Maze", "plus_maze"]


@dataclass(frozen=True)
class Arm:
    """One arm: its name, the start at its end and its direction from the centre."""

    name: str
    """The arm's name: the compass word in its zone's name (`arm-3-west`: `west`), else
    the zone's name (or `arm-K`, K its zone index)."""
    at: tuple[float, float]
    """The arm zone's centre (m): where a trial starting on this arm starts."""
    heading: float
    """The arm's direction from the intersection (degrees counter-clockwise from east)."""

    def start(self, centre: tuple[float, float]) -> tuple[float, float, float]:
        """The start pose on this arm, facing the intersection (x, y in m, heading rad)."""
        h = math.atan2(centre[1] - self.at[1], centre[0] - self.at[0])
        return (self.at[0], self.at[1], h)


@dataclass(frozen=True)
class Maze:
    """The arms, the intersection and the platform of an arena."""

    arena: Arena
    arms: tuple[Arm, ...]
    centre: tuple[float, float]
    platform: int
    """The platform zone's index (the brain's `platform_zone`)."""
    offset: tuple[float, float]
    """The platform's centre relative to the start of its own arm, along and across the
    arm (m): where it is put on another arm."""
    platform_arm: str
    """The platform's own arm: the one whose direction from the intersection is nearest
    to the platform's."""

    @staticmethod
    def of(arena: Arena) -> Maze:
        """The maze of `arena`; an arena without `arm` zones (two at least) or without a
        `platform` zone is an `ArenaError` saying what is missing, and so is a platform
        in the intersection (nearer the arms' centroid than half the way to its arm's
        zone: the brain feels it only at an arm's end), or one reaching into the
        intersection (a robot taking any arm would cross it)."""
        zones = arena.to_dict().get("zones", [])
        have = ", ".join(sorted({z["kind"] for z in zones})) or "none"
        arms_z = [(k, z) for k, z in enumerate(zones) if z["kind"] == "arm"]
        if len(arms_z) < 2:
            raise arena_error(
                "arena.zones",
                f"the arena {arena.name!r} has {len(arms_z)} zone(s) of kind 'arm' (its zone "
                f"kinds: {have}); plus-maze needs one 'arm' zone at the end of each arm, "
                "two at least (the trials start there)",
            )
        platforms = [k for k, z in enumerate(zones) if z["kind"] == "platform"]
        if not platforms:
            raise arena_error(
                "arena.zones",
                f"the arena {arena.name!r} has no zone of kind 'platform' (its zone kinds: "
                f"{have}); plus-maze needs the hidden platform at an arm's end",
            )
        labels = [_label(z.get("name") or f"arm-{k}") for k, z in arms_z]
        if len(set(labels)) < len(labels):
            raise arena_error(
                "arena.zones",
                f"the arena {arena.name!r} has two 'arm' zones named alike ({', '.join(labels)})",
            )
        cx = sum(z["at"][0] for _, z in arms_z) / len(arms_z)
        cy = sum(z["at"][1] for _, z in arms_z) / len(arms_z)
        arms = tuple(
            Arm(
                name=_label(z.get("name") or f"arm-{k}"),
                at=(float(z["at"][0]), float(z["at"][1])),
                heading=math.degrees(math.atan2(z["at"][1] - cy, z["at"][0] - cx)) % 360.0,
            )
            for k, z in arms_z
        )
        for i, a in enumerate(arms):
            for b in arms[:i]:
                if _angle(a.heading, b.heading) < MIN_ARM_ANGLE:
                    # Choices are read by direction: two such arms would be one.
                    raise arena_error(
                        "arena.zones",
                        f"the 'arm' zones {b.name!r} and {a.name!r} of {arena.name!r} lie "
                        f"{_angle(a.heading, b.heading):.0f}° apart as seen from the arms' "
                        f"centroid ({cx:g}, {cy:g}); plus-maze tells arms apart by "
                        f"direction: at least {MIN_ARM_ANGLE:g}° apart",
                    )
        k = platforms[0]
        px, py = zones[k]["at"]
        own = min(arms, key=lambda a: _angle(a.heading, _direction((cx, cy), (px, py))))
        out, reach = math.hypot(px - cx, py - cy), math.hypot(own.at[0] - cx, own.at[1] - cy)
        if out < reach / 2:
            raise arena_error(
                f"arena.zones[{k}]",
                f"the platform {zones[k].get('name') or 'zone'!r} of {arena.name!r} at "
                f"({px:g}, {py:g}) lies in the intersection ({out:.2f} m from the arms' "
                f"centroid ({cx:g}, {cy:g}), its nearest arm {own.name!r} ends {reach:.2f} m "
                "from it); plus-maze's robot feels the platform at an arm's end: put it in "
                "the outer half of an arm",
            )
        near = min(math.hypot(a.at[0] - cx, a.at[1] - cy) for a in arms)
        gap = _gap(zones[k], (cx, cy))
        if gap <= min(0.5, near / 4):
            # The platform reaches into the intersection: every choice would cross it.
            raise arena_error(
                f"arena.zones[{k}]",
                f"the platform {zones[k].get('name') or 'zone'!r} of {arena.name!r} reaches "
                f"within {gap:.2f} m of the arms' centroid ({cx:g}, {cy:g}), into the "
                "intersection, so a robot taking any arm would cross it: make it smaller "
                "or put it farther out along its arm",
            )
        h = math.radians(own.heading)
        dx, dy = px - own.at[0], py - own.at[1]
        along = dx * math.cos(h) + dy * math.sin(h)
        across = -dx * math.sin(h) + dy * math.cos(h)
        return Maze(arena, arms, (cx, cy), k, (along, across), own.name)

    def arm(self, name: str) -> Arm:
        """The arm called `name`."""
        for a in self.arms:
            if a.name == name:
                return a
        raise KeyError(name)

    def arm_at(self, x: float, y: float, inner: float | None = None) -> str | None:
        """The arm whose direction is nearest to (x, y), None within `inner` m of the
        centre (the intersection; by default 0.5 m, or a quarter of the way to the nearest
        arm's zone in a maze with arms too short for that: its robot stops at an arm's
        end wall nearer the centre)."""
        if inner is None:
            cx, cy = self.centre
            near = min(math.hypot(a.at[0] - cx, a.at[1] - cy) for a in self.arms)
            inner = min(0.5, near / 4)
        if math.hypot(x - self.centre[0], y - self.centre[1]) <= inner:
            return None
        d = _direction(self.centre, (x, y))
        return min(self.arms, key=lambda a: _angle(a.heading, d)).name

    def with_platform_at(self, name: str) -> Arena:
        """The arena with its platform moved to the end of arm `name` (at the same place
        relative to that arm's start as it is to its own)."""
        a = self.arm(name)
        h = math.radians(a.heading)
        along, across = self.offset
        d = self.arena.to_dict()
        d["zones"][self.platform]["at"] = [
            a.at[0] + along * math.cos(h) - across * math.sin(h),
            a.at[1] + along * math.sin(h) + across * math.cos(h),
        ]
        return Arena.from_dict(d)


#: The least angle (degrees) between two arms' directions from the intersection.
MIN_ARM_ANGLE = 20.0

#: The compass words an arm's zone name may carry.
COMPASS = ("east", "north", "west", "south")


def _label(name: str) -> str:
    words = [w for w in COMPASS if w in name]
    return words[0] if len(words) == 1 else name


def _gap(zone: dict, p: tuple[float, float]) -> float:
    """How far `p` lies from the zone (a disc or a rectangle; 0 inside it)."""
    (zx, zy), r = zone["at"], zone.get("radius")
    if r is not None:
        return max(0.0, math.hypot(p[0] - zx, p[1] - zy) - r)
    hx, hy = zone["size"][0] / 2, zone["size"][1] / 2
    return math.hypot(max(0.0, abs(p[0] - zx) - hx), max(0.0, abs(p[1] - zy) - hy))


def _direction(a: tuple[float, float], b: tuple[float, float]) -> float:
    return math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) % 360.0


def _angle(a: float, b: float) -> float:
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


#: The cue cards of the preset, east, north, west, south: (colour, glyph, glyph colour).
CUES = [
    ("#d02828", "triangle", "#ffffff"),
    ("#2850d0", "circle", "#ffe030"),
    ("#20a040", "cross", "#ffffff"),
    ("#f0c000", "diamond", "#202020"),
]


def plus_maze(
    *,
    arm_length: float = 2.5,
    arm_width: float = 1.0,
    name: str | None = None,
    platform: str = "west",
) -> Arena:
    """A plus maze like `plus-maze-front`: four arms `arm_length` m long (from the
    intersection's side) and `arm_width` m wide, a cue card at each end, an `arm` zone
    0.7 m from each end wall, the platform (0.8 m square, smaller in arms under 1 m long
    or wide) at the end of arm `platform`, the robot's front camera and IR ring."""
    w, length = float(arm_width), float(arm_length)
    side = 2 * length + w
    c = side / 2
    b = ArenaBuilder(
        name or f"plus-maze-{length:g}x{w:g}",
        size=(side, side),
        wall_height=1.0,
        wall_color="#a0a0a0",
    )
    t = 0.05  # the walls' faces on the corridors' sides
    for sx in (-1, 1):
        for sy in (-1, 1):
            # A corner: the wall along the east-west arm and the one along the
            # north-south arm, meeting at the intersection's corner.
            y = c + sy * (w / 2 + t)
            x = c + sx * (w / 2 + t)
            b.wall((c + sx * w / 2, y), (c + sx * c, y), color="#a0a0a0")
            b.wall((x, c + sy * c), (x, c + sy * (w / 2 + t)), color="#a0a0a0")
    names = ["east", "north", "west", "south"]
    ends = [(side, c), (c, side), (0.0, c), (c, 0.0)]
    for k, (arm, (ex, ey)) in enumerate(zip(names, ends, strict=True)):
        colour, glyph, colour2 = CUES[k]
        b.card(
            (ex, ey),
            color=colour,
            width=0.9 * w,
            bottom=0.05,
            height=0.95,
            pattern="glyph",
            glyph=glyph,
            color2=colour2,
            name=f"cue-{k + 1}-{arm}",
        )
        h = math.radians(90.0 * k)
        inset = min(0.7, length / 2)
        at = (ex - inset * math.cos(h), ey - inset * math.sin(h))
        b.zone("arm", at, size=(0.6, 0.6), name=f"arm-{k + 1}-{arm}")
        if arm == platform:
            # The preset's 0.8 m square 0.5 m from the end, smaller in short or narrow
            # arms so that it stays in its arm's outer part, out of the intersection.
            s, back = min(0.8, 0.8 * length, 0.8 * w), min(0.5, length / 2)
            p = (ex - back * math.cos(h), ey - back * math.sin(h))
            b.zone("platform", p, size=(s, s), name=f"platform-{arm}")
    b.robot(
        start=(c, min(0.7, length / 2), 90.0),
        radius=0.15,
        camera={"columns": 64, "rows": 48, "fov": 90.0, "vfov": 60.0, "height": 0.3, "range": 30.0},
    )
    return b.build()
