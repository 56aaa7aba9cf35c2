"""Figures: the arena from above, trajectories, panoramas, rate maps and population
vectors (matplotlib, no display needed).

Each `*_figure` function returns a matplotlib `Figure`; each `save_*` function draws it,
writes it atomically (a PNG at 200 dpi, or SVG or PDF by the file's suffix) and closes
it. Axes are in metres, with equal aspect.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from animat._cell_plots import figure_path, positive, save_population_vector, save_rate_maps
from animat.arenas.outline import outer_ring
from animat.config import parameter_error

__all__ = [
    "arena_figure",
    "draw_arena",
    "panorama_figure",
    "save_arena",
    "save_panorama",
    "save_population_vector",
    "save_rate_maps",
    "save_trajectory",
    "trajectory_figure",
]

ZONE_COLORS = {
    "food": "#e0a030",
    "water": "#3080e0",
    "nest": "#a060c0",
    "danger": "#e03030",
    "goal": "#30c060",
    "platform": "#40c0c0",
    "arm": "#b0b0b0",
}


def _figure(size: tuple[float, float]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    w, h = size
    scale = 6.0 / max(w, h)
    fig, ax = plt.subplots(figsize=(w * scale + 1.2, h * scale + 0.8), dpi=110)
    return fig, ax


def draw_arena(ax: Any, arena: Any) -> None:
    """Draws the arena from above on a matplotlib axes: the outer wall (its rectangle or
    its polygon outline) and the floor,
    the zones (labelled with their names or kinds), the walls and the landmarks (numbered
    by their index), in metres with equal aspect.

    Args:
        ax: A matplotlib `Axes`.
        arena: An `Arena`, or its dict (`Arena.to_dict()`).
    """
    from matplotlib.patches import Circle, Polygon, Rectangle

    d = arena.to_dict() if hasattr(arena, "to_dict") else arena
    room = d["arena"]
    w, h = room["size"]
    t = room.get("wall_thickness", 0.1)
    faces = outer_ring(room)
    ax.add_patch(Polygon(outer_ring(room, t), closed=True, color=room["wall_color"], zorder=0))
    ax.add_patch(Polygon(faces, closed=True, color=room["floor_color"], alpha=0.35, zorder=1))
    ax.add_patch(Polygon(faces, closed=True, fill=False, color="black", lw=0.8, zorder=1))
    for z in d.get("zones", []):
        c = ZONE_COLORS.get(z["kind"], "#888888")
        if z.get("radius") is not None:
            patch = Circle(z["at"], z["radius"], color=c, alpha=0.35, zorder=2)
        else:
            sw, sh = z["size"]
            patch = Rectangle(
                (z["at"][0] - sw / 2, z["at"][1] - sh / 2), sw, sh, color=c, alpha=0.35, zorder=2
            )
        ax.add_patch(patch)
        ax.annotate(
            z.get("name") or z["kind"], z["at"], ha="center", va="center", fontsize=7, zorder=6
        )
    for wall in d.get("walls", []):
        p, q = np.array(wall["from"], float), np.array(wall["to"], float)
        u = (q - p) / np.linalg.norm(q - p)
        n = np.array([-u[1], u[0]]) * wall.get("thickness", 0.1) / 2
        poly = [p + n, q + n, q - n, p - n]
        ax.add_patch(Polygon(poly, closed=True, color=wall["color"], ec="black", lw=0.5, zorder=3))
    for i, lm in enumerate(d.get("landmarks", [])):
        if lm["kind"] == "pillar":
            ax.add_patch(
                Circle(lm["at"], lm["radius"], color=lm["color"], ec="black", lw=0.6, zorder=4)
            )
        else:
            ax.add_patch(
                Rectangle(
                    (lm["at"][0] - 0.06, lm["at"][1] - 0.06),
                    0.12,
                    0.12,
                    color=lm["color"],
                    ec="black",
                    lw=0.6,
                    zorder=4,
                )
            )
        ax.annotate(
            str(i), lm["at"], xytext=(3, 3), textcoords="offset points", fontsize=6, zorder=6
        )
    ax.set_xlim(-t - 0.1, w + t + 0.1)
    ax.set_ylim(-t - 0.1, h + t + 0.1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(room.get("name", "arena"))


def _save(fig: Any, path: Path, dpi: int = 200) -> Path:
    """Saves `fig` atomically in the format of `path`'s suffix and closes it."""
    import matplotlib.pyplot as plt

    from animat.runfolder import atomic_write

    try:
        path, fmt = figure_path(path)
        fig.tight_layout()
        atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=fmt), field="path")
    finally:
        plt.close(fig)
    return path


def _arena_dict(arena: Any) -> dict[str, Any]:
    """`arena`'s dict: an `Arena`, its dict, or what names one (a preset, a TOML file,
    `generated:KIND:SEED`), else a `ParameterError` on `arena`."""
    from animat._animat import AnimatIOError, ArenaError, ParameterError

    if isinstance(arena, dict):
        return arena
    if hasattr(arena, "to_dict"):
        return arena.to_dict()
    if isinstance(arena, (str, Path)):
        from animat.experiments.common import resolve_arena

        try:
            return resolve_arena(arena).to_dict()
        except (ParameterError, ArenaError, AnimatIOError) as e:
            message = str(e).removeprefix(f"{getattr(e, 'field', None)}: ")
            if str(arena) not in message:
                message = f"{str(arena)!r}: {message}"
            raise parameter_error("arena", message) from None
    raise parameter_error(
        "arena",
        "must be an Arena, its dict, a preset name, an arena TOML file or "
        f"generated:KIND:SEED, got {type(arena).__name__}",
    )


def arena_figure(arena: Any, *, start: bool = True) -> Any:
    """A figure of `arena` from above (walls, landmarks, zones).

    Args:
        arena: The arena.
        start: Also draw the robot at its start pose, with an arrow for its heading.

    Returns:
        A matplotlib `Figure` (the caller closes it, or saves it with `save_arena`).
    """
    d = _arena_dict(arena)
    fig, ax = _figure(tuple(d["arena"]["size"]))
    draw_arena(ax, d)
    robot = d.get("robot", {})
    if start:
        # No start given: the world puts the robot at the frame's centre, facing east.
        w, h = d["arena"]["size"]
        x, y, hd = robot.get("start") or (w / 2, h / 2, 0.0)
        from matplotlib.patches import Circle

        ax.add_patch(Circle((x, y), robot["radius"], color=robot["color"], zorder=5))
        r = robot["radius"] * 1.8
        ax.arrow(
            x,
            y,
            r * np.cos(np.radians(hd)),
            r * np.sin(np.radians(hd)),
            width=0.01,
            color="k",
            zorder=6,
        )
    return fig


def save_arena(arena: Any, path: Path, *, start: bool = True) -> Path:
    """Saves `arena_figure(arena, start=start)` to `path`, atomically.

    Args:
        arena: The arena.
        path: The file; its suffix chooses the format (`.png` at 200 dpi, `.svg`, `.pdf`).
            Missing folders are made.
        start: Also draw the robot at its start pose.

    Returns:
        `path`.
    """
    figure_path(path)  # checked before the figure is drawn
    return _save(arena_figure(arena, start=start), path)


def trajectory_figure(arena: Any, trace: Any) -> Any:
    """A figure of the arena from above with the true path of `trace` (dots coloured by
    time, with a colour bar in seconds), odometry's estimate (dashed), the start (circle)
    and the end (square).

    Args:
        arena: The arena the run took place in.
        trace: The run (`animat.simulate`'s `Trace`).

    Returns:
        A matplotlib `Figure`.
    """
    d = _arena_dict(arena)
    fig, ax = _figure(tuple(d["arena"]["size"]))
    draw_arena(ax, d)
    pose = trace.pose
    if len(pose):
        ax.plot(
            trace.odometry_pose[:, 0],
            trace.odometry_pose[:, 1],
            color="0.4",
            lw=0.6,
            ls="--",
            label="odometry",
            zorder=7,
        )
        sc = ax.scatter(
            pose[:, 0], pose[:, 1], c=trace.time, s=1.5, cmap="viridis", zorder=8, label="true path"
        )
        fig.colorbar(sc, ax=ax, label="time (s)", shrink=0.8)
        ax.plot(*pose[0, :2], "o", color="white", mec="black", zorder=9, label="start")
        ax.plot(*pose[-1, :2], "s", color="black", zorder=9, label="end")
        ax.legend(loc="upper right", fontsize=7)
    return fig


def save_trajectory(arena: Any, trace: Any, path: Path) -> Path:
    """Saves `trajectory_figure(arena, trace)` to `path` (format by its suffix),
    atomically, and returns `path`."""
    figure_path(path)
    return _save(trajectory_figure(arena, trace), path)


def panorama_figure(image: np.ndarray, *, title: str = "panorama", fov: float = 360.0) -> Any:
    """A figure of a camera image with its azimuth axis in degrees (the image's left is
    the robot's left).

    Args:
        image: A (rows, columns, 3) uint8 image (`Senses.panorama`, `trace.frames[k]`,
            `World.render()`).
        title: The figure's title.
        fov: The camera's horizontal field of view (degrees); default 360.

    Returns:
        A matplotlib `Figure`.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    try:
        image = np.asarray(image)
    except (TypeError, ValueError):  # a ragged list
        image = np.zeros((0,))
    colour = image.ndim == 3 and image.shape[2] in (3, 4)
    if not (colour or image.ndim == 2) or 0 in image.shape or image.dtype.kind not in "buif":
        raise parameter_error(
            "image",
            "must be a (rows, columns, 3) image of at least one pixel, as Senses.panorama "
            f"gives, got {'shape ' + str(image.shape) if image.dtype != object else 'no array'}",
        )
    fov = positive(fov, "fov")
    if fov > 360:
        raise parameter_error("fov", f"must be at most 360 degrees, got {fov!r}")
    rows, cols = image.shape[:2]
    fig, ax = plt.subplots(figsize=(10, 10 * rows / cols + 0.9), dpi=110)
    ax.imshow(
        image, extent=(fov / 2, -fov / 2, -0.5, rows - 0.5), aspect="auto", interpolation="nearest"
    )
    ax.set_xlabel("azimuth relative to the heading (deg; the image's left is the robot's left)")
    ax.set_ylabel("image row (top: up)")
    ax.set_yticks([])
    ax.set_title(title)
    return fig


def save_panorama(
    image: np.ndarray, path: Path, *, title: str = "panorama", fov: float = 360.0
) -> Path:
    """Saves `panorama_figure(image, title=title, fov=fov)` to `path` (format by its
    suffix), atomically, and returns `path`."""
    figure_path(path)
    return _save(panorama_figure(image, title=title, fov=fov), path)
