"""The comparison's `goal-moved` task (paper 003's switch, Fig. 10, in any arena): after a
walk without reward, the goal is where the walk ends and `trials_before` trials go there;
then the goal moves to a point at least `move_distance` m away (along the free path) over
the walked space, the brain is told (`Adapter.move_goal`: the robot stands on the new
goal, as a discovery), and `trials_after` trials go to the new goal.

Measured after the move: `success_rate` (the new goal reached), `reliable_after` (the
trials until the new goal is reached in `reliable` trials in a row: the trial number
after the move at which such a run starts, None if none), `old_goal_visits` (the fraction
of the trials after the move that passed within `goal_radius` of the old goal before
reaching the new one or timing out, among the trials whose shortest way does not lead
past it), and before the move `success_before`; `path_ratio`, `spl` and `time_to_goal_s`
are those of the trials after the move, and `learning_min` the simulated minutes of them
before the first success (re-learning).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import Field

from animat.compare.tasks import TaskProtocol, _register, measures, walk_first
from animat.experiments.common import geodesic
from animat.experiments.trials import draw_starts, run_trials

__all__ = ["GoalMovedProtocol"]


class GoalMovedProtocol(TaskProtocol):
    """Homing to where the walk ended, then to a goal moved elsewhere."""

    trials_before: int = Field(4, gt=0, le=256, description="trials to the first goal")
    trials_after: int = Field(8, gt=0, le=256, description="trials after the goal moved")
    timeout_s: float = Field(120.0, gt=0, le=3600, description="longest trial (s, simulated)")
    min_start_distance: float = Field(
        1.5, ge=0, le=50, description="starts are this far from the goal at least (m, geodesic)"
    )
    move_distance: float = Field(
        2.5, gt=0, le=50, description="the new goal is this far from the old one at least (m)"
    )
    reliable: int = Field(
        3, gt=0, le=64, description="successes in a row that count as reaching it reliably"
    )


def _passed(trace: Any, point: tuple[float, float], radius: float) -> bool:
    xy = np.asarray(trace.pose)[:, :2]
    return bool(len(xy)) and bool(np.any(np.hypot(*(xy - np.asarray(point)).T) <= radius))


def _detours(
    world: Any,
    outcomes: list[Any],
    traces: list[Any],
    old: tuple[float, float],
    new: tuple[float, float],
    radius: float,
) -> float | None:
    """The fraction of trials that passed by the old goal, among those whose shortest way
    to the new goal does not lead past it (None if every one does)."""
    between = geodesic(world, old, new)
    visits = [
        _passed(tr, old, radius)
        for o, tr in zip(outcomes, traces, strict=True)
        if geodesic(world, o.start[:2], old) + between > o.geodesic_m + 2 * radius
    ]
    return float(np.mean(visits)) if visits else None


def _relearning_min(outcomes: list[Any]) -> float | None:
    """Simulated minutes of trials after the move until the first success, or None."""
    spent = 0.0
    for o in outcomes:
        if o.success:
            return spent / 60.0
        spent += o.time_s
    return None


def _reliable_from(successes: list[bool], n: int) -> int | None:
    """The 1-based trial at which `n` successes in a row start, or None."""
    for k in range(len(successes) - n + 1):
        if all(successes[k : k + n]):
            return k + 1
    return None


@_register(
    "goal-moved",
    summary="comparison task: homing to where a walk ended, then to a goal moved elsewhere",
    protocol=GoalMovedProtocol,
    arena="open-field",
    needs="free space reachable from where the walk ends, with room for a second goal "
    "protocol.move_distance away",
    arenas=("open-field",),
    full=("open-field", "generated:rooms:0", "generated:clutter:1"),
)
def goal_moved(run: Any) -> dict[str, Any]:
    """Walk, the goal where it ends, trials; the goal moved, trials to the new one."""
    p: GoalMovedProtocol = run.protocol
    w = walk_first(run, "goal-moved")
    adapter, world, walk = w.adapter, w.world, w.walk
    old = w.end
    adapter.set_goal(world, old, None)

    def starts(goal: tuple[float, float], n: int) -> list:
        return draw_starts(world, goal, n, run.rng, min_distance=p.min_start_distance, among=walk)

    before, _ = run_trials(
        run,
        world,
        adapter.brain,
        starts(old, p.trials_before),
        old,
        radius=w.radius,
        timeout_s=p.timeout_s,
        phase="trials to the first goal",
    )
    moved = draw_starts(
        world,
        old,
        1,
        run.rng,
        min_distance=p.move_distance,
        among=walk,
        field="protocol.move_distance",
    )
    new = (float(moved[0][0]), float(moved[0][1]))
    adapter.move_goal(world, new)
    after, traces = run_trials(
        run,
        world,
        adapter.brain,
        starts(new, p.trials_after),
        new,
        radius=w.radius,
        timeout_s=p.timeout_s,
        phase="trials after the move",
    )
    successes = [o.success for o in after]
    summary: dict[str, Any] = {
        **w.summary(run, "goal-moved", [*before, *after]),
        "goal": [old[0], old[1]],
        "moved_goal": [new[0], new[1]],
        "trials": len(after),
        "success_before": float(np.mean([o.success for o in before])),
        **measures(after, w.radius, new),
        "reliable_after": _reliable_from(successes, p.reliable),
        "old_goal_visits": _detours(world, after, traces, old, new, p.goal_radius),
        "learning_min": _relearning_min(after),
        "outcomes": successes,
    }
    return summary
