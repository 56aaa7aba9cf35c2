"""Figures of `animat run homing`, mirroring paper 000's Figs. 3, 8, 9–11.

The homing figure reads the trial runner's outcomes (`trials.Outcome.success`): it never
measures success again."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from animat.experiments.traces import concat_traces
from animat.plots import _figure, draw_arena

__all__ = [
    "best_transitions_figure",
    "exploration_figure",
    "gradient_levels",
    "homing_figure",
    "place_fields_figure",
    "place_positions",
    "save_all",
    "transitions_figure",
]


def gradient_levels(g: np.ndarray) -> np.ndarray:
    """Goal activities mapped to [0, 1] on a log scale (the gradient decays geometrically
    with the distance to the goal, so a linear scale shows only the last few places)."""
    g = np.asarray(g, dtype=np.float64)
    out = np.zeros_like(g)
    pos = g > 0
    if not pos.any():
        return out
    lg = np.log(g[pos])
    lo, hi = lg.min(), lg.max()
    out[pos] = (lg - lo) / (hi - lo) if hi > lo else 1.0
    return out


def place_positions(walk: Any) -> np.ndarray:
    """Where each place cell was recruited: the pose at the first step its count rose
    (an empty (0, 2) array for a brain that does not export `transition.place_cells`)."""
    if "transition.place_cells" not in walk.channels:
        return np.zeros((0, 2))
    counts = np.asarray(walk.channels["transition.place_cells"])[:, 0]
    steps = walk.channel_steps("transition.place_cells")
    pose_at = {int(s): p for s, p in zip(walk.step, walk.pose, strict=True)}
    out = []
    prev = 0
    for s, c in zip(steps, counts, strict=True):
        c = int(c)
        while prev < c:
            out.append(pose_at[int(s)][:2])
            prev += 1
    return np.array(out).reshape(-1, 2)


def _segments(ax: Any, places: np.ndarray, pairs: np.ndarray, color: Any, width: Any) -> None:
    for k, (d, a) in enumerate(pairs):
        if d >= len(places) or a >= len(places):
            continue
        c = color[k] if isinstance(color, np.ndarray) else color
        lw = width[k] if isinstance(width, np.ndarray) else width
        p, q = places[d], places[a]
        if d == a:
            ax.plot(*p, "o", mfc="none", mec=c, ms=4 + 3 * lw, zorder=8)
        else:
            m = (p + q) / 2
            ax.plot([p[0], m[0]], [p[1], m[1]], "-", color=c, lw=lw, zorder=8)
            ax.plot([m[0], q[0]], [m[1], q[1]], "--", color=c, lw=lw, zorder=8)


def _goal(ax: Any, goal: tuple[float, float], **kw: Any) -> None:
    ax.plot(*goal, "*", color="tab:blue", ms=14, zorder=10, **kw)


def exploration_figure(arena: Any, walk: Any, places: np.ndarray, goal: tuple[float, float]):
    """The random walk and where each place cell was recruited (Fig. 10)."""
    fig, ax = _figure(tuple(arena.size))
    draw_arena(ax, arena)
    ax.plot(walk.pose[:, 0], walk.pose[:, 1], "-", color="0.3", lw=0.3, zorder=7)
    ax.plot(
        places[:, 0], places[:, 1], "o", color="tab:orange", ms=3, zorder=8, label="place cells"
    )
    _goal(ax, goal, label="goal")
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title(f"random walk and the recruitment of {len(places)} place cells (cf. Fig. 10)")
    return fig


def transitions_figure(arena: Any, places: np.ndarray, pairs: np.ndarray):
    """Every learned transition, departure (solid) to arrival (dashed) (Figs. 8a, 10b)."""
    fig, ax = _figure(tuple(arena.size))
    draw_arena(ax, arena)
    _segments(ax, places, pairs, "goldenrod", 0.8)
    ax.set_title(f"{len(pairs)} learned transitions between {len(places)} places (cf. Fig. 8a)")
    return fig


def best_transitions_figure(
    arena: Any, places: np.ndarray, pairs: np.ndarray, g: np.ndarray, goal: tuple[float, float]
):
    """The best transition from each place with the drive on, coloured by its goal
    activity (Fig. 8b)."""
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    best = []
    for p in range(len(places)):
        ks = np.flatnonzero(pairs[:, 0] == p)
        if len(ks) and g[ks].max() > 0:
            best.append(ks[np.argmax(g[ks])])
    best = np.array(best, dtype=int)
    fig, ax = _figure(tuple(arena.size))
    draw_arena(ax, arena)
    cmap = colormaps["plasma"]
    if len(best):
        v = gradient_levels(g[best])
        _segments(ax, places, pairs[best], cmap(v), 0.5 + 2.5 * v)
    _goal(ax, goal)
    bar = ScalarMappable(norm=Normalize(0, 1), cmap=cmap)
    fig.colorbar(bar, ax=ax, shrink=0.8, label="goal activity (log scale, min → max)")
    ax.set_title(f"best transition from {len(best)} places, drive on (cf. Fig. 8b)")
    return fig


def homing_figure(
    arena: Any, outcomes: Sequence[Any], trials: Sequence[Any], goal: tuple[float, float], radius
):
    """Every homing trajectory, green when the trial runner counted it a success (Figs. 9,
    11)."""
    from matplotlib.patches import Circle

    fig, ax = _figure(tuple(arena.size))
    draw_arena(ax, arena)
    for o, t in zip(outcomes, trials, strict=True):
        colour = "tab:green" if o.success else "tab:red"
        pose = np.vstack([t.pose[:, :2], np.asarray(o.end[:2])[None]])
        ax.plot(pose[:, 0], pose[:, 1], "-", color=colour, lw=0.9, zorder=8)
        ax.plot(*o.start[:2], "o", color="black", ms=3, zorder=9)
    ax.add_patch(Circle(goal, radius, fill=False, ec="tab:blue", lw=1.0, zorder=9))
    _goal(ax, goal)
    ok = sum(o.success for o in outcomes)
    ax.set_title(
        f"homing: {ok}/{len(outcomes)} trials reached the goal (within {radius:g} m; green) "
        "(cf. Figs. 9, 11)"
    )
    return fig


def place_fields_figure(run: Any, world: Any, brain: Any, places: np.ndarray, n: int = 21):
    """Place-cell activity over the arena: the cells recruited nearest to a regular 5 × 5
    grid (Fig. 3), each mapped over the reachable free space on a grid of about n × n
    cells (`animat.cells.brain_rate_map`, in Rust, without learning)."""
    import matplotlib.pyplot as plt

    from animat.cells import brain_rate_map

    w, h = run.arena.size
    res = max(w, h) / n
    maps = brain_rate_map(world, brain, res)
    grid = [
        (gx, gy)
        for gy in np.linspace(h * 0.85, h * 0.15, 5)
        for gx in np.linspace(w * 0.15, w * 0.85, 5)
    ]
    fig = plt.figure(figsize=(10.8, 10 * h / w), dpi=100)
    # A sixth, narrow column holds the colour bar (a subplot: tight_layout keeps it).
    gs = fig.add_gridspec(5, 6, width_ratios=[1, 1, 1, 1, 1, 0.08])
    axes = np.array([[fig.add_subplot(gs[r, c]) for c in range(5)] for r in range(5)])
    image = None
    for ax, (gx, gy) in zip(axes.flat, grid, strict=True):
        ax.set_xticks([])
        ax.set_yticks([])
        if len(places) == 0:
            continue
        k = int(np.argmin(np.hypot(places[:, 0] - gx, places[:, 1] - gy)))
        if k >= len(maps):
            continue
        ny, nx = maps.shape[1:]
        extent = (0, nx * res, 0, ny * res)
        image = ax.imshow(maps[k], origin="lower", extent=extent, vmin=0, vmax=1, cmap="viridis")
        ax.plot(*places[k], "w+", ms=6)
        ax.set_title(f"cell {k}", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel(f"x (0–{w:g} m)", fontsize=7)
    for ax in axes[:, 0]:
        ax.set_ylabel(f"y (0–{h:g} m)", fontsize=7)
    if image is not None:
        fig.colorbar(image, cax=fig.add_subplot(gs[1:4, 5]), label="place-cell activity")
    fig.suptitle("place-cell activity over the arena (5 × 5 sample, cf. paper 000 Fig. 3)")
    return fig


def save_all(
    run: Any,
    world: Any,
    brain: Any,
    walk: Any,
    outcomes: Sequence[Any],
    trials: Sequence[Any],
    goal: tuple[float, float],
) -> None:
    """The experiment's figures, through `run.figure`. Those of the learned graph need a
    brain that exports it (`transition_pairs`, `gradient`, `place_activities`)."""
    if not run.figures_on:
        return
    arena = run.arena
    radius = run.protocol.goal_radius
    run.figure(homing_figure(arena, outcomes, trials, goal, radius), "homing")
    # Latent learning goes on while homing: places recruited then have positions too.
    places = place_positions(concat_traces([walk, *trials]) if trials else walk)
    explored = places[: len(place_positions(walk))]
    run.figure(exploration_figure(arena, walk, explored, goal), "exploration")
    graph = ("transition_pairs", "gradient", "place_activities", "place_count")
    if not all(hasattr(brain, m) for m in graph):
        return
    pairs = np.asarray(brain.transition_pairs())
    run.figure(transitions_figure(arena, places, pairs), "transitions")
    g = np.asarray(brain.gradient())
    run.figure(best_transitions_figure(arena, places, pairs, g, goal), "best_transitions")
    run.figure(place_fields_figure(run, world, brain, places), "place_fields")
