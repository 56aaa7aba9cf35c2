"""Generality of paper 000's homing: success on generated arenas, not the presets.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/generality_000.py                    # seeds 100-109
    .venv/bin/python benchmarks/generality_000.py --seeds 0:10 --json g.json

For each seed it builds a `generated:rooms:SEED` arena of 2, 3 or 4 rooms in turn (1 x 2,
1 x 3 with the doors at alternating ends, 2 x 2; rooms of 3.5 x 3.5 m) with a goal zone
placed by the generator as far as it can from the start, and runs `animat run homing
--goal goal` with the default protocol (a walk of 267 iterations per m² of reachable free
space, at least 3,000, with latent learning; 16 trials
from starts at least 1 m from the goal along the free path) for each front end. It
prints, per experiment x family x front end, the mean and the spread (standard deviation,
minimum) over the arenas of the success rate and of the walk's coverage of the reachable
free space, then one row per run. Seeds 0-9 were used while choosing parameters; the
table in docs/reproduction.md ("Generality") is of seeds 100-109.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import animat

#: Room layouts by number of rooms: the generator's keywords.
LAYOUTS = {
    2: "rows=1,cols=2",
    3: "rows=1,cols=3,door_at=alternate",
    4: "rows=2,cols=2",
}


def arena_spec(seed: int, k: int) -> tuple[int, str]:
    """The k-th arena of the table: (rooms, spec), 2, 3, 4 rooms in turn."""
    rooms = 2 + k % 3
    return rooms, f"generated:rooms:{seed}:{LAYOUTS[rooms]},zones=goal"


def run_one(
    spec: str, seed: int, front_end: str, trials: int, sets: Sequence[str] = ()
) -> dict[str, Any]:
    """One homing run's summary; `sets` are `animat run --set` overrides."""
    return animat.run(
        "homing",
        arena=spec,
        seed=seed,
        brain={"front_end": front_end},
        protocol={"goal": "goal", "trials": trials},
        sets=sets,
        progress=False,
    )


def _seeds(text: str) -> list[int]:
    a, _, b = text.partition(":")
    return list(range(int(a), int(b))) if b else [int(a)]


def _spread(values: list[float]) -> str:
    """Mean ± standard deviation (min) of the values that are numbers (a run that failed
    has no coverage)."""
    values = [v for v in values if v == v]
    if not values:
        return "–"
    mean = statistics.fmean(values)
    sd = statistics.pstdev(values) if len(values) > 1 else 0.0
    return f"{mean:.2f} ± {sd:.2f} (min {min(values):.2f})"


def _job(job: tuple[int, int, str, int, tuple[str, ...]]) -> dict[str, Any]:
    """One run of the table: its row (success 0 if the walk never passed the goal)."""
    seed, k, fe, trials, sets = job
    rooms, spec = arena_spec(seed, k)
    t0 = time.perf_counter()
    try:
        s = run_one(spec, seed, fe, trials, sets)
    except animat.ParameterError as e:  # the walk never passed the goal
        print(f"seed {seed}: {fe}: {e}", file=sys.stderr)
        s = {
            "homing.success_rate": 0.0,
            "explore.coverage": float("nan"),
            "homing.path_ratio_median": None,
            "place_cells": None,
        }
    r = {
        "seed": seed,
        "rooms": rooms,
        "front_end": fe,
        "arena": spec,
        "success": s["homing.success_rate"],
        "coverage": s["explore.coverage"],
        "path_ratio": s["homing.path_ratio_median"],
        "place_cells": s["place_cells"],
        "wall_s": time.perf_counter() - t0,
    }
    print(
        f"seed {seed:4d}  {rooms} rooms  {fe:9s}  success {r['success']:.2f}  "
        f"coverage {r['coverage']:.2f}  ratio {r['path_ratio'] or float('nan'):.2f}  "
        f"places {r['place_cells']}  ({r['wall_s']:.0f} s)",
        file=sys.stderr,
        flush=True,
    )
    return r


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100:110", help="A:B (half-open) or one seed")
    ap.add_argument("--front-ends", default="landmarks,visual")
    ap.add_argument("--trials", type=int, default=16)
    ap.add_argument("--json", help="also write every run's summary here")
    ap.add_argument("--workers", type=int, default=2, help="runs in parallel (processes)")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an `animat run --set` override for every run (brain.confirm=2), repeatable",
    )
    args = ap.parse_args(argv)
    front_ends = args.front_ends.split(",")
    jobs = [
        (seed, k, fe, args.trials, tuple(args.set))
        for k, seed in enumerate(_seeds(args.seeds))
        for fe in front_ends
    ]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(_job, jobs))
    print("| experiment | family | front end | arenas | success | coverage |")
    print("| --- | --- | --- | ---: | --- | --- |")
    for fe in front_ends:
        mine = [r for r in rows if r["front_end"] == fe]
        succ = [r["success"] for r in mine]
        cov = [r["coverage"] for r in mine]
        print(f"| homing | rooms (2–4) | {fe} | {len(mine)} | {_spread(succ)} | {_spread(cov)} |")
    print()
    print("| seed | rooms | front end | success | coverage | path ratio | place cells |")
    print("| ---: | ---: | --- | ---: | ---: | ---: | ---: |")
    for r in rows:
        ratio = "–" if r["path_ratio"] is None else f"{r['path_ratio']:.2f}"
        print(
            f"| {r['seed']} | {r['rooms']} | {r['front_end']} | {r['success']:.2f} | "
            f"{r['coverage']:.2f} | {ratio} | {r['place_cells']} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
