"""Sweeps: one experiment over a grid of parameter values and a list of seeds, each run in
its own run folder, on a local process pool or a Ray cluster, gathered in one table.

    animat sweep homing --grid brain.vigilance=0.8,0.9,0.95 --seeds 0:8 --workers 2 \\
        --out sweeps/vigilance
    animat sweep homing ... --backend ray                 # a local Ray instance
    animat sweep homing ... --backend ray=auto            # the running cluster (ray start)

The sweep folder holds `sweep.toml` (what was asked), `runs/POINT-seedS/` (whole run
folders), `results.parquet` and `results.csv` (a row per run: its parameters, seed,
status, error and every scalar of its summary), `aggregate.parquet` / `.csv` (per point:
mean, standard deviation and a 95 % bootstrap interval of every metric) and
`figures/PARAM.png` (each metric against each swept parameter). A sweep is resumable:
finished runs are kept and skipped; a failing run is recorded with its error and does
not stop the others.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from animat.config import parameter_error, toml_value
from animat.sweep_plan import (
    check_reachable,
    parse_grid,
    parse_seeds,
    plan,
    read_definition,
    same_sweep,
)

__all__ = ["add_parser", "aggregate", "parse_backend", "parse_grid", "parse_seeds", "plan", "sweep"]


def _slug(point: dict[str, Any]) -> str:
    if not point:
        return "default"
    text = ",".join(f"{k.split('.')[-1]}={v}" for k, v in point.items())
    return re.sub(r"[^A-Za-z0-9_.=,-]+", "_", text)[:120]


def _scalars(summary: dict[str, Any]) -> dict[str, Any]:
    """A summary's table columns: numbers, strings and booleans; lists as JSON text."""
    out: dict[str, Any] = {}
    for k, v in summary.items():
        if isinstance(v, bool) or isinstance(v, (int, float, str)) or v is None:
            out[k] = v
        elif isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v):
            out[k] = json.dumps(v)
    return out


def run_one(task: dict[str, Any]) -> dict[str, Any]:
    """Runs one point of a sweep (in a worker) and returns its table row."""
    from animat.experiments.runner import run

    t0 = time.perf_counter()
    row: dict[str, Any] = {**task["columns"], "seed": task["seed"], "run": task["name"]}
    try:
        summary = run(
            task["experiment"],
            config=task["config"],
            sets=task["sets"],
            seed=task["seed"],
            out=task["out"],
            progress=False,
        )
        row.update(status="ok", error=None)
        row.update({f"summary.{k}": v for k, v in _scalars(summary).items()})
    except Exception as e:  # a failing run is recorded, never stops the sweep
        row.update(status="failed", error=f"{type(e).__name__}: {e}")
    row["wall_s"] = time.perf_counter() - t0
    return row


def _finished(out: Path, task: dict[str, Any]) -> dict[str, Any] | None:
    """The row of a run a previous sweep finished, or None."""
    from animat.runfolder import MANIFEST

    folder = Path(task["out"])
    if not (folder / MANIFEST).is_file() or not (folder / "summary.json").is_file():
        return None
    try:
        summary = json.loads((folder / "summary.json").read_text())
    except (ValueError, OSError):
        return None  # unreadable: the run is done again
    if not isinstance(summary, dict):
        return None
    row = {**task["columns"], "seed": task["seed"], "run": task["name"], "status": "ok"}
    row["error"] = None
    row.update({f"summary.{k}": v for k, v in _scalars(summary).items()})
    row["wall_s"] = None
    return row


def _column(pa: Any, values: list[Any]) -> Any:
    """A table column; integers past 2^63 (seeds run to 2^64 - 1) as unsigned, where
    int64 would overflow."""
    ints = [v for v in values if v is not None]
    if ints and all(type(v) is int for v in ints) and max(ints) >= 2**63 and min(ints) >= 0:
        return pa.array(values, type=pa.uint64())
    return pa.array(values)


def _bootstrap(values: np.ndarray, rng: np.random.Generator, n: int = 1000) -> tuple[float, float]:
    if len(values) < 2:
        v = float(values[0]) if len(values) else math.nan
        return v, v
    means = rng.choice(values, size=(n, len(values)), replace=True).mean(axis=1)
    return float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def aggregate(rows: list[dict[str, Any]], params: Sequence[str]) -> list[dict[str, Any]]:
    """Per point: the number of runs and failures, and each numeric metric's mean,
    standard deviation and 95 % bootstrap interval over the point's successful runs."""
    rng = np.random.default_rng(0)
    groups: dict[tuple[Any, ...], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault(tuple(json.dumps(r.get(p)) for p in params), []).append(r)
    metrics = sorted(
        {
            k
            for r in rows
            for k, v in r.items()
            if k.startswith("summary.") and isinstance(v, (int, float)) and not isinstance(v, bool)
        }
    )
    out = []
    for members in groups.values():
        ok = [r for r in members if r["status"] == "ok"]
        agg: dict[str, Any] = {p: members[0].get(p) for p in params}
        agg.update(runs=len(members), failed=len(members) - len(ok))
        for m in metrics:
            v = np.array(
                [r[m] for r in ok if isinstance(r.get(m), (int, float)) and r[m] is not None],
                dtype=float,
            )
            v = v[np.isfinite(v)]
            name = m[len("summary.") :]
            if len(v) == 0:
                continue
            lo, hi = _bootstrap(v, rng)
            agg[f"{name}.mean"] = float(v.mean())
            agg[f"{name}.std"] = float(v.std(ddof=1)) if len(v) > 1 else 0.0
            agg[f"{name}.ci95_low"] = lo
            agg[f"{name}.ci95_high"] = hi
        out.append(agg)
    return out


def _write_tables(out: Path, rows: list[dict[str, Any]], params: Sequence[str]) -> Any:
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    from animat.runfolder import atomic_write

    def write(name: str, records: list[dict[str, Any]]) -> Any:
        columns = list(dict.fromkeys(k for r in records for k in r))
        table = pa.Table.from_arrays(
            [_column(pa, [r.get(c) for r in records]) for c in columns], names=columns
        )
        atomic_write(out / f"{name}.parquet", lambda tmp: pq.write_table(table, tmp))
        atomic_write(out / f"{name}.csv", lambda tmp: pacsv.write_csv(table, tmp))
        return table

    table = write("results", rows)
    write("aggregate", aggregate(rows, params))
    return table


def _figures(out: Path, agg: list[dict[str, Any]], params: Sequence[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from animat.runfolder import atomic_write

    metrics = sorted(
        {
            k[: -len(".mean")]
            for a in agg
            for k in a
            if k.endswith(".mean") and not k.startswith("timing")
        }
    )
    if not metrics:
        return
    for param in params:
        values = [a[param] for a in agg]
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            xs = list(range(len(values)))
            labels = [str(v) for v in values]
        else:
            xs, labels = values, None
        n = len(metrics)
        cols = min(3, n)
        rows = math.ceil(n / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.0 * rows), squeeze=False)
        for ax, m in zip(axes.flat, metrics, strict=False):
            mean = np.array([a.get(f"{m}.mean", np.nan) for a in agg], dtype=float)
            lo = np.array([a.get(f"{m}.ci95_low", np.nan) for a in agg], dtype=float)
            hi = np.array([a.get(f"{m}.ci95_high", np.nan) for a in agg], dtype=float)
            order = np.argsort(xs) if labels is None else np.arange(len(xs))
            x = np.asarray(xs, dtype=float)[order]
            ax.fill_between(x, lo[order], hi[order], alpha=0.25, lw=0)
            ax.plot(x, mean[order], "o-", ms=3)
            ax.set_xlabel(param)
            ax.set_ylabel(m)
            if labels is not None:
                ax.set_xticks(x, [labels[i] for i in order], rotation=30, fontsize=7)
        for ax in list(axes.flat)[n:]:
            ax.set_visible(False)
        fig.suptitle(f"mean and 95 % interval over seeds, against {param}")
        fig.tight_layout()
        path = out / "figures" / f"{re.sub(r'[^A-Za-z0-9_.-]+', '_', param)}.png"
        atomic_write(path, lambda tmp, f=fig: f.savefig(tmp, dpi=150, format="png"))
        plt.close(fig)


def parse_backend(spec: str) -> tuple[str, str | None]:
    """`local`, `ray` or `ray=ADDRESS` as (name, address)."""
    name, _, address = spec.partition("=")
    if name not in ("local", "ray"):
        raise parameter_error("backend", f"must be local or ray[=ADDRESS], got {spec!r}")
    if name == "local" and address:
        raise parameter_error("backend", "the local backend takes no address")
    return name, address or None


def _run_local(tasks: list[dict[str, Any]], workers: int, report: Any) -> list[dict[str, Any]]:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    if workers <= 1:
        rows = []
        for t in tasks:
            rows.append(run_one(t))
            report(rows[-1])
        return rows
    # A fork server imports animat once and forks each worker from it (spawn would
    # import it again in every worker); spawn where there is no fork server (Windows).
    if "forkserver" in multiprocessing.get_all_start_methods():
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(["animat.sweep", "animat.experiments.runner"])
    else:
        ctx = multiprocessing.get_context("spawn")
    rows = []
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        futures = [pool.submit(run_one, t) for t in tasks]
        for f in as_completed(futures):
            rows.append(f.result())
            report(rows[-1])
    return rows


def _run_ray(tasks: list[dict[str, Any]], address: str | None, workers: int | None, report: Any):
    try:
        import ray
    except ImportError:
        raise parameter_error(
            "backend", "the Ray backend needs ray: pip install 'animat[ray]'"
        ) from None
    started = False
    if not ray.is_initialized():
        check_reachable(address)
        kwargs: dict[str, Any] = {"address": address, "log_to_driver": False}
        if address is None and workers:
            kwargs["num_cpus"] = workers
        ray.init(**kwargs)
        started = True
    try:
        remote = ray.remote(num_cpus=1)(run_one)
        pending = [remote.remote(t) for t in tasks]
        rows = []
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                rows.append(ray.get(ref))
                report(rows[-1])
        return rows
    finally:
        if started:
            ray.shutdown()


def sweep(
    experiment: str,
    *,
    grid: Sequence[str] | dict[str, Sequence[Any]] = (),
    seeds: str | Iterable[int] = (0,),
    sets: Sequence[str] = (),
    config: str | Path | dict[str, Any] | None = None,
    workers: int | None = None,
    backend: str = "local",
    out: str | Path,
    progress: bool | None = None,
) -> Any:
    """Runs `experiment` at every point of `grid` for every seed, each run into its own
    run folder under `out/runs/`, and returns the results table.

    Args:
        experiment: The experiment's name (`animat.experiments.EXPERIMENTS`).
        grid: The swept options: a dict of key path → values (`{"brain.speed": [0.1,
            0.2]}`) or `--grid` strings (`"brain.speed=0.1,0.2"`); the points are their
            product. Empty: one point, the configuration as it is.
        seeds: The seeds of every point: an iterable of integers, or `"A:B"` (a range),
            `"a,b,c"`, `"s"`. Default: seed 0.
        sets: Options fixed for every run, as `--set` strings (`"protocol.steps=600"`).
        config: A base configuration (a TOML file or a dict), under `sets` and the grid.
        workers: Runs at a time: the local pool's processes (default: the cores), or the
            CPUs of a Ray instance started for the sweep.
        backend: `"local"` (a process pool, the default), `"ray"` (a Ray instance
            started on this machine for the sweep) or `"ray=ADDRESS"` (a running cluster;
            `ray=auto` finds the one `ray start` started here).
        out: The sweep folder: `sweep.json`, `runs/`, `results.parquet` and `.csv`,
            `aggregate.parquet` and `.csv`, `figures/PARAM.png`. Runs a previous sweep
            finished there are kept and skipped.
        progress: A progress bar over the runs: None shows one on a terminal.

    Returns:
        A `pyarrow.Table` with a row per run, in plan order: the swept parameters,
        `seed`, `run` (its folder's name), `status` (`"ok"` or `"failed"`), `error` and
        every scalar of its summary as `summary.KEY`.

    Raises:
        ParameterError: Before anything runs, when a point's configuration is invalid,
            the grid or the seeds are malformed, the backend is unknown (or Ray is not
            installed), or `out` holds a different sweep. A run that fails is recorded
            in its row instead.
    """
    import os

    from animat.experiments.runner import check_sets, configure
    from animat.runfolder import atomic_write

    grid_ = parse_grid(grid)
    seeds_ = parse_seeds(seeds)
    sets = check_sets(sets)
    for item in sets:
        if str(item).partition("=")[0].strip() == "seed":
            raise parameter_error("sets", f"{item!r}: a sweep's seeds are its seeds (--seeds)")
    kind, address = parse_backend(backend)
    cores = os.cpu_count() or 1
    if workers is not None:  # a numpy integer too, not a bool
        count = isinstance(workers, (int, np.integer)) and not isinstance(workers, bool)
        if not count or workers < 1 or workers > 4096:
            raise parameter_error("workers", f"must be a positive count, got {workers!r}")
        workers = int(workers)
    base = (
        dict(config) if isinstance(config, dict) else (str(config) if config is not None else None)
    )
    tasks: list[dict[str, Any]] = []
    out = Path(out)
    for index, point, seed in plan(grid_, seeds_):
        point_sets = [f"{k}={toml_value(v)}" for k, v in point.items()]
        # Checks every point's configuration before anything runs.
        configure(experiment, config=base, sets=[*sets, *point_sets], seed=seed)
        name = f"p{index:03d}-{_slug(point)}-seed{seed}"
        tasks.append(
            {
                "experiment": experiment,
                "config": base,
                "sets": [*sets, *point_sets],
                "seed": seed,
                "name": name,
                "out": str(out / "runs" / name),
                "columns": point,
            }
        )
    definition = {
        "experiment": experiment,
        "grid": grid_,
        "seeds": seeds_,
        "sets": list(sets),
        "config": base if isinstance(base, str) else json.dumps(base),
    }
    if out.exists() and not out.is_dir():
        raise parameter_error("out", f"{out} is a file, not a sweep folder")
    out.mkdir(parents=True, exist_ok=True)
    known = out / "sweep.json"
    if known.is_file() and not same_sweep(read_definition(known), definition, base):
        raise parameter_error(
            "out", f"{out} holds a different sweep (see its sweep.json); choose another --out"
        )
    atomic_write(known, lambda tmp: tmp.write_text(json.dumps(definition, indent=1) + "\n"))
    rows: list[dict[str, Any]] = []
    todo = []
    for t in tasks:
        row = _finished(out, t)
        if row is None:
            todo.append(t)
        else:
            rows.append(row)
    show = sys.stderr.isatty() if progress is None else progress
    bar = None
    if show:
        from tqdm import tqdm

        bar = tqdm(total=len(tasks), initial=len(rows), unit="run", desc=f"sweep {experiment}")

    def report(row: dict[str, Any]) -> None:
        if bar is not None:
            bar.update(1)
            if row["status"] != "ok":
                bar.write(f"{row['run']}: {row['error']}")

    try:
        if kind == "local":
            rows += _run_local(todo, min(workers or cores, max(1, len(todo))), report)
        else:
            rows += _run_ray(todo, address, workers, report)
    finally:
        if bar is not None:
            bar.close()
    order = {t["name"]: k for k, t in enumerate(tasks)}
    rows.sort(key=lambda r: order[r["run"]])
    params = list(grid_)
    table = _write_tables(out, rows, params)
    _figures(out, aggregate(rows, params), params)
    return table


def _sweep_cmd(args: argparse.Namespace) -> int:
    out = Path(args.out or f"sweeps/{args.experiment}")
    table = sweep(
        args.experiment,
        grid=args.grid or (),
        seeds=args.seeds,
        sets=args.set or (),
        config=args.config,
        workers=args.workers,
        backend=args.backend,
        out=out,
        progress=not args.quiet,
    )
    failed = sum(1 for s in table.column("status").to_pylist() if s != "ok")
    print(f"{table.num_rows} runs ({failed} failed): {out / 'results.parquet'}")
    return 0 if failed == 0 else 1


def add_parser(sub: Any) -> None:
    """Adds `animat sweep` to the command line."""
    from animat.experiments import EXPERIMENTS

    p = sub.add_parser(
        "sweep",
        help="run an experiment over parameter values and seeds",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument("experiment", choices=sorted(EXPERIMENTS), help="which experiment")
    p.add_argument(
        "--grid",
        action="append",
        metavar="KEY.PATH=V1,V2,...",
        help="a swept option and its values (repeatable: the grid is their product)",
    )
    p.add_argument("--seeds", default="0", help="A:B (a range), a,b,c, or one seed (default: 0)")
    p.add_argument("--set", action="append", metavar="KEY.PATH=VALUE", help="a fixed option")
    p.add_argument("--config", metavar="TOML", help="a base configuration file")
    p.add_argument("--workers", type=int, default=None, help="parallel runs (default: the cores)")
    p.add_argument(
        "--backend",
        default="local",
        help="local (a process pool, default) or ray[=ADDRESS] "
        "(Ray tasks; ray=auto: a running cluster)",
    )
    p.add_argument("--out", help="the sweep folder (default: sweeps/EXPERIMENT)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_sweep_cmd)
