"""Train PPO (stable-baselines3) on `animat/Navigate-v0` with the native vector env, save its
learning curve, then run the trained agent and a paper-style brain through the same loop.

    .venv/bin/python -m pip install -e '.[rl]'     # stable-baselines3 (and torch)
    .venv/bin/python examples/ppo_navigate.py --timesteps 200000 --out runs/ppo

The task: `open-field`, a goal of 0.4 m drawn per episode over the reachable free space at
least 1.5 m from the start; the agent observes its 8 infrared range readings and the goal's
position in its own frame (`goal_vector`); the reward is 10 on reaching the goal, 1 per
metre of geodesic progress, -0.05 per step touching an obstacle and -0.005 per step;
episodes are truncated at 500 steps. Writes `learning_curve.png`, `learning_curve.csv`
and `ppo_navigate.zip` (the model) into `--out`.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
from typing import Any

import gymnasium
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from stable_baselines3 import PPO  # noqa: E402

import animat  # noqa: E402
import animat.gym  # noqa: E402
from animat.gym import BrainPolicy  # noqa: E402
from animat.gym.sb3 import SB3Vector  # noqa: E402

TASK: dict[str, Any] = dict(
    arena="open-field",
    observations=("range", "goal_vector"),
    goal_radius=0.4,
    min_goal_distance=1.5,
    goal_reward=10.0,
    shaping=1.0,
    contact_penalty=0.05,
    time_cost=0.005,
)
MAX_STEPS = 500


def evaluate(policy: Any, episodes: int, seed: int) -> tuple[float, float]:
    """Success rate and mean return of `policy(obs, env) -> action` over `episodes` single-env
    episodes (the same seeds for every policy)."""
    env = gymnasium.make(animat.gym.ENV_ID, max_episode_steps=MAX_STEPS, **TASK)
    successes, returns = 0, []
    obs, _ = env.reset(seed=seed)
    act = policy(env)
    for _ in range(episodes):
        total, done = 0.0, False
        while not done:
            obs, r, terminated, truncated, _ = env.step(act(obs))
            total += r
            done = terminated or truncated
        successes += int(terminated)
        returns.append(total)
        obs, _ = env.reset()
    return successes / episodes, float(np.mean(returns))


def plot(episodes: list[tuple[int, float, int, bool]], path: Path, window: int = 100) -> None:
    steps = np.array([e[0] for e in episodes])
    returns = np.array([e[1] for e in episodes])
    success = np.array([e[3] for e in episodes], dtype=float)
    k = min(window, len(episodes))
    kernel = np.ones(k) / k
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a.plot(steps, returns, ".", ms=2, alpha=0.25, color="0.5", label="episode")
    a.plot(steps[k - 1 :], np.convolve(returns, kernel, "valid"), color="C0", label=f"mean of {k}")
    a.set_ylabel("return")
    a.legend(loc="lower right")
    b.plot(steps[k - 1 :], np.convolve(success, kernel, "valid"), color="C2")
    b.set_ylabel(f"goal reached (mean of {k})")
    b.set_ylim(-0.02, 1.02)
    b.set_xlabel("environment steps")
    a.set_title("PPO on animat/Navigate-v0 (open-field, range + goal_vector)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--timesteps", type=int, default=200_000)
    parser.add_argument("--num-envs", type=int, default=16)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--eval-episodes", type=int, default=50)
    parser.add_argument("--out", type=Path, default=Path("runs/ppo_navigate"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    envs = SB3Vector(args.num_envs, seed=args.seed, max_episode_steps=MAX_STEPS, **TASK)
    model = PPO(
        "MultiInputPolicy", envs, n_steps=128, batch_size=512, gamma=0.99, seed=args.seed, verbose=0
    )
    model.learn(total_timesteps=args.timesteps)
    model.save(args.out / "ppo_navigate.zip")

    with open(args.out / "learning_curve.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["timesteps", "return", "length", "reached_goal"])
        w.writerows(envs.episodes)
    plot(envs.episodes, args.out / "learning_curve.png")

    def ppo(env: Any) -> Any:
        return lambda obs: model.predict(obs, deterministic=True)[0]

    def random_walk(env: Any) -> Any:
        return BrainPolicy(animat.RandomWalk(seed=args.seed), env)

    for name, policy in (("PPO", ppo), ("RandomWalk brain", random_walk)):
        rate, mean = evaluate(policy, args.eval_episodes, seed=1000 + args.seed)
        print(
            f"{name:18} goal reached in {rate:.0%} of {args.eval_episodes} episodes, "
            f"mean return {mean:.2f}"
        )
    print(f"wrote {args.out / 'learning_curve.png'}")


if __name__ == "__main__":
    main()
