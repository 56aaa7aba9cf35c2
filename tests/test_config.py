"""One configuration model: TOML round trips, --set paths, errors naming their path, the
CLI built from it, and a run repeated bit for bit from its own config.toml."""

import json
import subprocess
import sys
import tomllib

import pytest

import animat
from animat.cli import main
from animat.config import dumps, parse_value, set_path, toml_value
from animat.experiments import EXPERIMENTS, configure, run


@pytest.mark.parametrize("name", sorted(EXPERIMENTS))
def test_every_experiment_round_trips_through_toml(name, tmp_path):
    cfg = configure(name)
    text = dumps(cfg)
    back = configure(config=tomllib.loads(text))
    assert back == cfg
    assert dumps(back) == text
    # Every default is filled in: the brain's whole parameter set and the protocol's.
    d = tomllib.loads(text)
    assert d["brain"]["class"] == EXPERIMENTS[name].brain
    assert set(d["protocol"]) == {
        k for k, f in EXPERIMENTS[name].protocol.model_fields.items() if f.default is not None
    }


def test_keywords_files_and_sets_layer_in_that_order(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('experiment = "explore"\nseed = 3\n[protocol]\nsteps = 100\n')
    cfg = configure(config=f, seed=4, sets=["protocol.steps=50", "brain.avoid.distance=0.25"])
    assert (cfg.seed, cfg.protocol.steps, cfg.brain["avoid"]["distance"]) == (4, 50, 0.25)
    assert cfg.brain["speed"] == animat.RandomWalk().params["speed"], "defaults filled in"


@pytest.mark.parametrize(
    "sets, field",
    [
        (["protocol.stepz=1"], "protocol.stepz"),
        (["protocol.steps=-1"], "protocol.steps"),
        (["protocol.steps=many"], "protocol.steps"),
        (["seed=-2"], "seed"),
        (["dt=0"], "dt"),
        (["record.figures=gif"], "record.figures"),
        (["brain.avoid.distance=-1"], "brain.avoid.distance"),
        (["brain.avoid.nonsense=1"], "brain.avoid.nonsense"),
        (["brain.speed=fast"], "brain.speed"),
        (["brain.class=NoSuchBrain"], "brain.class"),
        (["brain.class=no.such.module:Brain"], "brain.class"),
        (["arena=no-such-preset"], "arena"),
        (["nonsense=1"], "nonsense"),
        (["protocol"], "protocol"),
    ],
)
def test_bad_settings_name_their_path(sets, field):
    with pytest.raises(animat.ParameterError) as e:
        configure("explore", sets=sets)
    assert e.value.field == field, str(e.value)
    assert str(e.value).startswith(f"{field}: ")


def test_values_parse_as_toml_or_text():
    assert parse_value("0.9") == 0.9 and parse_value("true") is True
    assert parse_value("[1, 2]") == [1, 2] and parse_value("two-rooms") == "two-rooms"
    d = {}
    set_path(d, "a.b.c", 1)
    assert d == {"a": {"b": {"c": 1}}}
    with pytest.raises(animat.ParameterError):
        set_path({"a": 1}, "a.b", 2)


def test_a_run_repeats_bit_for_bit_from_its_config(tmp_path):
    first = tmp_path / "first"
    assert (
        main(["run", "explore", "--steps", "400", "--seed", "5", "--out", str(first), "--quiet"])
        == 0
    )
    again = tmp_path / "again"
    assert (
        main(["run", "--config", str(first / "config.toml"), "--out", str(again), "--quiet"]) == 0
    )
    a, b = (json.loads((p / "summary.json").read_text()) for p in (first, again))
    strip = lambda s: {k: v for k, v in s.items() if not k.startswith("timing.")}  # noqa: E731
    assert strip(a) == strip(b) and a["steps"] == 400
    assert (first / "config.toml").read_text() == (again / "config.toml").read_text()
    assert (first / "arena.toml").read_text() == (again / "arena.toml").read_text()


def test_print_config_shows_every_default(capsys):
    assert main(["run", "explore", "--print-config", "--set", "brain.speed=0.1"]) == 0
    d = tomllib.loads(capsys.readouterr().out)
    assert d["experiment"] == "explore" and d["brain"]["speed"] == 0.1
    assert d["protocol"]["seconds_per_m2"] == 120.0 and d["record"]["dpi"] == 200
    assert "steps" not in d["protocol"]  # none: the walk scaled with the area


def cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "animat", *args], capture_output=True, text=True, timeout=120
    )


def test_an_option_the_experiment_lacks_is_an_error():
    r = cli("run", "explore", "--trials", "3")
    assert r.returncode == 2 and "--trials" in r.stderr and "Traceback" not in r.stderr
    r = cli("run", "explore", "--set", "protocol.trials=3", "--print-config")
    assert r.returncode == 2 and "protocol.trials" in r.stderr


def test_each_experiment_has_its_own_help():
    for name, exp in EXPERIMENTS.items():
        r = cli("run", name, "--help")
        assert r.returncode == 0, r.stderr
        for field in exp.protocol.model_fields:
            assert "--" + field.replace("_", "-") in r.stdout
        assert "brain." in r.stdout and "needs from the arena" in r.stdout


def test_version():
    r = cli("--version")
    assert r.returncode == 0 and animat.__version__ in r.stdout


def test_the_default_folder_name_holds_the_changed_options(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "explore", "--steps", "200", "--seed", "2", "--quiet"]) == 0
    assert (tmp_path / "runs" / "explore-open-field-seed2-steps=200" / "summary.json").is_file()


def test_python_keywords_are_the_same_model():
    s = run("explore", protocol={"steps": 300}, seed=1)
    assert s["steps"] == 300
    with pytest.raises(animat.ParameterError, match="protocol.steps"):
        run("explore", protocol={"steps": 0})


@pytest.mark.parametrize(
    "sets, field",
    [
        (["dt=nan"], "dt"),
        (["protocol.seconds_per_m2=nan"], "protocol.seconds_per_m2"),
        (["protocol.seconds_per_m2=inf"], "protocol.seconds_per_m2"),
    ],
)
def test_nan_and_infinity_are_not_finite_numbers(sets, field):
    # They read "must be less than or equal to 1, got nan" before.
    with pytest.raises(animat.ParameterError, match="must be a finite number") as e:
        configure("explore", sets=sets)
    assert e.value.field == field


def test_a_run_on_an_arena_file_repeats_from_its_folder_anywhere(tmp_path, monkeypatch):
    # config.toml named the arena as given, relative to where the run was started, so
    # `--config RUN/config.toml` failed from anywhere else (and followed later edits).
    src = tmp_path / "src"
    (src / "arenas").mkdir(parents=True)
    (src / "arenas" / "room.toml").write_text(animat.Arena.preset("open-field").to_toml())
    monkeypatch.chdir(src)
    first = tmp_path / "first"
    args = ["run", "explore", "--arena", "arenas/room.toml", "--steps", "300"]
    assert main([*args, "--seed", "2", "--out", str(first), "--quiet"]) == 0
    assert tomllib.loads((first / "config.toml").read_text())["arena"] == "arena.toml"
    (src / "arenas" / "room.toml").write_text("not an arena")  # the source changes
    monkeypatch.chdir(tmp_path)
    again = tmp_path / "again"
    assert (
        main(["run", "--config", str(first / "config.toml"), "--out", str(again), "--quiet"]) == 0
    )
    a, b = (json.loads((p / "summary.json").read_text()) for p in (first, again))
    strip = lambda s: {k: v for k, v in s.items() if not k.startswith("timing.")}  # noqa: E731
    assert strip(a) == strip(b)
    assert (first / "arena.toml").read_text() == (again / "arena.toml").read_text()


def test_config_files_that_cannot_be_read_name_config_or_arena(tmp_path):
    # A file that is not UTF-8 raised UnicodeDecodeError, a folder "Is a directory", a
    # moved run folder's missing arena.toml no field; a table value in a sweep's grid
    # was written as its first value only ("invalid type: floating point 0.1").
    latin = tmp_path / "latin.toml"
    latin.write_bytes(b'experiment = "explore"\n# caf\xe9\n')
    for bad, field in ((latin, "config"), (tmp_path, "config")):
        with pytest.raises(animat.ParameterError) as e:
            configure(config=bad)
        assert e.value.field == field
    moved = tmp_path / "moved.toml"
    moved.write_text('experiment = "explore"\narena = "arena.toml"\n')
    with pytest.raises(animat.ParameterError, match="arena.toml") as e:
        configure(config=moved)
    assert e.value.field == "arena"
    for value in ({"gamma0": 0.1}, {}, {"a b": 1, "c": {"d": [1, 2]}}):
        assert parse_value(toml_value(value)) == value


def test_a_bad_seed_names_seed():
    from animat.experiments.common import split_seed

    with pytest.raises(animat.ParameterError, match="non-negative") as e:
        split_seed(-1)
    assert e.value.field == "seed"


def test_a_protocols_own_check_names_its_field_once():
    # It was field "protocol", "protocol: value error, protocol.explore_max_s: ... got {...}".
    for name in ("survival", "danger"):
        with pytest.raises(animat.ParameterError) as e:
            configure(name, protocol={"explore_s": 100, "explore_max_s": 50})
        assert e.value.field == "protocol.explore_max_s"
        assert str(e.value) == (
            "protocol.explore_max_s: must be at least protocol.explore_s = 100.0, got 50.0"
        )


@pytest.mark.parametrize(
    "argv, field, match",
    [
        (["--goal", "nan,1"], "protocol.goal", r"item \[0\] must be a finite number"),
        (["--goal", "1,2,3"], "protocol.goal", "at most 2 items"),
        (["--set", "protocol.goal=[1]"], "protocol.goal", r"item \[1\] is required"),
        (["--set", "protocol.goal={a = 1}"], "protocol.goal", "must be a valid tuple"),
        (["--set", "protocol.goal-radius=1"], "protocol.goal-radius", "is not an option"),
    ],
)
def test_a_unions_member_type_is_not_part_of_a_field(argv, field, match):
    # The fields were protocol.goal.tuple[float, float][0] and the like.
    from animat.cli import parser

    args = parser().parse_args(["run", "homing", *argv, "--print-config"])
    with pytest.raises(animat.ParameterError, match=match) as e:
        args.func(args)
    assert e.value.field == field
    assert "tuple[" not in str(e.value)


def test_a_configuration_of_another_experiment_is_refused_by_run():
    # run("homing", config=configure("explore")) ran explore.
    cfg = configure("explore", sets=["protocol.steps=20"])
    for sets in ((), ["protocol.steps=30"]):
        with pytest.raises(animat.ParameterError, match="'explore', not 'homing'") as e:
            run("homing", config=cfg, sets=sets)
        assert e.value.field == "experiment"


def test_sets_and_config_of_the_wrong_kind_name_themselves():
    # A string for sets was read letter by letter (field 'b'); config=5 raised
    # "'int' object is not iterable".
    for sets, field in (("brain.speed=0.1", "sets"), (5, "sets"), (["seed=1", 2], "sets[1]")):
        with pytest.raises(animat.ParameterError, match="a list of 'key=value' strings") as e:
            configure("explore", sets=sets)
        assert e.value.field == field
    with pytest.raises(animat.ParameterError, match="a list of 'key=value'") as e:
        animat.sweep("explore", sets="protocol.steps=20", out="/nonexistent/sweep")
    assert e.value.field == "sets"
    for config in (5, ["seed=1"]):
        with pytest.raises(animat.ParameterError, match="a TOML file's path or a dict") as e:
            configure("explore", config=config)
        assert e.value.field == "config"
    cfg = configure("explore", sets=("protocol.steps=20",))
    assert cfg.protocol.steps == 20 and configure(config=cfg, seed=2).protocol.steps == 20
