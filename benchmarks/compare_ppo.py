"""The comparison's RL row: PPO (stable-baselines3) trained through the Gymnasium env on
each task's arena and goal, beside the baselines and the paper brains, in one table.

    pip install 'animat[rl]'       # stable-baselines3 and torch
    .venv/bin/python benchmarks/compare_ppo.py [--timesteps 200000] [--retrain 100000] \\
        [--seeds 0:2] [--tasks homing,rooms] [--out runs/compare-ppo]

Each run trains its own PPO when the task makes the goal known (the homing task's goal is
where a random walk ends, as for the other entrants that learn nothing from the walk);
its training budget is the leaderboard's `training_env_steps`, its simulated time counted
in `learning_min`. On the changing tasks (`goal-moved`, `new-obstacle`) it trains on
`--retrain` env steps after the change; on `two-needs` it trains one network per need.
See docs/comparison.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import animat.compare.rl  # noqa: F401  (registers PPO's adapter)
from animat.compare import ENTRANTS, compare


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=200_000)
    ap.add_argument("--retrain", type=int, default=100_000, help="env steps after a change")
    ap.add_argument("--seeds", default="0:2")
    ap.add_argument("--tasks", default="homing,rooms")
    ap.add_argument(
        "--brains",
        default="RandomWalk,Oracle,TransitionBrain/landmarks,MapBrain/landmarks,PerAcBrain/landmarks",
        help="the other entrants",
    )
    ap.add_argument("--out", type=Path, default=Path("runs/compare-ppo"))
    args = ap.parse_args()
    name = f"PPO/{args.timesteps}"
    ENTRANTS[name] = {
        "class": "animat.compare.rl:PPOPolicy",
        "timesteps": args.timesteps,
        "retrain_timesteps": args.retrain,
    }
    compare(
        tasks=args.tasks.split(","),
        brains=[*args.brains.split(","), name],
        seeds=args.seeds,
        workers=1,
        out=args.out,
    )
    print((args.out / "leaderboard.md").read_text())


if __name__ == "__main__":
    main()
