"""`animat run follow-person`'s options and arena checked before anything runs (beside
tests/test_follow.py, which is near its size bound)."""

import importlib

import pytest

import animat

module = importlib.import_module("animat.experiments.paper002.follow_person")

QUICK = {"mapping_s": 5.0, "trials": 1, "timeout_s": 5.0}


@pytest.fixture
def nothing_runs(monkeypatch):
    """The mapping phase fails the test: the error must come before it."""

    def mapping(*_a, **_k):
        raise AssertionError("the mapping ran before the error")

    monkeypatch.setattr(module, "_mapping", mapping)


@pytest.mark.parametrize("name", ["obstacle_thickness", "obstacle_length"])
def test_an_obstacle_too_thin_or_short_names_its_option_before_anything_runs(name, nothing_runs):
    # They failed naming the world's own thickness / end, after mapping and the trials.
    with pytest.raises(animat.ParameterError, match="at least 0.02 m") as e:
        animat.run("follow-person", protocol={**QUICK, name: 0.001}, progress=False)
    assert e.value.field == f"protocol.{name}"


def test_a_person_the_robot_cannot_reach_is_an_arena_error_on_the_person(tmp_path, nothing_runs):
    # A wall across the room, the person on the far side: it blamed min_separation_m.
    sonar = {"name": "sonar", "angles": [20.0, -20.0], "max_range": 0.8}
    d = animat.ArenaBuilder("sealed", size=(6.0, 5.0)).robot(start=(1.5, 2.5, 0.0)).to_dict()
    d["robot"]["range"] = [sonar]
    d["walls"] = [{"from": [3.0, 0.0], "to": [3.0, 5.0], "thickness": 0.1}]
    d["landmarks"] = [{"kind": "pillar", "at": [0.5, 0.5], "radius": 0.1, "color": "#d02020"}]
    d["person"] = {"start": [4.5, 2.5]}
    d["ceiling_camera"] = {"height": 3.0, "image_size": [640, 480], "focal": 200.0}
    path = tmp_path / "sealed.toml"
    path.write_text(animat.Arena.from_dict(d).to_toml())
    with pytest.raises(animat.ArenaError, match="not in the free space the robot reaches") as e:
        animat.run("follow-person", arena=str(path), protocol=QUICK, progress=False)
    assert e.value.field == "arena.person"


def test_a_separation_the_arena_cannot_hold_names_min_separation(nothing_runs):
    # In the 6 x 5 m preset, 50 m blamed protocol.mapping_s ("the track spans ... m").
    with pytest.raises(animat.ParameterError, match="farthest two places") as e:
        animat.run("follow-person", protocol={**QUICK, "min_separation_m": 50.0}, progress=False)
    assert e.value.field == "protocol.min_separation_m"


def test_a_ceiling_camera_that_sees_neither_start_is_an_arena_error(tmp_path, nothing_runs):
    # A focal length of 10^6 px puts the room off the image: it mapped blind (0 GNG nodes).
    d = animat.Arena.preset("follow-person").to_dict()
    d["ceiling_camera"]["focal"] = 1e6
    path = tmp_path / "blind.toml"
    path.write_text(animat.Arena.from_dict(d).to_toml())
    with pytest.raises(animat.ArenaError, match="does not see the robot's start") as e:
        animat.run("follow-person", arena=str(path), protocol=QUICK, progress=False)
    assert e.value.field == "arena.ceiling_camera"
