"""Figures of `animat run homing`, mirroring paper 000's Figs. 3, 8, 9–11."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat.plots import _figure, _save, draw_arena
from animat.runfolder import RunFolder

__all__ = ["gradient_levels", "place_positions", "save_all"]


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


def place_positions(explore: Any) -> np.ndarray:
    """Where each place cell was recruited: the pose at the first step its count rose."""
    counts = np.asarray(explore.channels["transition.place_cells"])[:, 0]
    steps = explore.channel_steps("transition.place_cells")
    pose_at = {int(s): p for s, p in zip(explore.step, explore.pose, strict=True)}
    out = []
    prev = 0
    for s, c in zip(steps, counts, strict=True):
        c = int(c)
        while prev < c:
            out.append(pose_at[int(s)][:2])
            prev += 1
    return np.array(out).reshape(-1, 2)


def _place_fields(
    folder: RunFolder, world: Any, brain: Any, arena: Any, places: np.ndarray
) -> None:
    import matplotlib.pyplot as plt

    w, h = arena.size
    n = 21
    xs, ys = np.linspace(0.2, w - 0.2, n), np.linspace(0.2, h - 0.2, n)
    saved = world.pose
    maps = np.full((brain.place_count, n, n), np.nan, dtype=np.float32)
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            if not world.is_free(x, y):
                continue
            world.teleport(x, y, 0.0)
            a = brain.place_activities(world)
            maps[: len(a), i, j] = a
    world.teleport(*saved)
    # A 5 × 5 sample: the cells recruited nearest to a regular 5 × 5 grid (Fig. 3).
    grid = [
        (gx, gy)
        for gy in np.linspace(h * 0.85, h * 0.15, 5)
        for gx in np.linspace(w * 0.15, w * 0.85, 5)
    ]
    fig, axes = plt.subplots(5, 5, figsize=(10, 10 * h / w), dpi=100)
    for ax, (gx, gy) in zip(axes.flat, grid, strict=True):
        ax.set_xticks([])
        ax.set_yticks([])
        if len(places) == 0:
            continue
        k = int(np.argmin(np.hypot(places[:, 0] - gx, places[:, 1] - gy)))
        ax.imshow(maps[k], origin="lower", extent=(0, w, 0, h), vmin=0, vmax=1, cmap="viridis")
        ax.plot(*places[k], "w+", ms=6)
        ax.set_title(f"cell {k}", fontsize=7)
    fig.suptitle("place-cell activity over the arena (5 × 5 sample, cf. paper 000 Fig. 3)")
    _save(fig, folder.file("figures/place_fields.png"))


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


def save_all(
    folder: RunFolder,
    world: Any,
    brain: Any,
    arena: Any,
    explore: Any,
    trials: list[Any],
    goal: tuple[float, float],
) -> None:
    """Writes the experiment's figures into `folder/figures`."""
    from matplotlib import colormaps

    places = place_positions(explore)
    pairs = brain.transition_pairs()
    size = tuple(arena.size)

    # The random walk (Fig. 10a).
    fig, ax = _figure(size)
    draw_arena(ax, arena)
    ax.plot(explore.pose[:, 0], explore.pose[:, 1], "-", color="0.3", lw=0.3, zorder=7)
    ax.plot(
        places[:, 0], places[:, 1], "o", color="tab:orange", ms=3, zorder=8, label="place cells"
    )
    ax.plot(*goal, "*", color="tab:blue", ms=14, zorder=9, label="goal")
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title("random walk and place-cell recruitment (cf. Fig. 10)")
    _save(fig, folder.file("figures/exploration.png"))

    # Every learned transition (Fig. 8a / 10b).
    fig, ax = _figure(size)
    draw_arena(ax, arena)
    _segments(ax, places, pairs, "goldenrod", 0.8)
    ax.set_title(f"{len(pairs)} learned transitions between {len(places)} places (cf. Fig. 8a)")
    _save(fig, folder.file("figures/transitions.png"))

    # The best transition from each place with the drive active (Fig. 8b).
    g = brain.gradient()
    best = []
    for p in range(len(places)):
        ks = np.flatnonzero(pairs[:, 0] == p)
        if len(ks) and g[ks].max() > 0:
            best.append(ks[np.argmax(g[ks])])
    best = np.array(best, dtype=int)
    fig, ax = _figure(size)
    draw_arena(ax, arena)
    if len(best):
        v = gradient_levels(g[best])
        _segments(ax, places, pairs[best], colormaps["plasma"](v), 0.5 + 2.5 * v)
    ax.plot(*goal, "*", color="tab:blue", ms=14, zorder=9)
    ax.set_title("best transition from each place, drive active (cf. Fig. 8b)")
    _save(fig, folder.file("figures/best_transitions.png"))

    # Homing trajectories (Figs. 9 and 11).
    fig, ax = _figure(size)
    draw_arena(ax, arena)
    for t in trials:
        pose = t.pose
        end = pose[-1]
        ok = np.hypot(end[0] - goal[0], end[1] - goal[1]) <= 0.35
        ax.plot(
            pose[:, 0], pose[:, 1], "-", color="tab:green" if ok else "tab:red", lw=0.9, zorder=8
        )
        ax.plot(*pose[0, :2], "o", color="black", ms=3, zorder=9)
    ax.plot(*goal, "*", color="tab:blue", ms=14, zorder=10)
    ax.set_title("homing trajectories: green reached the goal (cf. Figs. 9, 11)")
    _save(fig, folder.file("figures/homing.png"))

    _place_fields(folder, world, brain, arena, places)
