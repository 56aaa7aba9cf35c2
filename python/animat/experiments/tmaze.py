"""`animat run t-maze`: choosing between goals in a T maze (paper 001, Sec. 6, Figs. 14–15).

The `t-maze` preset: the nest A at the bottom of the stem, water alone at the end of the
right arm (B), water and food in the left arm (C). Design (ours, the paper gives no
protocol details):

- The essential variables run in Python (`Essentials`, a port of eq 4 of
  `crates/brain/src/perac/essential.rs` with its default parameters: α = 0.003,
  β = 0.3, γ = 0.0003, x ∈ [0, 100], μ = 0.01, μ' = −0.03, LT = 30, HT = 70,
  viability [10, 120]). Its time unit is one brain iteration (`MapBrain.params
  ["period"]`, 0.5 s), so that a need does not kill the slow (0.15 m/s) robot on its
  way down the arm; δn, δh are 1 inside a food, water zone.
- A `MapBrain` with two motivations (0 food, 1 water); every food zone is a goal zone
  of motivation 0, every water zone of motivation 1 (a goal is discovered when the
  robot stands in the zone). First a random exploration of the maze (no motivation),
  continued until each food and water zone has been discovered.
- Episodes: the robot starts in the nest, having just rested, with both needs under
  LT (food and water levels drawn uniformly in [LT − 10, LT)): both motivations are on,
  at eq 4's graded level (HT − x)/(HT − 10). The levels are stepped along the path and
  the motivations updated every iteration; a need switches off past HT (hysteresis).
  The episode ends when both needs are satisfied or on a timeout; the robot then
  "goes home to rest" (a teleport back to the nest). The map keeps learning (eq 3).
- A crossing: entering an arm, the left arm being x < 2.5 and the right x > 3.5 with
  y > 3.2 (the corridor faces of the stem and arms). The choice of an episode is the
  first arm entered. `tmaze.both_arm_fraction_last_quarter`: the fraction of the last
  quarter of the episodes whose choice was the arm with both food and water.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from animat._animat import Arena, MapBrain, ParameterError, World
from animat.experiments.common import resolve_arena, split_seed
from animat.runfolder import RunFolder, flat_table, toml_table
from animat.sim import simulate

__all__ = ["Essentials", "arm_of", "tmaze"]

#: The stem's corridor faces and the arms' south face (m), from the preset.
STEM_X = (2.5, 3.5)
ARM_Y = 3.2


@dataclass
class Essentials:
    """Eq 4 for food (n) and water (h), the defaults of `essential.rs`; exact steps."""

    alpha: float = 0.003
    beta: float = 0.3
    gamma: float = 0.0003
    x_max: float = 100.0
    x_min: float = 0.0
    mu: float = 0.01
    mu_prime: float = -0.03
    lt: float = 30.0
    ht: float = 70.0
    viability: tuple[float, float] = (10.0, 120.0)
    level: list[float] = field(default_factory=lambda: [100.0, 100.0])
    seeking: list[bool] = field(default_factory=lambda: [False, False])
    alive: bool = True

    def set_levels(self, food: float, water: float) -> None:
        self.level = [float(food), float(water)]
        self.seeking = [False, False]
        self._drives()

    def step(self, food: bool, water: bool, dt: float) -> None:
        """One step with the contacts held: x ← x·e^{−k·dt} + A·(1 − e^{−k·dt})/k."""
        deltas = (float(food), float(water))
        cross = (self.mu * deltas[1], self.mu_prime * deltas[0])
        for k in range(2):
            d = deltas[k]
            a = self.beta * self.x_max * d + self.gamma * self.x_min * (1.0 - d)
            rate = self.alpha + self.beta * d + self.gamma * (1.0 - d) - cross[k]
            x = rate * dt
            phi = dt if abs(x) < 1e-12 else -math.expm1(-x) / rate
            self.level[k] = self.level[k] * math.exp(-x) + a * phi
        self._drives()
        low, high = self.viability
        if any(not (low <= x <= high) for x in self.level):
            self.alive = False

    def _drives(self) -> None:
        for k, x in enumerate(self.level):
            if x < self.lt:
                self.seeking[k] = True
            elif x > self.ht:
                self.seeking[k] = False

    def motivation(self, k: int) -> float:
        """Seeking: (HT − x)/(HT − viability low) in [0, 1]; otherwise 0."""
        if not self.seeking[k]:
            return 0.0
        return float(np.clip((self.ht - self.level[k]) / (self.ht - self.viability[0]), 0, 1))


def arm_of(x: float, y: float) -> str | None:
    """'left', 'right' or None (the stem or the junction)."""
    if y <= ARM_Y:
        return None
    if x < STEM_X[0]:
        return "left"
    if x > STEM_X[1]:
        return "right"
    return None


def _zones(arena: Arena) -> list[dict[str, Any]]:
    return list(arena.to_dict().get("zones", []))


def _inside(zone: dict[str, Any], x: float, y: float) -> bool:
    return bool(math.hypot(x - zone["at"][0], y - zone["at"][1]) <= zone["radius"])


def tmaze(
    *,
    arena: str | Path | Arena = "t-maze",
    episodes: int = 40,
    seed: int = 0,
    explore_iterations: int = 3000,
    max_explore_iterations: int = 20000,
    timeout: float = 240.0,
    out: str | Path | None = None,
    dt: float = 0.05,
    progress: bool | None = None,
    brain_params: dict[str, Any] | None = None,
    **_ignored: Any,
) -> dict[str, Any]:
    """Run the experiment; write the run folder to `out` if given; return the summary.

    `explore_iterations` is the initial exploration (brain iterations), continued in
    chunks up to `max_explore_iterations` until every food and water zone is a goal;
    `timeout` is the longest episode in simulated seconds.
    """
    if not isinstance(episodes, int) or episodes <= 0:
        raise ParameterError(f"episodes: must be a positive integer, got {episodes!r}")
    if not (timeout > 0):
        raise ParameterError(f"timeout: must be a positive number of seconds, got {timeout!r}")
    arena = resolve_arena(arena)
    zones = _zones(arena)
    kinds = [z["kind"] for z in zones]
    if "food" not in kinds or "water" not in kinds or "nest" not in kinds:
        raise ParameterError(f"the arena needs nest, food and water zones, has {kinds}")
    nest = zones[kinds.index("nest")]
    both_arm = arm_of(*zones[kinds.index("food")]["at"])
    if both_arm is None:
        raise ParameterError("the food zone is in no arm")
    world_seed, brain_seed, protocol_seed = split_seed(seed)
    rng = np.random.default_rng(protocol_seed)
    t0 = time.perf_counter()

    world = World(arena, seed=world_seed, dt=dt)
    brain = MapBrain(seed=brain_seed, **{"motivations": 2, **(brain_params or {})})
    for i, kind in enumerate(kinds):
        if kind in ("food", "water"):
            brain.set_goal_zone(i, 0 if kind == "food" else 1)
    period = float(brain.params["period"])
    chunk = max(1, int(round(period / dt)))
    need_dt = dt / period  # eq 4's time unit: one brain iteration

    # Exploration until every food and water zone has been discovered.
    target = {i: 0 if kinds[i] == "food" else 1 for i in range(len(kinds)) if kinds[i] != "nest"}
    visited: set[int] = set()
    explored = 0
    explore_xy = []
    while explored < max_explore_iterations:
        n = explore_iterations if explored == 0 else 500
        tr = simulate(world, brain, n * chunk, progress=False)
        explored += n
        xy = tr.pose[:, :2]
        explore_xy.append(xy)
        for i in target:
            if any(_inside(zones[i], x, y) for x, y in xy):
                visited.add(i)
        if explored >= explore_iterations and len(visited) == len(target):
            break
    goals = brain.goals

    ess = Essentials()
    start = (float(nest["at"][0]), float(nest["at"][1]), math.pi / 2)
    timeout_chunks = int(round(timeout / (chunk * dt)))
    results: list[dict[str, Any]] = []
    crossings: list[tuple[int, str]] = []  # (episode, arm) for every arm entry
    for ep in range(episodes):
        world.teleport(*start)
        brain.reset()
        ess.set_levels(*rng.uniform(ess.lt - 10.0, ess.lt, size=2))
        ess.alive = True
        choice: str | None = None
        arm_prev: str | None = None
        entries: list[str] = []
        ate = drank = False
        steps = 0
        for _ in range(timeout_chunks):
            brain.motivate(0, ess.motivation(0))
            brain.motivate(1, ess.motivation(1))
            tr = simulate(world, brain, chunk, progress=False)
            for x, y in tr.pose[:, :2]:
                inside = [_inside(z, x, y) for z in zones]
                food = any(v and k == "food" for v, k in zip(inside, kinds, strict=True))
                water = any(v and k == "water" for v, k in zip(inside, kinds, strict=True))
                ate |= food
                drank |= water
                ess.step(food, water, need_dt)
                arm = arm_of(float(x), float(y))
                if arm is not None and arm != arm_prev:
                    entries.append(arm)
                    crossings.append((ep, arm))
                    if choice is None:
                        choice = arm
                arm_prev = arm
            steps += len(tr)
            if not any(ess.seeking):
                break
        results.append(
            {
                "episode": ep,
                "choice": choice,
                "entries": entries,
                "satisfied": not any(ess.seeking),
                "ate": ate,
                "drank": drank,
                "alive": ess.alive,
                "steps": steps,
                "levels_end": list(ess.level),
            }
        )

    choices = [r["choice"] for r in results]
    q = max(1, episodes // 4)
    last = [c for c in choices[-q:] if c is not None]
    made = [c for c in choices if c is not None]
    summary: dict[str, Any] = {
        "experiment": "t-maze",
        "arena": arena.name,
        "seed": seed,
        "tmaze.episodes": episodes,
        "tmaze.both_arm": both_arm,
        "tmaze.both_arm_fraction_last_quarter": (
            sum(c == both_arm for c in last) / len(last) if last else None
        ),
        "tmaze.both_arm_fraction_all": (
            sum(c == both_arm for c in made) / len(made) if made else None
        ),
        "tmaze.first_quarter_both_arm_fraction": _fraction(choices[:q], both_arm),
        "tmaze.satisfied_rate": float(np.mean([r["satisfied"] for r in results])),
        "tmaze.crossings_left": sum(a == "left" for _, a in crossings),
        "tmaze.crossings_right": sum(a == "right" for _, a in crossings),
        "tmaze.explore_iterations": explored,
        "tmaze.zones_discovered": len(visited),
        "tmaze.goals_food": len(goals[0]),
        "tmaze.goals_water": len(goals[1]),
        "tmaze.map_places": brain.place_count,
        "tmaze.map_links": brain.link_count,
    }
    summary["timing.total_s"] = time.perf_counter() - t0
    if progress:
        print(
            f"t-maze: both-arm fraction (last quarter) "
            f"{summary['tmaze.both_arm_fraction_last_quarter']}, "
            f"{summary['tmaze.satisfied_rate']:.2f} of episodes satisfied"
        )
    if out is None:
        summary["episodes"] = results
        return summary

    folder = RunFolder(out)
    config = toml_table(
        "experiment",
        {
            "name": "t-maze",
            "episodes": episodes,
            "seed": seed,
            "dt": dt,
            "timeout_s": timeout,
            "explore_iterations": explore_iterations,
            "max_explore_iterations": max_explore_iterations,
            "need_time_unit_s": period,
        },
    )
    config += "\n" + toml_table(
        "essentials",
        {
            "alpha": ess.alpha,
            "beta": ess.beta,
            "gamma": ess.gamma,
            "mu": ess.mu,
            "mu_prime": ess.mu_prime,
            "lt": ess.lt,
            "ht": ess.ht,
        },
    )
    config += "\n" + toml_table("brain", {"kind": "map", **flat_table(brain.params)})
    config += "\n# The arena, every default filled in:\n" + arena.to_toml()
    folder.write_text("config.toml", config)
    folder.write_json("episodes.json", results)
    _crossings_figure(folder, crossings, episodes, both_arm)
    brain.save(folder.file("brain.json"))
    folder.write_json("summary.json", summary)
    return summary


def _fraction(choices: list[str | None], arm: str) -> float | None:
    made = [c for c in choices if c is not None]
    return sum(c == arm for c in made) / len(made) if made else None


def _crossings_figure(
    folder: RunFolder, crossings: list[tuple[int, str]], episodes: int, both_arm: str
) -> None:
    """Cumulative arm crossings at four moments (after 1/4, 1/2, 3/4 and all episodes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    moments = [max(1, round(episodes * k / 4)) for k in (1, 2, 3, 4)]
    fig, axes = plt.subplots(1, 4, figsize=(12, 3.2), sharey=True)
    top = 1
    for ax, label, m in zip(axes, "abcd", moments, strict=True):
        left = sum(1 for e, a in crossings if e < m and a == "left")
        right = sum(1 for e, a in crossings if e < m and a == "right")
        top = max(top, left, right)
        colors = ["tab:green" if a == both_arm else "tab:blue" for a in ("left", "right")]
        ax.bar(["left (C)", "right (B)"], [left, right], color=colors)
        ax.set_title(f"({label}) after {m} episodes")
    axes[0].set_ylabel("cumulative arm crossings")
    for ax in axes:
        ax.set_ylim(0, top * 1.1)
    fig.tight_layout()
    fig.savefig(folder.file("figures/crossings.png"), dpi=120)
    plt.close(fig)
