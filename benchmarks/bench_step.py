"""The world's own step in the loop: `simulate` with a RandomWalk and nothing but the pose
recorded, in `open-field`, a plain 7 x 7 m box and bench_cells.py's room (the box with
four interior walls), best of N runs, on one core.

    taskset -c 0 env RAYON_NUM_THREADS=1 .venv/bin/python benchmarks/bench_step.py

This is the part of bench_cells.py's loop that is not the cells: the bound of its
"loop with 100 place cells" row.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import animat

sys.path.insert(0, os.path.dirname(__file__))
import bench_cells  # noqa: E402

BOX = "[arena]\nsize = [7.0, 7.0]\n[robot]\nstart = [3.5, 2.0, 0.0]\n"


def arenas() -> dict[str, animat.Arena]:
    return {
        "open-field": animat.Arena.preset("open-field"),
        "box 7 x 7 m": animat.Arena.parse(BOX),
        "bench_cells room": bench_cells.room(),
    }


def steps_per_s(arena: animat.Arena, steps: int, repeats: int) -> float:
    """Best of `repeats` fresh runs of `steps` steps (a fresh world and walk each)."""
    best = float("inf")
    for _ in range(repeats):
        world, walk = animat.World(arena, seed=0), animat.RandomWalk(seed=0)
        t0 = time.perf_counter()
        animat.simulate(world, walk, steps, record_range=False, progress=False)
        best = min(best, time.perf_counter() - t0)
    return steps / best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20_000)
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--json", help="also write the results here")
    args = ap.parse_args()
    load = os.getloadavg()
    print(f"CPUs: {sorted(os.sched_getaffinity(0))}; load before: {load[0]:.2f} {load[1]:.2f}")
    out = {name: steps_per_s(a, args.steps, args.repeats) for name, a in arenas().items()}
    load = os.getloadavg()
    for name, r in out.items():
        print(f"| {name} | {r:,.0f} steps/s | {1e6 / r:.2f} µs/step |")
    print(f"load after: {load[0]:.2f} {load[1]:.2f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=2)


if __name__ == "__main__":
    main()
