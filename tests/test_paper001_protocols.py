"""Paper 001's protocols read the arena, not a preset: each runs on a small generated
arena, an arena lacking what it needs is an `ArenaError` naming it, an option a protocol
lacks is refused, and a goal given as a point or a zone is honoured."""

from __future__ import annotations

import json
import math

import pytest

import animat
from animat.cli import main
from animat.experiments import run

ROOM = "generated:rooms:3:rows=1,cols=1"


def exit_code(argv: list[str]) -> int:
    """`animat ARGV`'s exit status (argparse exits on an unknown option)."""
    try:
        return main(argv)
    except SystemExit as e:
        return int(e.code or 0)


def test_perac_on_a_generated_room(tmp_path):
    s = run(
        "perac",
        arena=ROOM,
        protocol={
            "trials": 2,
            "goal_separation": 1.5,
            "min_start_distance": 1.0,
            "timeout_s": 40.0,
            "obstacle": False,
        },
        out=tmp_path / "p",
    )
    assert s["perac.trials"] == 2 and s["place_cells"] == 6
    assert 0.0 <= s["perac.success_rate"] <= 1.0
    trials = json.loads((tmp_path / "p" / "trials.json").read_text())["open"]
    assert [t["goal"] for t in trials] == ["A", "B"]
    assert all(t["geodesic_m"] >= 1.0 for t in trials)
    assert (tmp_path / "p" / "figures" / "potential_open_A.png").is_file()


def test_detour_on_generated_rooms_honours_the_goal_zone():
    s = run(
        "detour",
        arena="generated:rooms:4:rows=1,cols=2,zones=goal",
        protocol={"trials": 2, "explore_iterations": 300, "timeout_s": 30.0},
    )
    goal = animat.experiments.trials.resolve_goal(
        animat.arenas.from_spec("generated:rooms:4:rows=1,cols=2,zones=goal"), "goal"
    )
    assert s["goal"] == list(goal)
    assert s["detour.trials"] == 2 and s["detour.explore_iterations"] == 300
    assert 0.0 <= s["detour.explore_coverage"] <= 1.0 and s["detour.map_places"] > 0


def test_detour_takes_a_point_goal_and_scales_its_exploration():
    s = run(
        "detour",
        protocol={"trials": 1, "goal": [6.5, 4.0], "explore_per_m2": 5.0, "timeout_s": 20.0},
    )
    assert s["goal"] == [6.5, 4.0]
    assert s["detour.explore_iterations"] == round(5.0 * s["detour.explore_area_m2"])


def test_lives_on_generated_rooms():
    arena = "generated:rooms:1:zones=food+water+nest+danger"
    life = {"hours": 0.01, "explore_s": 30.0, "explore_max_s": 60.0}
    s = run("survival", arena=arena, protocol=life)
    assert s["survival.time_alive_s"] > 0 and s["survival.map_places"] > 0
    d = run("danger", arena=arena, protocol={**life, "lives": 1})
    assert d["danger.lives"] == 1 and 0.0 <= d["danger.occupancy_with"] <= 1.0
    t = run(
        "t-maze",
        arena="generated:rooms:2:zones=food+water+water+nest",
        protocol={"hours": 0.01, "explore_s": 30.0},
    )
    assert t["tmaze.both_arm"] in ("left", "right") and t["tmaze.time_alive_s"] > 0


@pytest.mark.parametrize(
    "name, missing",
    [
        ("detour", "goal"),
        ("survival", "food"),
        ("danger", "danger"),
        ("t-maze", "nest"),
    ],
)
def test_an_arena_lacking_a_zone_is_an_arena_error(name, missing):
    with pytest.raises(animat.ArenaError, match=missing) as e:
        run(name, arena="open-field", protocol={})
    assert "open-field" in str(e.value)


def test_a_goal_the_arena_lacks_is_named():
    with pytest.raises(animat.ArenaError, match="no zone 'kitchen'"):
        run("perac", protocol={"goals": ["kitchen", [5.0, 5.0]], "trials": 1})


@pytest.mark.parametrize(
    "name, option",
    [
        ("perac", "goal"),
        ("detour", "lives"),
        ("survival", "trials"),
        ("danger", "goal"),
        ("t-maze", "lives"),
        ("perac", "front_end"),
    ],
)
def test_an_option_the_protocol_lacks_is_refused(name, option):
    with pytest.raises(animat.ParameterError) as e:
        run(name, protocol={option: 1})
    assert e.value.field == f"protocol.{option}"
    flag = "--" + option.replace("_", "-")
    assert exit_code(["run", name, flag, "1", "--print-config"]) == 2


def test_the_obstacle_behaviour_is_a_brain_parameter():
    for cls in (animat.PerAcBrain, animat.MapBrain):
        assert cls().params["obstacle"] == "reflex"  # the paper's, by default
        b = cls(obstacle="avoidance", avoid={"distance": 0.25})
        assert b.params["obstacle"] == "avoidance" and b.params["avoid"]["distance"] == 0.25
        with pytest.raises(animat.ParameterError) as e:
            cls(avoid={"distance": -1.0})
        assert e.value.field == "avoid.distance"


SEALED = """
[arena]
size = [4.0, 4.0]
[[walls]]
from = [3.0, 0.0]
to = [3.0, 4.0]
[[landmarks]]
kind = "card"
at = [0.0, 2.0]
color = "#2040d0"
[[zones]]
kind = "goal"
name = "{name}"
at = [{x}, 2.0]
radius = 0.3
[robot]
start = [1.5, 2.0, 0.0]
"""


@pytest.mark.parametrize("experiment", ["homing", "detour"])
def test_a_goal_zone_the_robot_cannot_reach_is_refused_before_the_walk(experiment, tmp_path):
    # Behind a wall from floor to frame: the walk used to run in full, then fail.
    path = tmp_path / "sealed.toml"
    path.write_text(SEALED.format(name="g", x=3.5))
    with pytest.raises(animat.ArenaError, match="covers no free space") as e:
        run(experiment, arena=str(path), protocol={"goal": "g"})
    assert e.value.field == "protocol.goal"
    # On the robot's side, even a zone whose centre sits against the wall is reachable:
    # its goal point is the reachable free cell in it nearest to its centre.
    near = animat.Arena.parse(SEALED.format(name="g", x=2.9))
    x, y = animat.experiments.trials.resolve_goal(near, "g")
    assert animat.World(near).is_free(x, y) and math.hypot(x - 2.9, y - 2.0) <= 0.3
    assert x == pytest.approx(2.775) and abs(y - 2.0) <= 0.025 + 1e-9


@pytest.mark.parametrize("experiment", ["perac", "detour"])
def test_an_arena_without_landmarks_is_refused_before_anything_runs(experiment, tmp_path):
    # It failed mid-run before ("world: no landmark in sight", or a blocked_only error).
    path = tmp_path / "bare.toml"
    path.write_text(
        '[arena]\nsize = [4.0, 4.0]\n[[zones]]\nkind = "goal"\nat = [3.0, 3.0]\nradius = 0.3\n'
    )
    with pytest.raises(animat.ArenaError, match="no cards and no pillars") as e:
        run(experiment, arena=str(path))
    assert e.value.field == "arena"
