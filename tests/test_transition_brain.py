"""Paper 000's brain on its own (`TransitionBrain`): exports, saves, seeds, planning,
bad parameters and corrupted saves. Its experiment is in test_homing.py."""

import json

import numpy as np
import pytest

import animat


def test_brain_exports_to_the_trace():
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    b = animat.TransitionBrain(front_end="landmarks", seed=0)
    t = animat.simulate(w, b, 2000)
    ch = t.channels
    assert ch["transition.movement"].shape == (2000, 61)
    assert ch["transition.place_cells"][-1, 0] == b.place_count
    assert ch["transition.transitions"][-1, 0] == b.transition_count
    assert set(np.unique(ch["transition.place"][:, 0])) <= set(range(-1, b.place_count))
    assert (ch["transition.chosen"][:, 0] == -1).all(), "no drive, no plan"


def test_save_load_round_trip(tmp_path):
    w = animat.World(animat.Arena.preset("open-field"), seed=4)
    b = animat.TransitionBrain(front_end="visual", seed=4)
    animat.simulate(w, b, 1500)
    b.save(tmp_path / "b.json")
    c = animat.TransitionBrain.load(tmp_path / "b.json")
    assert c == b and c.to_json() == b.to_json()
    assert c.landmark_count == b.landmark_count > 0
    # Both continue identically in identical worlds.
    w1 = animat.World(animat.Arena.preset("open-field"), seed=9)
    w2 = animat.World(animat.Arena.preset("open-field"), seed=9)
    t1, t2 = animat.simulate(w1, b, 500), animat.simulate(w2, c, 500)
    assert np.array_equal(t1.pose, t2.pose)
    with pytest.raises(animat.AnimatIOError) as e:
        animat.TransitionBrain.load(tmp_path / "missing.json")
    assert e.value.field == "path" and "missing.json" in str(e.value)
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(animat.ParameterError):
        animat.TransitionBrain.load(tmp_path / "bad.json")
    # A state with something after it (two saves in one file, garbage) is not a brain.
    for kind in (animat.TransitionBrain, animat.MapBrain, animat.PerAcBrain):
        with pytest.raises(animat.ParameterError, match="trailing"):
            kind.from_json(kind().to_json() + "GARBAGE{[")
        assert kind.from_json(kind().to_json() + " \n") == kind()


def test_same_seed_same_brain():
    def run(seed):
        w = animat.World(animat.Arena.preset("two-rooms"), seed=seed)
        b = animat.TransitionBrain(front_end="landmarks", seed=seed)
        return animat.simulate(w, b, 3000), b

    (ta, a), (tb, b), (tc, _) = run(1), run(1), run(2)
    assert np.array_equal(ta.pose, tb.pose) and a == b
    assert not np.array_equal(ta.pose, tc.pose)


def test_gradient_and_planning_after_goal_discovery():
    w = animat.World(animat.Arena.preset("open-field"), seed=5)
    b = animat.TransitionBrain(front_end="ideal", seed=5)
    animat.simulate(w, b, 20000)
    assert not b.gradient().any(), "no motivation: no gradient"
    b.discover_goal(w)
    b.motivate(0, 1.0)
    g = b.gradient()
    pairs = b.transition_pairs()
    assert g.max() == pytest.approx(1.0)
    goal_place = b.place
    assert pairs[np.argmax(g)].tolist() == [goal_place, goal_place], (
        "the goal is a reflexive transition"
    )
    assert (g > 0).mean() > 0.9, "the gradient reaches almost every transition"


@pytest.mark.parametrize(
    "kw,field",
    [
        ({"front_end": "sonar"}, "front_end"),
        ({"vigilance": 1.5}, "vigilance"),
        ({"lambda_t": 1.0}, "lambda_t"),
        ({"n_m": 2}, "n_m"),
        ({"speed": -0.1}, "speed"),
        ({"map": {"gamma1": "x"}}, "map.gamma1"),
        ({"avoid": {"distance": -1.0}}, "avoid.distance"),
        ({"avoid": {"escape": 3}}, "avoid.escape"),
        ({"avoid": {"nonsense": 1}}, "avoid.nonsense"),
        ({"explore_turn": 0.0}, "explore_turn"),
        ({"explore_turn": 3.5}, "explore_turn"),
        ({"contact_heading": "yes"}, "contact_heading"),
        ({"colour": 1}, "colour"),
        ({"seed": -1}, "seed"),
    ],
)
def test_bad_parameters_name_the_field(kw, field):
    with pytest.raises(animat.ParameterError) as info:
        animat.TransitionBrain(**kw)
    assert info.value.field == field


def _planned_brain() -> tuple[animat.World, animat.TransitionBrain]:
    """The fuzzing report's brain: explored, its goal discovered, drive 0 on."""
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    b = animat.TransitionBrain(front_end="ideal", seed=0)
    animat.simulate(w, b, 4000)
    b.discover_goal(w)
    b.motivate(0, 1.0)
    return w, b


@pytest.mark.parametrize(
    "corrupt,field",
    [
        (lambda d: d["map"]["links"].__delitem__(slice(1, None)), "map.links"),
        (lambda d: d["transitions"]["arrival"].__delitem__(slice(1, None)), "transitions.arrival"),
        (lambda d: d["params"].__setitem__("vigilance", 5.0), "params.vigilance"),
        (lambda d: d["params"].__setitem__("period", -1), "params.period"),
        (lambda d: d["map"]["links"][0].append([10**6, 0.5]), "map.links[0]"),
        (lambda d: d["params"]["map"].__setitem__("nonsense", 1), "params.map.nonsense"),
        (lambda d: d["params"]["avoid"].__setitem__("turn", -1.0), "params.avoid.turn"),
    ],
)
def test_corrupted_saves_are_refused_by_path(corrupt, field):
    w, b = _planned_brain()
    doc = json.loads(b.to_json())
    assert len(doc["map"]["links"]) > 1 and len(doc["transitions"]["arrival"]) > 1
    corrupt(doc)
    with pytest.raises(animat.ParameterError) as info:
        animat.TransitionBrain.from_json(json.dumps(doc))
    assert info.value.field.startswith(field), str(info.value)
    # The brain the save came from answers, and runs, as before.
    assert b.gradient().max() == pytest.approx(1.0)
    assert b.transition_pairs().shape == (b.transition_count, 2)
    animat.simulate(w, b, 50)


def test_a_failed_call_leaves_the_brain_usable():
    w, b = _planned_brain()
    with pytest.raises(animat.ParameterError, match="drive"):
        b.discover_goal(w, drive=3)
    with pytest.raises(animat.ParameterError, match="level"):
        b.motivate(0, -1.0)
    b.set_goal_zone(99)
    with pytest.raises(animat.ParameterError) as info:
        animat.simulate(w, b, 10)
    assert info.value.field == "goal_zone" and "does not exist" in str(info.value)
    b.set_goal_zone(None)
    t = animat.simulate(w, b, 100)
    assert len(t) == 100 and b.gradient().max() == pytest.approx(1.0)


def test_params_round_trip_and_nest():
    b = animat.TransitionBrain(front_end="ideal", map={"gamma0": 0.2}, vigilance=0.9)
    p = b.params
    assert p["front_end"] == "ideal" and p["vigilance"] == pytest.approx(0.9)
    assert p["map"]["gamma0"] == pytest.approx(0.2)
    assert p["map"]["gamma1"] == animat.TransitionBrain().params["map"]["gamma1"]
    c = animat.TransitionBrain(**p)
    assert c.params == p and c == b
    with pytest.raises(animat.ParameterError) as info:
        animat.TransitionBrain(map={"nonsense": 1})
    assert info.value.field == "map.nonsense"
    with pytest.raises(animat.ParameterError) as info:
        animat.TransitionBrain(product={"bins": 10**9})
    assert info.value.field == "product.bins"
    d = animat.TransitionBrain(avoid={"escape": False})
    assert d.params["avoid"]["escape"] is False
    assert d.params["avoid"]["distance"] == animat.TransitionBrain().params["avoid"]["distance"]
