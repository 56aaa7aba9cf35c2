"""Adapters: how the comparison drives each brain class through its public Python API.

Every task has the same phases (`animat.compare.tasks`): a walk without reward (latent
learning, for a brain that learns from it), the goal made known (discovered where the walk
ends, or a goal zone), then trials from starts. An adapter declares the interface its
brain implements, from

- `explore`: learns a map while it walks without reward;
- `goal`: can be given a goal (a place it discovers, a zone, or a point);
- `motivation`: has a drive toward the goal that the trials switch on;
- `reset`: forgets its trial state (not its map) between trials,

and `unable(task)` says why a task cannot run the brain at all (the cell then reads
"n/a" with that reason). One adapter per brain class; `register` adds one (a user's
brain that must be driven otherwise, as the PPO baseline's in `animat.compare.rl`).
A user's Python class without an adapter gets `PythonAdapter`: it walks with its own
`step` and, when it has them, is given the goal by `set_goal((x, y))` and reset by
`reset()`.
"""

from __future__ import annotations

import contextlib
from typing import Any, ClassVar

import numpy as np

from animat._animat import RandomWalk, Trace, World
from animat.experiments.common import arena_error, grid

__all__ = ["ADAPTERS", "INTERFACE", "Adapter", "adapter_class", "register"]

#: The interface words an adapter may declare.
INTERFACE = ("explore", "goal", "motivation", "reset")
#: Places PerAc learns around a goal ("turn back and look"), and their distance (m).
GOAL_PLACES, GOAL_PLACE_RADIUS = 3, 0.35


class Adapter:
    """The comparison's view of a brain; the base drives a brain that learns nothing."""

    implements: ClassVar[frozenset[str]] = frozenset({"reset"})
    #: A baseline (floor or ceiling) runs every task, motivations or not.
    baseline: ClassVar[bool] = False

    def __init__(self, run: Any, brain: Any) -> None:
        self.run = run
        self.brain = brain
        self.goal: tuple[float, float] | None = None
        self.goals: list[tuple[float, float]] = []
        #: What named a goal zone, for a goal zone's errors (`tasks` sets it).
        self.goal_field = "protocol.goal"

    @classmethod
    def unable(cls, task: str) -> str | None:
        """Why `task` cannot run this brain, or None when it can."""
        if task == "two-needs" and "motivation" not in cls.implements and not cls.baseline:
            return "has no motivations to choose between two goals"
        return None

    @classmethod
    def brain_for(cls, task: str, zones: list[int] | None = None) -> dict[str, Any]:
        """Brain parameters `task` needs (e.g. two drives for two needs; `zones`, the
        indices of the task's goal zones, when the task knows them)."""
        return {}

    @classmethod
    def build(cls, run: Any, arena: Any = None, **overrides: Any) -> tuple[World, Adapter]:
        """The world of `arena` (default: the run's) and the adapter of the run's brain
        (`overrides` over its parameters); a brain whose learning needs something the
        arena lacks adds it here (`animat.compare.person`: a person who walks first)."""
        return run.world(arena), cls(run, run.brain(**overrides))

    def walker(self) -> Any:
        """What walks in the unrewarded phase: the brain itself when it learns from the
        walk, else a `RandomWalk` seeded like the brain (so the goal found at the walk's
        end is still where a walk ends)."""
        if "explore" in self.implements:
            return self.brain
        return RandomWalk(seed=self.run.brain_seed)

    def explore(self, world: World, steps: int, zone: int | None) -> list[Trace]:
        """The unrewarded walk of `steps` steps (`zone`: the goal zone's index, if the task
        gives one); returns its traces."""
        if steps <= 0:
            return []
        return [self.run.simulate(world, self.walker(), steps, phase="explore")]

    def walked(self, parts: list[Trace]) -> np.ndarray:
        """The positions (N, 2) the walk visited (`parts`: the traces `explore` returned):
        the robot's."""
        if not parts:
            return np.zeros((0, 2))
        return np.concatenate([t.pose[:, :2] for t in parts])

    def walk_end(self, world: World) -> tuple[float, float]:
        """Where the walk ended (the goal of the tasks whose goal it is): the robot's
        position."""
        x, y, _ = world.pose
        return (float(x), float(y))

    def goal_radius(self, radius: float) -> float:
        """A trial's success radius round the goal's point for this brain, given the
        task's `radius` (a person standing on the goal covers it: paper 002)."""
        return radius

    def learned_goal(self) -> bool:
        """Whether the brain has its goal (False when it still looks for the goal zone)."""
        return True

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        """Makes the goal known: with `zone` None the goal was discovered where the walk
        ended (the robot stands on it), else it is the goal zone `zone` (the robot stands
        where the walk left it)."""
        self.goal = goal

    def move_goal(self, world: World, goal: tuple[float, float]) -> None:
        """The goal has moved to `goal`: the robot is put on it and the brain told as at a
        discovery (`set_goal` with no zone); what it learned of the old goal stays."""
        if not _teleported(world, goal):
            raise arena_error("protocol.move_distance", f"the robot does not fit at {goal}")
        self.set_goal(world, goal, None)

    def training_s(self) -> float:
        """Simulated seconds of experience the brain had outside the task (training)."""
        return 0.0

    def training_steps(self) -> int | None:
        """Env steps of training outside the task (an RL baseline's budget), or None."""
        return None

    def world_changed(self, world: World, added: list[tuple[Any, Any, float]]) -> None:
        """The arena changed: `added` obstacles ((start, end, thickness), m) were put in
        `world`; a brain learns of them by moving in it, so by default nothing is done."""

    def set_needs(self, world: World, goals: list[tuple[tuple[float, float], int]]) -> None:
        """Makes each need's goal known ((x, y), zone index), need k as motivation k."""
        self.goals = [g for g, _ in goals]

    def motivate_need(self, world: World, need: int) -> None:
        """Motivates the brain by need `need` alone (before a trial): its motivation
        `need` on, the others off; nothing for a brain without motivations."""
        if "motivation" in self.implements:
            for k in range(len(self.goals)):
                self.brain.motivate(k, 1.0 if k == need else 0.0)

    def memory_bytes(self) -> int | None:
        """The size of what the brain has learned (its saved state), if it can say."""
        to_json = getattr(self.brain, "to_json", None)
        return len(to_json().encode()) if callable(to_json) else None


def _teleported(world: World, goal: tuple[float, float]) -> bool:
    """Puts the robot on the goal, facing +x; False if it does not fit there."""
    try:
        world.teleport(goal[0], goal[1], 0.0)
    except Exception:
        return False
    return True


class RandomWalkAdapter(Adapter):
    """The floor: a correlated random walk that ignores the goal."""

    baseline = True


class OracleAdapter(Adapter):
    """The ceiling: knows the true map (the geodesic distance field) and its pose."""

    implements = frozenset({"goal", "reset"})
    baseline = True

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        res = grid(world, 0.05)
        self.brain.set_goal(goal, world.distance_field(goal, resolution=res), res)

    def motivate_need(self, world: World, need: int) -> None:
        self.set_goal(world, self.goals[need], None)

    def world_changed(self, world: World, added: list[tuple[Any, Any, float]]) -> None:
        # The true map is the ceiling's: it knows the change at once.
        if self.goal is not None:
            self.set_goal(world, self.goal, None)

    def memory_bytes(self) -> int | None:
        return int(self.brain.memory_bytes)


class TransitionAdapter(Adapter):
    """Paper 000: place cells, transitions and the cognitive map learned on the walk; the
    goal is discovered where the robot stands (`discover_goal`) or, with a goal zone,
    when the walk first passes it (`set_goal_zone`)."""

    implements = frozenset(INTERFACE)

    def explore(self, world: World, steps: int, zone: int | None) -> list[Trace]:
        if zone is not None:
            self.brain.set_goal_zone(zone)
        parts = super().explore(world, steps, zone)
        # With a zone: walk on (up to half as long again) until the goal has been passed.
        extra = 0
        while zone is not None and self.brain.goal_pending and extra < steps // 2:
            n = max(1, steps // 10)
            parts.append(self.run.simulate(world, self.brain, n, phase=""))
            extra += n
        return parts

    def learned_goal(self) -> bool:
        return not self.brain.goal_pending

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        if zone is None:
            self.brain.discover_goal(world)
        self.brain.motivate(0, 1.0)

    @classmethod
    def brain_for(cls, task: str, zones: list[int] | None = None) -> dict[str, Any]:
        return {"drives": 2} if task == "two-needs" else {}

    def set_needs(self, world: World, goals: list[tuple[tuple[float, float], int]]) -> None:
        super().set_needs(world, goals)
        for k, (goal, _) in enumerate(goals):
            if not _teleported(world, goal):
                raise arena_error(f"protocol.needs[{k}]", f"the robot does not fit at {goal}")
            self.brain.discover_goal(world, k)


class MapAdapter(Adapter):
    """Paper 001's cognitive map of places: explores without motivation, the place it
    recognises at the goal becomes the goal, PerAc's places are taught around it (as
    `animat run detour`), then max-rule goal diffusion drives the trials. Where the map
    recognises no place at the goal (`_recognised`) it is given no map goal there, and the
    goal places alone lead to it."""

    implements = frozenset(INTERFACE)

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        if not _teleported(world, goal):
            raise arena_error(self.goal_field, f"the robot does not fit at the goal {goal}")
        place = _recognised(self.brain, world)
        if place is not None:
            self.brain.set_goal(place, 0)
        for x, y, h in _around(world, goal):
            world.teleport(x, y, h)
            self.brain.learn_goal_place(world, 0, goal)
        self.brain.motivate(0, 1.0)

    @classmethod
    def brain_for(cls, task: str, zones: list[int] | None = None) -> dict[str, Any]:
        return {"motivations": 2} if task == "two-needs" else {}

    def set_needs(self, world: World, goals: list[tuple[tuple[float, float], int]]) -> None:
        super().set_needs(world, goals)
        for k, (goal, _) in enumerate(goals):
            if not _teleported(world, goal):
                raise arena_error(f"protocol.needs[{k}]", f"the robot does not fit at {goal}")
            place = _recognised(self.brain, world)
            if place is not None:
                self.brain.set_goal(place, k)
            for x, y, h in _around(world, goal, f"protocol.needs[{k}]"):
                world.teleport(x, y, h)
                self.brain.learn_goal_place(world, k, goal)


def _recognised(brain: Any, world: World) -> int | None:
    """The place a map recognises where the robot stands, or None when it recognises none:
    no place yet, or no place active there (`recognise` then still names the winner of
    all-zero activities, place 0, which is no recognition)."""
    place, recognition = brain.recognise(world)
    return place if place is not None and recognition > 0 else None


def _around(
    world: World, goal: tuple[float, float], field: str = "protocol.goal"
) -> list[tuple[float, float, float]]:
    """Poses `GOAL_PLACE_RADIUS` m around the goal, facing it, where the robot fits; none
    is an `ArenaError` on `field`, the option that gave the goal."""
    out = []
    for k in range(GOAL_PLACES * 4):
        a = np.pi / 2 + 2 * np.pi * k / (GOAL_PLACES * 4)
        x, y = goal[0] + GOAL_PLACE_RADIUS * np.cos(a), goal[1] + GOAL_PLACE_RADIUS * np.sin(a)
        if world.is_free(x, y):
            out.append((float(x), float(y), float(a + np.pi)))
    if not out:
        raise arena_error(field, f"no free place {GOAL_PLACE_RADIUS} m around {goal}")
    # Spread: every fourth free pose, up to GOAL_PLACES of them.
    return out[:: max(1, len(out) // GOAL_PLACES)][:GOAL_PLACES]


class PerAcAdapter(Adapter):
    """Paper 001's PerAc homing: no map; places taught around the goal ("turn back and
    look", as `animat run perac`), each associated with the direction to the goal."""

    implements = frozenset({"goal", "motivation", "reset"})

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        for x, y, h in _around(world, goal):
            world.teleport(x, y, h)
            self.brain.learn_place(world, 0, goal)
        self.brain.motivate(0, 1.0)

    @classmethod
    def brain_for(cls, task: str, zones: list[int] | None = None) -> dict[str, Any]:
        return {"motivations": 2} if task == "two-needs" else {}

    def set_needs(self, world: World, goals: list[tuple[tuple[float, float], int]]) -> None:
        super().set_needs(world, goals)
        for k, (goal, _) in enumerate(goals):
            for x, y, h in _around(world, goal, f"protocol.needs[{k}]"):
                world.teleport(x, y, h)
                self.brain.learn_place(world, k, goal)


class SurvivalAdapter(Adapter):
    """Paper 001's survival animat: its cognitive map is driven by eq 4's needs. On
    *two needs* the task's two goal zones are its food and water sources (no nest, no
    danger); it explores with its needs held (learning the sources as it passes them, as
    `animat run survival` does), and a trial motivated by need k starts with that level
    halfway between the viability floor and LT (seeking) and the others at their maximum
    (sated: their goals repel)."""

    implements = frozenset({"explore", "goal", "motivation"})

    @classmethod
    def brain_for(cls, task: str, zones: list[int] | None = None) -> dict[str, Any]:
        if task != "two-needs" or zones is None:
            return {}
        return {"food": [zones[0]], "water": [zones[1]], "nest": [], "danger": []}

    def explore(self, world: World, steps: int, zone: int | None) -> list[Trace]:
        self.brain.set_living(False)
        return super().explore(world, steps, zone)

    def motivate_need(self, world: World, need: int) -> None:
        e = self.brain.params["essentials"]
        floor = e["viability"][0]
        names = ("food", "water", "rest")
        levels = [e[n]["max"] for n in names]
        levels[need] = (max(floor, e[names[need]]["min"]) + e["lt"]) / 2
        self.brain.set_levels(tuple(levels))
        self.brain.set_living(True)

    @classmethod
    def unable(cls, task: str) -> str | None:
        if task == "two-needs":
            return None
        return (
            "drives its map by three needs (food, water, rest zones, eq 4); a one-goal task "
            "has no needs to satisfy (its navigation is MapBrain's, which runs here)"
        )


class HippocampusAdapter(Adapter):
    """Paper 003: chooses an arm at a plus maze's intersection (view, decide, reward)."""

    implements = frozenset({"goal", "reset"})

    @classmethod
    def unable(cls, task: str) -> str | None:
        return "decides only between the arms of a plus maze (view, decide, reward); no arms here"


class PythonAdapter(Adapter):
    """A user's Python brain: walks with its own `step` (learning inside it if it learns),
    given the goal by `set_goal((x, y))` when it has that method."""

    implements = frozenset({"explore"})

    def __init__(self, run: Any, brain: Any) -> None:
        super().__init__(run, brain)
        have = {"set_goal": "goal", "reset": "reset", "motivate": "motivation"}
        self.implements = frozenset(
            {"explore"} | {word for m, word in have.items() if callable(getattr(brain, m, None))}
        )

    def set_goal(self, world: World, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        if callable(getattr(self.brain, "set_goal", None)):
            self.brain.set_goal(goal)
        if callable(getattr(self.brain, "motivate", None)):
            self.brain.motivate(0, 1.0)


#: The adapter of each brain class, by the name a configuration gives it.
ADAPTERS: dict[str, type[Adapter]] = {
    "RandomWalk": RandomWalkAdapter,
    "animat.compare.baselines:Oracle": OracleAdapter,
    "TransitionBrain": TransitionAdapter,
    "PerAcBrain": PerAcAdapter,
    "MapBrain": MapAdapter,
    "SurvivalBrain": SurvivalAdapter,
    "HippocampusBrain": HippocampusAdapter,
}


def register(class_name: str, adapter: type[Adapter]) -> None:
    """Adds the adapter of a brain class (its configuration name, `module:Class`)."""
    if not (isinstance(adapter, type) and issubclass(adapter, Adapter)):
        raise TypeError(f"{adapter!r} is not an Adapter subclass")
    ADAPTERS[class_name] = adapter


def adapter_class(class_name: str) -> type[Adapter]:
    """The adapter of a brain class: its own, or `PythonAdapter` for a user's class. A
    `module:Class` not registered yet has its module imported first (a module may
    register its classes' adapters when imported, as `animat.compare.rl` does)."""
    if class_name not in ADAPTERS and ":" in class_name:
        import importlib

        with contextlib.suppress(ImportError):
            importlib.import_module(class_name.split(":", 1)[0])
    return ADAPTERS.get(class_name, PythonAdapter)
