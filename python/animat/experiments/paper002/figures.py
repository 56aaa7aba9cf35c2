"""The figures of `animat run follow-person`, drawn as the paper does in the ceiling
camera's image (pixels, v down): Fig. 3 (the GNG growing, shaded by reward), Fig. 4 (a
navigation sequence with the ring field's bump drawn around the robot) and Fig. 5 (the
sonar interaction at the obstacle), and every approach path in the room (m). Each
function returns a matplotlib figure; `save_all` saves them through `run.figure`."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat._animat import World

__all__ = ["gng_growth", "navigation", "obstacle_figure", "paths", "save_all"]


def _outline(world: World, pts: np.ndarray, n: int = 12) -> np.ndarray:
    """A closed polygon (m) sampled along its edges and projected into the image."""
    out = []
    for a, b in zip(pts, np.roll(pts, -1, axis=0), strict=True):
        for f in np.linspace(0.0, 1.0, n, endpoint=False):
            out.append(world.ceiling_project(*(a + f * (b - a))))
    return np.array(out)


def _room(ax: Any, world: World, obstacle: dict[str, Any] | None = None) -> None:
    """The room's walls, furniture and pillars, projected (fish-eye) into the image."""
    from matplotlib.patches import Polygon

    d = world.arena.to_dict()
    w, h = d["arena"]["size"]
    ax.add_patch(
        Polygon(_outline(world, np.array([[0, 0], [w, 0], [w, h], [0, h]]), 40), fill=False, lw=1)
    )
    walls = list(d.get("walls", []))
    if obstacle is not None:
        walls.append(
            {
                "from": obstacle["start"],
                "to": obstacle["end"],
                "thickness": obstacle["thickness"],
                "color": "#e0c020",
            }
        )
    for wall in walls:
        p, q = np.array(wall["from"], float), np.array(wall["to"], float)
        u = (q - p) / np.linalg.norm(q - p)
        nrm = np.array([-u[1], u[0]]) * wall.get("thickness", 0.1) / 2
        poly = _outline(world, np.array([p + nrm, q + nrm, q - nrm, p - nrm]))
        hatch = "//" if wall.get("blocks") == "robot" else None
        ax.add_patch(Polygon(poly, color=wall["color"], alpha=0.6, hatch=hatch, lw=0.3))
    for lm in d.get("landmarks", []):
        if lm["kind"] == "pillar":
            a = np.linspace(0, 2 * np.pi, 24, endpoint=False)
            c = np.array(lm["at"]) + lm["radius"] * np.c_[np.cos(a), np.sin(a)]
            ax.add_patch(Polygon(_outline(world, c, 1), color=lm["color"], alpha=0.6, lw=0.3))
    iw, ih = world.ceiling_image_size
    ax.set_xlim(0, iw)
    ax.set_ylim(ih, 0)
    ax.set_aspect("equal")
    ax.set_xlabel("image u (px)", fontsize=7)
    ax.set_ylabel("image v (px)", fontsize=7)
    ax.tick_params(labelsize=6)


def _gng(ax: Any, nodes: np.ndarray, edges: np.ndarray, reward: np.ndarray | None) -> Any:
    for i, j, c in edges:
        a, b = nodes[int(i)], nodes[int(j)]
        ax.plot([a[0], b[0]], [a[1], b[1]], color="k", lw=0.4 + 0.8 * c, alpha=0.3 + 0.5 * c)
    alive = np.isfinite(nodes[:, 0])
    r = np.zeros(len(nodes)) if reward is None or len(reward) != len(nodes) else reward
    return ax.scatter(
        nodes[alive, 0],
        nodes[alive, 1],
        c=r[alive],
        cmap="gray",
        vmin=0,
        vmax=1,
        s=14,
        edgecolors="k",
        linewidths=0.4,
        zorder=5,
    )


def _bump(ax: Any, at: np.ndarray, field: np.ndarray, base: float = 15.0) -> None:
    """The ring field around the robot: radius base + 30·[u]⁺ per neuron (the paper's red
    circle of 15 px where the activation is zero); image angles, v down."""
    k = len(field)
    a = np.arange(k + 1) * 2 * np.pi / k
    u = np.r_[field, field[:1]]
    rad = base + 30.0 * np.clip(u, 0, None)
    ax.plot(at[0] + rad * np.cos(a), at[1] + rad * np.sin(a), color="red", lw=1.0, zorder=7)


def _image_path(world: World, trace: Any) -> np.ndarray:
    return np.array([world.ceiling_project(x, y) for x, y in trace.pose[:, :2]])


def _sequence(ax_row: Any, world: World, tr: Any, result: dict, obstacle: Any) -> None:
    field = np.asarray(tr.channels["field"])
    robot = np.asarray(tr.channels["robot_px"])
    path = _image_path(world, tr)
    person = world.ceiling_project(*result["person"])
    n = len(tr)
    for ax, k in zip(ax_row, np.linspace(0, n - 1, len(ax_row)).astype(int), strict=True):
        _room(ax, world, obstacle)
        ax.plot(path[: k + 1, 0], path[: k + 1, 1], color="tab:blue", lw=1)
        ax.scatter(*person, marker="*", s=120, color="tab:green", zorder=8)
        ax.scatter(*robot[k, :2], s=10, color="magenta", zorder=8)
        o = robot[k, 2]
        ax.plot(
            [robot[k, 0], robot[k, 0] + 14 * np.cos(o)],
            [robot[k, 1], robot[k, 1] + 14 * np.sin(o)],
            color="gold",
            lw=1.5,
            zorder=8,
        )
        _bump(ax, robot[k, :2], field[k])
        ax.set_title(f"step {k}", fontsize=8)


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def gng_growth(world: World, snaps: list[dict[str, Any]]) -> Any:
    """Fig. 3: the map growing while the person walks; grey level = reward."""
    plt = _plt()
    fig, axes = plt.subplots(
        1, len(snaps), figsize=(3.2 * len(snaps) + 1, 2.9), layout="constrained"
    )
    dots = None
    for ax, s in zip(np.atleast_1d(axes), snaps, strict=True):
        _room(ax, world)
        dots = _gng(ax, s["nodes"], s["edges"], s["reward"])
        ax.scatter(*world.ceiling_project(*s["person"]), marker="*", s=80, color="tab:green")
        ax.set_title(
            f"t = {s['t']:.0f} s, {int(np.isfinite(s['nodes'][:, 0]).sum())} neurons", fontsize=8
        )
    if dots is not None:
        fig.colorbar(dots, ax=axes, label="reward r (unitless)", shrink=0.8)
    fig.suptitle("The GNG learned by watching the person (paper 002, Fig. 3)", fontsize=9)
    return fig


def navigation(world: World, trace: Any, result: dict[str, Any]) -> Any:
    """Fig. 4: one approach, with the field's bump around the robot."""
    plt = _plt()
    fig, axes = plt.subplots(1, 4, figsize=(12.8, 2.9))
    _sequence(axes, world, trace, result, None)
    fig.suptitle("Navigation to the person; red: the ring field (paper 002, Fig. 4)", fontsize=9)
    return fig


def obstacle_figure(
    world: World, trace: Any, result: dict[str, Any], obstacle: dict[str, Any]
) -> Any:
    """Fig. 5: the sonar interaction at the obstacle in one trial."""
    plt = _plt()
    tr = trace
    reflex = np.asarray(tr.channels["reflex"])[:, 0]
    on = np.flatnonzero(reflex)
    k0 = int(on[0]) if len(on) else len(tr) // 2
    fig = plt.figure(figsize=(12.8, 5.8))
    ks = np.clip([k0 - 40, k0, k0 + 60, k0 + 160], 0, len(tr) - 1)
    field = np.asarray(tr.channels["field"])
    robot = np.asarray(tr.channels["robot_px"])
    path = _image_path(world, tr)
    person = world.ceiling_project(*result["person"])
    for col, k in enumerate(ks):
        ax = fig.add_subplot(2, 4, col + 1)
        _room(ax, world, obstacle)
        ax.plot(path[: k + 1, 0], path[: k + 1, 1], color="tab:blue", lw=1)
        ax.scatter(*person, marker="*", s=120, color="tab:green", zorder=8)
        _bump(ax, robot[k, :2], field[k])
        ax.set_title(f"step {k}" + (" (reflex)" if reflex[k] else ""), fontsize=8)
    ax = fig.add_subplot(2, 2, 3)
    t = np.arange(len(tr)) * tr.dt
    im = ax.imshow(
        np.clip(field.T, 0, None),
        aspect="auto",
        origin="lower",
        cmap="Reds",
        extent=(0, t[-1] if len(t) else 1, 0, 360),
    )
    fig.colorbar(im, ax=ax, label="[u]⁺ (unitless)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("field neuron (deg)")
    ax.set_title("ring field [u]⁺", fontsize=8)
    ax = fig.add_subplot(2, 2, 4)
    ax.plot(t, np.asarray(tr.channels["c_followed"])[:, 0], label="c_ij followed")
    ax.fill_between(t, 0, reflex, color="tab:red", alpha=0.3, step="mid", label="reflex")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("c_ij (unitless); reflex (on/off)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
    fig.suptitle("Sonar interaction at the obstacle (paper 002, Fig. 5)", fontsize=9)
    return fig


def paths(
    world: World,
    track: np.ndarray,
    runs: list[tuple[str, list[Any], list[dict[str, Any]]]],
) -> Any:
    """Every approach path in the room (m): blue reached the person, red did not."""
    from animat.plots import draw_arena

    plt = _plt()
    fig, axes = plt.subplots(1, len(runs), figsize=(5 * len(runs), 4.2))
    for ax, (title, trs, res) in zip(np.atleast_1d(axes), runs, strict=True):
        draw_arena(ax, world.arena.to_dict())
        ax.plot(track[:, 0], track[:, 1], color="0.6", lw=0.3)
        for tr, r in zip(trs, res, strict=True):
            ax.plot(
                tr.pose[:, 0],
                tr.pose[:, 1],
                lw=0.8,
                color="tab:blue" if r["success"] else "tab:red",
            )
            ax.scatter(*r["person"], marker="*", color="tab:green", s=40, zorder=6)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{title}: {sum(r['success'] for r in res)}/{len(res)} reached", fontsize=9)
    return fig


def save_all(
    run: Any,
    world: World,
    snaps: list[dict[str, Any]],
    track: np.ndarray,
    traces: list[Any],
    results: list[dict[str, Any]],
    o_traces: list[Any],
    o_results: list[dict[str, Any]],
    obstacle: dict[str, Any] | None,
) -> None:
    """figures/gng_growth, navigation, obstacle and paths, through `run.figure`."""
    if run.folder is None or run.config.record.figures == "none":
        return
    run.figure(gng_growth(world, snaps), "gng_growth")
    if traces:
        ok = [i for i, r in enumerate(results) if r["success"]] or [0]
        i = max(ok, key=lambda k: results[k]["geodesic_m"])
        run.figure(navigation(world, traces[i], results[i]), "navigation")
    if o_traces and obstacle is not None:
        # A successful trial with reflexes (the paper's Fig. 5), else the most reflexes.
        score = [r["reflex_steps"] * (1 + 1000 * r["success"]) for r in o_results]
        i = int(np.argmax(score))
        run.figure(obstacle_figure(world, o_traces[i], o_results[i], obstacle), "obstacle")
    runs = [("approach", traces, results)]
    if o_traces:
        runs.append(("approach with the obstacle", o_traces, o_results))
    run.figure(paths(world, track, runs), "paths")
