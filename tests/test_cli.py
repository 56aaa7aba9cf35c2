"""The command line: arenas, show, run explore and its run folder."""

import json
import subprocess
import sys
import tomllib

import pytest

import animat
from animat.cli import main


def test_arenas_lists_the_presets(capsys):
    assert main(["arenas"]) == 0
    out = capsys.readouterr().out
    for name in animat.presets():
        assert name in out


def test_show_writes_a_png(tmp_path):
    out = tmp_path / "t.png"
    assert main(["show", "t-maze", "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_show_reports_a_bad_arena(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[arena]\nsize = [1.0, -2.0]\n")
    assert main(["show", str(bad)]) == 2
    assert "arena.size[1]" in capsys.readouterr().err


@pytest.mark.parametrize(
    "arena, words",
    [
        ("nope", "arena: no preset arena"),  # was "arena: name: no preset arena"
        ("generated:rooms:x", "arena: the seed in"),  # was "arena: arena: the seed"
        (".", "is a directory, not an arena TOML file"),  # was "no preset arena"
    ],
)
def test_a_bad_arena_is_named_once(arena, words, capsys):
    assert main(["run", "explore", "--arena", arena, "-q"]) == 2
    err = capsys.readouterr().err
    assert words in err and "arena: arena:" not in err and "arena: name:" not in err


def test_run_explore_writes_the_whole_run_folder(tmp_path):
    out = tmp_path / "run"
    assert (
        main(
            [
                "run",
                "explore",
                "--arena",
                "open-field",
                "--steps",
                "1200",
                "--seed",
                "3",
                "--out",
                str(out),
                "--quiet",
            ]
        )
        == 0
    )
    names = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert names == [
        ".animat-run.json",
        "arena.toml",
        "config.toml",
        "figures/panorama.png",
        "figures/trajectory.png",
        "recording.rrd",
        "summary.json",
    ]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["steps"] == 1200
    assert 1.0 < summary["explore.distance_m"] < 1200 * 0.05 * 0.5
    assert 0.0 < summary["explore.coverage"] < 1.0
    config = tomllib.loads((out / "config.toml").read_text())
    assert config["seed"] == 3 and config["arena"] == "open-field"
    assert not list(out.rglob("*.tmp*"))


def test_explore_is_deterministic():
    from animat.experiments import run

    a = run("explore", protocol={"steps": 800}, seed=4)
    b = run("explore", protocol={"steps": 800}, seed=4)
    c = run("explore", protocol={"steps": 800}, seed=5)
    keys = ["explore.distance_m", "explore.coverage", "explore.contact_fraction"]
    assert [a[k] for k in keys] == [b[k] for k in keys]
    assert a["explore.distance_m"] != c["explore.distance_m"]


def test_a_walk_scaled_with_the_reachable_area(tmp_path):
    """`seconds_per_m2` makes the walk last that long per m² of the space the robot can
    reach (120 s without steps): a room sealed off by walls adds nothing; steps and another
    rate together are refused by name; steps beside the default rate is the walk."""
    from animat.experiments import run

    box = "[arena]\nsize = [3.0, 2.0]\n[robot]\nstart = [0.5, 1.0, 0.0]\n"
    sealed = box + "[[walls]]\nfrom = [2.0, 0.0]\nto = [2.0, 2.0]\n"
    open_, closed = tmp_path / "open.toml", tmp_path / "sealed.toml"
    open_.write_text(box)
    closed.write_text(sealed)
    a = run("explore", arena=open_, protocol={"seconds_per_m2": 10.0}, seed=1)
    b = run("explore", arena=closed, protocol={"seconds_per_m2": 10.0}, seed=1)
    for s in (a, b):
        assert s["steps"] == round(10.0 * s["explore.free_area_m2"] / 0.05)
        assert 0.0 <= s["explore.longest_contact_s"] <= s["explore.sim_time_s"]
    # The robot's centre keeps its radius (0.15 m) from the walls: (3 - 0.3) x (2 - 0.3)
    # m² open, (1.95 - 0.3) x 1.7 m² on the start's side of the sealing wall, within a
    # 10 cm cell along the border.
    assert a["explore.free_area_m2"] == pytest.approx(2.7 * 1.7, abs=0.1 * 2 * (2.7 + 1.7))
    assert b["explore.free_area_m2"] == pytest.approx(1.65 * 1.7, abs=0.1 * 2 * (1.65 + 1.7))
    assert b["explore.free_area_m2"] < 0.7 * a["explore.free_area_m2"]
    default = run("explore", arena=closed, seed=1)
    assert default["steps"] == round(120.0 * b["explore.free_area_m2"] / 0.05)
    assert default["explore.coverage"] > b["explore.coverage"]
    with pytest.raises(animat.ParameterError, match="seconds_per_m2"):
        run("explore", arena=open_, protocol={"steps": 100, "seconds_per_m2": 1.0})
    given = run("explore", arena=open_, protocol={"steps": 100, "seconds_per_m2": 120.0})
    assert given["steps"] == 100
    # The run folder's config.toml repeats the walk, scaled or given.
    for protocol in ({"seconds_per_m2": 10.0}, {"steps": 100}):
        first = run("explore", arena=open_, protocol=protocol, seed=1, out=tmp_path / "first")
        again = run(config=tmp_path / "first" / "config.toml", out=tmp_path / "again")
        assert again["steps"] == first["steps"]
        assert again["explore.distance_m"] == first["explore.distance_m"]


@pytest.mark.parametrize(
    "args", [["--help"], ["run", "--help"], ["show", "--help"], ["arenas", "--help"]]
)
def test_help_everywhere(args):
    r = subprocess.run([sys.executable, "-m", "animat", *args], capture_output=True, text=True)
    assert r.returncode == 0 and "usage" in r.stdout


def test_bad_cli_values_fail_cleanly(tmp_path):
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "animat",
            "run",
            "explore",
            "--steps",
            "0",
            "--out",
            str(tmp_path / "x"),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and "steps" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize(
    "argv, field",
    [
        (["run", "explore", "--set", "=3"], "set"),  # the field was ''
        (["run", "explore", "--seed", "3", "--set", "seed=7"], "seed"),  # 7 won in silence
        (["run", "explore", "--out", ""], "out"),  # the default folder in silence
        (["show", ""], "arena"),  # "is a directory"
        (["show", "open-field", "--out", ""], "out"),
    ],
)
def test_empty_and_doubled_options_are_named(argv, field, capsys):
    assert main(argv) != 0
    assert f"animat: error: {field}: " in capsys.readouterr().err
