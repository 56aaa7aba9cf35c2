"""Issue 13's generality numbers in one figure, from the generality benchmarks' JSON rows.

Run from the repository root, after the benchmarks have written their rows:

    .venv/bin/python benchmarks/generality_walk.py --json walk.json
    .venv/bin/python benchmarks/generality_explore.py --json explore.json
    .venv/bin/python benchmarks/generality_000.py --json homing.json
    .venv/bin/python benchmarks/generality_001.py --json detour.json
    .venv/bin/python benchmarks/generality_figure.py --walk walk.json \\
        --explore explore.json --homing homing.json --detour detour.json \\
        --out docs/assets/generality.png

Left: the coverage of the reachable free space after each exploration, per family; right:
the success of homing (paper 000, each front end) and of the detour (paper 001's map, PerAc
as the contrast) through generated rooms. One dot per arena, a bar at the mean, the
issue's target as a dashed line. Any input may be left out.
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path
from typing import Any

#: Each exploration's label in the figure, by the `brain` of the benchmarks' rows.
EXPLORATIONS = {
    "RandomWalk": "RandomWalk",
    "landmarks": "000 landmarks",
    "visual": "000 visual",
    "MapBrain": "001 MapBrain",
}
COLOURS = ("#2e86c1", "#27ae60", "#e67e22", "#8e44ad")


def _rows(path: Path | None) -> list[dict[str, Any]]:
    return json.loads(path.read_text()) if path else []


def _strip(ax: Any, groups: list[tuple[str, list[float], str]], target: float, title: str) -> None:
    """One dot per arena and a bar at the mean for each group; the target dashed."""
    for k, (_label, values, colour) in enumerate(groups):
        values = [v for v in values if v == v]
        if not values:
            continue
        xs = [k + 0.12 * ((i % 5) - 2) / 2 for i in range(len(values))]
        ax.plot(xs, values, "o", color=colour, ms=4, alpha=0.75)
        mean = statistics.fmean(values)
        ax.plot((k - 0.3, k + 0.3), (mean, mean), color="k", lw=2)
        ax.annotate(f"{mean:.2f}", (k + 0.32, mean), fontsize=7, va="center")
    ax.axhline(target, color="#c0392b", ls="--", lw=1)
    ax.set_xticks(range(len(groups)), [g[0] for g in groups], rotation=35, ha="right", fontsize=7)
    ax.set_ylim(-0.02, 1.05)
    ax.set_title(title, fontsize=9)
    ax.grid(axis="y", alpha=0.3)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--walk", type=Path, help="generality_walk.py --json rows")
    ap.add_argument("--explore", type=Path, help="generality_explore.py --json rows")
    ap.add_argument("--homing", type=Path, help="generality_000.py --json rows")
    ap.add_argument("--detour", type=Path, help="generality_001.py --json rows")
    ap.add_argument("--out", type=Path, default=Path("generality.png"))
    ap.add_argument("--title", default="generated arenas 100-109")
    args = ap.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    explored = _rows(args.walk) + _rows(args.explore)
    families = [f for f in ("rooms", "clutter", "maze") if any(r["family"] == f for r in explored)]
    coverage = []
    for family in families:
        for (brain, label), colour in zip(EXPLORATIONS.items(), COLOURS, strict=True):
            values = [
                r["coverage"] for r in explored if r["family"] == family and r["brain"] == brain
            ]
            if values:
                coverage.append((f"{family}: {label}", values, colour))
    success = []
    homing = _rows(args.homing)
    for fe, colour in (("landmarks", COLOURS[1]), ("visual", COLOURS[2])):
        values = [r["success"] for r in homing if r["front_end"] == fe]
        if values:
            success.append((f"homing, {fe}", values, colour))
    detour = [r for r in _rows(args.detour) if "error" not in r]
    if detour:
        success.append(("detour: map", [r["detour.map_success_rate"] for r in detour], COLOURS[3]))
        success.append(
            ("detour: PerAc", [r["detour.perac_success_rate"] for r in detour], "#7f8c8d")
        )

    panels = [p for p in (coverage, success) if p]
    widths = [max(3, len(p)) for p in panels]
    fig, axes = plt.subplots(
        1, len(panels), figsize=(0.55 * sum(widths) + 1.5, 3.6), width_ratios=widths, squeeze=False
    )
    k = 0
    if coverage:
        _strip(axes[0][k], coverage, 0.8, "coverage of the reachable free space")
        k += 1
    if success:
        _strip(axes[0][k], success, 0.9, "success through 2-4 rooms")
    fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
