"""The Tartarus maze of de Cothi et al. 2022 ("Predictive maps in rats and humans for
spatial navigation", Current Biology 32:3676) as animat arenas, with the paper's measure.

The maze is a 10 × 10 grid of square modules; in each of its 25 configurations some
modules are removed (the animal cannot cross them), the goal module stays, and ten trials
start from ten published modules. `python/animat/data/tartarus.json` holds the layouts,
starts, goal and the proportion of trials that reached the goal within the time limit
(45 s) for rats, humans and the paper's model-based (MB), model-free (MF) and successor
representation (SR) agents (`tools/tartarus_data.py` derives it from the authors' files).

The paper's modules are 0.2 m, too narrow for animat's robot (0.3 m across), so the maze
is built with modules of `module` m (0.5 by default: a corridor of one module is 1.7 robot
diameters wide, as a rat's body is to a 0.2 m module) and the time limit is scaled with
it (`time_limit`: the same modules per second). Removed modules are solid blocks; the
outer wall carries cue cards (the paper's room had distal cues).

Registered as the arena family `tartarus` (`generated:tartarus:SEED[:module=0.5]`, the
seed 0..24 naming configuration SEED + 1; seeds wrap), so a run's `config.toml` names its
maze like any generated arena. The goal module is not a zone of the family's arenas (a
family's zones are the ones asked for); the task adds it (`with_goal`).
"""

from __future__ import annotations

import functools
import json
from importlib import resources
from typing import Any

import numpy as np

from animat._animat import Arena, ArenaError, ParameterError
from animat.arenas._parts import Builder, Param, Plan, Styles, cards_along, error
from animat.arenas.generate import FAMILIES, from_spec

__all__ = [
    "AGENTS",
    "CONFIGURATIONS",
    "PAPER_MODULE_M",
    "arena",
    "cell_centre",
    "data",
    "published",
    "recognise",
    "spec",
    "starts",
    "time_limit",
]

#: The paper's module side (m).
PAPER_MODULE_M = 0.2
#: The configurations, numbered as in the paper.
CONFIGURATIONS = range(1, 26)
#: The published groups, as `data()["proportion_reached"]` names them, and their labels.
AGENTS = {
    "rat": "rats",
    "human": "humans",
    "successor": "SR agent",
    "model_based": "MB agent",
    "model_free": "MF agent",
}
BLOCK_COLOR = "#5a4a3a"
PARAMS = {"module": Param(0.5, 0.4, 2.0), "cards": Param(3, 1, 8)}


@functools.cache
def data() -> dict[str, Any]:
    """The published data (`python/animat/data/tartarus.json`)."""
    text = resources.files("animat").joinpath("data/tartarus.json").read_text()
    return json.loads(text)


def _configuration(k: int) -> dict[str, Any]:
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k not in CONFIGURATIONS:
        raise error("configuration", f"must be a Tartarus configuration 1..25, got {k!r}")
    return data()["configurations"][int(k) - 1]


def cell_centre(row: int, col: int, module: float) -> tuple[float, float]:
    """The centre (m) of module (row, col): row 0 is the top of the maze (largest y)."""
    rows, _ = data()["grid"]
    return ((col + 0.5) * module, (rows - 1 - row + 0.5) * module)


def time_limit(module: float) -> float:
    """The paper's time limit (s) scaled to modules of `module` m."""
    return float(data()["time_limit_s"]) * module / PAPER_MODULE_M


def starts(k: int, module: float) -> list[tuple[float, float]]:
    """Configuration `k`'s ten trial starts (m), in trial order."""
    c = _configuration(k)
    return [cell_centre(*c["starts"][str(t)], module) for t in range(1, 11)]


def published(k: int) -> dict[str, float]:
    """The proportion of configuration `k`'s trials that reached the goal, per group."""
    _configuration(k)
    reached = data()["proportion_reached"]
    return {g: float(reached[g]["by_configuration"][int(k) - 1]) for g in AGENTS}


def _build(k: int, p: dict[str, Any], name: str, robot_radius: float) -> Plan:
    c = _configuration(k)
    module = p["module"]
    if module < 2.5 * robot_radius:
        raise error("module", f"must be at least 2.5 robot radii ({2.5 * robot_radius:g} m)")
    rows, cols = data()["grid"]
    b = Builder(name, size=(cols * module, rows * module))
    blocked = np.asarray(c["blocked"], dtype=bool)
    # Each row's runs of removed modules as one thick wall along the row's centre line.
    for r in range(rows):
        c0 = None
        for col in range(cols + 1):
            here = col < cols and blocked[r, col]
            if here and c0 is None:
                c0 = col
            elif not here and c0 is not None:
                y = cell_centre(r, 0, module)[1]
                b.wall((c0 * module, y), (col * module, y), thickness=module, color=BLOCK_COLOR)
                c0 = None
    styles = Styles(np.random.default_rng(int(k)))
    w, h = cols * module, rows * module
    for a, z, label in (
        ((0.0, 0.0), (w, 0.0), "S"),
        ((w, 0.0), (w, h), "E"),
        ((w, h), (0.0, h), "N"),
        ((0.0, h), (0.0, 0.0), "W"),
    ):
        cards_along(
            b, styles, np.random.default_rng(int(k)), a, z, p["cards"], width=0.6, name=label
        )
    # The robot's start: the first published start clear of the walls' rounded ends, as
    # the arena's check sees them (the walls themselves are square blocks).
    walls = b.to_dict().get("walls", [])
    opens = [
        cell_centre(r, q, module) for r in range(rows) for q in range(cols) if not blocked[r, q]
    ]
    for sx, sy in [*starts(k, module), *opens]:
        if all(_clear((sx, sy), w, robot_radius + 0.01) for w in walls):
            return Plan(builder=b, start=(sx, sy, 0.0))
    raise error("module", f"configuration {k}: no module is clear for the robot's start")


def _clear(p: tuple[float, float], wall: dict[str, Any], radius: float) -> bool:
    """Whether a disc of `radius` at `p` keeps clear of a wall's centre line by more than
    half its thickness."""
    a, z = np.asarray(wall["from"], float), np.asarray(wall["to"], float)
    d = z - a
    t = float(np.clip(np.dot(np.asarray(p) - a, d) / max(float(np.dot(d, d)), 1e-12), 0, 1))
    return float(np.hypot(*(np.asarray(p) - a - t * d))) >= radius + wall["thickness"] / 2


def configuration_of(seed: int) -> int:
    """The configuration (1..25) of the family's seed: seed 0 is configuration 1, and
    seeds wrap around the 25 (the family is valid for every seed)."""
    return int(seed) % len(CONFIGURATIONS) + 1


def _family(rng: np.random.Generator, p: dict, name: str, robot_radius: float) -> Plan:
    # `generate` names the arena `tartarus-SEED-...`.
    return _build(configuration_of(int(name.split("-")[1])), p, name, robot_radius)


def with_goal(arena: Arena, module: float) -> tuple[Arena, int]:
    """`arena` with the goal module as a `goal` zone (last), and that zone's index."""
    d = arena.to_dict()
    gx, gy = cell_centre(*data()["goal"], module)
    zone = {"kind": "goal", "at": [gx, gy], "radius": min(0.3, module / 2), "name": "goal"}
    d["zones"] = [*d.get("zones", []), zone]
    return Arena.from_dict(d), len(d["zones"]) - 1


FAMILIES["tartarus"] = (_family, PARAMS)


def _blocks(d: dict[str, Any]) -> list[tuple[float, ...]]:
    return sorted(
        tuple(round(float(v), 6) for v in (*w["from"], *w["to"], w["thickness"]))
        for w in d.get("walls", [])
    )


def recognise(arena: Arena) -> tuple[int, float]:
    """The configuration (1..25) and the module (m) of a Tartarus maze: an arena of the
    family (`generated:tartarus:SEED`, or one saved from it), named `tartarus-SEED...`,
    square, with exactly the configuration's blocks. Any other arena is an `ArenaError`
    on `arena`."""

    def refuse(why: str) -> ArenaError:
        e = ArenaError(
            f"arena: {arena.name!r} is not a Tartarus maze ({why}; use generated:tartarus:SEED, "
            "configuration SEED + 1, or an arena saved from one)"
        )
        e.field = "arena"
        return e

    parts = arena.name.split("-")
    if parts[0] != "tartarus" or len(parts) < 2 or not parts[1].isdigit():
        raise refuse("its name is not tartarus-SEED")
    k = configuration_of(int(parts[1]))
    rows, cols = data()["grid"]
    d = arena.to_dict()
    w, h = arena.size
    module = float(w) / cols
    if d["arena"].get("outline") or not np.isclose(h, rows * module):
        raise refuse(f"it is not a {cols} x {rows} grid of square modules")
    try:
        expected = from_spec(f"generated:tartarus:{k - 1}:module={module:.12g}").to_dict()
    except (ArenaError, ParameterError) as e:
        raise refuse(f"no maze has its modules of {module:g} m: {e}") from None
    if _blocks(d) != _blocks(expected):
        raise refuse(f"its walls are not configuration {k}'s removed modules")
    return k, module


def spec(k: int, module: float = 0.5) -> str:
    """The arena spec of configuration `k` (`generated:tartarus:K-1:module=M`)."""
    _configuration(k)
    return f"generated:tartarus:{int(k) - 1}:module={module:g}"


def arena(k: int, module: float = 0.5) -> Arena:
    """Configuration `k` as an `Arena` (without the goal zone: `with_goal`)."""
    return from_spec(spec(k, module))
