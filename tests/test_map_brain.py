"""Paper 001's cognitive-map brain through the bindings."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import animat


def test_explores_links_saves_and_plans(tmp_path):
    world = animat.World(animat.Arena.preset("two-rooms"), seed=1)
    brain = animat.MapBrain(seed=2, motivations=1)
    assert brain.place_count == 0 and brain.place is None
    tr = animat.simulate(world, brain, 4000)
    assert brain.place_count > 3 and brain.link_count >= brain.place_count - 1
    for name in ("map.place", "map.places", "map.links", "map.subgoal", "map.goal_activity"):
        assert name in tr.channels
    pairs = brain.link_pairs()
    assert pairs.shape == (brain.link_count, 2) and len(brain.link_weights()) == len(pairs)
    i, j = pairs[0]
    assert brain.link_direction(int(i), int(j)) is not None
    place, act = brain.recognise(world)
    assert place is not None and 0.0 < act <= 1.0
    brain.set_goal(place, 0)
    brain.motivate(0, 1.0)
    g = brain.goal_activities()
    assert g[place] == pytest.approx(1.0) and np.all(g <= 1.0)
    assert brain.goals == [[place]]
    with pytest.raises(animat.ParameterError):
        brain.set_goal(10**6, 0)
    with pytest.raises(animat.ParameterError):
        animat.MapBrain(nonsense=1)
    # PerAc's goal places ("turn back and look"), outside the map.
    n = brain.place_count
    assert brain.goal_place_count == 0
    assert brain.learn_goal_place(world, 0, (6.8, 1.2)) == 0
    assert brain.goal_place_count == 1 and brain.place_count == n
    x, y, _ = world.pose
    [(m, d)] = brain.goal_place_directions()
    assert m == 0 and d == pytest.approx(math.atan2(1.2 - y, 6.8 - x), abs=1e-5)
    with pytest.raises(animat.ParameterError):
        brain.learn_goal_place(world, 5, (6.8, 1.2))
    brain.save(tmp_path / "b.json")
    assert animat.MapBrain.load(tmp_path / "b.json") == brain
    animat.simulate(world, brain, 200)
    assert brain.goal_activity >= 0.0


def test_params_round_trip_and_nest():
    b = animat.MapBrain(map={"lambda": 1e-3}, navigation="potential", both_ways=True)
    p = b.params
    assert p["map"]["lambda"] == pytest.approx(1e-3) and p["navigation"] == "potential"
    assert p["map"]["c"] == animat.MapBrain().params["map"]["c"]
    c = animat.MapBrain(**p)
    assert c.params == p and c == b
    with pytest.raises(animat.ParameterError) as info:
        animat.MapBrain(map={"nonsense": 1})
    assert info.value.field == "map.nonsense"
    with pytest.raises(animat.ParameterError) as info:
        animat.MapBrain(probe={"directions": 10**6})
    assert info.value.field == "probe.directions"


def test_corrupted_saves_are_refused_by_path():
    world = animat.World(animat.Arena.preset("two-rooms"), seed=1)
    brain = animat.MapBrain(seed=2, motivations=1)
    animat.simulate(world, brain, 2000)
    doc = json.loads(brain.to_json())
    doc["map"]["links"] = doc["map"]["links"][:1]
    with pytest.raises(animat.ParameterError) as info:
        animat.MapBrain.from_json(json.dumps(doc))
    assert info.value.field == "map.links"
    doc = json.loads(brain.to_json())
    doc["goals"][0] = [10**6]
    with pytest.raises(animat.ParameterError) as info:
        animat.MapBrain.from_json(json.dumps(doc))
    assert info.value.field == "goals[0][0]"
    brain.set_goal_zone(42, 0)
    with pytest.raises(animat.ParameterError) as info:
        animat.simulate(world, brain, 10)
    assert info.value.field == "goal_zones[0][0]"
    brain.set_goal_zone(None)
    assert len(animat.simulate(world, brain, 20)) == 20


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: animat.TransitionBrain().motivate(-1), "drive"),
        (lambda: animat.TransitionBrain().motivate(2**70), "drive"),
        (lambda: animat.TransitionBrain().set_goal_zone(-1), "zone"),
        (lambda: animat.MapBrain().set_goal_zone(2**33), "zone"),
        (lambda: animat.MapBrain().motivate(-1), "motivation"),
        (lambda: animat.MapBrain().set_goal(-1), "place"),
        (lambda: animat.MapBrain().link_direction(0, -1), "j"),
        (lambda: animat.PerAcBrain().motivate(-2), "motivation"),
    ],
)
def test_a_negative_or_huge_index_is_a_parameter_error_not_an_overflow(call, field):
    # pyo3 raised OverflowError for these before: the arguments were unsigned.
    with pytest.raises(animat.ParameterError) as e:
        call()
    assert e.value.field == field
