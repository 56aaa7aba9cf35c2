"""`animat compare`: every brain on every task it can do, with the baselines, in one table.

    animat compare                                   # the small default (minutes)
    animat compare --tasks homing,rooms --brains TransitionBrain/visual,RandomWalk,Oracle \\
        --seeds 0:16 --backend local --out compare/NAME
    animat compare --full --seeds 0:16 --out compare/full     # every arena of every task

Each (task, entrant) cell runs the task's experiment over its arenas and the seeds, every
run of every cell in one pool of `animat.sweep`'s runner (local processes or Ray tasks),
into `OUT/runs/TASK/ENTRANT/ARENA-seedS/` (resumable: finished runs are kept and skipped;
a failing run is recorded with its error). An entrant
is a brain class with its front end (`TransitionBrain/landmarks`), a baseline
(`RandomWalk`, `Oracle`) or a user's class (`package.module:Class`). A brain its adapter
says cannot run a task gets an "n/a" row with the reason (no run).

`OUT` holds `compare.json` (what was asked: re-running it gives the same table),
`runs.parquet` / `.csv` (a row per run), `results.parquet` / `.csv` (a row per task ×
entrant: mean and 95 % bootstrap interval over seeds and arenas of each metric, status and
reason), `leaderboard.md`, `tartarus.csv` (the paper's measure per configuration beside
its published numbers) and `figures/`.
"""

from __future__ import annotations

import contextlib
import json
import re
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

from animat._animat import AnimatError
from animat.brains import brain_class
from animat.compare.adapters import adapter_class
from animat.compare.tasks import TASKS
from animat.config import parameter_error, toml_value
from animat.experiments.common import resolve_arena
from animat.sweep import aggregate, parse_backend, parse_seeds

__all__ = ["DEFAULT_BRAINS", "ENTRANTS", "METRICS", "TASK_METRICS", "compare", "entrant_spec"]

#: The entrants by name: a brain table (class and the parameters that make the entrant).
ENTRANTS: dict[str, dict[str, Any]] = {
    "RandomWalk": {"class": "RandomWalk"},
    "Oracle": {"class": "animat.compare.baselines:Oracle"},
    "TransitionBrain/visual": {"class": "TransitionBrain", "front_end": "visual"},
    "TransitionBrain/landmarks": {"class": "TransitionBrain", "front_end": "landmarks"},
    "MapBrain/landmarks": {"class": "MapBrain", "front_end": "landmarks", "motivations": 1},
    "MapBrain/visual": {"class": "MapBrain", "front_end": "visual", "motivations": 1},
    "PerAcBrain/landmarks": {"class": "PerAcBrain", "front_end": "landmarks", "motivations": 1},
    "PerAcBrain/visual": {"class": "PerAcBrain", "front_end": "visual", "motivations": 1},
    "SurvivalBrain": {"class": "SurvivalBrain"},
    "FollowPersonBrain": {"class": "FollowPersonBrain"},
    "HippocampusBrain": {"class": "HippocampusBrain"},
}
#: The small default's entrants (every entrant but MapBrain/visual, whose visual system
#: costs ~75 ms per simulated second here: `--brains` or `--full` add it).
DEFAULT_BRAINS = (
    "RandomWalk",
    "Oracle",
    "TransitionBrain/visual",
    "TransitionBrain/landmarks",
    "MapBrain/landmarks",
    "PerAcBrain/landmarks",
    "PerAcBrain/visual",
    "SurvivalBrain",
    "FollowPersonBrain",
    "HippocampusBrain",
)
#: The metrics of the table, with their labels.
METRICS = {
    "success_rate": "success",
    "path_ratio": "path / geodesic",
    "spl": "SPL",
    "time_to_goal_s": "time to goal (s)",
    "learning_min": "learning (sim. min)",
    "training_env_steps": "training (env steps)",
    "timing.ms_per_sim_s": "compute (ms / sim. s)",
    "memory_kb": "memory (kB)",
}


#: Metrics of one task only, shown in a second table under its leaderboard.
TASK_METRICS: dict[str, dict[str, str]] = {
    "goal-moved": {
        "success_before": "success before the move",
        "reliable_after": "trials until reliable",
        "old_goal_visits": "detours by the old goal",
    },
    "two-needs": {"wrong_goal": "detours by the other need's goal"},
    "new-obstacle": {
        "success_before": "success before the obstacle",
        "detour_m": "detour (m)",
    },
}


def entrant_spec(name: str) -> dict[str, Any]:
    """The brain table of entrant `name`: a known entrant, `Class/front_end`, or a
    class name (`module:Class`)."""
    if name in ENTRANTS:
        return dict(ENTRANTS[name])
    cls, _, front = name.partition("/")
    if front and ":" not in cls:
        spec: dict[str, Any] = {"class": cls, "front_end": front}
    else:
        spec = {"class": name}
    brain_class(spec["class"])  # a clear error for an unknown or unimportable class
    return spec


def _list(value: str | Iterable[str], field: str) -> list[str]:
    items = [s.strip() for s in value.split(",")] if isinstance(value, str) else list(value)
    items = [s for s in items if s]
    if not items:
        raise parameter_error(field, "names nothing")
    return items


def _slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.=-]+", "_", name)


def _na_row(task: str, entrant: str, spec: dict[str, Any], reason: str) -> dict[str, Any]:
    adapter = adapter_class(spec["class"])
    return {
        "task": task,
        "entrant": entrant,
        "brain": spec["class"],
        "front_end": spec.get("front_end", ""),
        "interface": ",".join(sorted(adapter.implements)),
        "arena": None,
        "seed": None,
        "status": "n/a",
        "reason": reason,
    }


def compare(
    *,
    tasks: str | Iterable[str] = ("homing", "rooms", "tartarus"),
    brains: str | Iterable[str] | None = None,
    seeds: str | Iterable[int] = "0:2",
    arenas: dict[str, Sequence[str]] | None = None,
    full: bool = False,
    sets: dict[str, Sequence[str]] | None = None,
    workers: int | None = None,
    backend: str = "local",
    out: str | Path,
    progress: bool | None = None,
    figures: bool = True,
) -> Any:
    """Runs every entrant of `brains` (default: `DEFAULT_BRAINS`, every entrant with
    `full`) on every task of `tasks` over `seeds` and each task's
    arenas (its small default, every arena with `full`, or `arenas[task]`), and returns
    the results table (a `pyarrow.Table`, a row per task × entrant; also written to
    `out`). `sets[task]` are `--set` paths for that task's runs (`protocol.trials=4`);
    `figures=False` draws none."""
    from animat.compare.report import write_report

    task_names = _list(tasks, "tasks")
    for t in task_names:
        if t not in TASKS:
            raise parameter_error("tasks", f"no task {t!r}; the tasks are {', '.join(TASKS)}")
    if brains is None:
        brains = tuple(ENTRANTS) if full else DEFAULT_BRAINS
    entrants = {name: entrant_spec(name) for name in _list(brains, "brains")}
    seeds_ = parse_seeds([seeds] if isinstance(seeds, int) else seeds)
    arenas = dict(arenas or {})
    sets = dict(sets or {})
    for key, field in ((arenas, "arenas"), (sets, "sets")):
        for t, value in key.items():
            if t not in task_names:
                raise parameter_error(f"{field}.{t}", "is not one of the compared tasks")
            if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
                raise parameter_error(f"{field}.{t}", f"must be a list, got {value!r}")
    for t, names in arenas.items():
        if not names:
            raise parameter_error(f"arenas.{t}", "names no arena (leave the task out instead)")
        for k, name in enumerate(names):
            if not isinstance(name, str):
                raise parameter_error(f"arenas.{t}[{k}]", f"must be an arena's name, got {name!r}")
            try:
                resolve_arena(name)
            except AnimatError as e:
                message = str(e).removeprefix(f"{getattr(e, 'field', '')}: ")
                raise parameter_error(f"arenas.{t}[{k}]", message) from None
    _check_options(workers, backend, out, figures)
    out = Path(out)
    definition = {
        "tasks": task_names,
        "brains": entrants,
        "seeds": seeds_,
        "arenas": {
            t: list(arenas.get(t) or (TASKS[t].full if full else TASKS[t].arenas))
            for t in task_names
        },
        "sets": {t: list(sets.get(t, ())) for t in task_names},
    }
    out.mkdir(parents=True, exist_ok=True)
    known = out / "compare.json"
    if known.is_file() and json.loads(known.read_text()) != json.loads(json.dumps(definition)):
        raise parameter_error(
            "out", f"{out} holds a different comparison (see its compare.json); use another --out"
        )
    known.write_text(json.dumps(definition, indent=1) + "\n")
    with _ray_session(backend, workers):
        rows = _run_all(definition, entrants, workers, backend, out, progress)
    return write_report(out, rows, definition, figures=figures)


def _check_options(workers: Any, backend: Any, out: Any, figures: Any) -> None:
    """The options that shape where and how the comparison runs, checked before its
    folder is written (a bad one would otherwise leave a compare.json behind)."""
    if workers is not None and (type(workers) is not int or workers < 1):
        raise parameter_error("workers", f"must be a positive integer or None, got {workers!r}")
    if not isinstance(backend, str):
        raise parameter_error("backend", f"must be local or ray[=ADDRESS], got {backend!r}")
    parse_backend(backend)
    if not isinstance(out, (str, Path)) or not str(out).strip():
        raise parameter_error("out", f"must name a folder, got {out!r}")
    if not isinstance(figures, bool):
        raise parameter_error("figures", f"must be True or False, got {figures!r}")


@contextlib.contextmanager
def _ray_session(backend: str, workers: int | None) -> Iterator[None]:
    """One Ray session for all the comparison's sweeps (each sweep would start its own)."""
    name, _, address = backend.partition("=")
    if name != "ray":
        yield
        return
    try:
        import ray
    except ImportError:
        raise parameter_error(
            "backend", "the Ray backend needs ray: pip install 'animat[ray]'"
        ) from None
    if ray.is_initialized():
        yield
        return
    kwargs: dict[str, Any] = {"address": address or None, "log_to_driver": False}
    if not address and workers:
        kwargs["num_cpus"] = workers
    ray.init(**kwargs)
    try:
        yield
    finally:
        ray.shutdown()


def _run_all(
    definition: dict[str, Any],
    entrants: dict[str, dict[str, Any]],
    workers: int | None,
    backend: str,
    out: Path,
    progress: bool | None,
) -> list[dict[str, Any]]:
    """Every (task, entrant) cell's runs, or its n/a row. The runs of every cell go to one
    pool (`animat.sweep`'s runner and backends), so short cells do not wait for each other;
    a finished run (its folder committed) is kept and skipped."""
    import os
    import sys

    from animat.experiments.runner import configure
    from animat.sweep import _finished, _run_local, _run_ray

    kind, address = parse_backend(backend)
    rows: list[dict[str, Any]] = []
    jobs: list[dict[str, Any]] = []
    owner: dict[str, tuple[str, str, dict[str, Any]]] = {}
    for task in definition["tasks"]:
        for entrant, spec in entrants.items():
            reason = adapter_class(spec["class"]).unable(task)
            if reason is not None:
                rows.append(_na_row(task, entrant, spec, reason))
                continue
            # What the task needs at least (two drives for two needs) over the entrant's own.
            needed = dict(spec)
            for k, v in adapter_class(spec["class"]).brain_for(task).items():
                needed[k] = max(v, needed.get(k, v)) if isinstance(v, int) else v
            brain_sets = [f"brain.{k}={toml_value(v)}" for k, v in needed.items()]
            for arena in definition["arenas"][task]:
                for seed in definition["seeds"]:
                    sets = [*definition["sets"][task], *brain_sets, f"arena={toml_value(arena)}"]
                    # Checks every run's configuration before anything runs.
                    configure(TASKS[task].experiment, sets=sets, seed=seed)
                    name = f"{task}/{_slug(entrant)}/{_slug(arena)}-seed{seed}"
                    owner[name] = (task, entrant, spec)
                    jobs.append(
                        {
                            "experiment": TASKS[task].experiment,
                            "config": None,
                            "sets": sets,
                            "seed": seed,
                            "name": name,
                            "out": str(out / "runs" / name),
                            "columns": {"arena": arena},
                        }
                    )
    done = [r for r in (_finished(out, j) for j in jobs) if r is not None]
    finished = {r["run"] for r in done}
    todo = [j for j in jobs if j["name"] not in finished]
    show = sys.stderr.isatty() if progress is None else progress
    bar = None
    if show:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), initial=len(done), unit="run", desc="compare")

    def report(row: dict[str, Any]) -> None:
        if bar is not None:
            bar.update(1)
            if row["status"] != "ok":
                bar.write(f"{row['run']}: {row['error']}")

    try:
        if kind == "local":
            cores = os.cpu_count() or 1
            done += _run_local(todo, min(workers or cores, max(1, len(todo))), report)
        else:
            done += _run_ray(todo, address, workers, report)
    finally:
        if bar is not None:
            bar.close()
    order = {j["name"]: k for k, j in enumerate(jobs)}
    done.sort(key=lambda r: order[r["run"]])
    for r in done:
        task, entrant, spec = owner[r["run"]]
        base = _na_row(task, entrant, spec, "")
        base.update(arena=r["arena"], seed=r["seed"], status=r["status"], reason=r["error"])
        if r.get("summary.interface"):
            base["interface"] = r["summary.interface"]
        base.update({k: v for k, v in r.items() if k.startswith("summary.")})
        rows.append(base)
    # n/a rows first came in plan order; keep the table in task, entrant order.
    rank = {
        (t, e): k for k, (t, e) in enumerate((t, e) for t in definition["tasks"] for e in entrants)
    }
    rows.sort(key=lambda r: rank[(r["task"], r["entrant"])])
    return rows


def cells(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """A row per task × entrant: the runs' status and reason, and each metric's mean and
    95 % interval over the runs that finished."""
    keyed: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        keyed.setdefault((r["task"], r["entrant"]), []).append(r)
    out = []
    for members in keyed.values():
        first = members[0]
        cell: dict[str, Any] = {
            k: first[k] for k in ("task", "entrant", "brain", "front_end", "interface")
        }
        if first["status"] == "n/a":
            cell.update(status="n/a", reason=first["reason"], runs=0, failed=0)
            out.append(cell)
            continue
        ok = [m for m in members if m["status"] == "ok"]
        errors = sorted({m["reason"] for m in members if m["status"] != "ok" and m["reason"]})
        agg = aggregate(ok, ["task"])[0] if ok else {}
        cell.update(
            status="ok" if ok else "failed",
            reason="; ".join(errors) if errors else None,
            runs=len(members),
            failed=len(members) - len(ok),
        )
        for m in [*METRICS, *TASK_METRICS.get(first["task"], {})]:
            for stat in ("mean", "ci95_low", "ci95_high"):
                cell[f"{m}.{stat}"] = agg.get(f"{m}.{stat}")
        out.append(cell)
    return out
