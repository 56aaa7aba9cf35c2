"""Paper 000's learned map against the arena: the transitions between places that lie far
apart along the free path ("jumps", learned when a view there looked like a place
elsewhere), from a finished `animat run homing` folder.

    .venv/bin/python benchmarks/jumps_000.py RUN_FOLDER [RUN_FOLDER ...] [--jump 1.5]

Each place cell is put at the peak of its field (`brain_rate_map` at 10 cm, heading 0).
An effective transition A -> B (A != B) is a jump when the geodesic distance between the
peaks of A and B exceeds `--jump` m: the robot crosses a place in 4-5 iterations, so two
places it passes in a row lie well under a metre apart. Prints, per run, the transitions,
the jumps, the fraction of the free points whose winning place peaks farther than
`--jump` away, and the run's homing success. See docs/reproduction.md, Paper 000.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import animat
from animat.cells import brain_rate_map


def jumps(folder: Path, jump: float, res: float = 0.1) -> dict[str, float]:
    """The jumps of one run's map."""
    brain = animat.TransitionBrain.load(folder / "brain.json")
    world = animat.World(animat.Arena.load(folder / "arena.toml"), seed=0)
    m = brain_rate_map(world, brain, res)
    n, ny, nx = m.shape
    filled = np.where(np.isnan(m), -1.0, m)
    flat = filled.reshape(n, -1).argmax(axis=1)
    peaks = np.stack([(flat % nx + 0.5) * res, (flat // nx + 0.5) * res], axis=1)
    apart: dict[tuple[int, int], float] = {}

    def far(a: int, b: int) -> bool:
        key = (min(a, b), max(a, b))
        if key not in apart:
            apart[key] = world.geodesic_distance(tuple(peaks[a]), tuple(peaks[b]))
        return apart[key] > jump

    pairs = [(int(a), int(b)) for a, b in brain.transition_pairs() if a != b]
    jumped = sum(far(a, b) for a, b in pairs)
    free = ~np.isnan(m[0])
    winner = filled.argmax(axis=0)
    points = np.argwhere(free)
    sample = points[:: max(1, len(points) // 400)]
    misplaced = np.mean(
        [
            world.geodesic_distance(
                ((ix + 0.5) * res, (iy + 0.5) * res), tuple(peaks[winner[iy, ix]])
            )
            > jump
            for iy, ix in sample
        ]
    )
    summary = json.loads((folder / "summary.json").read_text())
    return {
        "places": n,
        "transitions": len(pairs),
        "jumps": jumped,
        "misplaced": float(misplaced),
        "success": summary.get("homing.success_rate", float("nan")),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--jump", type=float, default=1.5, help="m along the free path")
    args = ap.parse_args()
    head = ("run", "places", "transitions", "jumps", "misplaced", "success")
    print(f"{head[0]:<28} " + " ".join(f"{h:>11}" for h in head[1:]))
    for folder in args.runs:
        r = jumps(folder, args.jump)
        print(
            f"{folder.name:<28} {r['places']:>11} {r['transitions']:>11} {r['jumps']:>11} "
            f"{r['misplaced']:>11.3f} {r['success']:>11.2f}"
        )


if __name__ == "__main__":
    main()
