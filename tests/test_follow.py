"""Paper 002: `FollowPersonBrain`, the person and obstacle methods of `World`, the ceiling
camera in `Senses`, and a small `animat run follow-person`."""

import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

import animat


def follow_person(*, seed=0, out=None, arena="follow-person", **protocol):
    """The experiment with these protocol fields (an `Arena` is given by a TOML file)."""
    with tempfile.TemporaryDirectory() as tmp:
        if isinstance(arena, animat.Arena):
            path = Path(tmp) / f"{arena.name}.toml"
            path.write_text(arena.to_toml())
            arena = str(path)
        return animat.run("follow-person", seed=seed, arena=arena, protocol=protocol, out=out)


def _timing_free(summary):
    return {k: v for k, v in summary.items() if not k.startswith("timing.")}


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("follow") / "run"
    summary = follow_person(mapping_s=300.0, trials=6, timeout_s=90.0, seed=1, out=out)
    return out, summary


def test_small_run_reaches_the_person_and_writes_the_folder(small_run):
    out, s = small_run
    assert s["approach.success_rate"] > 0.5, s
    assert s["gng.nodes"] >= 20
    assert s["gng.edges"] >= s["gng.nodes"] - 1
    assert 0 < s["gng.quantization_error"] < 40
    for key in ("approach_obstacle.success_rate", "dnf.heading_error_median"):
        assert key in s
    for name in (
        "summary.json",
        "config.toml",
        "trials.json",
        "brain.json",
        "recording.rrd",
        "figures/gng_growth.png",
        "figures/navigation.png",
        "figures/obstacle.png",
        "figures/paths.png",
    ):
        assert (out / name).is_file(), name
    assert json.loads((out / "summary.json").read_text())["gng.nodes"] == s["gng.nodes"]
    brain = animat.FollowPersonBrain.load(out / "brain.json")
    assert brain.node_count == s["gng.nodes"]
    assert brain.mode == "approach"


def test_same_seed_same_summary():
    a = follow_person(mapping_s=60.0, trials=2, timeout_s=20.0, seed=3, obstacle=False)
    b = follow_person(mapping_s=60.0, trials=2, timeout_s=20.0, seed=3, obstacle=False)
    assert _timing_free(a) == _timing_free(b)


def _small_home():
    """A 4 x 3 m room that is no preset: a table, a person, a ceiling camera, sonars."""
    return (
        animat.ArenaBuilder("small-home", size=(4.0, 3.0))
        .pillar((1.2, 1.0), radius=0.3, color="#8b5a2b", name="table")
        .card((2.0, 3.0), color="#2a6f97", width=0.8, name="picture")
        .robot(
            start=(3.2, 1.5, 180.0),
            range=[
                {"name": "sonar", "angles": [20.0, -20.0], "max_range": 0.8},
                {"name": "ir", "angles": [0.0, 90.0, 180.0, -90.0], "max_range": 0.5},
            ],
        )
        .to_dict()
    )


def _with(d, **tables):
    return animat.Arena.from_dict({**d, **tables})


CAMERA = {"height": 3.0, "image_size": [640, 480], "focal": 200.0}


def test_a_room_that_is_no_preset_is_learned_and_approached():
    arena = _with(_small_home(), person={"start": [1.0, 2.2]}, ceiling_camera=CAMERA)
    s = follow_person(arena=arena, mapping_s=200.0, trials=4, timeout_s=60.0, seed=0)
    assert s["arena"] == "small-home"
    assert s["gng.nodes"] >= 10
    assert s["approach.trials"] == 4
    assert s["approach.success_rate"] >= 0.5, s
    assert "approach_obstacle.success_rate" in s


def test_an_arena_without_person_or_camera_names_what_is_missing():
    d = _small_home()
    for arena, field in (
        (_with(d, ceiling_camera=CAMERA), "arena.person"),
        (_with(d, person={"start": [1.0, 2.2]}), "arena.ceiling_camera"),
        ("open-field", "arena.person"),
    ):
        with pytest.raises(animat.ArenaError) as e:
            follow_person(arena=arena, mapping_s=5.0, trials=1)
        assert e.value.field == field, (field, e.value)
    no_sonar = dict(d, robot={**d["robot"], "range": d["robot"]["range"][1:]})
    with pytest.raises(animat.ArenaError) as e:
        follow_person(
            arena=_with(no_sonar, person={"start": [1.0, 2.2]}, ceiling_camera=CAMERA),
            mapping_s=5.0,
            trials=1,
        )
    assert e.value.field == "arena.robot.range" and "sonar" in str(e.value)


def test_options_follow_person_lacks_are_refused():
    with pytest.raises(animat.ParameterError) as e:
        follow_person(hours=3)
    assert e.value.field == "protocol.hours"
    with pytest.raises(animat.ParameterError) as e:
        animat.run("follow-person", protocol={"trials": 1}, brain={"image_size": [320, 240]})
    assert e.value.field == "brain.image_size"


def _mapped_brain(steps=1200):
    world = animat.World(animat.Arena.preset("follow-person"), seed=2)
    brain = animat.FollowPersonBrain(world.ceiling_image_size, seed=2)
    world.set_person_walking()
    animat.simulate(world, brain, steps, progress=False)
    return world, brain


def test_mapping_grows_the_map_while_the_robot_stands():
    world, brain = _mapped_brain()
    assert brain.mode == "mapping"
    assert brain.node_count > 2
    nodes = brain.nodes()
    assert nodes.shape[1] == 2
    edges = brain.edges()
    assert edges.shape == (brain.edge_count, 3)
    assert np.all((edges[:, 2] >= 0) & (edges[:, 2] <= 1))
    assert len(brain.field_activity()) == 36
    person, robot = brain.particles()
    assert person.shape[1] == 2 and robot.shape[1] == 2
    assert world.pose[:2] == pytest.approx(
        animat.Arena.preset("follow-person").to_dict()["robot"]["start"][:2], abs=1e-3
    )


def test_the_gng_neurons_have_rate_maps_through_the_ceiling_camera():
    from animat.cells import brain_rate_map

    world, brain = _mapped_brain()
    maps = brain_rate_map(world, brain, 0.25)
    nodes = brain.nodes()
    assert maps.shape[0] >= len(nodes) > 2
    free = np.isfinite(maps[0])
    assert free.any()
    # Each neuron fires somewhere in the arena, most where the camera sees the robot on
    # it, and not everywhere: fields, not constants.
    peaks = np.nanmax(maps, axis=(1, 2))
    alive = peaks > 0
    assert alive.sum() >= len(nodes) // 2
    for k in np.flatnonzero(alive)[:5]:
        assert np.nanmin(maps[k]) < 0.1 * peaks[k]


def test_save_load_identical_and_continues_identically(tmp_path):
    world, brain = _mapped_brain(600)
    brain.set_mode("approach")
    brain.save(tmp_path / "b.json")
    again = animat.FollowPersonBrain.load(tmp_path / "b.json")
    assert again == brain
    assert again.to_json() == brain.to_json()
    w2 = animat.World(animat.Arena.preset("follow-person"), seed=2)
    w2.set_person_walking()
    animat.simulate(w2, animat.Commands([(0.0, 0.0)] * 600), 600, progress=False)
    t1 = animat.simulate(world, brain, 100, progress=False)
    t2 = animat.simulate(w2, again, 100, progress=False)
    assert np.array_equal(t1.pose, t2.pose)
    assert brain.to_json() == again.to_json()


def test_bad_inputs_name_their_fields():
    world = animat.World(animat.Arena.preset("follow-person"), seed=0)
    size = world.ceiling_image_size
    for kwargs, field in (
        ({"forward": -1.0}, "forward"),
        ({"kernels": {"gng": {"lambda": 0}}}, "kernels.gng.lambda"),
        ({"kernels": {"particles": {"particles": -3}}}, "kernels.particles.particles"),
        (
            {"kernels": {"camera": {"pixels_per_metre": float("nan")}}},
            "kernels.camera.pixels_per_metre",
        ),
        ({"arrive": -2.0}, "arrive"),
        ({"reflex_exit": 0.1}, "reflex_exit"),
        ({"reflex_exit": float("nan")}, "reflex_exit"),
        ({"block_cone": 4.0}, "block_cone"),
        ({"kernels": {"reward": {"c_floor": 1.5}}}, "kernels.reward.c_floor"),
        ({"kernels": {"reward": {"c_floor": float("nan")}}}, "kernels.reward.c_floor"),
    ):
        with pytest.raises(animat.ParameterError) as e:
            animat.FollowPersonBrain(size, **kwargs)
        assert e.value.field == field, kwargs
    with pytest.raises(animat.ParameterError) as e:
        animat.FollowPersonBrain((0.0, 480.0))
    assert e.value.field == "image_size[0]"
    brain = animat.FollowPersonBrain(size)
    with pytest.raises(animat.ParameterError) as e:
        brain.set_mode("fly")
    assert e.value.field == "mode"
    with pytest.raises(animat.ParameterError) as e:
        world.add_obstacle((1.0, 1.0), (2.0, 1.0), blocks="cat")
    assert e.value.field == "blocks"
    with pytest.raises(animat.ParameterError) as e:
        world.add_obstacle((1.0, float("inf")), (2.0, 1.0))
    assert e.value.field == "start[1]"
    with pytest.raises(animat.ParameterError) as e:
        world.add_obstacle((1.0, 1.0), (2.0, 1.0), thickness=0.0)
    assert e.value.field == "thickness"
    with pytest.raises(animat.ParameterError) as e:
        world.set_person_stand(float("nan"), 1.0)
    assert e.value.field == "x"
    with pytest.raises(animat.ParameterError) as e:
        world.set_person_target(100.0, 1.0)
    assert e.value.field == "x, y"


def test_sizes_are_bounded_and_unknown_keys_named():
    size = (640, 480)
    with pytest.raises(animat.ParameterError) as e:
        animat.FollowPersonBrain(size, kernels={"particles": {"particles": 10**7}})
    assert e.value.field == "kernels.particles.particles"
    assert "10000" in str(e.value)
    for kernels, field in (
        ({"gng": {"max_nodes": 10**6}}, "kernels.gng.max_nodes"),
        ({"field": {"neurons": 10**4}, "sigma_pi": {"outputs": 10**4}}, "kernels.sigma_pi.outputs"),
        ({"gng": {"lamda": 3}}, "kernels.gng.lamda"),
    ):
        with pytest.raises(animat.ParameterError) as e:
            animat.FollowPersonBrain(size, kernels=kernels)
        assert e.value.field == field, kernels
    with pytest.raises(animat.ParameterError) as e:
        animat.FollowPersonBrain(size, motion_window=10**9)
    assert e.value.field == "motion_window"
    with pytest.raises(animat.ParameterError) as e:
        animat.FollowPersonBrain((10**6, 480))
    assert e.value.field == "image_size[0]"


def test_params_round_trip():
    brain = animat.FollowPersonBrain(
        (320, 240), seed=3, forward=0.2, kernels={"gng": {"max_nodes": 300}}
    )
    p = brain.params
    assert tuple(p["image_size"]) == (320.0, 240.0)
    assert p["kernels"]["gng"]["max_nodes"] == 300
    assert p["kernels"]["gng"]["lambda"] == 50, "the brain's default, not the GNG's"
    again = type(brain)(**p)
    assert again.params == p
    assert again.to_json() != brain.to_json(), "another seed"
    assert type(brain)(**p, seed=3) == brain


def _corrupt(text, edit):
    state = json.loads(text)
    edit(state)
    return json.dumps(state)


def test_a_corrupted_saved_brain_names_its_field_and_nothing_breaks(tmp_path):
    _, brain = _mapped_brain(600)
    brain.set_mode("approach")
    text = brain.to_json()
    assert json.loads(text)["gng"]["edges"], "a map to corrupt"

    def truncate(s):
        s["person"]["particles"]["weights"].pop()

    def out_of_range(s):
        s["gng"]["edges"][0]["b"] = 10**6

    def bad_param(s):
        s["params"]["kernels"]["gng"]["lambda"] = 0

    def huge(s):
        s["params"]["kernels"]["particles"]["particles"] = 10**7

    for edit, field in (
        (truncate, "person.particles.weights"),
        (out_of_range, "gng.edges[0].b"),
        (bad_param, "params.kernels.gng.lambda"),
        (huge, "params.kernels.particles.particles"),
    ):
        with pytest.raises(animat.ParameterError) as e:
            animat.FollowPersonBrain.from_json(_corrupt(text, edit))
        assert e.value.field == field
        path = tmp_path / "bad.json"
        path.write_text(_corrupt(text, edit))
        with pytest.raises(animat.ParameterError) as e:
            animat.FollowPersonBrain.load(path)
        assert e.value.field == field
    # A failed call leaves the brain usable.
    with pytest.raises(animat.ParameterError):
        brain.set_mode("fly")
    world = animat.World(animat.Arena.preset("follow-person"), seed=2)
    assert len(animat.simulate(world, brain, 20, progress=False)) == 20
    assert animat.FollowPersonBrain.from_json(brain.to_json()) == brain


def test_the_arena_must_have_the_ceiling_camera_and_the_sonars():
    brain = animat.FollowPersonBrain((640, 480))
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(animat.World(animat.Arena.preset("open-field")), brain, 5)
    assert e.value.field == "ceiling_camera"  # the arena lacks it, not the brain
    assert "ceiling_camera" in str(e.value)


def test_world_person_obstacle_and_ceiling_methods():
    world = animat.World(animat.Arena.preset("follow-person"), seed=4)
    assert world.ceiling_image_size == (640, 480)
    s = world.sense(camera=False, landmarks=False)
    assert s.ceiling_image_size == (640, 480)
    assert s.ceiling_person is None or len(s.ceiling_person) == 2
    assert set(s.range) == {"sonar", "ir"}
    u, v = world.ceiling_project(3.0, 2.5)
    assert 0 < u < 640 and 0 < v < 480
    world.set_person_stand(1.5, 1.0)
    world.step(0.0, 0.0)
    assert world.person_pose[:2] == pytest.approx((1.5, 1.0))
    assert not world.person_moving
    world.set_person_target(2.2, 1.6)
    for _ in range(5):
        world.step(0.0, 0.0)
    assert world.person_moving
    world.set_person_walking()
    k = world.add_obstacle((3.0, 4.0), (3.0, 4.4), thickness=0.2, height=0.4)
    assert any(e["id"] == k for e in world.entities())
    assert not world.is_free(3.0, 4.2)
    # Arenas without a person or a ceiling camera.
    plain = animat.World(animat.Arena.preset("open-field"))
    assert plain.person_pose is None and plain.ceiling_image_size is None
    assert plain.ceiling_project(1.0, 1.0) is None
    assert plain.sense(camera=False).ceiling_person is None


def test_a_brain_for_another_ceiling_image_is_refused_when_the_run_starts():
    # FollowPersonBrain((10, 10)) under the preset's 640 x 480 camera ran in silence before.
    w = animat.World(animat.Arena.preset("follow-person"), seed=0)
    with pytest.raises(animat.ParameterError, match="640 × 480") as e:
        animat.simulate(w, animat.FollowPersonBrain((10, 10)), 5)
    assert e.value.field == "image_size"


def _room(name, size, robot, person, outline=None):
    """A bare room with the robot's sonars, a person and a ceiling camera."""
    d = (
        animat.ArenaBuilder(name, size=size)
        .robot(start=robot, range=[{"name": "sonar", "angles": [20.0, -20.0], "max_range": 0.8}])
        .to_dict()
    )
    if outline is not None:
        d["arena"]["outline"] = outline
    return _with(d, person={"start": person}, ceiling_camera=CAMERA)


def test_the_box_lies_in_an_l_shaped_room():
    # The arena's centre (2, 1.5) lies in the cut-out: the box went there, outside the
    # room, and the obstacle phase had no obstacle. Now: the nearest place that fits.
    from animat.experiments.paper002.follow_person import FollowPersonProtocol, _box

    outline = [[0, 0], [4, 0], [4, 1], [1.5, 1], [1.5, 3], [0, 3]]
    arena = _room("l-room", (4.0, 3.0), (3.2, 0.5, 180.0), [0.7, 2.2], outline)
    box = _box(animat.World(arena), FollowPersonProtocol())
    for x, y in (box["start"], box["end"]):
        assert 0 < x < 1.5 and 0 < y < 3, box
    assert box["end"][1] - box["start"][1] == pytest.approx(1.6)
    s = follow_person(arena=arena, mapping_s=30.0, trials=1, timeout_s=10.0)
    assert "approach_obstacle.success_rate" in s
    # The preset's box is where it was.
    box = _box(animat.World(animat.Arena.preset("follow-person")), FollowPersonProtocol())
    assert (box["start"], box["end"]) == ((3.0, 1.7), (3.0, 3.3))


def test_a_box_that_does_not_fit_names_its_option():
    # Were "start: (...) is outside the arena" (add_obstacle's argument), or blamed
    # obstacle_centre for a box too long; now before the mapping.
    corridor = _room("corridor", (10.0, 1.5), (1.0, 0.75, 0.0), [8.0, 0.75])
    cases = [
        (dict(arena=corridor), animat.ArenaError, "protocol.obstacle_length"),
        (
            dict(arena=corridor, obstacle_length=1.6),
            animat.ParameterError,
            "protocol.obstacle_length",
        ),
        (dict(obstacle_length=30.0), animat.ParameterError, "protocol.obstacle_length"),
        (dict(obstacle_centre=[0.3, 0.3]), animat.ParameterError, "protocol.obstacle_centre"),
        (
            dict(obstacle_centre=[3.0, 4.5]),
            animat.ParameterError,
            "protocol.obstacle_length",
        ),
    ]
    for kwargs, kind, field in cases:
        with pytest.raises(kind) as e:
            follow_person(mapping_s=600.0, trials=1, **kwargs)
        assert e.value.field == field, (kwargs, e.value)
    assert "at most 0.70 m fits" in str(e.value) and "(3, 4.5)" in str(e.value)


def test_a_reach_the_robot_cannot_come_within_is_refused():
    # The robot's centre comes no nearer the person's than 0.25 + 0.15 m: reach_m 0.3
    # timed every trial out in silence.
    for reach in (0.3, 0.4):
        with pytest.raises(animat.ParameterError) as e:
            follow_person(mapping_s=600.0, trials=1, reach_m=reach)
        assert e.value.field == "protocol.reach_m" and "0.4 m" in str(e.value), e.value
    s = follow_person(mapping_s=20.0, trials=1, timeout_s=5.0, reach_m=0.45, obstacle=False)
    assert s["approach.trials"] == 1


def test_the_person_s_mode_in_the_arena_is_documented_as_replaced(capsys):
    # The experiment makes the person walk while mapping and stand in the trials, so an
    # arena's `mode = "scripted"` and its points were dropped without a word.
    from animat.cli import main
    from animat.experiments.registry import EXPERIMENTS

    assert "scripted person's points are not followed" in EXPERIMENTS["follow-person"].needs
    with pytest.raises(SystemExit):
        main(["run", "follow-person", "--help"])
    assert "whatever its mode in the arena" in " ".join(capsys.readouterr().out.split())
    arena = _room("scripted", (4.0, 3.0), (3.2, 1.5, 180.0), [1.0, 1.0])
    d = arena.to_dict()
    d["person"].update(mode="scripted", points=[[1.0, 1.0], [1.5, 1.0]])
    arena = animat.Arena.from_dict(d)
    s = follow_person(arena=arena, mapping_s=20.0, trials=1, timeout_s=5.0, obstacle=False)
    assert s["approach.trials"] == 1


def test_a_mapping_too_short_to_clear_the_box_names_mapping_s():
    # It blamed protocol.obstacle_centre, which was fine: the walk was too short.
    with pytest.raises(animat.ArenaError, match="a longer mapping") as e:
        animat.run("follow-person", protocol={"mapping_s": 3}, progress=False)
    assert e.value.field == "protocol.mapping_s"


def test_a_mapping_too_short_for_the_trials_names_mapping_s():
    # A 1 s walk spans a few centimetres: the pair's separation was blamed before.
    with pytest.raises(animat.ArenaError) as e:
        follow_person(mapping_s=1.0, trials=1, obstacle=False)
    assert e.value.field == "protocol.mapping_s", e.value
    assert "spans" in str(e.value)
