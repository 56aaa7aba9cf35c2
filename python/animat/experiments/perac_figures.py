"""Figures and recording of `animat run perac`: the potential and its gradient over the
arena (paper 001's Fig. 7) and the homing trajectories (Fig. 6)."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat.plots import _figure, _save, draw_arena
from animat.recording import record
from animat.runfolder import RunFolder

__all__ = ["potential_grid", "record_perac", "save_all"]

_GOAL_COLORS = ["#1f77b4", "#d62728"]


def potential_grid(
    world: Any, brain: Any, arena: Any, motivation: list[float], n: int = 29
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Eq 2's potential and the chosen direction on an n × n grid (NaN where not free),
    evaluated by teleporting the robot, under `motivation`; the brain's motivations and
    the world's pose are restored."""
    w, h = arena.size
    xs, ys = np.linspace(0.25, w - 0.25, n), np.linspace(0.25, h - 0.25, n)
    saved_pose, saved_m = world.pose, brain.motivation
    for m, level in enumerate(motivation):
        brain.motivate(m, level)
    pot = np.full((n, n), np.nan)
    dirs = np.full((n, n), np.nan)
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            if not world.is_free(x, y):
                continue
            world.teleport(x, y, 0.0)
            p, _, d = brain.evaluate(world)
            pot[i, j] = p
            if d is not None:
                dirs[i, j] = d
    for m, level in enumerate(saved_m):
        brain.motivate(m, level)
    world.teleport(*saved_pose)
    return xs, ys, pot, dirs


def _goals(ax: Any, goals: list[tuple[float, float]], places: list[tuple[float, float]]) -> None:
    per = len(places) // max(1, len(goals))
    for k, (g, c) in enumerate(zip(goals, _GOAL_COLORS, strict=False)):
        ax.plot(*g, marker="*", ms=16, color=c, mec="k", zorder=5)
        ax.annotate("AB"[k], g, xytext=(6, 6), textcoords="offset points", fontsize=12)
        pl = np.array(places[k * per : (k + 1) * per]).reshape(-1, 2)
        ax.plot(pl[:, 0], pl[:, 1], "o", ms=5, color=c, mec="k", zorder=5)


def save_all(
    folder: RunFolder,
    world: Any,
    brain: Any,
    arena: Any,
    goals: list[tuple[float, float]],
    places: list[tuple[float, float]],
    results: list[dict[str, Any]],
    traces: list[Any],
    tag: str,
) -> None:
    """figures/potential_{tag}_{A,B}.png and figures/trajectories_{tag}.png."""
    for k in range(len(goals)):
        motivation = [1.0 if m == k else 0.0 for m in range(len(goals))]
        xs, ys, pot, dirs = potential_grid(world, brain, arena, motivation)
        fig, ax = _figure(arena.size)
        draw_arena(ax, arena)
        im = ax.imshow(
            pot,
            origin="lower",
            extent=(xs[0], xs[-1], ys[0], ys[-1]),
            cmap="viridis",
            zorder=1.5,
            alpha=0.9,
        )
        fig.colorbar(im, ax=ax, label="potential (eq 2)")
        gx, gy = np.meshgrid(xs, ys)
        ax.quiver(gx, gy, np.cos(dirs), np.sin(dirs), color="w", scale=40, width=0.003, zorder=2)
        _goals(ax, goals, places)
        ax.set_title(f"PerAc potential and chosen direction, goal {'AB'[k]} motivated ({tag})")
        _save(fig, folder.file(f"figures/potential_{tag}_{'AB'[k]}.png"))
    fig, ax = _figure(arena.size)
    draw_arena(ax, arena)
    for r, tr in zip(results, traces, strict=True):
        c = _GOAL_COLORS["AB".index(r["goal"])]
        p = tr.pose
        ax.plot(p[:, 0], p[:, 1], "-", lw=1.0, color=c, alpha=0.8 if r["success"] else 0.35)
        ax.plot(p[0, 0], p[0, 1], "o", ms=4, color=c)
        if not r["success"]:
            ax.plot(p[-1, 0], p[-1, 1], "x", ms=6, color="k")
    _goals(ax, goals, places)
    ok = sum(r["success"] for r in results)
    ax.set_title(f"PerAc homing ({tag}): {ok}/{len(results)} reached (blue → A, red → B)")
    _save(fig, folder.file(f"figures/trajectories_{tag}.png"))


def record_perac(
    trace: Any,
    arena: Any,
    goals: list[tuple[float, float]],
    places: list[tuple[float, float]],
    *,
    path: Any = None,
    spawn: bool = False,
    connect: str | None = None,
) -> Any:
    """Records the open-field trials with the goals and the learned places."""
    import rerun as rr

    def extra(rec: rr.RecordingStream, flip: Any) -> None:
        rec.log(
            "arena/brain/places",
            rr.Points2D(flip(np.array(places)), radii=0.05, colors=[255, 160, 40]),
            static=True,
        )
        rec.log(
            "arena/brain/goals",
            rr.Points2D(
                flip(np.array(goals)),
                radii=0.12,
                colors=[[31, 119, 180], [214, 39, 40]],
                labels=["A", "B"],
            ),
            static=True,
        )

    return record(trace, arena, path=path, spawn=spawn, connect=connect, extra=extra)
