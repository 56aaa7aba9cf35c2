"""The life of paper 001's animat (Section 6): a protected first exploration, then hours
in which eq 4's needs drive the cognitive map (`SurvivalBrain`).

Shared by `survival`, `danger` and `t-maze`: the zones of the arena by kind (a kind the
experiment needs and the arena lacks is an `ArenaError`), the survival brain built for
them, the two phases (each with its progress bar), and the measures (comfort, deaths,
visits, place positions).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import Arena, ArenaError
from animat.config import Protocol, parameter_error
from animat.experiments.common import brain_period
from animat.experiments.trials import require_landmarks, zone_reachable

__all__ = [
    "MODES",
    "NEEDS",
    "Life",
    "LifeProtocol",
    "animat",
    "live",
    "place_positions",
    "require",
    "zone_indices",
]

NEEDS = ("food", "water", "rest")
#: `map.mode`'s values, in the order of the Rust `Mode` enum.
MODES = ["explore", "repelled", "subgoal", "potential", "homing", "climb", "wander", "attraction"]
#: The zone kinds of a survival brain's parameters.
KINDS = ("food", "water", "nest", "danger")


class LifeProtocol(Protocol):
    """A life: the protected first exploration, then `hours` of living."""

    hours: float = Field(3.0, gt=0, le=1000, description="the life after the exploration (h)")
    explore_s: float = Field(
        600.0,
        ge=0,
        le=10**6,
        description="the first exploration with the needs held (s of simulated time)",
    )
    explore_max_s: float = Field(
        7200.0,
        ge=0,
        le=10**7,
        description="the exploration goes on past explore_s, up to this (s), until every kind "
        "of source of the arena is a goal",
    )

    def model_post_init(self, _: Any) -> None:
        if self.explore_max_s < self.explore_s:
            raise parameter_error(
                "protocol.explore_max_s",
                f"must be at least protocol.explore_s = {self.explore_s}, got {self.explore_max_s}",
            )


def zone_indices(arena: Arena) -> dict[str, list[int]]:
    """The indices of the arena's zones by kind (food, water, nest, danger)."""
    out: dict[str, list[int]] = {k: [] for k in KINDS}
    for i, z in enumerate(arena.to_dict().get("zones", [])):
        if z["kind"] in out:
            out[z["kind"]].append(i)
    return out


def _and(words: Sequence[str]) -> str:
    return ", ".join(words[:-1]) + " and " + words[-1] if len(words) > 1 else "".join(words)


def require(arena: Arena, kinds: Sequence[str], experiment: str) -> dict[str, list[int]]:
    """The zones by kind, when the arena has a zone of each of `kinds`; else an
    `ArenaError` naming the kinds missing."""
    found = zone_indices(arena)
    missing = [k for k in kinds if not found.get(k)]
    if missing:
        have = sorted({z["kind"] for z in arena.to_dict().get("zones", [])}) or ["no zones"]
        e = ArenaError(
            f"arena: {experiment} needs zones of kind {_and(kinds)}; the arena "
            f"{arena.name!r} has no {' and no '.join(missing)} zone (it has: {', '.join(have)})"
        )
        e.field = "arena"
        raise e
    zones = arena.to_dict().get("zones", [])
    for k in kinds:
        # A source the robot cannot stand in is never found: the life would run blind.
        if k != "danger" and not any(zone_reachable(arena, zones[i]) for i in found[k]):
            e = ArenaError(
                f"arena: {experiment} needs a {k} zone the robot can reach; every {k} zone "
                f"of {arena.name!r} covers no free space reachable from the robot's start"
            )
            e.field = "arena"
            raise e
    return found


def _check_zones(arena: Arena, given: dict[str, Any]) -> None:
    """The zones the configuration gives the brain (`brain.food = [2]`, ...) are zones of
    the arena of their kind: else a `ParameterError` on the item (`brain.food[0]`)."""
    zones = arena.to_dict().get("zones", [])
    for kind in KINDS:
        listed = given.get(kind)
        if not isinstance(listed, (list, tuple)):
            continue  # the brain says what is wrong with it
        have = [i for i, z in enumerate(zones) if z["kind"] == kind]
        hint = f"the arena's {kind} zones: {have}" if have else f"it has no {kind} zone"
        for i, zone in enumerate(listed):
            if isinstance(zone, bool) or not isinstance(zone, int):
                continue
            if not 0 <= zone < len(zones):
                raise parameter_error(
                    f"brain.{kind}[{i}]",
                    f"zone {zone} does not exist: the arena {arena.name!r} has {len(zones)} "
                    f"zone(s), numbered from 0 ({hint}; or leave brain.{kind} empty for them "
                    "all)",
                )
            if zones[zone]["kind"] != kind:
                raise parameter_error(
                    f"brain.{kind}[{i}]",
                    f"zone {zone} of {arena.name!r} is a {zones[zone]['kind']} zone, not a "
                    f"{kind} zone ({hint}; or leave brain.{kind} empty for them all)",
                )


def animat(run: Any, kinds: dict[str, list[int]], *, danger: bool = True, seed: int | None = None):
    """A newborn survival brain of the run's configuration for the arena's zones: the
    zone lists the configuration leaves empty (the default) are the arena's zones of that
    kind; `danger=False` gives it no dangerous zone (no negative reward)."""
    given = run.config.brain
    brain_period(
        run.config.dt,
        given,
        "the map would iterate less often than at its period",
        key="map.period",
    )
    cognitive_map = given.get("map")
    if isinstance(cognitive_map, dict):
        require_landmarks(run.arena, cognitive_map.get("front_end"), "brain.map.front_end")
    _check_zones(run.arena, given)
    zones = {k: list(given.get(k) or kinds[k]) for k in KINDS if k in given or k in kinds}
    if not danger:
        zones["danger"] = []
    if seed is None:
        return run.brain(**zones)
    from animat.brains import build_brain
    from animat.config import merge

    return build_brain(merge(given, zones), seed, default=run.experiment.brain)


@dataclass
class Life:
    """What a life produced: the traces of both phases and the brain's final state."""

    explore_steps: int
    steps: int
    dt: float
    pose: np.ndarray
    level: np.ndarray
    alive: np.ndarray
    danger: np.ndarray
    place: np.ndarray
    motivation: np.ndarray
    #: What set the heading at each step (`map.mode`, an index into `MODES`).
    mode: np.ndarray
    events: list[tuple[int, str, float]] = field(default_factory=list)
    explore_pose: np.ndarray | None = None
    explore_place: np.ndarray | None = None
    #: The last chunk of the life as a `Trace` (for the recording).
    last: Any = None

    @property
    def time_alive_s(self) -> float:
        """Simulated time alive (s)."""
        return float(self.alive.sum() * self.dt)

    @property
    def died(self) -> bool:
        """Whether the life ended in death."""
        return bool(len(self.alive) and not self.alive[-1])

    def comfort(self, lt: float, ht: float) -> dict[str, float]:
        """The fraction of the life (alive) each level spent in [LT, HT]."""
        alive = self.alive.astype(bool)
        lv = self.level[alive]
        if not len(lv):
            return dict.fromkeys(NEEDS, 0.0)
        return {n: float(np.mean((lv[:, k] >= lt) & (lv[:, k] <= ht))) for k, n in enumerate(NEEDS)}

    def visits(self, names: list[str], zones: list[int]) -> dict[str, int]:
        """Entries into each zone during the life."""
        count = dict.fromkeys(names, 0)
        for _, name, value in self.events:
            if name == "zone.enter" and int(value) in zones:
                count[names[zones.index(int(value))]] += 1
        return count


def _channel(trace: Any, name: str, width: int | None = None) -> np.ndarray:
    ch = trace.channels
    if name not in ch:
        raise parameter_error(
            "brain.class",
            f"the brain exports no {name!r} channel, which paper 001's lives read "
            "(a SurvivalBrain does)",
        )
    v = np.asarray(ch[name])
    return v[:, 0] if width is None else v


def live(
    run: Any,
    world: Any,
    brain: Any,
    *,
    hours: float,
    explore_s: float,
    explore_max_s: float,
    chunk_s: float = 600.0,
    label: str = "",
) -> Life:
    """Explores with the needs held for `explore_s` (continued up to `explore_max_s`
    until every kind of source of the arena is a goal), then lives `hours`, stopping at
    death; a progress bar for each phase (`label` prefixes their names)."""
    dt = run.config.dt
    kinds = zone_indices(world.arena)
    wanted = [k for k, z in enumerate((kinds["food"], kinds["water"], kinds["nest"])) if z]
    brain.set_living(False)
    explored = 0
    xs, ps = [], []
    least, most = int(round(explore_s / dt)), int(round(explore_max_s / dt))
    bout = max(1, int(round(100.0 / dt)))
    with run.progress.phase(f"{label}explore", most) as update:
        while explored < most:
            if explored >= least and all(brain.goals[k] for k in wanted):
                break
            # Bouts of 100 s, the last one cut at explore_s and at explore_max_s.
            bound = least if explored < least else most
            n = min(bout, bound - explored)
            tr = run.simulate(world, brain, n, phase="")
            explored += n
            xs.append(tr.pose[:, :2])
            ps.append(_channel(tr, "map.place"))
            update(explored)
    brain.set_living(True)
    total = int(round(hours * 3600 / dt))
    chunk = max(1, int(round(chunk_s / dt)))
    done = 0
    parts: dict[str, list[np.ndarray]] = {
        k: [] for k in ("pose", "lv", "al", "dg", "pl", "mo", "md")
    }
    events: list[tuple[int, str, float]] = []
    tr = None
    with run.progress.phase(f"{label}life", total) as update:
        while done < total and brain.alive:
            tr = run.simulate(world, brain, min(chunk, total - done), phase="")
            parts["pose"].append(tr.pose)
            parts["lv"].append(_channel(tr, "essentials.level", 3))
            parts["al"].append(_channel(tr, "essentials.alive"))
            parts["dg"].append(_channel(tr, "essentials.danger"))
            parts["pl"].append(_channel(tr, "map.place"))
            parts["mo"].append(_channel(tr, "essentials.motivation", 3))
            parts["md"].append(_channel(tr, "map.mode"))
            events.extend((done + s, name, v) for s, name, v in tr.events)
            done += len(tr)
            update(done)
    cat = {k: np.concatenate(v) for k, v in parts.items()}
    return Life(
        explore_steps=explored,
        steps=done,
        dt=dt,
        pose=cat["pose"],
        level=cat["lv"],
        alive=cat["al"] > 0.5,
        danger=cat["dg"] > 0.5,
        place=cat["pl"].astype(np.int64),
        motivation=cat["mo"],
        mode=cat["md"].astype(np.int64),
        events=events,
        explore_pose=np.concatenate(xs) if xs else None,
        explore_place=np.concatenate(ps).astype(np.int64) if ps else None,
        last=tr,
    )


def place_positions(pose_xy: np.ndarray, place: np.ndarray, count: int) -> np.ndarray:
    """Where each place was recognised: the mean robot position while it was the winner
    (NaN for a place never recognised in these steps). For figures only: the brain itself
    knows no positions."""
    out = np.full((count, 2), np.nan)
    ok = place >= 0
    for i in np.unique(place[ok]):
        if i < count:
            out[i] = pose_xy[ok][place[ok] == i].mean(axis=0)
    return out


def thresholds(brain: Any) -> tuple[float, float, float]:
    """(LT, HT, the lower viability bound) of a survival brain's `params.essentials`."""
    try:
        e = brain.params["essentials"]
        return float(e["lt"]), float(e["ht"]), float(e["viability"][0])
    except (AttributeError, KeyError, TypeError, IndexError):
        raise parameter_error(
            "brain.class",
            "paper 001's lives read LT, HT and the viability range from the brain's "
            "params['essentials'] (a SurvivalBrain has them)",
        ) from None
