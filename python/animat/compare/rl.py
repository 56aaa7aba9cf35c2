"""The comparison's reinforcement-learning baseline: PPO (stable-baselines3, the `rl`
extra) trained through the Gymnasium env on each task's arena and goal, then run in the
task's trials as a brain.

`PPOPolicy` observes what `animat/Navigate-v0` gives it with `observations=("range",
"goal_vector")`: the range readings and the goal in its own frame (it reads its true
pose, as the env's `goal_vector` does). Its adapter trains it when the task makes the goal
known (`timesteps` env steps on `envs` native worlds, starts drawn over the reachable
free space at least `min_goal_distance` m from the goal, the reward of the gym tutorial's
PPO), and reports the training budget: `training_env_steps`, and `learning_min` counts
the training's simulated time. Run it with `benchmarks/compare_ppo.py`, not in the tests
(training takes a minute or more per run).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from animat.compare.adapters import Adapter, register
from animat.config import parameter_error

__all__ = ["PPOAdapter", "PPOPolicy"]

#: The task's reward and episodes, as `examples/ppo_navigate.py` trains them.
REWARD = dict(goal_reward=10.0, shaping=1.0, contact_penalty=0.05, time_cost=0.005)


class PPOPolicy:
    """PPO's policy as a brain: range readings and the goal vector in, (forward, turn) out.

    Args:
        seed: Seeds the training (PPO's and the env's).
        timesteps: The training budget (env steps).
        envs: Native worlds stepped together while training.
        max_episode_steps: A training episode's longest (steps).
        min_goal_distance: Training starts are at least this far from the goal (m).
    """

    name = "ppo"
    needs = ("position", "range")

    def __init__(
        self,
        *,
        seed: int | None = None,
        timesteps: int = 200_000,
        envs: int = 16,
        max_episode_steps: int = 500,
        min_goal_distance: float = 1.5,
    ) -> None:
        for field, v in (
            ("timesteps", timesteps),
            ("envs", envs),
            ("max_episode_steps", max_episode_steps),
        ):
            if isinstance(v, bool) or not isinstance(v, int) or v <= 0:
                raise parameter_error(field, f"must be a positive integer, got {v!r}")
        # torch and numpy take 32-bit seeds; the run seeds brains with 64 bits.
        self.seed = 0 if seed is None else int(seed) % 2**32
        self.params = dict(
            timesteps=timesteps,
            envs=envs,
            max_episode_steps=max_episode_steps,
            min_goal_distance=float(min_goal_distance),
        )
        self.model: Any = None
        self.goal: tuple[float, float] | None = None

    def train(self, arena: Any, goal: tuple[float, float], goal_radius: float, dt: float) -> None:
        """Trains PPO on `arena` with the goal fixed at `goal` (m)."""
        from stable_baselines3 import PPO

        from animat.gym.sb3 import SB3Vector

        p = self.params
        envs = SB3Vector(
            p["envs"],
            seed=self.seed,
            max_episode_steps=p["max_episode_steps"],
            arena=arena,
            goal=goal,
            goal_radius=goal_radius,
            min_goal_distance=p["min_goal_distance"],
            observations=("range", "goal_vector"),
            dt=dt,
            **REWARD,
        )
        self.model = PPO(
            "MultiInputPolicy", envs, n_steps=128, batch_size=512, gamma=0.99, seed=self.seed
        )
        self.model.learn(total_timesteps=p["timesteps"])
        self.goal = (float(goal[0]), float(goal[1]))

    def reset(self) -> None:
        """Nothing to forget between trials."""

    def observation(self, senses: Any, goal: tuple[float, float]) -> dict[str, np.ndarray]:
        """What the env would observe: the range readings, and the goal in the robot's
        frame (x ahead, y to its left; m)."""
        x, y, h = senses.position
        dx, dy = goal[0] - x, goal[1] - y
        c, s = np.cos(h), np.sin(h)
        return {
            "range": np.concatenate([np.asarray(v, np.float32) for v in senses.range.values()]),
            "goal_vector": np.array([c * dx + s * dy, -s * dx + c * dy], np.float32),
        }

    def step(self, senses: Any) -> tuple[float, float]:
        """The policy's action for these senses (deterministic); still before training."""
        if self.model is None or self.goal is None:
            return (0.0, 0.0)
        action, _ = self.model.predict(self.observation(senses, self.goal), deterministic=True)
        return (float(action[0]), float(action[1]))


class PPOAdapter(Adapter):
    """Trains the policy when the goal is known (it learns nothing from the walk)."""

    implements = frozenset({"goal", "reset"})

    def set_goal(self, world: Any, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        self.brain.train(world.arena, goal, self.run.protocol.goal_radius, world.dt)

    def training_s(self) -> float:
        return self.brain.params["timesteps"] * self.run.config.dt

    def training_steps(self) -> int | None:
        return int(self.brain.params["timesteps"])

    @classmethod
    def unable(cls, task: str) -> str | None:
        if task in ("two-needs", "goal-moved", "new-obstacle"):
            return "trained for one fixed goal in an unchanging arena (retraining is left to do)"
        return None


register("animat.compare.rl:PPOPolicy", PPOAdapter)
