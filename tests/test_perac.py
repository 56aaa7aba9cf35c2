"""Paper 001's PerAc brain and its experiment, at small sizes."""

from __future__ import annotations

import importlib
import json
import math

import numpy as np
import pytest

import animat
from animat.experiments import run
from animat.experiments.paper001.perac import default_goals, teach, with_obstacle

A, B = (1.5, 1.5), (5.5, 5.5)


def _taught() -> tuple[animat.World, animat.PerAcBrain]:
    world = animat.World(animat.Arena.preset("open-field"), seed=1)
    brain = animat.PerAcBrain()
    teach(world, brain, [A, B], 0.35, 3)
    return world, brain


def test_teaching_recruits_three_places_per_goal():
    world, brain = _taught()
    assert brain.place_count == 6
    # At the first place learned around A (straight above it), the way is straight down.
    world.teleport(A[0], A[1] + 0.35, 0.0)
    brain.motivate(0, 1.0)
    pot, winner, direction = brain.evaluate(world)
    assert winner == 0
    assert pot == pytest.approx(1.0, abs=1e-5)
    assert direction == pytest.approx(-np.pi / 2, abs=1e-4)


def test_motivation_chooses_the_goal_from_between():
    world, brain = _taught()
    world.teleport(3.5, 3.4, 0.0)
    brain.motivate(0, 1.0)
    brain.motivate(1, 0.2)
    _, wa, da = brain.evaluate(world)
    assert wa < 3 and np.cos(da - np.arctan2(A[1] - 3.4, A[0] - 3.5)) > 0.5
    brain.motivate(0, 0.2)
    brain.motivate(1, 1.0)
    _, wb, db = brain.evaluate(world)
    assert wb >= 3 and np.cos(db - np.arctan2(B[1] - 3.4, B[0] - 3.5)) > 0.5
    brain.motivate(1, 0.0)
    brain.motivate(0, 0.0)
    assert brain.evaluate(world) == (0.0, None, None)


def test_homes_in_the_simulator_and_exports():
    world, brain = _taught()
    brain.motivate(1, 1.0)
    world.teleport(1.0, 4.0, 0.0)
    tr = animat.simulate(world, brain, 3000, stop_at=(B[0], B[1], 0.3))
    assert len(tr) < 3000
    x, y, _ = world.pose
    assert np.hypot(x - B[0], y - B[1]) <= 0.3
    for name in ("perac.winner", "perac.places", "perac.potential", "perac.direction"):
        assert name in tr.channels
    assert brain.winner is not None and brain.winner >= 3
    assert 0.0 < brain.potential <= 1.0
    assert tr.brain == "perac"


def test_the_camera_route_homes_from_a_metre():
    # Paper 000's visual system on the panorama instead of the landmark sensor: the same
    # three places per goal, landmark neurons learned with them.
    world = animat.World(animat.Arena.preset("open-field"), seed=1)
    brain = animat.PerAcBrain(front_end="visual")
    assert brain.front_end == "visual"
    teach(world, brain, [A, B], 0.35, 3)
    assert brain.place_count == 6
    brain.motivate(1, 1.0)
    brain.motivate(0, 0.3)
    homed = tried = 0
    for k in range(8):
        a = 2 * np.pi * k / 8
        x, y = B[0] + np.cos(a), B[1] + np.sin(a)
        if not world.is_free(x, y):
            continue
        world.teleport(x, y, a + 1.0)
        brain.reset()
        tr = animat.simulate(world, brain, 1600, stop_at=(B[0], B[1], 0.3))
        tried += 1
        homed += len(tr) < 1600
    assert tried >= 5 and homed >= tried - 2, (homed, tried)
    # The landmark neurons are part of the learned state.
    back = animat.PerAcBrain.from_json(brain.to_json())
    assert back == brain and back.front_end == "visual"


def test_parameters_are_validated_by_name():
    with pytest.raises(animat.ParameterError, match="front_end"):
        animat.PerAcBrain(front_end="sonar")
    with pytest.raises(animat.ParameterError, match="front_end"):
        animat.MapBrain(front_end="visual", navigation="potential")
    with pytest.raises(animat.ParameterError, match="radius"):
        animat.PerAcBrain(perac={"radius": -1.0})
    with pytest.raises(animat.ParameterError, match="nonsense"):
        animat.PerAcBrain(nonsense=1)
    with pytest.raises(animat.ParameterError, match="motivation"):
        animat.PerAcBrain().motivate(5, 1.0)
    b = animat.PerAcBrain(perac={"k": 3}, period=0.25, motivations=3)
    assert b.params["perac"]["k"] == 3 and b.params["period"] == 0.25
    assert b.motivation == [0.0, 0.0, 0.0]


def test_save_load_round_trip(tmp_path):
    _, brain = _taught()
    brain.motivate(1, 0.5)
    path = tmp_path / "b.json"
    brain.save(path)
    back = animat.PerAcBrain.load(path)
    assert back == brain
    assert json.loads(back.to_json()) == json.loads(brain.to_json())
    back.motivate(1, 0.7)
    assert back != brain
    with pytest.raises(animat.ParameterError, match="PerAcBrain"):
        animat.PerAcBrain.from_json("{}")


def test_obstacle_arena_has_a_wall_between_the_goals():
    arena = with_obstacle(animat.Arena.preset("open-field"), A, B)
    world = animat.World(arena)
    assert not world.is_free(3.5, 3.5)
    assert world.is_free(*A) and world.is_free(*B)


def test_small_perac_run(tmp_path):
    s = run("perac", protocol={"trials": 4}, seed=0, out=tmp_path / "run")
    assert s["perac.trials"] == 4
    assert s["perac.success_rate"] >= 0.75
    assert s["perac.path_ratio_median"] is not None and s["perac.path_ratio_median"] >= 1.0
    assert "perac.obstacle_success_rate" in s
    for name in ("summary.json", "config.toml", "recording.rrd", "brain.json"):
        assert (tmp_path / "run" / name).is_file()
    for name in ("potential_open_A", "potential_open_B", "trajectories_open"):
        assert (tmp_path / "run" / "figures" / f"{name}.png").is_file()


def test_cli_front_end(tmp_path):
    from animat.cli import main

    out = tmp_path / "v"
    bad = ["run", "perac", "--set", "brain.front_end=ideal", "--out", str(out), "--quiet"]
    assert main(bad) == 2
    # The front end is a brain parameter now, not a protocol option.
    try:
        code = main(["run", "perac", "--front-end", "visual", "--out", str(out), "--quiet"])
    except SystemExit as e:  # argparse exits on an unknown option
        code = e.code
    assert code == 2
    args = ["run", "perac", "--set", "brain.front_end=visual", "--trials", "2", "--out", str(out)]
    assert main([*args, "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["front_end"] == "visual" and s["place_cells"] == 6


def test_goals_too_close_are_refused():
    with pytest.raises(animat.ParameterError, match="goals"):
        run("perac", protocol={"goals": [[2.0, 2.0], [3.0, 3.0]], "trials": 2})


def test_params_round_trip_and_nest():
    b = animat.PerAcBrain(front_end="visual", perac={"k": 3}, motivations=3)
    p = b.params
    assert p["front_end"] == "visual" and p["perac"]["k"] == 3
    assert p["perac"]["places"] == animat.PerAcBrain().params["perac"]["places"]
    c = animat.PerAcBrain(**p)
    assert c.params == p and c == b and c.front_end == "visual"
    with pytest.raises(animat.ParameterError) as info:
        animat.PerAcBrain(perac={"nonsense": 1})
    assert info.value.field == "perac.nonsense"
    with pytest.raises(animat.ParameterError) as info:
        animat.PerAcBrain(place_cells={"max_cells": 10**9})
    assert info.value.field == "place_cells.max_cells"


def test_corrupted_saves_are_refused_by_path():
    _, brain = _taught()
    doc = json.loads(brain.to_json())
    doc["attraction"]["m"] = doc["attraction"]["m"][:1]
    with pytest.raises(animat.ParameterError) as info:
        animat.PerAcBrain.from_json(json.dumps(doc))
    assert info.value.field == "attraction.m"
    doc = json.loads(brain.to_json())
    doc["params"]["place_cells"]["rt"] = 5.0
    with pytest.raises(animat.ParameterError) as info:
        animat.PerAcBrain.from_json(json.dumps(doc))
    assert info.value.field == "params.place_cells.rt"
    assert brain.place_count == 6


def test_a_goal_with_no_landmark_in_view_is_an_arena_error_naming_it(tmp_path):
    # It stopped with "world: no landmark in sight (or the place cells are full)".
    far = animat.Arena.from_dict(
        {
            "arena": {"size": [80.0, 8.0]},
            "robot": {"start": [3.0, 4.0, 0.0]},
            "landmarks": [
                {"kind": "pillar", "at": [x, y], "radius": 0.1, "color": "#d02020"}
                for x, y in [(1.0, 1.0), (1.0, 7.0), (6.0, 1.0)]
            ],
        }
    )
    path = tmp_path / "far.toml"
    path.write_text(far.to_toml())
    with pytest.raises(animat.ArenaError, match=r"goals\[1\].*no landmark in sight") as e:
        animat.run(
            "perac",
            arena=str(path),
            protocol={"goals": [[3.0, 3.0], [75.0, 4.0]], "trials": 2},
            progress=False,
        )
    assert e.value.field == "protocol.goals[1]"


def test_a_place_past_the_bound_names_the_bound():
    world = animat.World(animat.Arena.preset("open-field"), seed=0)
    brain = animat.PerAcBrain(front_end="landmarks", place_cells={"max_cells": 1})
    assert brain.learn_place(world, 0, (1.0, 1.0)) == 0
    with pytest.raises(animat.ParameterError, match="every place cell is in use") as e:
        brain.learn_place(world, 0, (1.0, 1.0))
    assert e.value.field == "place_cells.max_cells"


def test_the_obstacle_wall_fits_the_arena_it_is_put_in():
    # The protocol's own wall was never clipped: it stuck out of a corridor ("walls[0].from
    # is outside the arena"), overlapped clutter's pillars ("the pillar overlaps walls[4]",
    # 2 of 6 clutter seeds) or cut a corridor in two.
    for seed in (3, 5):
        arena = animat.arenas.generate("clutter", seed)
        a, b = default_goals(animat.World(arena))
        wall = with_obstacle(arena, a, b).to_dict()["walls"][-1]
        assert 0.3 < np.hypot(*np.subtract(wall["to"], wall["from"])) <= 0.4 * math.dist(a, b)
    corridor = animat.Arena.from_dict({"arena": {"size": [20.0, 1.0]}, "robot": {}})
    a, b = (4.4, 0.3), (15.6, 0.7)
    world = animat.World(with_obstacle(corridor, a, b))
    assert math.dist(a, b) < world.geodesic_distance(a, b) < math.inf
    ell = animat.Arena.from_dict(
        {
            "arena": {
                "size": [7.0, 7.0],
                "outline": [[0, 0], [7, 0], [7, 3], [3, 3], [3, 7], [0, 7]],
            },
            "robot": {"start": [1.0, 1.0, 0.0]},
        }
    )
    with pytest.raises(animat.ParameterError, match="midway between the goals") as e:
        with_obstacle(ell, (1.0, 6.0), (6.0, 1.0))  # the middle, (3.5, 3.5), is off the L
    assert e.value.field == "protocol.obstacle"


@pytest.mark.parametrize("b", [[2.0, 2.0], [2.01, 2.0], [2.39, 2.0]])
def test_goals_too_close_for_the_obstacle_are_refused_before_anything_runs(b, monkeypatch):
    # They stopped after the open trials, in the obstacle's wall: a bare ZeroDivisionError
    # for the same goal twice, "walls[0].to: the wall is 0.004 m long" for goals 1 cm
    # apart, "robot.start: ... overlaps walls[0]" for goals 0.39 m apart.
    module = importlib.import_module("animat.experiments.paper001.perac")

    def no_teaching(*_a, **_k):
        raise AssertionError("taught before the goals were checked")

    monkeypatch.setattr(module, "teach", no_teaching)
    with pytest.raises(animat.ParameterError, match="at least 0.4 m apart") as e:
        run("perac", protocol={"goals": [[2.0, 2.0], b], "goal_separation": 0, "trials": 2})
    assert e.value.field == "protocol.goals"
    assert module.with_obstacle(animat.Arena.preset("open-field"), (2.0, 2.0), (2.4, 2.0))


def test_a_world_step_longer_than_the_brains_period_is_refused(monkeypatch):
    module = importlib.import_module("animat.experiments.paper001.perac")
    monkeypatch.setattr(module, "teach", lambda *_a, **_k: pytest.fail("taught"))
    with pytest.raises(animat.ParameterError, match="longer than brain.period") as e:
        run("perac", dt=1.0, protocol={"trials": 2})
    assert e.value.field == "dt"
