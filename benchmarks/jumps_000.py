"""Paper 000's learned map against the arena: the transitions between places that lie far
apart along the free path ("jumps", learned when a view there looked like a place
elsewhere), from a finished `animat run homing` folder.

    .venv/bin/python benchmarks/jumps_000.py RUN_FOLDER [RUN_FOLDER ...] [--jump 1.5]
    .venv/bin/python benchmarks/jumps_000.py RUN_FOLDER --figure jumps.png

Each place cell is put at the peak of its field (`brain_rate_map` at 10 cm, heading 0).
An effective transition A -> B (A != B) is a jump when the geodesic distance between the
peaks of A and B exceeds `--jump` m: the robot crosses a place in 4-5 iterations, so two
places it passes in a row lie well under a metre apart. Prints, per run, the transitions,
the jumps, the fraction of the free points whose winning place peaks farther than
`--jump` away, and the run's homing success. With `--figure`, draws the first run's map
from above: the free space, each place at its peak, its transitions (jumps in red), the
goal and where each failed homing trial ended. See docs/reproduction.md, Paper 000.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import animat
from animat.cells import brain_rate_map


def jumps(
    folder: Path, jump: float, res: float = 0.1, figure: Path | None = None
) -> dict[str, float]:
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
    if figure is not None:
        draw(folder, world, peaks, [(a, b, far(a, b)) for a, b in pairs], summary, figure)
    return {
        "places": n,
        "transitions": len(pairs),
        "jumps": jumped,
        "misplaced": float(misplaced),
        "success": summary.get("homing.success_rate", float("nan")),
    }


def draw(
    folder: Path,
    world: animat.World,
    peaks: np.ndarray,
    pairs: list[tuple[int, int, bool]],
    summary: dict,
    path: Path,
) -> None:
    """The map from above: places at their peaks, transitions, jumps in red, the goal and
    the ends of the failed trials."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = 0.05
    free = world.free_space(resolution=res)
    ny, nx = free.shape
    fig, ax = plt.subplots(figsize=(max(4.0, nx * res * 0.9), max(3.0, ny * res * 0.9) + 0.6))
    ax.imshow(
        free,
        origin="lower",
        extent=(0, nx * res, 0, ny * res),
        cmap="Greys_r",
        vmin=-1.5,
        vmax=1,
        interpolation="nearest",
    )
    for a, b, jumped in sorted(pairs, key=lambda p: p[2]):
        (x0, y0), (x1, y1) = peaks[a], peaks[b]
        style = (
            {"color": "#c0392b", "lw": 0.8, "alpha": 0.8}
            if jumped
            else {"color": "#2e86c1", "lw": 0.4, "alpha": 0.5}
        )
        ax.plot((x0, x1), (y0, y1), **style)
    ax.plot(peaks[:, 0], peaks[:, 1], ".", color="#1f3a93", ms=2.5)
    trials = json.loads((folder / "trials.json").read_text())
    ends = np.array([t["end"][:2] for t in trials if not t["success"]]).reshape(-1, 2)
    ax.plot(
        ends[:, 0],
        ends[:, 1],
        "x",
        color="#e67e22",
        ms=7,
        mew=2,
        label=f"end of a failed trial ({len(ends)} of {len(trials)})",
    )
    goal = summary.get("goal")
    if goal:
        ax.plot(goal[0], goal[1], "*", color="#f1c40f", mec="k", ms=14, label="goal")
    ax.plot([], [], color="#c0392b", label=f"jump ({sum(p[2] for p in pairs)})")
    ax.plot([], [], color="#2e86c1", label=f"transition ({len(pairs)})")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(
        f"{summary.get('arena', folder.name)}, {summary.get('front_end', '')}, "
        f"seed {summary.get('seed', '')}: success {summary.get('homing.success_rate', 0):.2f}",
        fontsize=9,
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--jump", type=float, default=1.5, help="m along the free path")
    ap.add_argument("--figure", type=Path, help="draw the first run's map to this PNG")
    args = ap.parse_args()
    head = ("run", "places", "transitions", "jumps", "misplaced", "success")
    print(f"{head[0]:<28} " + " ".join(f"{h:>11}" for h in head[1:]))
    for k, folder in enumerate(args.runs):
        r = jumps(folder, args.jump, figure=args.figure if k == 0 else None)
        print(
            f"{folder.name:<28} {r['places']:>11} {r['transitions']:>11} {r['jumps']:>11} "
            f"{r['misplaced']:>11.3f} {r['success']:>11.2f}"
        )


if __name__ == "__main__":
    main()
