"""Generality of the brains' own explorations: coverage on generated clutter and mazes.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/generality_explore.py                 # seeds 100-109
    .venv/bin/python benchmarks/generality_explore.py --seeds 0:4 --families maze

For each family (`clutter`, `maze`) and seed it runs each brain's standard exploration
on `generated:FAMILY:SEED` and measures the coverage of the reachable free space (10 cm
cells) and the longest unbroken contact (s, a run of steps with the bump sensor on):

- paper 000: `homing`'s walk (`iterations_per_m2` = 267 iterations of `brain.period` =
  0.9 s per square metre of reachable free space, 240 s per m², and at least the paper's
  3,000) through `animat run explore --brain TransitionBrain`, with each front end
  (`landmarks`, `visual`); `--paper-walk` walks the paper's 3,000 whatever the area;
- paper 001: `animat run explore --brain MapBrain` for the detour protocol's walk,
  `explore_per_m2` (480) iterations per square metre of reachable free space, one every
  `brain.period` s.

Issue 13's targets: coverage >= 0.8 and no contact with one obstacle over 10 s.
`benchmarks/generality_walk.py` measures RandomWalk on the same arenas.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from generality_000 import _spread  # benchmarks/ is on the path of a script run from it

import animat
from animat.experiments.paper000.homing import (
    PAPER_ITERATIONS,
    HomingProtocol,
    walk_iterations,
)
from animat.experiments.paper001.detour import DetourProtocol


def run_000(
    spec: str, seed: int, front_end: str, sets: Sequence[str] = (), paper_walk: bool = False
) -> dict[str, Any]:
    """Paper 000's standard walk (homing's), through `explore`; `sets` are `brain.*`
    overrides (`brain.explore_turn=1.0`); `paper_walk`: the paper's 3,000 iterations."""
    period = float(animat.TransitionBrain().params["period"])
    walk = HomingProtocol(iterations=PAPER_ITERATIONS if paper_walk else None)
    iterations = walk_iterations(walk, animat.World(animat.arenas.from_spec(spec)))
    steps = int(round(iterations * period / 0.05))
    s = animat.run(
        "explore",
        arena=spec,
        seed=seed,
        brain={"class": "TransitionBrain", "front_end": front_end},
        protocol={"steps": steps},
        sets=sets,
        progress=False,
    )
    return {"coverage": s["explore.coverage"], "contact_s": s["explore.longest_contact_s"]}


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
    return {"coverage": s["explore.coverage"], "contact_s": s["explore.longest_contact_s"]}


def one(job: tuple[str, int, str, tuple[str, ...], bool]) -> dict[str, Any]:
    family, seed, brain, sets, paper_walk = job
    spec = f"generated:{family}:{seed}"
    t0 = time.perf_counter()
    try:
        if brain == "MapBrain":
            r = run_001(spec, seed)
        else:
            r = run_000(spec, seed, brain, sets, paper_walk)
    except animat.AnimatError as e:
        print(f"{spec} {brain}: {e}", file=sys.stderr)
        r = {"coverage": float("nan"), "contact_s": float("nan"), "error": str(e)}
    r.update(family=family, seed=seed, brain=brain, wall_s=time.perf_counter() - t0)
    print(
        f"{family:8s} {seed:4d} {brain:10s} coverage {r['coverage']:.2f}  "
        f"longest contact {r['contact_s']:.1f} s  ({r['wall_s']:.0f} s)",
        file=sys.stderr,
        flush=True,
    )
    return r


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100:110", help="A:B (half-open) or one seed")
    ap.add_argument("--families", default="clutter,maze")
    ap.add_argument("--brains", default="landmarks,visual,MapBrain")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", help="also write every row here")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a `brain.*` override for paper 000's runs (brain.explore_turn=1.0), repeatable",
    )
    ap.add_argument(
        "--paper-walk",
        action="store_true",
        help="paper 000 walks the paper's 3,000 iterations whatever the area",
    )
    args = ap.parse_args(argv)
    a, _, b = args.seeds.partition(":")
    seeds = list(range(int(a), int(b))) if b else [int(a)]
    jobs = [
        (f, s, br, tuple(args.set), args.paper_walk)
        for f in args.families.split(",")
        for s in seeds
        for br in args.brains.split(",")
    ]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(one, jobs))
    print("| family | exploration | arenas | coverage | longest contact (s) |")
    print("| --- | --- | ---: | --- | --- |")
    for f in args.families.split(","):
        for br in args.brains.split(","):
            mine = [r for r in rows if r["family"] == f and r["brain"] == br]
            name = "001 MapBrain" if br == "MapBrain" else f"000 {br}"
            print(
                f"| {f} | {name} | {len(mine)} | {_spread([r['coverage'] for r in mine])} | "
                f"{max((r['contact_s'] for r in mine), default=float('nan')):.1f} |"
            )
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
