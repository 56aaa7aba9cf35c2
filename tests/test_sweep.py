"""Sweeps: a grid × seeds on the local pool and on Ray, one whole run folder per run, a
results table and an aggregate, resumable, failures recorded."""

import os
import shutil
from pathlib import Path

import pyarrow.parquet as pq
import pytest

import animat
from animat.sweep import parse_grid, parse_seeds, plan
from animat.sweep_plan import check_reachable

HERE = Path(__file__).parent
GRID = ["protocol.steps=150,250", "brain.after=60,100000"]
SETS = ["brain.class=sweep_helpers:Crash"]


def check_table(out: Path, table) -> None:
    assert table.num_rows == 8
    rows = table.to_pylist()
    crashed = [r for r in rows if r["brain.after"] == 60]
    fine = [r for r in rows if r["brain.after"] == 100000]
    assert all(r["status"] == "failed" and "crashed after 60" in r["error"] for r in crashed)
    assert all(r["status"] == "ok" and r["error"] is None for r in fine)
    assert sorted({(r["protocol.steps"], r["seed"]) for r in fine}) == [
        (150, 0),
        (150, 1),
        (250, 0),
        (250, 1),
    ]
    assert all(r["summary.steps"] == r["protocol.steps"] for r in fine)
    for r in fine:
        assert (out / "runs" / r["run"] / "summary.json").is_file()
    for r in crashed:
        assert not (out / "runs" / r["run"]).exists(), "a failed run leaves no folder"
    agg = pq.read_table(out / "aggregate.parquet").to_pylist()
    assert len(agg) == 4
    for a in agg:
        assert a["runs"] == 2
        if a["brain.after"] == 100000:
            assert a["failed"] == 0
            assert a["explore.distance_m.ci95_low"] <= a["explore.distance_m.mean"]
            assert a["explore.distance_m.mean"] <= a["explore.distance_m.ci95_high"]
        else:
            assert a["failed"] == 2
    assert (out / "results.csv").is_file()
    assert (out / "figures" / "protocol.steps.png").is_file()


def test_a_sweep_on_the_local_pool_records_failures_and_resumes(tmp_path):
    out = tmp_path / "sw"
    table = animat.sweep(
        "explore", grid=GRID, seeds="0:2", sets=SETS, workers=2, out=out, progress=False
    )
    check_table(out, table)
    # A sweep killed before it finished: one run folder is missing. Only that one runs.
    victim = next(p for p in (out / "runs").iterdir())
    shutil.rmtree(victim)
    kept = {p.name: (p / "summary.json").stat().st_mtime_ns for p in (out / "runs").iterdir()}
    again = animat.sweep(
        "explore", grid=GRID, seeds="0:2", sets=SETS, workers=1, out=out, progress=False
    )
    check_table(out, again)
    rerun = [r for r in again.to_pylist() if r["wall_s"] is not None and r["status"] == "ok"]
    assert [r["run"] for r in rerun] == [victim.name]
    for name, mtime in kept.items():
        assert (out / "runs" / name / "summary.json").stat().st_mtime_ns == mtime
    with pytest.raises(animat.ParameterError, match="different sweep"):
        animat.sweep("explore", grid=["protocol.steps=1"], out=out, progress=False)


def test_a_sweep_on_ray(tmp_path):
    ray = pytest.importorskip("ray")
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [str(HERE), *filter(None, [os.environ.get("PYTHONPATH")])]
    )
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        out = tmp_path / "ray"
        table = animat.sweep(
            "explore", grid=GRID, seeds="0:2", sets=SETS, backend="ray", out=out, progress=False
        )
        check_table(out, table)
    finally:
        ray.shutdown()


def test_grids_and_seeds_parse():
    assert parse_seeds("0:3") == [0, 1, 2] and parse_seeds("4,7") == [4, 7]
    assert parse_grid(["a.b=0.8,0.9", "c=[1,2],[3,4]", "d=x,y"]) == {
        "a.b": [0.8, 0.9],
        "c": [[1, 2], [3, 4]],
        "d": ["x", "y"],
    }
    for bad in ["", "3:1", "a", "0:100000000000", "0:18446744073709551616", "18446744073709551616"]:
        with pytest.raises(animat.ParameterError, match="seeds"):
            parse_seeds(bad)  # the huge range refused before it is built (MemoryError before)
    with pytest.raises(animat.ParameterError, match="grid: 2,000,000 runs"):
        plan({"a": list(range(1000)), "b": list(range(1000))}, [0, 1])
    with pytest.raises(animat.ParameterError, match="grid"):
        parse_grid(["nothing"])
    with pytest.raises(animat.ParameterError, match="backend"):
        animat.sweep("explore", backend="slurm", out="/tmp/x")


def test_an_unreachable_ray_address_is_refused_at_once(tmp_path):
    # ray.init retried 127.0.0.1:1 for more than two minutes.
    pytest.importorskip("ray")
    import socket

    with socket.socket() as s:  # a port nobody listens on: bound, never listening
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        for address in (f"127.0.0.1:{port}", f"ray://127.0.0.1:{port}"):
            with pytest.raises(animat.ParameterError, match="no Ray cluster answers") as e:
                animat.sweep(
                    "explore",
                    seeds="0",
                    sets=SETS,
                    backend=f"ray={address}",
                    out=tmp_path / "r",
                    progress=False,
                )
            assert e.value.field == "backend"
    for bad in ("nowhere", "host:port", "host:70000"):
        with pytest.raises(animat.ParameterError, match="HOST:PORT"):
            check_reachable(bad)
    check_reachable(None)
    check_reachable("auto")


def test_grids_and_seeds_that_would_run_a_different_sweep_are_refused(tmp_path):
    np = pytest.importorskip("numpy")
    cases = [
        (["brain.vigilance=0.2,0.3", "brain.vigilance=0.5"], "grid.brain.vigilance"),  # dropped
        (["seed=5"], "grid.seed"),  # replaced every run's seed, labelled 0 and 1
        ({"brain.vigilance": 0.2}, "grid.brain.vigilance"),  # a raw TypeError
        ({"brain.vigilance": "0.2"}, "grid.brain.vigilance"),  # split into characters
        (None, "grid"),
    ]
    for grid, field in cases:
        with pytest.raises(animat.ParameterError) as e:
            parse_grid(grid)
        assert e.value.field == field, grid
    assert parse_grid({"a": [np.float32(0.5), np.int64(3)]}) == {"a": [0.5, 3]}
    with pytest.raises(animat.ParameterError, match="at most 100,000 seeds"):
        parse_seeds(range(10**8))  # built into a list before (out of memory)
    with pytest.raises(animat.ParameterError, match="its seeds") as e:
        animat.sweep("explore", seeds="0,1", sets=["seed=5"], out=tmp_path / "s", progress=False)
    assert e.value.field == "sets"
    (tmp_path / "file").write_text("")
    with pytest.raises(animat.ParameterError, match="is a file") as e:
        animat.sweep("explore", seeds="0", out=tmp_path / "file", progress=False)
    assert e.value.field == "out"


def test_seeds_past_two_to_the_63_are_tabled_and_a_corrupt_run_is_run_again(tmp_path):
    # The table's int64 seed column overflowed ("Python int too large to convert to C
    # long") at every resume; a corrupt summary.json or sweep.json raised JSONDecodeError.
    big = 2**64 - 1
    out = tmp_path / "big"
    kw = dict(grid=["protocol.steps=20"], seeds=[big], out=out, progress=False)
    table = animat.sweep("explore", **kw)
    assert table.to_pylist()[0]["seed"] == big and table.to_pylist()[0]["status"] == "ok"
    (run,) = (out / "runs").iterdir()
    (run / "summary.json").write_text("{not json")
    again = animat.sweep("explore", **kw).to_pylist()[0]
    assert again["status"] == "ok" and again["wall_s"] is not None, "run again"
    (out / "sweep.json").write_text("{not json")
    with pytest.raises(animat.ParameterError, match="not a sweep's definition") as e:
        animat.sweep("explore", **kw)
    assert e.value.field == "out"


def test_the_same_sets_in_another_order_are_the_same_sweep(tmp_path):
    out = tmp_path / "sw"
    sets = ["protocol.steps=40", "brain.speed=0.1"]
    first = animat.sweep("explore", seeds="0:1", sets=sets, out=out, progress=False)
    again = animat.sweep("explore", seeds="0:1", sets=sets[::-1], out=out, progress=False)
    assert again.column("wall_s").to_pylist() == [None], "resumed, not run again"
    assert again.column("summary.explore.distance_m").to_pylist() == (
        first.column("summary.explore.distance_m").to_pylist()
    )
    # A set that configures the runs otherwise is another sweep.
    with pytest.raises(animat.ParameterError, match="different sweep"):
        animat.sweep(
            "explore",
            seeds="0:1",
            sets=["protocol.steps=40", "brain.speed=0.2"],
            out=out,
            progress=False,
        )
    # So is the same key given twice, the last one differing (the last one wins).
    with pytest.raises(animat.ParameterError, match="different sweep"):
        animat.sweep(
            "explore", seeds="0:1", sets=[*sets, "brain.speed=0.3"], out=out, progress=False
        )


def test_workers_may_be_a_numpy_integer_but_not_a_bool(tmp_path):
    # workers=np.int64(1) was "must be a positive count, got np.int64(1)"; True ran as 1.
    np = pytest.importorskip("numpy")
    table = animat.sweep(
        "explore",
        seeds="0",
        sets=["protocol.steps=20"],
        workers=np.int64(1),
        out=tmp_path / "sw",
        progress=False,
    )
    assert table.column("status").to_pylist() == ["ok"]
    for bad in (True, np.int64(0), 1.0):
        with pytest.raises(animat.ParameterError, match="positive count") as e:
            animat.sweep("explore", seeds="0", workers=bad, out=tmp_path / "no", progress=False)
        assert e.value.field == "workers"
    assert not (tmp_path / "no").exists()
