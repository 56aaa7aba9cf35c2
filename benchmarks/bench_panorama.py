"""`World.render()` of the 360 x 48 panorama from Python, one core: issue 15's target.

Run from the repository root with the project's venv, pinned to one core:

    taskset -c 0 .venv/bin/python benchmarks/bench_panorama.py            # the table
    taskset -c 0 .venv/bin/python benchmarks/bench_panorama.py --json /tmp/pano.json

For each arena it times `world.render()` (the numpy array included) from the robot's
start pose, best of `--repeats` loops of `--renders` calls (wall time, and the process's
CPU time, which a shared core does not inflate), then the same with a camera
of one row (what is left is the ray casts and the call), and along the poses of a
RandomWalk path (the `teleport` time subtracted), and the closed loop: `simulate` with a
RandomWalk and the camera on every step (best of 5 x `--steps`). The machine is shared:
the load average is printed with the numbers. See docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections.abc import Callable
from typing import Any

import animat

ARENAS = ("open-field", "two-rooms", "home-lab")
TARGET = 12_000  # panoramas per second per core (issue 15)


def best_time(fn: Callable[[], object], repeats: int) -> float:
    """The shortest wall-clock time (s) of `repeats` calls of `fn`."""
    return best_times(fn, repeats)[0]


def best_times(fn: Callable[[], object], repeats: int) -> tuple[float, float]:
    """The shortest wall-clock and CPU times (s) of `repeats` calls of `fn`: on a shared
    core the CPU time is what the calls cost the core, the wall time includes waiting."""
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu


def world(name: str, rows: int | None = None) -> animat.World:
    data = animat.Arena.preset(name).to_dict()
    if rows is not None:
        data["robot"].setdefault("camera", {})["rows"] = rows
    return animat.World(animat.Arena.from_dict(data), seed=0, dt=0.05)


def per_render(w: animat.World, n: int, repeats: int) -> tuple[float, float]:
    """Wall and CPU seconds per `w.render()` (best of `repeats` loops of `n`)."""
    w.render()  # warm-up

    def loop() -> None:
        for _ in range(n):
            w.render()

    wall, cpu = best_times(loop, repeats)
    return wall / n, cpu / n


def per_render_along_path(name: str, n: int, repeats: int) -> float:
    """Seconds per render at the poses of an `n`-step RandomWalk, `teleport` excluded."""
    poses = animat.simulate(world(name), animat.RandomWalk(seed=0), n, progress=False).pose
    w = world(name)
    w.render()

    def teleport_only() -> None:
        for x, y, h in poses:
            w.teleport(x, y, h)

    def teleport_and_render() -> None:
        for x, y, h in poses:
            w.teleport(x, y, h)
            w.render()

    return (best_time(teleport_and_render, repeats) - best_time(teleport_only, repeats)) / n


def closed_loop(name: str, steps: int, repeats: int) -> tuple[float, float]:
    """Wall and CPU seconds per step of `simulate` with a RandomWalk and the camera on
    every step (every frame kept in the trace), best of `repeats` runs of `steps`."""
    w = world(name)
    brain = animat.RandomWalk(seed=0)
    animat.simulate(w, brain, 300, camera_every=1, progress=False)  # warm-up
    wall, cpu = best_times(
        lambda: animat.simulate(w, brain, steps, camera_every=1, progress=False), repeats
    )
    return wall / steps, cpu / steps


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--steps", type=int, default=2000, help="steps of the closed loop")
    ap.add_argument("--json", help="also write the results here")
    args = ap.parse_args()
    cpus = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else []
    load = os.getloadavg()
    print(f"CPUs allowed: {cpus}; load average before: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    rows: list[dict[str, Any]] = []
    for name in ARENAS:
        full, full_cpu = per_render(world(name), args.renders, args.repeats)
        one_row = per_render(world(name, rows=1), args.renders, args.repeats)[0]
        path = per_render_along_path(name, args.renders, args.repeats)
        loop_wall, loop_cpu = closed_loop(name, args.steps, 5)
        rows.append(
            {
                "arena": name,
                "us_per_render": full * 1e6,
                "renders_per_s": 1.0 / full,
                "cpu_us_per_render": full_cpu * 1e6,
                "us_one_row": one_row * 1e6,
                "us_along_path": path * 1e6,
                "renders_per_s_along_path": 1.0 / path,
                "loop_steps_per_s": 1.0 / loop_wall,
                "loop_steps_per_cpu_s": 1.0 / loop_cpu,
            }
        )
    load_after = os.getloadavg()
    print(f"best of {args.repeats} x {args.renders} renders, 360 x 48")
    print("| arena | start pose | per second | CPU time | rows = 1 | along a RandomWalk path |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        print(
            f"| {r['arena']} | {r['us_per_render']:.1f} µs | {r['renders_per_s']:,.0f} "
            f"| {r['cpu_us_per_render']:.1f} µs | {r['us_one_row']:.1f} µs "
            f"| {r['us_along_path']:.1f} µs ({r['renders_per_s_along_path']:,.0f}/s) |"
        )
    print("| arena | closed loop, camera every step | per CPU second |")
    print("| --- | ---: | ---: |")
    for r in rows:
        print(
            f"| {r['arena']} | {r['loop_steps_per_s']:,.0f} steps/s "
            f"| {r['loop_steps_per_cpu_s']:,.0f} |"
        )
    met = all(r["renders_per_s"] >= TARGET for r in rows)
    verdict = "met" if met else "not met"
    print(f"target {TARGET:,}/s, render() from the start pose everywhere: {verdict}")
    print(f"load average after: {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            out = {"cpus": cpus, "load_before": load, "load_after": load_after, "rows": rows}
            json.dump(out, f, indent=2)


if __name__ == "__main__":
    main()
