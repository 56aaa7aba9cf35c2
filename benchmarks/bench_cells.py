"""Cell populations beside RatInABox 1.15, in the same run, on one core.

Run from the repository root with the project's venv (RatInABox is a benchmark-only
dependency: `.venv/bin/pip install ratinabox==1.15.3`; without it only animat's numbers
are printed):

    .venv/bin/python benchmarks/bench_cells.py [--quick] [--repeat N]

Pins itself to one core and sets RAYON_NUM_THREADS=1 before importing animat. Two rooms,
the same in both libraries:

- `box`: the issue's configuration (issue 15's targets are these rows): a plain 7 × 7 m
  room, its four walls and nothing else; default place cells (`geodesic`, which with no
  obstacle in the room is the straight distance) and 100 default boundary vector cells;
- `interior`: the same room with four interior walls (harder: geodesic place fields wrap
  around them; RatInABox falls back to line of sight, which it prints).

In each it measures:

- the loop with 100 place cells: animat's `simulate` (world, random walk, the cells
  recorded every step) against RatInABox's `Agent.update()` + `PlaceCells.update()`,
  steps per second; and animat's world and random walk alone, without cells;
- the rate maps of 100 place cells and of 100 boundary vector cells at 5 cm
  (RatInABox's `get_state(evaluate_at="all")` on its grid at 5 cm, its boundary vector
  cells 1,000 positions at a time, since all at once needs more than 8 GiB; in the box
  its place map also at its default 1 cm, the issue's reference);
- the memory of recording 1,000 place cells over 20,000 steps (peak resident growth of a
  fresh process, so it counts every byte the run held).

Times are the best of `--repeat` runs (default 5; RatInABox's slow ones once or twice).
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

#: The rooms: their interior walls.
ROOMS = {"box": [], "interior": WALLS}

#: What each room is called in the table.
LABELS = {
    "box": "plain 7 x 7 m box (issue 15's targets)",
    "interior": "7 x 7 m room with 4 interior walls (harder; no target)",
}


def room(name: str = "interior") -> animat.Arena:
    walls = "".join(
        f"[[walls]]\nfrom = [{a[0]}, {a[1]}]\nto = [{b[0]}, {b[1]}]\n" for a, b in ROOMS[name]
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


def animat_numbers(name: str, quick: bool, repeat: int) -> dict[str, float]:
    world = animat.World(room(name), seed=0)
    pc = PlaceCells(world, n=100, seed=0)
    steps = 5_000 if quick else 20_000
    walk = animat.RandomWalk(seed=0)

    def run(cells: list) -> None:
        animat.simulate(world, walk, steps, cells=cells, record_range=False)

    out = {"loop steps/s": steps / best(lambda: run([pc]), repeat)}
    out["world alone steps/s (no cells)"] = steps / best(lambda: run([]), repeat)
    out["place map 5 cm ms"] = 1e3 * best(lambda: pc.rate_map(world, 0.05, threads=1), repeat)
    bvc = BoundaryVectorCells(world, n=100, seed=0)
    out["bvc map 5 cm ms"] = 1e3 * best(lambda: bvc.rate_map(world, 0.05, threads=1), repeat)
    # A population's first map also finds the grid's reachable points (kept for the next).
    fresh_pc = lambda: PlaceCells(world, n=100, seed=1)  # noqa: E731
    fresh_bvc = lambda: BoundaryVectorCells(world, n=100)  # noqa: E731
    out["first place map 5 cm ms"] = 1e3 * first_map(world, fresh_pc)
    out["first bvc map 5 cm ms"] = 1e3 * first_map(world, fresh_bvc)
    return out


def first_map(world: animat.World, make) -> float:
    """The best over three fresh populations of the time of their first rate map."""
    times = []
    for _ in range(3):
        cells = make()
        t0 = time.perf_counter()
        cells.rate_map(world, 0.05, threads=1)
        times.append(time.perf_counter() - t0)
    return min(times)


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


def ratinabox_numbers(name: str, quick: bool, repeat: int) -> dict[str, float] | None:
    try:
        from ratinabox.Agent import Agent
        from ratinabox.Environment import Environment
        from ratinabox.Neurons import BoundaryVectorCells as RiabBVCs
        from ratinabox.Neurons import PlaceCells as RiabPlaceCells
    except ImportError:
        return None

    def setup(dx: float):
        env = Environment(params={"scale": 7.0, "aspect": 1.0, "dx": dx})
        for a, b in ROOMS[name]:
            env.add_wall(np.array([a, b]))
        agent = Agent(env)
        agent.pos = np.array([3.5, 2.0])
        return agent, RiabPlaceCells(agent, params={"n": 100, "widths": 0.2})

    agent, pcs = setup(0.05)
    steps = 500 if quick else 2_000

    def loop() -> None:
        for _ in range(steps):
            agent.update()
            pcs.update()

    slow = max(1, min(repeat, 2))
    out = {"loop steps/s": steps / best(loop, slow)}
    out["place map 5 cm ms"] = 1e3 * best(lambda: pcs.get_state(evaluate_at="all"), slow)
    # At 1 cm four interior walls' line of sight needs more than 24 GiB: the box only.
    if name == "box" and not quick:
        _, pcs1 = setup(0.01)
        out["place map 1 cm ms"] = 1e3 * best(lambda: pcs1.get_state(evaluate_at="all"), 1)
    bvcs = RiabBVCs(agent, params={"n": 100})
    out["bvc map 5 cm ms"] = 1e3 * best(lambda: in_chunks(bvcs), 1)
    return out


def in_chunks(cells, chunk: int = 1000) -> None:
    """RatInABox's rate map, `chunk` positions at a time: all 19,600 at once needs more than
    8 GiB for 100 boundary vector cells (arrays of positions x 180 rays x cells)."""
    coords = cells.Agent.Environment.flattened_discrete_coords
    for i in range(0, len(coords), chunk):
        cells.get_state(evaluate_at=None, pos=coords[i : i + chunk])


def main() -> None:
    quick = "--quick" in sys.argv
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 5
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")
    print(f"{'measure':<40} {'animat':>12} {'RatInABox':>12} {'ratio':>8}")
    for name in ROOMS:
        ours = animat_numbers(name, quick, repeat)
        theirs = ratinabox_numbers(name, quick, repeat) or {}
        print(f"-- {LABELS[name]}")
        for k in dict.fromkeys([*ours, *theirs]):
            v, t = ours.get(k), theirs.get(k)
            a = "-" if v is None else f"{v:12.2f}"
            b = "-" if t is None else f"{t:12.2f}"
            ratio = "-"
            if v is not None and t is not None:
                ratio = f"{v / t if 'steps/s' in k else t / v:7.0f}x"
            print(f"{k:<40} {a:>12} {b:>12} {ratio:>8}")
    print(f"{'memory MiB (1000 cells x 20000 steps)':<40} {memory_mib():12.2f}")
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")


if __name__ == "__main__":
    main()
