"""The comparison's reinforcement-learning baseline: PPO (stable-baselines3, the `rl`
extra) trained through the Gymnasium env on each task's arena and goal, then run in the
task's trials as a brain.

`PPOPolicy` observes what `animat/Navigate-v0` gives it with `observations=("range",
"goal_vector")`: the range readings and the goal in its own frame (it reads its true
pose, as the env's `goal_vector` does). Its adapter trains it when the task makes the goal
known (`timesteps` env steps on `envs` native worlds, starts drawn over the reachable
free space at least `min_goal_distance` m from the goal, the reward of the gym tutorial's
PPO), and reports the training budget: `training_env_steps`, and `learning_min` counts
the training's simulated time.

After a change it re-learns as an RL agent does, by training on: when the goal moves,
and when an obstacle is added (on the arena with the obstacle), the same network trains
`retrain_timesteps` more env steps on the changed task; the budget so spent is part of
`training_env_steps`. For two needs it trains one network per need's goal (each with the
full budget) and the motivated need picks which acts. Run it with
`benchmarks/compare_ppo.py`, not in the tests (training takes a minute or more per run).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from animat._animat import Arena
from animat.compare.adapters import Adapter, _teleported, register
from animat.config import parameter_error
from animat.experiments.common import arena_error

__all__ = ["PPOAdapter", "PPOPolicy", "with_walls"]

#: The task's reward and episodes, as `examples/ppo_navigate.py` trains them.
REWARD = dict(goal_reward=10.0, shaping=1.0, contact_penalty=0.05, time_cost=0.005)
#: A goal's key among the policy's networks (mm, so a float's last bits do not matter).
Key = tuple[int, int]


def _key(goal: tuple[float, float]) -> Key:
    return (round(goal[0] * 1000), round(goal[1] * 1000))


def with_walls(arena: Arena, walls: list[tuple[Any, Any, float]]) -> Arena:
    """`arena` with `walls` ((start, end, thickness), m) added as walls of its own: the
    arena a world with those obstacles added stands in, for training envs. An arena's
    wall may not pass through a pillar (an obstacle may), so the stretch of a wall
    within a pillar's radius plus half its thickness is left out: the pillar fills it."""
    data = arena.to_dict()
    pillars = [
        (np.asarray(lm["at"], float), float(lm["radius"]))
        for lm in data.get("landmarks", [])
        if lm.get("kind") == "pillar"
    ]
    added = []
    for a, b, t in walls:
        a, b = np.asarray(a, float), np.asarray(b, float)
        for lo, hi in _outside(a, b, [(c, r + t / 2 + 1e-6) for c, r in pillars]):
            p, q = a + lo * (b - a), a + hi * (b - a)
            added.append({"from": p.tolist(), "to": q.tolist(), "thickness": float(t)})
    data["walls"] = [*data.get("walls", []), *added]
    return Arena.from_dict(data)


def _outside(a: np.ndarray, b: np.ndarray, discs: list[tuple[np.ndarray, float]]) -> list:
    """The stretches [lo, hi] of the segment a-b (as fractions, each at least 1 mm long)
    outside every disc (centre, radius)."""
    d = b - a
    length2 = float(d @ d)
    cuts = []
    for c, radius in discs:
        # |a + s d - c|^2 = radius^2, a quadratic in s.
        f = a - c
        qb, qc = float(f @ d), float(f @ f) - radius * radius
        disc = qb * qb - length2 * qc
        if disc > 0:
            root = np.sqrt(disc)
            cuts.append(((-qb - root) / length2, (-qb + root) / length2))
    pieces, start = [], 0.0
    for lo, hi in sorted(cuts):
        if lo > start:
            pieces.append((start, min(lo, 1.0)))
        start = max(start, hi)
    if start < 1.0:
        pieces.append((start, 1.0))
    least = 1e-3 / max(np.sqrt(length2), 1e-12)
    return [(lo, hi) for lo, hi in pieces if hi - lo >= least]


class PPOPolicy:
    """PPO's policy as a brain: range readings and the goal vector in, (forward, turn) out.

    Args:
        seed: Seeds the training (PPO's and the env's).
        timesteps: The training budget for a new goal (env steps).
        retrain_timesteps: The budget of re-learning after a change (env steps).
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
        retrain_timesteps: int = 100_000,
        envs: int = 16,
        max_episode_steps: int = 500,
        min_goal_distance: float = 1.5,
    ) -> None:
        for field, v in (
            ("timesteps", timesteps),
            ("retrain_timesteps", retrain_timesteps),
            ("envs", envs),
            ("max_episode_steps", max_episode_steps),
        ):
            if isinstance(v, bool) or not isinstance(v, int) or v <= 0:
                raise parameter_error(field, f"must be a positive integer, got {v!r}")
        if not np.isfinite(min_goal_distance) or min_goal_distance < 0:
            raise parameter_error(
                "min_goal_distance", f"must be a finite distance >= 0 m, got {min_goal_distance!r}"
            )
        # torch and numpy take 32-bit seeds; the run seeds brains with 64 bits.
        self.seed = 0 if seed is None else int(seed) % 2**32
        self.params = dict(
            timesteps=timesteps,
            retrain_timesteps=retrain_timesteps,
            envs=envs,
            max_episode_steps=max_episode_steps,
            min_goal_distance=float(min_goal_distance),
        )
        #: The networks, by goal (one per need's goal; one when the goal moves on).
        self.models: dict[Key, Any] = {}
        self.goal: tuple[float, float] | None = None
        #: Env steps trained so far, re-learning included.
        self.trained = 0

    def _envs(self, arena: Any, goal: tuple[float, float], goal_radius: float, dt: float) -> Any:
        from animat.gym.sb3 import SB3Vector

        p = self.params
        return SB3Vector(
            p["envs"],
            seed=self.seed + self.trained,
            max_episode_steps=p["max_episode_steps"],
            arena=arena,
            goal=goal,
            goal_radius=goal_radius,
            min_goal_distance=p["min_goal_distance"],
            observations=("range", "goal_vector"),
            dt=dt,
            **REWARD,
        )

    def train(self, arena: Any, goal: tuple[float, float], goal_radius: float, dt: float) -> None:
        """Trains a new network on `arena` with the goal fixed at `goal` (m), `timesteps`
        env steps; it acts from now on (and for `goal` when needs choose)."""
        from stable_baselines3 import PPO

        envs = self._envs(arena, goal, goal_radius, dt)
        model = PPO(
            "MultiInputPolicy", envs, n_steps=128, batch_size=512, gamma=0.99, seed=self.seed
        )
        model.learn(total_timesteps=self.params["timesteps"])
        self.trained += self.params["timesteps"]
        self.goal = (float(goal[0]), float(goal[1]))
        self.models[_key(self.goal)] = model

    def retrain(self, arena: Any, goal: tuple[float, float], goal_radius: float, dt: float) -> None:
        """Re-learns after a change: the acting network trains `retrain_timesteps` more
        env steps on `arena` with the goal at `goal` (m); a new one if none acts yet."""
        model = self.models.get(_key(self.goal)) if self.goal is not None else None
        if model is None:
            self.train(arena, goal, goal_radius, dt)
            return
        model.set_env(self._envs(arena, goal, goal_radius, dt))
        steps = self.params["retrain_timesteps"]
        model.learn(total_timesteps=steps, reset_num_timesteps=False)
        self.trained += steps
        del self.models[_key(self.goal)]
        self.goal = (float(goal[0]), float(goal[1]))
        self.models[_key(self.goal)] = model

    def act_for(self, goal: tuple[float, float]) -> None:
        """The network trained for `goal` acts from now on."""
        if _key(goal) not in self.models:
            raise parameter_error("goal", f"no network was trained for {goal}")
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
        """The acting network's action for these senses (deterministic); still before
        training."""
        model = self.models.get(_key(self.goal)) if self.goal is not None else None
        if model is None or self.goal is None:
            return (0.0, 0.0)
        action, _ = model.predict(self.observation(senses, self.goal), deterministic=True)
        return (float(action[0]), float(action[1]))


class PPOAdapter(Adapter):
    """Trains the policy when the goal is known (it learns nothing from the walk), trains
    it on after a change, and one network per need."""

    implements = frozenset({"goal", "motivation", "reset"})

    def __init__(self, run: Any, brain: Any) -> None:
        super().__init__(run, brain)
        #: Obstacles added to the task's world: (start, end, thickness).
        self.added: list[tuple[Any, Any, float]] = []

    def _arena(self, world: Any) -> Any:
        return with_walls(world.arena, self.added) if self.added else world.arena

    def set_goal(self, world: Any, goal: tuple[float, float], zone: int | None) -> None:
        super().set_goal(world, goal, zone)
        self.brain.train(self._arena(world), goal, self.run.protocol.goal_radius, world.dt)

    def move_goal(self, world: Any, goal: tuple[float, float]) -> None:
        if not _teleported(world, goal):
            raise arena_error("protocol.move_distance", f"the robot does not fit at {goal}")
        self._retrain(world, goal)

    def _retrain(self, world: Any, goal: tuple[float, float]) -> None:
        self.goal = goal
        self.brain.retrain(self._arena(world), goal, self.run.protocol.goal_radius, world.dt)

    def world_changed(self, world: Any, added: list[tuple[Any, Any, float]]) -> None:
        self.added.extend(added)
        if self.goal is not None:
            self._retrain(world, self.goal)

    def set_needs(self, world: Any, goals: list[tuple[tuple[float, float], int]]) -> None:
        super().set_needs(world, goals)
        for goal, _ in goals:
            self.brain.train(self._arena(world), goal, self.run.protocol.goal_radius, world.dt)

    def motivate_need(self, world: Any, need: int) -> None:
        self.brain.act_for(self.goals[need])

    def training_s(self) -> float:
        return self.brain.trained * self.run.config.dt

    def training_steps(self) -> int | None:
        return int(self.brain.trained)


register("animat.compare.rl:PPOPolicy", PPOAdapter)
