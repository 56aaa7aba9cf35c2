"""Generality of the brains' own explorations: coverage on generated clutter and mazes.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/generality_explore.py                 # seeds 100-109
    .venv/bin/python benchmarks/generality_explore.py --seeds 0:4 --families maze

For each family (`clutter`, `maze`) and seed it runs each brain's standard exploration
on `generated:FAMILY:SEED` and measures the coverage of the reachable free space (10 cm
cells) and the longest unbroken contact (s, a run of steps with the bump sensor on):

- paper 000: `animat run homing` with each front end (`landmarks`, `visual`), the goal
  at the reachable point farthest from the start along the free path (these families
  have no goal zone), `--trials` homing trials after the walk (their success is printed
  too, beside the coverage of the walk before them);
- paper 001: `animat run explore --brain MapBrain` for the detour protocol's walk,
  `explore_per_m2` (240) iterations per square metre of reachable free space, one every
  `brain.period` s.

Issue 13's targets: coverage >= 0.8 and no contact with one obstacle over 10 s.
`benchmarks/generality_walk.py` measures RandomWalk on the same arenas.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

import animat
from animat.arenas import from_spec
from animat.experiments.paper001.detour import DetourProtocol

RES = 0.1


def farthest_point(spec: str) -> list[float]:
    """The centre of the reachable 10 cm cell farthest from the start along the free path."""
    world = animat.World(from_spec(spec), seed=0)
    x, y, _ = world.pose
    field = world.distance_field((x, y), resolution=RES)
    field = np.where(np.isfinite(field), field, -1.0)
    iy, ix = np.unravel_index(int(np.argmax(field)), field.shape)
    return [(ix + 0.5) * RES, (iy + 0.5) * RES]


def run_000(spec: str, seed: int, front_end: str, trials: int) -> dict[str, Any]:
    """Paper 000's walk and homing to the farthest point."""
    goal = farthest_point(spec)
    s = animat.run(
        "homing",
        arena=spec,
        seed=seed,
        brain={"front_end": front_end},
        protocol={"goal": goal, "trials": trials},
        progress=False,
    )
    return {"coverage": s["explore.coverage"], "success": s["homing.success_rate"]}


def run_001(spec: str, seed: int) -> dict[str, Any]:
    """Paper 001's exploration: the detour protocol's walk, through `explore`."""
    period = float(animat.MapBrain().params["period"])
    per_m2 = DetourProtocol().explore_per_m2 * period
    s = animat.run(
        "explore",
        arena=spec,
        seed=seed,
        brain={"class": "MapBrain"},
        protocol={"seconds_per_m2": per_m2},
        progress=False,
    )
    return {
        "coverage": s["explore.coverage"],
        "contact_s": s["explore.longest_contact_s"],
        "success": None,
    }


def one(job: tuple[str, int, str, int]) -> dict[str, Any]:
    family, seed, brain, trials = job
    spec = f"generated:{family}:{seed}"
    t0 = time.perf_counter()
    try:
        if brain == "MapBrain":
            r = run_001(spec, seed)
        else:
            r = run_000(spec, seed, brain, trials)
    except animat.AnimatError as e:
        print(f"{spec} {brain}: {e}", file=sys.stderr)
        r = {"coverage": float("nan"), "success": None, "error": str(e)}
    r.update(family=family, seed=seed, brain=brain, wall_s=time.perf_counter() - t0)
    print(
        f"{family:8s} {seed:4d} {brain:10s} coverage {r['coverage']:.2f}  "
        f"success {r.get('success')}  ({r['wall_s']:.0f} s)",
        file=sys.stderr,
        flush=True,
    )
    return r


def _spread(values: list[float]) -> str:
    values = [v for v in values if v is not None and v == v]
    if not values:
        return "–"
    sd = statistics.pstdev(values) if len(values) > 1 else 0.0
    return f"{statistics.fmean(values):.2f} ± {sd:.2f} (min {min(values):.2f})"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100:110", help="A:B (half-open) or one seed")
    ap.add_argument("--families", default="clutter,maze")
    ap.add_argument("--brains", default="landmarks,visual,MapBrain")
    ap.add_argument("--trials", type=int, default=8, help="paper 000's homing trials")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", help="also write every row here")
    args = ap.parse_args(argv)
    a, _, b = args.seeds.partition(":")
    seeds = list(range(int(a), int(b))) if b else [int(a)]
    jobs = [
        (f, s, br, args.trials)
        for f in args.families.split(",")
        for s in seeds
        for br in args.brains.split(",")
    ]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(one, jobs))
    print("| family | brain | arenas | coverage | homing success |")
    print("| --- | --- | ---: | --- | --- |")
    for f in args.families.split(","):
        for br in args.brains.split(","):
            mine = [r for r in rows if r["family"] == f and r["brain"] == br]
            name = "001 MapBrain" if br == "MapBrain" else f"000 {br}"
            print(
                f"| {f} | {name} | {len(mine)} | {_spread([r['coverage'] for r in mine])} | "
                f"{_spread([r['success'] for r in mine])} |"
            )
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
