"""Paper 003: the HippocampusBrain, the rate network's description, `animat run plus-maze`."""

import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

import animat
from animat import ArenaError, HippocampusBrain, ParameterError, RateNetwork
from animat.experiments.paper003 import Maze, plus_maze


def plusmaze(**protocol):
    """The experiment with these protocol fields (seed, out and arena apart; an `Arena`
    is saved next to the run as a TOML file, the configuration names arenas by file)."""
    seed = protocol.pop("seed", 0)
    out = protocol.pop("out", None)
    arena = protocol.pop("arena", "plus-maze-front")
    with tempfile.TemporaryDirectory() as tmp:
        if isinstance(arena, animat.Arena):
            path = Path(tmp) / f"{arena.name}.toml"
            path.write_text(arena.to_toml())
            arena = str(path)
        return animat.run("plus-maze", seed=seed, arena=arena, protocol=protocol, out=out)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("plusmaze") / "run"
    return out, plusmaze(trials=6, switch_every=0, seed=0, out=out)


def test_the_goal_is_found_then_chosen(run):
    out, s = run
    first = s["plusmaze.trials_to_first_find"]
    assert first is not None and first <= 3, s["plusmaze.found"]
    assert s["plusmaze.accuracy_after_find"] == 1.0, s["plusmaze.found"]
    assert all(c in ("east", "north", "west", "south") for c in s["plusmaze.choices"])
    saved = json.loads((out / "summary.json").read_text())
    assert saved["plusmaze.trials_to_first_find"] == first
    for f in ["auto_association", "ca1_patterns", "similarity", "ca1_mhdg_weights", "mhdg"]:
        assert (out / "figures" / f"{f}.png").stat().st_size > 0
    assert (out / "recording.rrd").stat().st_size > 0
    assert s["plusmaze.timeouts"] == 0


def test_the_network_is_in_the_paper_regime(run):
    _, s = run
    assert s["network.areas"] == 20
    assert s["network.neurons"] == 8784
    assert 100_000 < s["network.synapses"] < 200_000
    assert 0.05 < s["ca1.active_fraction"] < 0.4
    assert s["ca1.similarity_same_heading"] > 0.6
    assert s["ca1.similarity_same_heading"] > s["ca1.similarity_other_heading"]


def test_goal_switch_is_scored():
    s = plusmaze(trials=6, switch_every=3, seed=1, probe=False)
    assert s["plusmaze.goals"] == ["west"] * 3 + ["east"] * 3
    assert s["plusmaze.trials_to_first_find"] is not None


def test_the_robot_searches_again_after_the_goal_moves():
    # Fig. 10's schedule: west for four trials, then east for six. Each seed must find
    # the new goal before the end (a learned goal that one negative reward cannot
    # undo keeps the robot going back to the old arm).
    for seed in range(5):
        s = plusmaze(seed=seed, probe=False)
        assert s["plusmaze.goals"] == ["west"] * 4 + ["east"] * 6
        assert s["plusmaze.trials_to_recover"] is not None, (seed, s["plusmaze.choices"])


def test_a_maze_with_short_arms_is_hunted_too():
    # Not a preset: 1.5-m arms, 0.9 m wide (the brain's drive finds the intersection
    # and the ends by its IR rays, the experiment the arms by their zones).
    arena = plus_maze(arm_length=1.5, arm_width=0.9)
    maze = Maze.of(arena)
    assert sorted(a.name for a in maze.arms) == ["east", "north", "south", "west"]
    assert maze.centre == pytest.approx((1.95, 1.95))
    s = plusmaze(arena=arena, trials=4, switch_every=0, seed=0, probe=False)
    assert s["plusmaze.timeouts"] == 0
    assert s["plusmaze.trials_to_first_find"] is not None, s["plusmaze.choices"]
    assert all(c in ("east", "north", "west", "south") for c in s["plusmaze.choices"])


def test_an_arena_without_arms_or_platform_names_what_is_missing():
    d = animat.Arena.preset("plus-maze-front").to_dict()
    no_arms = dict(d, zones=[z for z in d["zones"] if z["kind"] != "arm"])
    no_platform = dict(d, zones=[z for z in d["zones"] if z["kind"] != "platform"])
    for zones, word in ((no_arms, "'arm'"), (no_platform, "'platform'")):
        with pytest.raises(ArenaError) as e:
            plusmaze(arena=animat.Arena.from_dict(zones), trials=1, probe=False)
        assert e.value.field == "arena.zones" and word in str(e.value)


def test_an_option_plus_maze_lacks_is_refused():
    with pytest.raises(ParameterError) as e:
        plusmaze(trials=1, goal="west")
    assert e.value.field == "protocol.goal"
    with pytest.raises(ParameterError) as e:
        animat.run("plus-maze", protocol={"trials": 1}, brain={"drive": {"sped": 1.0}})
    assert e.value.field == "brain.drive.sped"


def test_bad_inputs_name_their_fields():
    cases = [
        (lambda: plusmaze(trials=0), "protocol.trials"),
        (lambda: plusmaze(switch_every=-1), "protocol.switch_every"),
        (lambda: HippocampusBrain(prototypes=0), "prototypes"),
        (lambda: HippocampusBrain(seed=-1), "seed"),
        (lambda: HippocampusBrain(network="[[areas]]\nname = 3\n"), "network.areas[0].name"),
        (lambda: HippocampusBrain(drive={"speed": 0.0}), "drive.speed"),
    ]
    for make, field in cases:
        with pytest.raises(ParameterError) as e:
            make()
        assert e.value.field == field, (field, e.value)
    b = HippocampusBrain()
    with pytest.raises(ParameterError) as e:
        b.view(np.zeros((4, 4), np.uint8), 0.0)
    assert e.value.field == "image"
    with pytest.raises(ParameterError) as e:
        b.view(np.zeros((4, 4, 3), np.uint8), float("nan"))
    assert e.value.field == "compass"
    with pytest.raises(ParameterError) as e:
        b.activity("CA9")
    assert e.value.field == "area"


def test_the_brain_runs_a_trial_in_the_loop_and_stops():
    # Algorithm 1 in `simulate`: from the south arm's end to the end of a chosen arm,
    # the trial over (the loop stops on the step that finished it).
    world = animat.World(animat.Arena.preset("plus-maze-front"), seed=0)
    b = HippocampusBrain(seed=0, platform_zone=0)
    trace = animat.simulate(world, b, 3000, progress=False)
    t = b.trial()
    assert t["phase"] == "done" and len(trace) < 3000, t
    assert t["looks"] == pytest.approx([90.0, 180.0, 0.0])
    assert t["decision"] is not None and t["target"] in t["looks"]
    x, y, _ = world.pose
    assert Maze.of(world.arena).arm_at(x, y) is not None, "at an arm's end"
    again = animat.simulate(world, b, 10, progress=False)
    assert len(again) == 0, "a finished trial takes no step until reset"
    b.reset()
    assert b.trial()["phase"] == "start"
    with pytest.raises(ParameterError) as e:
        animat.simulate(world, HippocampusBrain(platform_zone=1), 5, progress=False)
    assert e.value.field == "platform_zone" and "of kind arm" in str(e.value)


def test_ca1_has_rate_maps_over_the_maze():
    from animat.cells import brain_rate_map

    world = animat.World(animat.Arena.preset("plus-maze-front"), seed=0)
    b = HippocampusBrain(seed=0, platform_zone=0)
    animat.simulate(world, b, 3000, progress=False)  # one trial: its views sample HMAX
    saved = b.to_json()
    maps = brain_rate_map(world, b, 0.5)
    assert b.to_json() == saved, "mapping changed the brain"
    ca1 = maps.shape[0]
    assert ca1 > 100
    peaks = np.nanmax(maps, axis=(1, 2))
    assert (peaks > 0).any(), "CA1 silent over the whole maze"
    # Views differ over the maze: CA1 is not one pattern everywhere.
    free = np.isfinite(maps[0])
    patterns = maps[:, free].T
    assert len({tuple(np.round(p, 4)) for p in patterns}) > 1


def _views(seed):
    rng = np.random.default_rng(seed)
    return [rng.integers(0, 255, size=(48, 64, 3), dtype=np.uint8) for _ in range(3)]


def test_determinism_and_save_load(tmp_path):
    def go():
        b = HippocampusBrain(seed=3, prototypes=48, prototype_views=2)
        for k, img in enumerate(_views(0)):
            b.view(img, k * np.pi / 2)
        d = b.decide()
        b.reward(_views(1)[0], 0.0, True)
        return b, d

    (a, da), (b, db) = go(), go()
    assert a == b
    assert da["choice"] == db["choice"] and np.array_equal(da["mhdg"], db["mhdg"])
    a.save(tmp_path / "brain.json")
    c = HippocampusBrain.load(tmp_path / "brain.json")
    assert c == a
    assert np.array_equal(c.weights("CA1", "Mhdg"), a.weights("CA1", "Mhdg"))
    assert HippocampusBrain.from_json(a.to_json()) == a


def test_params_round_trip_and_bounds():
    b = HippocampusBrain(seed=4, prototypes=32, prototype_views=2, hmax={"s1": {"scales": 4}})
    p = b.params
    assert (p["seed"], p["prototypes"], p["hmax"]["s1"]["scales"]) == (4, 32, 4)
    assert p["readout"]["n"] == 60, "Mhdg's units"
    again = type(b)(**p)
    assert again.params == p
    assert again == b
    for kwargs, field in (
        ({"prototypes": 10**6}, "prototypes"),
        ({"prototypes": 300}, "prototypes"),
        ({"prototype_views": 10**6}, "prototype_views"),
        ({"hmax": {"s1": {"scales": 100}}}, "hmax.s1.scales"),
        ({"hmax": {"s1": {"scale": 4}}}, "hmax.s1.scale"),
        ({"readout": {"n": 61}}, "readout.n"),
        ({"readout": {"iterations": 10**9}}, "readout.iterations"),
    ):
        with pytest.raises(ParameterError) as e:
            HippocampusBrain(**kwargs)
        assert e.value.field == field, kwargs
    with pytest.raises(ParameterError) as e:
        b.view(np.zeros((2000, 4, 3), np.uint8), 0.0)
    assert e.value.field == "image"
    b.view(_views(0)[0], 0.0)
    assert b.views_seen == 1, "usable after a failed call"


def _corrupt(text, edit):
    state = json.loads(text)
    edit(state)
    return json.dumps(state)


def test_a_corrupted_saved_brain_names_its_field():
    b = HippocampusBrain(prototypes=16, prototype_views=1)
    b.view(_views(0)[0], 0.0)
    b.reward(_views(1)[0], 0.0, True)
    text = b.to_json()

    def truncate(s):
        del s["hmax"]["prototypes"]["patches"][-5:]

    def out_of_range(s):
        s["network"]["projections"][0]["synapses"]["pre"][0] = 10**6

    def bad_param(s):
        s["params"]["prototypes"] = 0

    for edit, field in (
        (truncate, "hmax.prototypes.patches"),
        (out_of_range, "network.projections[0].synapses.pre[0]"),
        (bad_param, "params.prototypes"),
    ):
        with pytest.raises(ParameterError) as e:
            HippocampusBrain.from_json(_corrupt(text, edit))
        assert e.value.field == field
    assert HippocampusBrain.from_json(text) == b
    d = b.decide()
    assert d is not None and d["choice"] == 0


def test_recording_takes_every_cycle():
    b = HippocampusBrain(prototypes=16, prototype_views=1)
    b.set_recording(["CA1", "Mhdg"])
    b.view(_views(0)[0], 0.0)
    cycles = b.take_cycles()
    assert [c for c, _ in cycles] == list(range(1, 14))
    assert cycles[-1][1]["CA1"].shape == (20, 20)
    assert np.array_equal(cycles[-1][1]["Mhdg"], b.activity("Mhdg"))
    assert b.take_cycles() == []
    with pytest.raises(ParameterError) as e:
        b.set_recording(["CA9"])
    assert e.value.field == "areas"


def test_a_user_description_changes_a_size(tmp_path):
    text = animat.paper003_network()
    # CA1 20 x 20 -> 10 x 10 (its inhibitory partner too).
    for name in ("CA1", "CA1i"):
        text = text.replace(
            f'name = "{name}"\nrows = 20\ncols = 20', f'name = "{name}"\nrows = 10\ncols = 10'
        )
    path = tmp_path / "small.toml"
    path.write_text(text)
    default = HippocampusBrain()
    for network in (text, path):
        b = HippocampusBrain(network=network)
        assert b.activity("CA1").shape == (10, 10)
        assert b.neuron_count == default.neuron_count - 2 * 300
        assert b.weights("CA1", "Mhdg").shape == (60, 100)
    n = RateNetwork(path)
    assert n.neuron_count == default.neuron_count - 600
    assert "CA1" in n.area_names


def test_rate_network_runs_and_learns():
    n = RateNetwork(
        """
[[areas]]
name = "X"
rows = 1
cols = 2
role = "input"
[[areas]]
name = "Y"
rows = 1
cols = 2
[[projections]]
from = "X"
to = "Y"
topology = { type = "rectangular", h = 1, w = 1 }
probability = 1
strength = 0.5
gain = 2
"""
    )
    n.set_input("X", [1.0, 0.0])
    n.run(1)
    assert np.allclose(n.activity("Y"), [[np.tanh(1.0), 0.0]])
    with pytest.raises(ParameterError) as e:
        n.run(1, learn=True, reward="maybe")
    assert e.value.field == "reward"
    with pytest.raises(ParameterError, match="learn=True") as e:
        n.run(1, reward="positive")  # was run without learning, the reward dropped
    assert e.value.field == "reward"
    with pytest.raises(ParameterError) as e:
        n.run(10**9)
    assert e.value.field == "cycles"
    with pytest.raises(ParameterError) as e:
        n.set_input("X", [float("nan"), 0.0])
    assert e.value.field == "values[0]"
    assert np.allclose(n.activity("Y"), [[np.tanh(1.0), 0.0]]), "unchanged"
    with pytest.raises(ParameterError) as e:
        RateNetwork("[[areas]]\nname = 'X'\nrows = 1000\ncols = 1000\n")
    assert e.value.field == "network.areas[0].cols"


def test_a_network_file_that_is_not_there_is_a_parameter_error_naming_network():
    # An empty string was an AnimatIOError with the field "" before.
    for network in ("", "/nonexistent/network.toml"):
        with pytest.raises(animat.ParameterError) as e:
            animat.HippocampusBrain(network=network)
        assert e.value.field == "network" and "No such file" in str(e.value)


def test_a_platform_in_the_intersection_is_an_arena_error():
    # Was `KeyError: None`: the platform's arm was looked up by position, and none is
    # within 0.5 m of the arms' centroid. The robot feels the platform only at an arm's
    # end, so one in the intersection could never be found.
    d = animat.Arena.preset("plus-maze-front").to_dict()
    for at in ([3.0, 3.0], [2.4, 3.1]):
        d["zones"][0]["at"] = at
        with pytest.raises(ArenaError) as e:
            plusmaze(arena=animat.Arena.from_dict(d), trials=3, switch_every=0, probe=False)
        assert e.value.field == "arena.zones[0]" and "intersection" in str(e.value)


def test_a_maze_with_arms_shorter_than_half_a_metre_runs():
    # Was `KeyError: None`: the platform and the arms' ends all lie within 0.5 m of the
    # centre. The platform's arm is its nearest by direction (as `Maze.of` takes it).
    arena = plus_maze(arm_length=0.4)
    assert Maze.of(arena).platform_arm == "west"
    s = plusmaze(arena=arena, trials=3, switch_every=0, seed=0, probe=False)
    assert s["plusmaze.goals"] == ["west"] * 3
    assert all(c in ("east", "north", "west", "south") for c in s["plusmaze.choices"])


def test_no_recovery_is_scored_when_the_goal_never_moves():
    # Six trials and switch_every 4: each position is kept four trials at least, so the
    # goal stays west; trials 5 and 6 were scored as after a switch that never happened.
    s = plusmaze(trials=6, switch_every=4, seed=0, probe=False)
    assert s["plusmaze.goals"] == ["west"] * 6
    assert s["plusmaze.trials_to_recover"] is None
    same = plusmaze(trials=6, switch_every=0, seed=0, probe=False)
    for key in ("trials_to_first_find", "accuracy_after_find", "found", "choices"):
        assert s[f"plusmaze.{key}"] == same[f"plusmaze.{key}"], key


@pytest.mark.parametrize(
    "fans, words",
    [
        ([], "no range fan named"),
        ([{"name": "ir", "angles": [0.0, 45.0, -45.0], "max_range": 0.5}], "no ray at"),
    ],
)
def test_a_robot_without_the_ir_rays_names_robot_range(tmp_path, fans, words):
    # The arena's fans were blamed on the brain's `drive` parameters.
    d = animat.Arena.preset("plus-maze-front").to_dict()
    d["robot"]["range"] = fans
    path = tmp_path / "maze.toml"
    path.write_text(animat.Arena.from_dict(d).to_toml())
    with pytest.raises(animat.ParameterError, match=words) as e:
        animat.run("plus-maze", arena=str(path), protocol={"trials": 1}, progress=False)
    assert e.value.field == "robot.range"


def test_a_platform_reaching_into_the_intersection_is_an_arena_error():
    # Was scored "found" whichever arm the robot took: a 0.8 m platform on a 0.5 m arm
    # covered the intersection. The builder now keeps it in its arm; a hand-made one that
    # reaches the centre is refused.
    arena = plus_maze(arm_length=0.5, arm_width=0.5)
    Maze.of(arena)  # fits now
    d = arena.to_dict()
    k = next(i for i, z in enumerate(d["zones"]) if z["kind"] == "platform")
    d["zones"][k]["size"] = [0.8, 0.8]
    with pytest.raises(ArenaError) as e:
        Maze.of(animat.Arena.from_dict(d))
    assert e.value.field == f"arena.zones[{k}]" and "any arm" in str(e.value)
    # Arms a metre long and wide keep the 0.8 m platform 0.5 m from the end wall.
    platform = [z for z in plus_maze(arm_length=1.0).to_dict()["zones"] if z["kind"] == "platform"]
    assert platform[0]["size"] == [0.8, 0.8] and platform[0]["at"][0] == pytest.approx(0.5)


def test_network_text_that_is_not_valid_toml_says_so():
    # "[[[" and "[[areas]]" were read as file names ("No such file"), and a syntax error
    # named `network.(toml)` or `network..`.
    for text, field in (("[[[", "network"), ("[[areas]]", "network.areas[0]"), ("a\nb", "network")):
        with pytest.raises(ParameterError) as e:
            RateNetwork(text)
        assert e.value.field == field, (text, e.value)
        assert "No such file" not in str(e.value)


def test_a_platform_zone_the_protocol_sets_is_refused():
    # It ran with the arena's platform instead, while config.toml recorded 99.
    platform = Maze.of(animat.Arena.preset("plus-maze-front")).platform
    with pytest.raises(ParameterError, match="sets it from the arena's platform zone") as e:
        animat.run("plus-maze", protocol={"trials": 1}, brain={"platform_zone": 99})
    assert e.value.field == "brain.platform_zone"
    s = animat.run("plus-maze", protocol={"trials": 1}, brain={"platform_zone": platform})
    assert s["plusmaze.trials"] == 1


def test_two_arm_zones_the_same_way_from_the_centre_are_an_arena_error():
    # Were both given heading 0 and scheduled as goals: a choice cannot tell them apart.
    d = animat.Arena.preset("plus-maze-front").to_dict()
    east = next(z for z in d["zones"] if z["kind"] == "arm" and "east" in z.get("name", ""))
    d["zones"].append({**east, "name": "arm-x", "at": [east["at"][0] - 0.3, east["at"][1]]})
    with pytest.raises(ArenaError) as e:
        Maze.of(animat.Arena.from_dict(d))
    assert e.value.field == "arena.zones" and "apart" in str(e.value)
