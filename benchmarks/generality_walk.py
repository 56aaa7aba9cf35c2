"""Generality of the walks: coverage of the reachable free space on generated arenas.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/generality_walk.py                 # seeds 100-109
    .venv/bin/python benchmarks/generality_walk.py --seeds 0:10 --per-m2 60
    .venv/bin/python benchmarks/generality_walk.py --json walk.json

For each family (`rooms` of 2-4 rooms in turn, `clutter`, `maze`) and seed it walks
`RandomWalk` for `--per-m2` simulated seconds per square metre of reachable free space
(by default 120, `animat run explore`'s default walk; each row is `animat run explore
--arena SPEC --seed SEED --set protocol.seconds_per_m2=S`), and prints the coverage of
that space (10 cm cells) and the longest unbroken contact (s; a run of steps with the
bump sensor on, so the longest contact with any one obstacle is at most that). Issue 13's
targets: coverage >= 0.8 and no contact with the same obstacle for more than 10 s.
"""

from __future__ import annotations

import argparse
import json
import statistics

import animat
from animat.experiments.explore import SECONDS_PER_M2

ROOMS = {2: "rows=1,cols=2", 3: "rows=1,cols=3,door_at=alternate", 4: "rows=2,cols=2"}


def spec(family: str, seed: int, k: int) -> str:
    """The k-th arena of a family."""
    if family == "rooms":
        return f"generated:rooms:{seed}:{ROOMS[2 + k % 3]}"
    return f"generated:{family}:{seed}"


def walk(arena_spec: str, seed: int, per_m2: float) -> dict[str, float]:
    """One walk's coverage and longest contact: `animat run explore` itself."""
    s = animat.run(
        "explore",
        arena=arena_spec,
        seed=seed,
        protocol={"seconds_per_m2": per_m2},
        progress=False,
    )
    return {
        "area_m2": s["explore.free_area_m2"],
        "walk_s": s["explore.sim_time_s"],
        "coverage": s["explore.coverage"],
        "contact_s": s["explore.longest_contact_s"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100:110")
    ap.add_argument("--per-m2", type=float, default=SECONDS_PER_M2, help="walk seconds per m²")
    ap.add_argument("--families", default="rooms,clutter,maze")
    ap.add_argument("--json", help="also write every row here")
    args = ap.parse_args()
    a, _, b = args.seeds.partition(":")
    seeds = list(range(int(a), int(b))) if b else [int(a)]
    print(
        f"{'family':<8} {'seed':>5} {'area m2':>8} {'walk s':>7} {'coverage':>9} {'contact s':>10}"
    )
    rows = []
    for family in args.families.split(","):
        covs, contacts = [], []
        for k, seed in enumerate(seeds):
            r = walk(spec(family, seed, k), seed, args.per_m2)
            rows.append({"family": family, "seed": seed, "brain": "RandomWalk", **r})
            covs.append(r["coverage"])
            contacts.append(r["contact_s"])
            print(
                f"{family:<8} {seed:>5} {r['area_m2']:8.1f} {r['walk_s']:7.0f} "
                f"{r['coverage']:9.3f} {r['contact_s']:10.2f}"
            )
        print(
            f"{family:<8} {'all':>5} coverage {statistics.mean(covs):.3f} ± "
            f"{statistics.pstdev(covs):.3f} (min {min(covs):.3f}); longest contact "
            f"{max(contacts):.2f} s"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
