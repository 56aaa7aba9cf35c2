"""Paper 001's cognitive-map brain through the bindings."""

from __future__ import annotations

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
