"""Throughput of paper 000's TransitionBrain in the closed loop, on one core, against RatInABox.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/bench_transition.py                # prints the tables
    .venv/bin/python benchmarks/bench_transition.py --json benchmarks/transition.json

It pins itself to one core (where the OS allows) and sets RAYON_NUM_THREADS=1 before
importing animat. It measures, in open-field:

1. For each front end, `simulate(world, TransitionBrain(front_end=fe), 54_000)` from a fresh
   brain and world (the exploration walk of `animat.experiments.homing`: 3,000 iterations
   of 0.9 s at dt = 0.05), and the brain's cost per network iteration: the same run minus
   a replay of the run's own commands with `Commands` (the same world steps, the same
   range fans, and for the visual front end the camera rendered every 18 steps).
2. The ideal front end with about 100 place cells (vigilance tuned here), iterating every
   0.9 s (the paper's design) and every world step (`period=0.05`), against RatInABox's
   `Agent` + `PlaceCells(n=100)` in a 7 x 7 m box, with the 50x target.

RatInABox (`pip install ratinabox`) is an optional, benchmark-only dependency: without it,
the comparison is skipped. See docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from collections.abc import Callable
from typing import Any

os.environ["RAYON_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402

import animat  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_simulate import (  # noqa: E402
    ROOM,
    best_time,
    fmt,
    machine,
    open_field_world,
    pin_to_one_core,
    table,
)

FRONT_ENDS = ("ideal", "landmarks", "visual")
DT = 0.05
#: The exploration of `homing(iterations=3000)`: 3,000 x 0.9 s / 0.05 s.
STEPS = 54_000
#: The place-cell count of the RatInABox comparison.
TARGET_CELLS = 100
#: Vigilances tried for the ideal front end, to end the walk with about TARGET_CELLS cells.
VIGILANCES = tuple(round(0.25 + 0.025 * k, 3) for k in range(11))  # 0.25 ... 0.5
#: A period longer than any run: the brain iterates once (at t = 0), then only holds its
#: heading and runs the reflex, which isolates the per-step part of its cost.
HOLD_PERIOD = 1e7
RATIO_TARGET = 50.0

METHOD = """\
method:
  loop       simulate(world, TransitionBrain(front_end=fe, seed=0), steps) in open-field,
             fresh world and brain each repeat, best of {repeats}; iterations = steps x dt /
             period (the brain iterates at t = 0, period, 2 period, ...).
  baseline   simulate(world, Commands(trace.command), steps) from a fresh world: the same
             world steps and the same recorded range fans, no brain. For the visual front end
             camera_every={every} renders the camera as often as the brain does (and stores
             the frames in the trace, which the brain's run does not); the landmark sensor,
             which Commands does not request, is timed separately with world.sense() at the
             iteration poses and added to the landmarks baseline.
  brain      (loop - baseline) / iterations: everything the brain adds, per iteration,
             including its per-step work between iterations (reflex, heading controller,
             the 7 exported channels recorded in the trace).
  per step   that per-step work alone: TransitionBrain(front_end="ideal", period=1e7) (one
             iteration, then holding its heading) minus its own Commands replay, per step.
  network    brain - per step x steps per iteration: the network iteration itself
             (front end, place cells, TP, TC, C, movement fields)."""


def pose_world() -> animat.World:
    return open_field_world(seed=0)


def best_run(
    make_brain: Callable[[], Any], steps: int, repeats: int, camera_every: int = 0
) -> tuple[float, animat.Trace, Any]:
    """Best wall time of `simulate` from a fresh world and brain; the last trace and brain."""
    best = float("inf")
    trace = brain = None
    for _ in range(repeats):
        world, brain = pose_world(), make_brain()
        t0 = time.perf_counter()
        trace = animat.simulate(world, brain, steps, camera_every=camera_every, progress=False)
        best = min(best, time.perf_counter() - t0)
    return best, trace, brain


def replay_time(trace: animat.Trace, repeats: int, camera_every: int = 0) -> float:
    """Best wall time of replaying `trace`'s commands with `Commands` (no brain)."""
    commands = np.asarray(trace.command)
    steps = len(commands)
    t, replay, _ = best_run(lambda: animat.Commands(commands), steps, repeats, camera_every)
    if not np.array_equal(np.asarray(replay.pose), np.asarray(trace.pose)):
        raise RuntimeError("the Commands replay did not retrace the brain's path")
    return t


def landmark_sense_time(trace: animat.Trace, every: int, repeats: int) -> float:
    """Seconds the landmark sensor takes at the iteration poses of `trace` (one call each).

    world.sense(landmarks=True) minus world.sense(landmarks=False), both without camera and
    range, after teleporting to each pose: the Python overhead cancels out.
    """
    poses = np.asarray(trace.pose)[::every]
    world = pose_world()

    def sense(landmarks: bool) -> Callable[[], None]:
        def loop() -> None:
            for x, y, h in poses:
                world.teleport(x, y, h)
                world.sense(camera=False, landmarks=landmarks, range=False)

        return loop

    return max(0.0, best_time(sense(True), repeats) - best_time(sense(False), repeats))


def warm_up(seconds: float = 1.0) -> None:
    """Runs the loops being measured for about `seconds` (caches, allocator, clock)."""
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        for fe in FRONT_ENDS:
            brain = animat.TransitionBrain(front_end=fe, seed=0)
            trace = animat.simulate(pose_world(), brain, 1_800, progress=False)
            animat.simulate(pose_world(), animat.Commands(np.asarray(trace.command)), 1_800)


def iterations(period: float, steps: int) -> int:
    return math.ceil(steps * DT / period - 1e-9)


def per_step_overhead(steps: int, repeats: int) -> float:
    """Seconds per step of the brain's work between iterations (see METHOD)."""

    def hold() -> Any:
        return animat.TransitionBrain(front_end="ideal", seed=0, period=HOLD_PERIOD)

    t, trace, _ = best_run(hold, steps, repeats)
    return max(0.0, (t - replay_time(trace, repeats)) / steps)


def bench_brain(
    front_end: str, steps: int, repeats: int, per_step_s: float, **overrides: Any
) -> dict[str, Any]:
    """The loop, the baseline and the brain's cost per iteration for one configuration."""

    def make() -> Any:
        return animat.TransitionBrain(front_end=front_end, seed=0, **overrides)

    t_loop, trace, brain = best_run(make, steps, repeats)
    period = float(brain.params["period"])
    every = max(1, round(period / DT))
    n_iter = iterations(period, steps)
    camera_every = every if front_end == "visual" else 0
    t_base = replay_time(trace, repeats, camera_every)
    t_landmarks = landmark_sense_time(trace, every, repeats) if front_end == "landmarks" else 0.0
    brain_s = t_loop - t_base - t_landmarks
    per_iter_s = brain_s / n_iter
    network_s = per_iter_s - per_step_s * steps / n_iter
    return {
        "front_end": front_end,
        "overrides": overrides,
        "period_s": period,
        "vigilance": float(brain.params["vigilance"]),
        "ideal_sigma": float(brain.params["ideal_sigma"]),
        "steps": steps,
        "iterations": n_iter,
        "loop_s": t_loop,
        "baseline_s": t_base,
        "baseline_camera_every": camera_every,
        "landmark_sensor_s": t_landmarks,
        "steps_per_s": steps / t_loop,
        "iterations_per_s": n_iter / t_loop,
        "baseline_steps_per_s": steps / t_base,
        "brain_us_per_iteration": 1e6 * per_iter_s,
        "network_us_per_iteration": 1e6 * network_s,
        "brain_share": brain_s / t_loop,
        "place_cells": brain.place_count,
        "transitions": brain.transition_count,
    }


def calibrate_ideal(period: float, steps: int) -> tuple[float, int, list[list[float]]]:
    """The vigilance in VIGILANCES whose walk ends closest to TARGET_CELLS place cells."""
    tried = []
    for v in VIGILANCES:
        brain = animat.TransitionBrain(front_end="ideal", seed=0, period=period, vigilance=v)
        animat.simulate(pose_world(), brain, steps, progress=False)
        tried.append([v, brain.place_count])
    v, n = min(tried, key=lambda vn: (abs(vn[1] - TARGET_CELLS), vn[0]))
    return v, int(n), tried


# --- RatInABox ------------------------------------------------------------------------


def bench_ratinabox(steps: int, repeats: int, sigma: float) -> dict[str, Any] | None:
    """Steps/s of RatInABox's `agent.update(); pcs.update()` with 100 Gaussian place cells."""
    try:
        from ratinabox.Agent import Agent
        from ratinabox.Environment import Environment
        from ratinabox.Neurons import PlaceCells
    except ImportError:
        return None
    env = Environment(params={"dimensionality": "2D", "scale": ROOM})
    agent = Agent(env, params={"dt": DT})
    pcs = PlaceCells(agent, params={"n": TARGET_CELLS, "description": "gaussian", "widths": sigma})
    for _ in range(200):  # warm-up
        agent.update()
        pcs.update()

    def loop() -> None:
        for _ in range(steps):
            agent.update()
            pcs.update()

    def agent_only() -> None:
        for _ in range(steps):
            agent.update()

    t = best_time(loop, repeats)
    t_agent = best_time(agent_only, repeats)
    return {
        "steps": steps,
        "repeats": repeats,
        "extent": [float(x) for x in env.extent],
        "place_cells": int(pcs.n),
        "widths": sigma,
        "wall_geometry": pcs.wall_geometry,
        "steps_per_s": steps / t,
        "agent_only_steps_per_s": steps / t_agent,
    }


# --- report ---------------------------------------------------------------------------


def brain_rows(rows: list[dict[str, Any]], label: Callable[[dict[str, Any]], str]) -> str:
    return table(
        [
            "configuration",
            "steps/s",
            "iter/s",
            "no-brain steps/s",
            "brain us/iter",
            "network us/iter",
            "brain share",
            "places",
            "transitions",
        ],
        [
            [
                label(r),
                fmt(r["steps_per_s"]),
                fmt(r["iterations_per_s"]),
                fmt(r["baseline_steps_per_s"]),
                f"{r['brain_us_per_iteration']:.1f}",
                f"{r['network_us_per_iteration']:.1f}",
                f"{100 * r['brain_share']:.0f} %",
                str(r["place_cells"]),
                str(r["transitions"]),
            ]
            for r in rows
        ],
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="PATH", help="also write the results as JSON here")
    ap.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    args = ap.parse_args(argv)

    pinning = pin_to_one_core()
    info = machine(pinning)
    q = args.quick
    steps = 5_400 if q else STEPS
    repeats = 1 if q else 3
    rat_steps = 1_000 if q else 5_000

    print("animat TransitionBrain benchmark (RAYON_NUM_THREADS=1)")
    for k, v in info.items():
        print(f"  {k:10s} {v if v is not None else 'not installed'}")
    print(f"  {'steps':10s} {steps:,} per run (dt = {DT} s), best of {repeats}")
    print(flush=True)
    print(METHOD.format(repeats=repeats, every=round(0.9 / DT)))
    print(flush=True)

    t_start = time.perf_counter()
    warm_up()
    per_step_s = per_step_overhead(steps, 5)
    front_ends = [bench_brain(fe, steps, repeats, per_step_s) for fe in FRONT_ENDS]
    print(f"open-field, default parameters, {steps:,} steps from a fresh brain:")
    print(brain_rows(front_ends, lambda r: r["front_end"]))
    print(f"per-step brain work (reflex, controller, exports): {1e6 * per_step_s:.2f} us/step")
    print(flush=True)

    # The RatInABox comparison: the ideal front end with about 100 place cells.
    v_design, n_design, tried_design = calibrate_ideal(0.9, steps)
    v_step, n_step, tried_step = calibrate_ideal(DT, steps)
    design = bench_brain("ideal", steps, repeats, per_step_s, vigilance=v_design)
    per_step = bench_brain("ideal", steps, repeats, per_step_s, period=DT, vigilance=v_step)
    rat = bench_ratinabox(rat_steps, 3, float(design["ideal_sigma"]))
    elapsed = time.perf_counter() - t_start

    print(f"ideal front end with about {TARGET_CELLS} Gaussian place cells (vigilance tuned):")
    print(
        brain_rows(
            [design, per_step],
            lambda r: f"period {r['period_s']:g} s, vigilance {r['vigilance']:g}",
        )
    )
    print(f"  vigilances tried (period 0.9 s): {tried_design}")
    print(f"  vigilances tried (period 0.05 s): {tried_step}")
    print(
        "  the 0.9 s design evaluates its place cells once per iteration (every "
        f"{round(0.9 / DT)} steps); with period 0.05 s, every world step, as RatInABox does"
    )
    comparison: dict[str, Any] = {"ratinabox": rat, "target": RATIO_TARGET}
    if rat is None:
        print("\nratinabox is not importable: the comparison is skipped")
    else:
        r_design = design["steps_per_s"] / rat["steps_per_s"]
        r_step = per_step["steps_per_s"] / rat["steps_per_s"]
        comparison.update(
            {
                "ratio_per_iteration_design": r_design,
                "ratio_per_step": r_step,
                "met_per_iteration_design": r_design >= RATIO_TARGET,
                "met_per_step": r_step >= RATIO_TARGET,
            }
        )
        print(
            f"\nRatInABox Agent.update() + PlaceCells(n={rat['place_cells']}, "
            f"widths={rat['widths']:g}).update(), {rat['extent'][1]:g} x "
            f"{rat['extent'][3]:g} m box, dt = {DT} s, best of 3 x {rat_steps:,} steps:"
        )
        print(
            f"  {fmt(rat['steps_per_s'])} steps/s "
            f"(Agent.update() alone: {fmt(rat['agent_only_steps_per_s'])} steps/s)"
        )

        def verdict(r: float) -> str:
            return "met" if r >= RATIO_TARGET else "NOT met"

        print(
            f"  animat / RatInABox, per-iteration design (period 0.9 s, {n_design} cells): "
            f"{r_design:.1f}x  target >= {RATIO_TARGET:g}x: {verdict(r_design)}"
        )
        print(
            f"  animat / RatInABox, per step (period 0.05 s, {n_step} cells): "
            f"{r_step:.1f}x  target >= {RATIO_TARGET:g}x: {verdict(r_step)}"
        )
    print(f"\n(ran in {elapsed:.0f} s)")

    if args.json:
        results = {
            "machine": info,
            "method": METHOD.format(repeats=repeats, every=round(0.9 / DT)),
            "per_step_brain_us": 1e6 * per_step_s,
            "front_ends": front_ends,
            "ideal_100": {
                "per_iteration_design": design,
                "per_step": per_step,
                "vigilances_tried_design": tried_design,
                "vigilances_tried_per_step": tried_step,
            },
            "comparison": comparison,
            "settings": {
                "steps": steps,
                "repeats": repeats,
                "ratinabox_steps": rat_steps,
                "quick": q,
            },
            "elapsed_s": elapsed,
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(results, f, indent=2)
            f.write("\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
