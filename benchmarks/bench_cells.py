"""Cell populations beside RatInABox 1.15, in the same run, on one core.

Run from the repository root with the project's venv (`pip install ratinabox==1.15.0`
there for the comparison; without it only animat's numbers are printed):

    .venv/bin/python benchmarks/bench_cells.py [--quick]

Pins itself to one core and sets RAYON_NUM_THREADS=1 before importing animat. The room
is 7 × 7 m with four interior walls, in both libraries. Measures:

- the loop with 100 place cells: animat's `simulate` (world, random walk, 100 geodesic
  Gaussian place cells recorded every step) against RatInABox's `Agent.update()` +
  `PlaceCells.update()` (its default geodesic geometry), steps per second;
- the rate map of 100 place cells at 5 cm, and of 100 boundary vector cells (animat;
  RatInABox's place-cell map with `get_state(evaluate_at="all")`);
- the memory of recording 1,000 place cells over 20,000 steps (peak resident growth of a
  fresh process, so it counts every byte the run held).
See docs/performance.md, "Cell populations".
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

os.environ.setdefault("RAYON_NUM_THREADS", "1")
if hasattr(os, "sched_setaffinity"):
    try:
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    except OSError:
        pass

import numpy as np  # noqa: E402

import animat  # noqa: E402
from animat.cells import BoundaryVectorCells, PlaceCells  # noqa: E402

WALLS = [((1.5, 1.5), (1.5, 4.0)), ((3.5, 5.5), (6.0, 5.5)), ((5.0, 1.0), (5.0, 3.0))]
WALLS += [((2.5, 3.5), (4.0, 3.5))]


def room() -> animat.Arena:
    walls = "".join(
        f"[[walls]]\nfrom = [{a[0]}, {a[1]}]\nto = [{b[0]}, {b[1]}]\n" for a, b in WALLS
    )
    return animat.Arena.parse(
        f"[arena]\nsize = [7.0, 7.0]\n{walls}[robot]\nstart = [3.5, 2.0, 0.0]\n"
    )


def best(f, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def animat_numbers(quick: bool) -> dict[str, float]:
    world = animat.World(room(), seed=0)
    pc = PlaceCells(world, n=100, seed=0)
    steps = 5_000 if quick else 20_000
    walk = animat.RandomWalk(seed=0)
    t = best(lambda: animat.simulate(world, walk, steps, cells=[pc], record_range=False), 3)
    out = {"loop steps/s": steps / t}
    out["place map ms"] = 1e3 * best(lambda: pc.rate_map(world, 0.05, threads=1), 5)
    bvc = BoundaryVectorCells(world, n=100, seed=0)
    out["bvc map ms"] = 1e3 * best(lambda: bvc.rate_map(world, 0.05, threads=1), 3)
    return out


MEMORY_CHILD = """
import os, sys
sys.path.insert(0, {bench!r})
os.environ["RAYON_NUM_THREADS"] = "1"
import bench_cells, animat
from animat.cells import PlaceCells

def hwm():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) * 1024

world = animat.World(bench_cells.room(), seed=0)
pc = PlaceCells(world, n=1000, seed=0, wall_geometry="euclidean")
before = hwm()
trace = animat.simulate(world, animat.RandomWalk(seed=0), 20_000, cells=[pc], record_range=False)
print(hwm() - before)
"""


def memory_mib() -> float:
    here = os.path.dirname(os.path.abspath(__file__))
    code = MEMORY_CHILD.format(bench=here)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return int(out.stdout.split()[-1]) / 2**20


def ratinabox_numbers(quick: bool) -> dict[str, float] | None:
    try:
        from ratinabox.Agent import Agent
        from ratinabox.Environment import Environment
        from ratinabox.Neurons import PlaceCells as RiabPlaceCells
    except ImportError:
        return None
    # Its rate maps are evaluated on the environment's grid: 5 cm, as animat's below (the
    # default 1 cm grid with four walls' line of sight needs more than 24 GiB).
    env = Environment(params={"scale": 7.0, "aspect": 1.0, "dx": 0.05})
    for a, b in WALLS:
        env.add_wall(np.array([a, b]))
    agent = Agent(env)
    agent.pos = np.array([3.5, 2.0])
    pcs = RiabPlaceCells(agent, params={"n": 100, "widths": 0.2})
    steps = 500 if quick else 2_000

    def loop() -> None:
        for _ in range(steps):
            agent.update()
            pcs.update()

    out = {"loop steps/s": steps / best(loop, 1)}
    out["place map ms"] = 1e3 * best(lambda: pcs.get_state(evaluate_at="all"), 1)
    return out


def main() -> None:
    quick = "--quick" in sys.argv
    ours = animat_numbers(quick)
    ours["memory MiB (1000 cells x 20000 steps)"] = memory_mib()
    theirs = ratinabox_numbers(quick)
    print(f"{'measure':<40} {'animat':>12} {'RatInABox':>12} {'ratio':>8}")
    for k, v in ours.items():
        t = theirs.get(k) if theirs else None
        if t is None:
            print(f"{k:<40} {v:12.2f} {'-':>12} {'-':>8}")
        else:
            ratio = v / t if "steps/s" in k else t / v
            print(f"{k:<40} {v:12.2f} {t:12.2f} {ratio:7.0f}x")


if __name__ == "__main__":
    main()
