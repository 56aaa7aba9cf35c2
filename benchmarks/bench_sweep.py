"""Sweep throughput: a 16-run sweep of a short experiment on 1 and 2 local workers and on a
local Ray instance, and the overhead per run (process start, configuration, run folder).

    .venv/bin/python benchmarks/bench_sweep.py [--steps 300000] [--runs 16] [--no-ray]

The short experiment is `explore` (a random walk in open-field, nothing recorded, no
figures; 300,000 steps, about 2 s) over a grid of two values × `runs / 2` seeds. The
overhead per run is measured on
the same sweep with a walk of 10 steps: its wall time × workers / runs.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import tempfile
import time
from pathlib import Path

import animat


def timed_sweep(out: Path, *, steps: int, runs: int, workers: int, backend: str) -> float:
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    table = animat.sweep(
        "explore",
        grid={"protocol.steps": [steps, steps + 1]},
        seeds=range(runs // 2),
        sets=["record.recording=false", "record.figures=none"],
        workers=workers,
        backend=backend,
        out=out,
        progress=False,
    )
    wall = time.perf_counter() - t0
    failed = [r for r in table.to_pylist() if r["status"] != "ok"]
    if failed:
        raise SystemExit(f"{len(failed)} runs failed: {failed[0]['error']}")
    return wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300_000, help="steps of each run's walk")
    ap.add_argument("--runs", type=int, default=16)
    ap.add_argument("--no-ray", action="store_true", help="skip the Ray backend")
    args = ap.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        rows = []
        for workers in (1, 2):
            wall = timed_sweep(
                root / f"w{workers}",
                steps=args.steps,
                runs=args.runs,
                workers=workers,
                backend="local",
            )
            rows.append((f"local, {workers} worker(s)", wall))
        over = timed_sweep(root / "o", steps=10, runs=args.runs, workers=2, backend="local")
        if not args.no_ray:
            import ray

            ray.init(num_cpus=2, log_to_driver=False, include_dashboard=False)
            try:
                wall = timed_sweep(
                    root / "r", steps=args.steps, runs=args.runs, workers=2, backend="ray"
                )
                rows.append(("ray (local instance, 2 CPUs)", wall))
                ray_over = timed_sweep(
                    root / "ro", steps=10, runs=args.runs, workers=2, backend="ray"
                )
            finally:
                ray.shutdown()
    base = rows[0][1]
    print(f"{args.runs} runs of explore ({args.steps} steps each):")
    for name, wall in rows:
        print(f"  {name:32s} {wall:7.2f} s   {base / wall:5.2f}x   {wall / args.runs:6.3f} s/run")
    print(f"overhead per run, local pool (10-step runs): {over * 2 / args.runs:.3f} s")
    if not args.no_ray:
        print(f"overhead per run, ray (10-step runs):        {ray_over * 2 / args.runs:.3f} s")


if __name__ == "__main__":
    main()
