"""`animat run plus-maze`: paper 003's goal hunting in a plus maze (Algorithm 1, Figs. 6–10).

The brain (`HippocampusBrain`) runs Algorithm 1 itself in the loop, one trial per
episode (`reset`): from the end of an arm it drives along the arm (compass-held) until
the IR rays at ±90° lose the side walls, on to the intersection's centre, turns in
place to look forward, left and right (one `view` of 13 cycles each), decides (never
back), turns to the chosen arm, drives to its end wall and feels the platform there
(`reward`); the episode then ends by itself (`Brain::finished`). The drives go through
the shared obstacle behaviour (`brain.drive.avoid`; `escape = false` switches its stall
escape off).

Trials: the first starts at the arm nearest the arena's robot start (south in the
preset, as trial 1 of Fig. 10); each next one at a random arm other than the goal's
(the robot never goes back). The goal is the platform zone's own arm first and moves
every `switch_every` trials through the arms in the order west, east, north, south
(an arena's other arms after those), each position kept for at least `switch_every`
trials (the last takes the remainder): ten trials and 4 give Fig. 10's west × 4, then
east × 6; fewer than twice `switch_every` trials keep the goal on its first arm (then
every trial is scored as before the switch and `trials_to_recover` is None). After the
trials, a probe without learning: the close view at each arm's end
(Fig. 6) and the intersection view towards each arm (Fig. 7), their CA1 patterns and
correlations (Fig. 8).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pydantic import Field

from animat._animat import World
from animat.config import Protocol, parameter_error
from animat.experiments.paper003.maze import Maze
from animat.experiments.registry import experiment

__all__ = ["PlusMazeProtocol", "goal_schedule", "plusmaze"]

#: The goal's arms in order (Fig. 10 starts west, then east); arms by their names'
#: compass words, then the others in the arena's order.
GOAL_ORDER = ["west", "east", "north", "south"]


class PlusMazeProtocol(Protocol):
    """The trials of Algorithm 1 and the probe."""

    trials: int = Field(10, gt=0, le=10_000, description="goal-hunting trials")
    switch_every: int = Field(
        4,
        ge=0,
        le=10_000,
        description=(
            "trials between moves of the goal (0: it never moves; each position is kept "
            "this long, so it moves only when trials >= 2 x switch_every)"
        ),
    )
    trial_timeout_s: float = Field(
        120.0,
        gt=0,
        le=3600,
        description="the longest trial (simulated s); one that has not ended is a failure",
    )
    probe: bool = Field(
        True, description="after the trials, the close and intersection views (Figs. 6–8)"
    )


def _order(maze: Maze) -> list[str]:
    """The arms in the goal's order: the platform's own arm first, then by compass word
    (west, east, north, south), then the rest."""
    own = maze.platform_arm
    names = [a.name for a in maze.arms]
    ranked = sorted(
        names,
        key=lambda n: next((k for k, w in enumerate(GOAL_ORDER) if w in n), len(GOAL_ORDER)),
    )
    return [own] + [n for n in ranked if n != own]


def goal_schedule(order: list[str], trials: int, switch_every: int) -> list[str]:
    """The goal arm of each trial: every position kept for at least `switch_every`
    trials, so the last takes the remainder (ten trials and 4: 4 then 6)."""
    if switch_every <= 0:
        return [order[0]] * trials
    phases = max(1, trials // switch_every)
    return [order[min(t // switch_every, phases - 1) % len(order)] for t in range(trials)]


def _corr(a: np.ndarray, b: np.ndarray) -> float:
    a, b = a.ravel().astype(float), b.ravel().astype(float)
    if a.std() == 0 or b.std() == 0:
        return 0.0
    return float(np.corrcoef(a, b)[0, 1])


@experiment(
    "plus-maze",
    summary="paper 003: goal hunting in a plus maze with a hippocampal rate network",
    paper="003",
    protocol=PlusMazeProtocol,
    brain="HippocampusBrain",
    arena="plus-maze-front",
    needs=(
        "'arm' zones at the arms' ends (two at least; the trials start there, the "
        "intersection is their centroid), a 'platform' zone (the hidden goal) at an arm's "
        "end, a camera, and an IR range fan named 'ir' with rays at 0° and ±90°"
    ),
    interface=("reset", "trial", "begin_probe", "view", "activity", "weights"),
)
def plusmaze(run: Any) -> dict[str, Any]:
    """Runs the trials and the probe; returns the summary (`plusmaze.*`, `ca1.*`,
    `network.*`, `timing.*`)."""
    p: PlusMazeProtocol = run.protocol
    maze = Maze.of(run.arena)
    t0 = time.perf_counter()
    given = run.config.brain.get("platform_zone")
    # Unset, the brain's default (every config.toml writes it) or the platform's own zone.
    if given is not None and given not in (0, maze.platform):
        raise parameter_error(
            "brain.platform_zone",
            f"the protocol sets it from the arena's platform zone (zone {maze.platform} of "
            f"{run.arena.name!r}), got {given!r} (leave it unset, or move the arena's "
            "platform zone)",
        )
    brain = run.brain(platform_zone=maze.platform)
    ca1_shape = brain.activity("CA1").shape
    mhdg_n = brain.activity("Mhdg").size
    units = [int(round(a.heading / 360.0 * mhdg_n)) % mhdg_n for a in maze.arms]
    arm_names = [a.name for a in maze.arms]
    goals = goal_schedule(_order(maze), p.trials, p.switch_every)
    recorder = None
    if run.recording:
        from animat.experiments.paper003.recording import AREAS, Recorder

        recorder = Recorder(run.recording_path, spawn=run.spawn, connect=run.connect)
        brain.set_recording([a for a in AREAS if a in brain.area_names])
    worlds: dict[str, World] = {}
    start = maze.arm_at(*run.arena.to_dict()["robot"]["start"][:2]) or arm_names[0]
    steps = max(1, int(round(p.trial_timeout_s / run.config.dt)))
    results: list[dict[str, Any]] = []
    weights: list[np.ndarray] = [brain.weights("CA1", "Mhdg")[units]]
    with run.progress.phase("trials", p.trials, unit="trial") as update:
        for t, goal in enumerate(goals):
            if goal not in worlds:
                worlds[goal] = run.world(maze.with_platform_at(goal))
            world = worlds[goal]
            if t > 0:
                start = str(run.rng.choice([a for a in arm_names if a != goal]))
            world.teleport(*maze.arm(start).start(maze.centre))
            brain.reset()
            trace = run.simulate(world, brain, steps, phase="")
            trial = brain.trial()
            done = trial["phase"] == "done"
            d = trial["decision"]
            x, y, _ = world.pose
            found = bool(done and trial["found"])
            if recorder is not None:
                recorder.trial(brain, t + 1, trial, maze.arm_at(x, y))
            weights.append(brain.weights("CA1", "Mhdg")[units])
            results.append(
                {
                    "trial": t + 1,
                    "goal": goal,
                    "start": start,
                    "choice": maze.arm_at(x, y),
                    "decoded": None if d is None else d["decoded"],
                    "found": found,
                    "ended": done,
                    "mhdg": [] if d is None else [float(v) for v in d["mhdg"]],
                    "world_steps": len(trace),
                    "ms_decision": trial["decision_ms"],
                }
            )
            update(t + 1)

    # Scores: before the first switch, and after it (none: every trial is before it,
    # and there is nothing to recover from).
    first_phase = next((t for t, g in enumerate(goals) if g != goals[0]), p.trials)
    pre = results[:first_phase]
    first = next((r["trial"] for r in pre if r["found"]), None)
    after = [r["found"] for r in pre if first is not None and r["trial"] > first]
    # After the switch: the trials until the goal moves again (the default's six).
    post = results[first_phase:]
    moved = [i for i, r in enumerate(post) if r["goal"] != post[0]["goal"]]
    post = post[: moved[0]] if moved else post
    recover = next((i + 1 for i, r in enumerate(post) if r["found"]), None)
    if recorder is not None:
        brain.set_recording(None)
        recorder.close()

    close: dict[str, np.ndarray] = {}
    inter: dict[str, np.ndarray] = {}
    if p.probe:
        with run.progress.phase("probe", len(maze.arms), unit="arm") as update:
            close, inter = _probe(run, maze, brain, worlds[goals[0]], steps, update)
    names = list(close)
    same = [_corr(inter[a], close[a]) for a in names]
    other = [_corr(inter[a], close[b]) for a in names for b in names if a != b]
    active = [int((close[a] > 0).sum()) for a in names]
    ms = [r["ms_decision"] for r in results if r["ended"]]
    summary: dict[str, Any] = {
        "experiment": "plus-maze",
        "arena": run.arena.name,
        "seed": run.config.seed,
        "plusmaze.trials": p.trials,
        "plusmaze.switch_every": p.switch_every,
        "plusmaze.trials_to_first_find": first,
        "plusmaze.accuracy_after_find": (float(np.mean(after)) if after else None),
        "plusmaze.trials_to_recover": recover,
        "plusmaze.found": [r["found"] for r in results],
        "plusmaze.choices": [r["choice"] for r in results],
        "plusmaze.goals": [r["goal"] for r in results],
        "plusmaze.timeouts": sum(not r["ended"] for r in results),
        "ca1.units": int(np.prod(ca1_shape)),
        "ca1.active_count": (float(np.mean(active)) if active else None),
        "ca1.active_fraction": (float(np.mean(active)) / np.prod(ca1_shape) if active else None),
        "ca1.similarity_same_heading": (float(np.mean(same)) if same else None),
        "ca1.similarity_other_heading": (float(np.mean(other)) if other else None),
        "ca1.similarity_same_by_arm": dict(zip(names, same, strict=True)),
        "network.areas": brain.area_count,
        "network.neurons": brain.neuron_count,
        "network.synapses": brain.synapse_count,
        "timing.ms_per_decision": float(np.mean(ms)) if ms else None,
        "timing.total_s": time.perf_counter() - t0,
    }
    if run.folder is not None:
        run.folder.write_json("trials.json", results)
        brain.save(run.folder.file("brain.json"))
    from animat.experiments.paper003 import figures

    figures.save_all(run, close, inter, np.stack(weights), maze, results)
    return summary


def _probe(
    run: Any, maze: Maze, brain: Any, world: World, steps: int, update: Any
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Without learning: the intersection view towards each arm, and the close view at
    its end (a probe episode: turn round at the arm's start, drive to its end, look)."""
    close: dict[str, np.ndarray] = {}
    inter: dict[str, np.ndarray] = {}
    for k, arm in enumerate(maze.arms):
        h = np.radians(arm.heading)
        world.teleport(maze.centre[0], maze.centre[1], h)
        s = world.sense(camera=True, landmarks=False, range=False)
        brain.view(s.panorama, s.compass, learn=False)
        inter[arm.name] = brain.activity("CA1").copy()
        world.teleport(*arm.start(maze.centre))
        brain.reset()
        brain.begin_probe()
        run.simulate(world, brain, steps, phase="")
        close[arm.name] = brain.activity("CA1").copy()
        update(k + 1)
    brain.reset()
    return close, inter
