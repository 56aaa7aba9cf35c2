"""The comparison's outputs: the tables (Parquet and CSV), the Markdown leaderboard, the
Tartarus table beside the paper's numbers, and the figures."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from animat.compare import tartarus
from animat.runfolder import atomic_write

__all__ = ["cell_text", "leaderboard", "learning_curves", "tartarus_rows", "write_report"]

#: What an empty metric reads when that is the normal case, not a failure.
NONE = {"training_env_steps": "none"}
#: Why a metric of a finished cell can be empty.
EMPTY = {
    "path_ratio": "no trial reached the goal",
    "time_to_goal_s": "no trial reached the goal",
    "learning_min": "no trial reached the goal",
    "memory_kb": "the brain does not report its state",
    "timing.ms_per_sim_s": "nothing was simulated",
    "reliable_after": "never reached reliably",
    "old_goal_visits": "every shortest way led past it",
    "wrong_goal": "every shortest way led past it",
}


def _table(out: Path, name: str, records: list[dict[str, Any]]) -> Any:
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    columns = list(dict.fromkeys(k for r in records for k in r))
    plain = [
        {c: (json.dumps(r[c]) if isinstance(r.get(c), (list, dict)) else r.get(c)) for c in columns}
        for r in records
    ]
    table = pa.Table.from_pylist(plain)
    atomic_write(out / f"{name}.parquet", lambda tmp: pq.write_table(table, tmp))
    atomic_write(out / f"{name}.csv", lambda tmp: pacsv.write_csv(table, tmp))
    return table


def _number(x: float, metric: str) -> str:
    if metric in ("success_rate", "success_before", "old_goal_visits", "wrong_goal"):
        return f"{100 * x:.0f} %"
    if metric in ("timing.ms_per_sim_s", "memory_kb"):
        return f"{x:.3g}"
    if metric == "training_env_steps":
        return f"{x:,.0f}"
    return f"{x:.2f}"


def cell_text(cell: dict[str, Any], metric: str) -> str:
    """One metric of a cell as the leaderboard shows it: mean [95 % interval], or n/a
    with the reason."""
    if cell["status"] == "n/a":
        return "n/a"
    if cell["status"] != "ok":
        return "failed"
    mean = cell.get(f"{metric}.mean")
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        if metric in NONE:
            return NONE[metric]
        return f"n/a ({EMPTY.get(metric, 'not measured')})"
    lo, hi = cell.get(f"{metric}.ci95_low"), cell.get(f"{metric}.ci95_high")
    text = _number(mean, metric)
    if lo is not None and hi is not None and hi > lo:
        text += f" [{_number(lo, metric)}, {_number(hi, metric)}]"
    return text


def _runs(cell: dict[str, Any]) -> str:
    failed = cell.get("failed") or 0
    return f"{cell['runs']} ({failed} failed)" if failed else str(cell["runs"])


def leaderboard(cells: list[dict[str, Any]], definition: dict[str, Any]) -> str:
    """The Markdown leaderboard: a table per task, entrants by success rate."""
    from animat.compare.suite import METRICS, TASK_METRICS

    lines = [
        "# animat compare: leaderboard",
        "",
        f"Seeds {definition['seeds']}; mean and 95 % bootstrap interval over seeds and arenas.",
        "",
    ]
    for task in definition["tasks"]:
        mine = [c for c in cells if c["task"] == task]
        mine.sort(
            key=lambda c: (c["status"] != "ok", -(c.get("success_rate.mean") or 0.0), c["entrant"])
        )
        lines += [f"## {task}", "", "Arenas: " + ", ".join(definition["arenas"][task]), ""]
        head = ["entrant", "interface", *METRICS.values(), "runs"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        notes = []
        for c in mine:
            values = [cell_text(c, m) for m in METRICS]
            lines.append(
                "| " + " | ".join([c["entrant"], c["interface"] or "-", *values, _runs(c)]) + " |"
            )
            if c.get("reason"):
                notes.append(f"- {c['entrant']}: {c['status']}: {c['reason']}")
        lines += ["", *notes, ""] if notes else [""]
        extra = TASK_METRICS.get(task)
        if extra:
            head = ["entrant", *extra.values()]
            lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
            for c in mine:
                values = [cell_text(c, m) for m in extra]
                lines.append("| " + " | ".join([c["entrant"], *values]) + " |")
            lines.append("")
    return "\n".join(lines)


def tartarus_rows(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per Tartarus configuration: each entrant's proportion of trials reaching the goal
    (mean over seeds) beside the published proportions."""
    by_config: dict[int, dict[str, Any]] = {}
    for r in rows:
        if r["task"] != "tartarus" or r["status"] != "ok":
            continue
        k = int(r["summary.configuration"])
        row = by_config.setdefault(
            k,
            {"configuration": k, **{f"published.{g}": v for g, v in tartarus.published(k).items()}},
        )
        row.setdefault(r["entrant"], []).append(r["summary.success_rate"])
    out = []
    for k in sorted(by_config):
        row = by_config[k]
        out.append(
            {c: (round(float(np.mean(v)), 4) if isinstance(v, list) else v) for c, v in row.items()}
        )
    return out


def _bars(out: Path, cells: list[dict[str, Any]], tasks: list[str], metric: str, label: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # At least 8 in wide, so that the title fits over a single task.
    width = max(8.0, 4.6 * len(tasks))
    fig, axes = plt.subplots(1, len(tasks), figsize=(width, 3.8), squeeze=False)
    for ax, task in zip(axes[0], tasks, strict=True):
        mine = [c for c in cells if c["task"] == task]
        xs = np.arange(len(mine))
        for x, c in zip(xs, mine, strict=True):
            mean = c.get(f"{metric}.mean") if c["status"] == "ok" else None
            if mean is None or (isinstance(mean, float) and math.isnan(mean)):
                ax.text(x, 0, "n/a", ha="center", va="bottom", fontsize=7, rotation=90)
                continue
            lo, hi = c.get(f"{metric}.ci95_low"), c.get(f"{metric}.ci95_high")
            err = [[mean - lo], [hi - mean]] if lo is not None and hi is not None else None
            ax.bar(x, mean, color="tab:blue" if c["brain"] not in BASELINES else "0.6")
            if err is not None:
                ax.errorbar(x, mean, yerr=err, color="k", capsize=3, lw=1)
        if metric == "path_ratio":
            ax.axhline(1.0, color="k", ls=":", lw=0.8)
        ax.set_xticks(xs, [c["entrant"] for c in mine], rotation=60, ha="right", fontsize=7)
        ax.set_ylabel(label)
        ax.set_title(task)
    fig.suptitle(f"{label} by brain (mean and 95 % interval; grey: baselines)")
    fig.tight_layout()
    path = out / "figures" / f"{metric}.png"
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=150, format="png"))
    plt.close(fig)


BASELINES = ("RandomWalk", "animat.compare.baselines:Oracle")


def learning_curves(rows: list[dict[str, Any]]) -> dict[str, dict[str, np.ndarray]]:
    """Per task and entrant, the fraction of runs whose k-th trial reached the goal
    (NaN where fewer runs had that many trials): success by trial."""
    curves: dict[str, dict[str, list[list[bool]]]] = {}
    for r in rows:
        outcomes = r.get("summary.outcomes")
        if isinstance(outcomes, str):  # a sweep's table holds lists as JSON text
            outcomes = json.loads(outcomes)
        if r.get("status") != "ok" or not isinstance(outcomes, list) or not outcomes:
            continue
        curves.setdefault(r["task"], {}).setdefault(r["entrant"], []).append(outcomes)
    out: dict[str, dict[str, np.ndarray]] = {}
    for task, entrants in curves.items():
        out[task] = {}
        for entrant, runs in entrants.items():
            n = max(len(o) for o in runs)
            grid = np.full((len(runs), n), np.nan)
            for i, o in enumerate(runs):
                grid[i, : len(o)] = o
            out[task][entrant] = np.nanmean(grid, axis=0)
    return out


def _curves_figure(out: Path, rows: list[dict[str, Any]], tasks: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = learning_curves(rows)
    tasks = [t for t in tasks if t in curves]
    if not tasks:
        return
    fig, axes = plt.subplots(1, len(tasks), figsize=(max(8.0, 4.6 * len(tasks)), 3.8))
    for ax, task in zip(np.atleast_1d(axes), tasks, strict=True):
        for entrant, curve in sorted(curves[task].items()):
            ls = ":" if any(entrant.startswith(b) for b in ("RandomWalk", "Oracle")) else "-"
            ax.plot(np.arange(1, len(curve) + 1), curve, ls, marker="o", ms=3, label=entrant)
        ax.set_xlabel("trial")
        ax.set_ylabel("runs reaching the goal (fraction)")
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(task)
    np.atleast_1d(axes)[-1].legend(fontsize=6, loc="best")
    fig.suptitle("success by trial (learning curves; dotted: baselines)")
    fig.tight_layout()
    path = out / "figures" / "learning_curves.png"
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=150, format="png"))
    plt.close(fig)


def _tartarus_figure(out: Path, rows: list[dict[str, Any]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not rows:
        return
    ks = [r["configuration"] for r in rows]
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for g, label in tartarus.AGENTS.items():
        ax.plot(ks, [r[f"published.{g}"] for r in rows], "o--", ms=3, lw=0.8, label=label)
    ours = sorted({k for r in rows for k in r if k != "configuration" and "." not in k})
    for name in ours:
        ax.plot(ks, [r.get(name, np.nan) for r in rows], "s-", ms=4, lw=1.5, label=name)
    ax.set_xlabel("Tartarus configuration")
    ax.set_ylabel("proportion of trials reaching the goal")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("Tartarus maze: published (dashed) and animat's brains (solid)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    atomic_write(
        out / "figures" / "tartarus.png", lambda tmp: fig.savefig(tmp, dpi=150, format="png")
    )
    plt.close(fig)


def write_report(
    out: Path, rows: list[dict[str, Any]], definition: dict[str, Any], *, figures: bool = True
) -> Any:
    """Writes every output of a comparison into `out` (the figures unless `figures` is
    False); returns the results table."""
    from animat.compare.suite import cells

    _table(out, "runs", rows)
    table_cells = cells(rows)
    table = _table(out, "results", table_cells)
    text = leaderboard(table_cells, definition)
    atomic_write(out / "leaderboard.md", lambda tmp: tmp.write_text(text + "\n"))
    tart = tartarus_rows(rows)
    if tart:
        _table(out, "tartarus", tart)
    if not figures:
        return table
    if tart:
        _tartarus_figure(out, tart)
    for metric, label in (
        ("success_rate", "trials reaching the goal (fraction)"),
        ("path_ratio", "path length / shortest path into the goal"),
    ):
        _bars(out, table_cells, definition["tasks"], metric, label)
    _curves_figure(out, rows, definition["tasks"])
    return table
