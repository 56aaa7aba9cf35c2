"""The detour experiment at a small size: the map succeeds where PerAc cannot."""

from __future__ import annotations

import math

import pytest

import animat
from animat.experiments import run


def test_map_beats_perac_behind_the_wall(tmp_path):
    s = run(
        "detour",
        protocol={"trials": 3, "explore_iterations": 4000, "timeout_s": 300.0},
        seed=0,
        out=tmp_path / "run",
    )
    assert s["detour.map_success_rate"] > s["detour.perac_success_rate"]
    assert s["detour.map_places"] > 10 and s["detour.map_links"] > 10
    for name in (
        "summary.json",
        "trials.json",
        "figures/trajectories.png",
        "figures/place_graph.png",
    ):
        assert (tmp_path / "run" / name).exists()


#: Five walls between the start and a goal whose landmarks the walk's start never sees.
MANY_WALLS = """
[arena]
size = [8.0, 6.0]
[[walls]]
from = [2.0, 0.0]
to = [2.0, 4.5]
[[walls]]
from = [4.0, 6.0]
to = [4.0, 1.5]
[[walls]]
from = [6.0, 0.0]
to = [6.0, 4.5]
[[landmarks]]
kind = "pillar"
at = [1.0, 5.0]
radius = 0.1
color = "#d02020"
[[landmarks]]
kind = "pillar"
at = [7.0, 1.0]
radius = 0.1
color = "#d0d020"
[[zones]]
kind = "goal"
at = [7.2, 0.8]
radius = 0.3
[robot]
start = [0.8, 0.8, 270.0]
"""


def _detour(tmp_path, *sets):
    path = tmp_path / "walls.toml"
    path.write_text(MANY_WALLS)
    small = ["protocol.trials=2", "protocol.timeout_s=20", "protocol.explore_iterations=30"]
    return run("detour", arena=str(path), sets=[*small, *sets], progress=False)


def test_a_goal_the_map_does_not_recognise_is_an_error_not_place_zero(tmp_path):
    # The cells' winner of activities all zero is place 0; the map homed towards it.
    with pytest.raises(animat.ArenaError, match="recognises no place at the goal") as e:
        _detour(tmp_path)
    assert e.value.field == "protocol.goal"


@pytest.mark.parametrize("contrast", ["MapBrain", "RandomWalk", "TransitionBrain"])
def test_a_contrast_that_cannot_be_taught_places_names_protocol_contrast(tmp_path, contrast):
    # It stopped with an AttributeError (MapBrain) or blamed brain.front_end / motivations.
    with pytest.raises(animat.ParameterError, match="taught places round the goal") as e:
        _detour(tmp_path, f"protocol.contrast={contrast}")
    assert e.value.field == "protocol.contrast"


def test_a_world_step_longer_than_the_maps_period_is_refused():
    # --dt 1 against MapBrain's 0.5 s reported 100 iterations and ran 50.
    with pytest.raises(animat.ParameterError, match="longer than brain.period") as e:
        run("detour", dt=1.0, protocol={"explore_iterations": 100, "trials": 1})
    assert e.value.field == "dt"


def test_a_goal_zone_whose_centre_the_robot_cannot_stand_on_is_read_where_it_can():
    # A goal zone in a corner: the protocols took its centre and failed teleporting there
    # ("x, y: not free space", "robot.start: outside the arena").
    from animat.experiments.trials import resolve_goal

    d = animat.ArenaBuilder("corner", size=(5.0, 5.0)).robot(start=(2.5, 2.5, 0.0)).to_dict()
    d["zones"] = [{"kind": "goal", "at": [4.95, 4.95], "radius": 0.5}]
    arena = animat.Arena.from_dict(d)
    x, y = resolve_goal(arena, "goal")
    world = animat.World(arena)
    assert world.is_free(x, y) and math.hypot(x - 4.95, y - 4.95) <= 0.5
    assert (x, y) != (4.95, 4.95)
    # A zone whose centre is free keeps its centre.
    d["zones"][0]["at"] = [4.0, 4.0]
    assert resolve_goal(animat.Arena.from_dict(d), "goal") == (4.0, 4.0)
