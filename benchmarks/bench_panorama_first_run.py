"""The panorama's closed loop in a fresh process: one run, every page of its frames new.

`bench_panorama.py` reports the best of five runs in one process, where later runs may
reuse memory freed by earlier ones. This is the other end: a new process builds the
arena's world and times one `simulate(world, RandomWalk(seed=0), STEPS, camera_every=1)`
(every frame kept), once. Run it several times, pinned to one core:

    for i in 1 2 3; do
        taskset -c 0 .venv/bin/python benchmarks/bench_panorama_first_run.py two-rooms
    done

See docs/performance.md, "Issue 15's numbers together".
"""

from __future__ import annotations

import argparse
import time

import animat


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("arena", nargs="?", default="two-rooms", help="a preset or arena spec")
    ap.add_argument("--steps", type=int, default=2000)
    args = ap.parse_args()
    world = animat.World(animat.Arena.preset(args.arena), seed=0, dt=0.05)
    t0 = time.perf_counter()
    animat.simulate(world, animat.RandomWalk(seed=0), args.steps, camera_every=1, progress=False)
    print(f"{args.arena}: {args.steps / (time.perf_counter() - t0):,.0f} steps/s")


if __name__ == "__main__":
    main()
