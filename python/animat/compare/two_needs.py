"""The comparison's `two-needs` task (paper 001's t-maze and survival, in any arena with
two zones): after a walk without reward each of two needs (`protocol.needs`, zone kinds or
names: food and water by default) is given its goal, its zone, as at a discovery; then the
trials alternate the need the brain is motivated by, each from a start at least
`min_start_distance` m from that need's goal, and succeed on reaching it.

Measured: `success_rate` (the motivated need's goal reached), `wrong_goal` (the fraction of
trials that passed by the other need's goal on the way, among those whose shortest way
does not lead past it), `path_ratio`, `spl`, `time_to_goal_s`, `learning_min`
(simulated minutes of trials before the first success). A brain without motivations
cannot choose between the two and is n/a; `RandomWalk` and the oracle run as floor and
ceiling.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import Field

from animat.compare.adapters import adapter_class
from animat.compare.goal_moved import _passed, _relearning_min
from animat.compare.tasks import TaskProtocol, _goal_zone, _register, measures, walk_first
from animat.config import parameter_error
from animat.experiments.common import geodesic
from animat.experiments.trials import draw_starts, run_trials

__all__ = ["TwoNeedsProtocol"]


class TwoNeedsProtocol(TaskProtocol):
    """Two goals, one per need; trials alternating the need."""

    needs: tuple[str, str] = Field(
        ("food", "water"), description="the two needs' goal zones (kinds or names)"
    )
    trials: int = Field(8, gt=0, le=256, description="trials, alternating the needs")
    timeout_s: float = Field(180.0, gt=0, le=3600, description="longest trial (s, simulated)")
    min_start_distance: float = Field(
        1.5, ge=0, le=50, description="starts are this far from the goal at least (m, geodesic)"
    )


@_register(
    "two-needs",
    summary="comparison task: two goals, one per need; trials alternate the motivating need",
    protocol=TwoNeedsProtocol,
    arena="survival",
    needs="two goal zones, one per need (protocol.needs: food and water by default)",
    arenas=("survival",),
    full=("survival", "generated:clutter:1:zones=food+water"),
)
def two_needs(run: Any) -> dict[str, Any]:
    """Walk, each need's goal made known, trials alternating the need."""
    p: TwoNeedsProtocol = run.protocol
    goals = [_goal_zone(run.arena, need, f"protocol.needs[{k}]") for k, need in enumerate(p.needs)]
    if goals[0][0] == goals[1][0]:
        raise parameter_error("protocol.needs", f"{p.needs[0]!r} and {p.needs[1]!r} are one zone")
    # Two drives (or motivations) at least, whatever the configuration gave.
    wants = adapter_class(run.config.brain["class"]).brain_for("two-needs", [z for _, z in goals])
    needed = {
        k: max(v, run.config.brain.get(k, v)) if isinstance(v, int) else v for k, v in wants.items()
    }
    w = walk_first(run, "two-needs", **needed)
    adapter, world, walk = w.adapter, w.world, w.walk
    adapter.set_needs(world, goals)
    outcomes, wrong, blocked = [], [], []
    for k in range(p.trials):
        need = k % 2
        goal, other = goals[need][0], goals[1 - need][0]
        start = draw_starts(world, goal, 1, run.rng, min_distance=p.min_start_distance, among=walk)[
            0
        ]
        done, traces = run_trials(
            run,
            world,
            adapter.brain,
            [start],
            goal,
            radius=w.radius,
            timeout_s=p.timeout_s,
            before=lambda brain, world, _, need=need: adapter.motivate_need(world, need),
            phase="",
        )
        outcomes += done
        straight = float(np.hypot(start[0] - goal[0], start[1] - goal[1]))
        blocked.append(done[0].geodesic_m > straight + 0.05)
        past = geodesic(world, start[:2], other) + geodesic(world, other, goal)
        if past > done[0].geodesic_m + 2 * p.goal_radius:
            wrong.append(_passed(traces[0], other, p.goal_radius))
    return {
        **w.summary(run, "two-needs", outcomes),
        "goals": [list(g[0]) for g in goals],
        "trials": len(outcomes),
        **measures(outcomes, w.radius, goals[0][0]),
        "blocked_fraction": float(np.mean(blocked)),
        "wrong_goal": float(np.mean(wrong)) if wrong else None,
        "learning_min": _relearning_min(outcomes),
        "outcomes": [o.success for o in outcomes],
    }
