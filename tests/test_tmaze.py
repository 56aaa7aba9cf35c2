"""`animat run t-maze` (paper 001, Sec. 6.2, Figs. 14–15): the arm with food and water wins."""

from __future__ import annotations

import json

import numpy as np
import pytest

import animat
from animat import Arena, ArenaError
from animat.cli import main
from animat.experiments import run
from animat.experiments.paper001.tmaze import arms, crossings

MAZE = arms(Arena.preset("t-maze"))
arm_of = MAZE.arm_of


def tmaze(*, seed=0, arena="t-maze", **protocol):
    return run("t-maze", arena=arena, protocol=protocol, seed=seed)


def test_arms() -> None:
    assert arm_of(0.5, 3.7) == "left" and arm_of(5.5, 3.7) == "right"
    assert arm_of(3.0, 3.7) is None and arm_of(3.0, 1.0) is None


def test_crossings_are_arm_entries() -> None:
    xy = np.array([[3.0, 1.0], [3.0, 3.5], [1.0, 3.7], [0.5, 3.7], [3.0, 3.6], [5.0, 3.7]])
    assert crossings(xy, MAZE) == [(2, "left"), (5, "right")]


def test_both_arm_preferred_after_learning() -> None:
    s = tmaze(hours=3.0, seed=0)
    assert s["tmaze.both_arm"] == "left"
    assert s["tmaze.deaths"] == 0
    assert s["tmaze.choices"] >= 8
    assert s["tmaze.both_arm_fraction_last_quarter"] > 0.5
    # The choices are motivated trips (a need on at the arm entry), and with water alone
    # on, which either arm satisfies, the reinforced route to the arm with both wins.
    assert s["tmaze.choices_with_need"] >= 0.8 * s["tmaze.choices"]
    assert s["tmaze.water_only_choices"] >= 3
    assert s["tmaze.water_only_both_arm_fraction"] > 0.5
    # Every kind of source was found during the life.
    assert all(v > 0 for v in s["tmaze.goals"].values())


def test_needs_nest_food_and_water() -> None:
    with pytest.raises(ArenaError, match="nest, food and water"):
        tmaze(arena="open-field", hours=0.1)


def test_cli_run_folder(tmp_path) -> None:
    out = tmp_path / "tm"
    assert main(["run", "t-maze", "--out", str(out), "--hours", "0.2", "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["experiment"] == "t-maze" and summary["arena"] == "t-maze"
    assert (out / "config.toml").exists() and (out / "figures" / "crossings.png").exists()


def test_a_water_zone_whose_centre_is_too_near_a_wall_is_still_an_arm_end():
    # Its centre's cell is not free for the body; the arm was read as missing ("water zones
    # within 0.00 m of the food").
    d = animat.Arena.preset("t-maze").to_dict()
    d["zones"][3]["at"] = [5.95, 3.7]  # 0.05 m from the east wall, radius 0.3
    maze = arms(animat.Arena.from_dict(d))
    assert maze.both == "left" and maze.ends["right"] == (5.95, 3.7)
    assert maze.arm_of(5.7, 3.7) == "right" and maze.arm_of(0.45, 3.8) == "left"
    d["zones"][3].update(at=[5.98, 3.7], radius=0.05)  # no free cell in it at all
    del d["zones"][2]  # nor the water beside the food
    with pytest.raises(animat.ArenaError, match="water zone the robot can reach"):
        arms(animat.Arena.from_dict(d))


def test_an_arena_without_landmarks_is_an_arena_error_on_arena(tmp_path) -> None:
    # It was a ParameterError on map.front_end, from the brain's first step.
    zones = [
        {"kind": kind, "at": at, "radius": 0.3}
        for kind, at in (("food", [1.0, 4.0]), ("water", [4.0, 1.0]), ("nest", [1.0, 1.0]))
    ]
    arena = Arena.from_dict({"arena": {"name": "nolm", "size": [5.0, 5.0]}, "zones": zones})
    path = tmp_path / "nolm.toml"
    path.write_text(arena.to_toml())
    with pytest.raises(ArenaError, match="has no cards and no pillars") as e:
        run("t-maze", arena=str(path), protocol={"hours": 0.01})
    assert e.value.field == "arena"
