"""`VectorNavigate` as a stable-baselines3 `VecEnv` (needs the `rl` extra:
`pip install 'animat[rl]'`): `SB3Vector(16, seed=0, max_episode_steps=500, **task)` with
the keywords of `VectorNavigate` as `task`."""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from animat.gym.vector import VectorNavigate

__all__ = ["SB3Vector"]


class SB3Vector(VecEnv):
    """`VectorNavigate` as a stable-baselines3 `VecEnv`: SB3 resets ended worlds within the
    step and wants their last observation in ``info["terminal_observation"]``, which is
    Gymnasium's ``SAME_STEP`` autoreset. Records each finished episode's return."""

    def __init__(self, num_envs: int, seed: int, max_episode_steps: int, **task: Any) -> None:
        self.envs = VectorNavigate(
            num_envs,
            max_episode_steps=max_episode_steps,
            autoreset_mode="SameStep",
            copy=True,
            **task,
        )
        super().__init__(
            num_envs, self.envs.single_observation_space, self.envs.single_action_space
        )
        self._seed, self._actions = seed, None
        self._returns = np.zeros(num_envs)
        self._lengths = np.zeros(num_envs, dtype=int)
        self.timesteps = 0
        #: (timesteps so far, return, length, reached the goal) of each finished episode.
        self.episodes: list[tuple[int, float, int, bool]] = []

    def reset(self) -> dict[str, np.ndarray]:
        obs, _ = self.envs.reset(seed=self._seed)
        self._returns[:], self._lengths[:] = 0.0, 0
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32)

    def step_wait(self) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, list[dict]]:
        obs, rewards, terminated, truncated, info = self.envs.step(self._actions)
        self.timesteps += self.num_envs
        self._returns += rewards
        self._lengths += 1
        dones = terminated | truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(dones):
            infos[i]["terminal_observation"] = info["final_obs"][i]
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            self.episodes.append(
                (
                    self.timesteps,
                    float(self._returns[i]),
                    int(self._lengths[i]),
                    bool(terminated[i]),
                )
            )
            self._returns[i], self._lengths[i] = 0.0, 0
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.envs.close()

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self.envs, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self.envs, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kw: Any) -> list:
        return [getattr(self.envs, method_name)(*args, **kw)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)
