"""Figures of cell populations (re-exported by `animat.plots`): a grid of rate maps and
a population-vector plot, in the manner of RatInABox's."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from animat.config import parameter_error


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def figure_path(path: Any) -> tuple[Path, str]:
    """`path` and the figure format its suffix names (none: PNG), or a `ParameterError`
    on `path` (matplotlib refused an unknown suffix only after the figure was drawn)."""
    from matplotlib.backend_bases import FigureCanvasBase

    if not isinstance(path, (str, os.PathLike)) or not str(path).strip():
        raise parameter_error("path", f"must name an image file (.png, .svg, .pdf), got {path!r}")
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower() or "png"
    known = FigureCanvasBase.get_supported_filetypes()
    if fmt not in known:
        raise parameter_error(
            "path",
            f"{str(path)!r}: .{fmt} is not a figure format; end it in .png, .svg or .pdf "
            f"(or {', '.join('.' + k for k in sorted(known) if k not in ('png', 'svg', 'pdf'))})",
        )
    return path, fmt


def positive(value: Any, field: str) -> float:
    """A positive, finite number, or a `ParameterError` on `field`."""
    number = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )
    if not number or not math.isfinite(value) or not value > 0:
        raise parameter_error(field, f"must be a positive number, got {value!r}")
    return float(value)


def _index(value: Any) -> int | None:
    """An integer (a numpy one too), not a bool; None otherwise."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        return None
    return int(value)


def _array(value: Any, field: str, shape: str) -> np.ndarray:
    try:
        return np.asarray(value, dtype=np.float32)
    except (TypeError, ValueError):
        raise parameter_error(field, f"must be a numeric array {shape}, got {value!r}") from None


def _finish(fig: Any, path: Path, fmt: str) -> Path:
    """Saves `fig` atomically in format `fmt` and closes it."""
    from animat.runfolder import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt), field="path")
    finally:
        _pyplot().close(fig)
    return path


def save_rate_maps(
    maps: np.ndarray,
    path: Path,
    *,
    resolution: float,
    units: Sequence[int] | None = None,
    columns: int = 5,
    title: str | None = None,
    label: str = "rate (Hz)",
) -> Path:
    """A grid of rate maps (`maps`: units × rows × columns, as `rate_map` gives, NaN off
    the free space) with one colour bar and axes in metres; `units` picks which (default
    the first 25)."""
    path, fmt = figure_path(path)
    maps = _array(maps, "maps", "(units, rows, columns)")
    if maps.ndim != 3 or 0 in maps.shape[1:]:
        hint = "; for one map give maps[None]" if maps.ndim == 2 else ""
        raise parameter_error(
            "maps",
            f"must be (units, rows, columns), as rate_map gives, got shape {maps.shape}{hint}",
        )
    resolution = positive(resolution, "resolution")
    n = len(maps)
    if units is None:
        chosen = list(range(min(25, n)))
        if not chosen:
            raise parameter_error("maps", "holds no units to draw (its shape is (0, ...))")
    else:
        picked = [_index(u) for u in units] if isinstance(units, Sequence | np.ndarray) else None
        if not picked or any(u is None or not 0 <= u < n for u in picked):
            raise parameter_error(
                "units", f"must be unit indexes in [0, {n}) (maps holds {n}), got {units!r}"
            )
        chosen = [u for u in picked if u is not None]
    if _index(columns) is None or columns < 1:
        raise parameter_error("columns", f"must be a positive count, got {columns!r}")
    cols = max(1, min(int(columns), len(chosen)))
    rows = -(-len(chosen) // cols)
    _, ny, nx = maps.shape
    extent = (0.0, nx * resolution, 0.0, ny * resolution)
    finite = maps[chosen][np.isfinite(maps[chosen])]
    vmax = float(finite.max()) if finite.size else 1.0
    vmax = vmax if vmax > 0 else 1.0
    aspect = ny / nx
    plt = _pyplot()
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(1.9 * cols + 1.0, 1.9 * rows * aspect + 0.8),
        dpi=110,
        squeeze=False,
        layout="constrained",
    )
    image = None
    for k, ax in enumerate(axes.flat):
        if k >= len(chosen):
            ax.set_axis_off()
            continue
        u = chosen[k]
        image = ax.imshow(
            maps[u], origin="lower", extent=extent, vmin=0.0, vmax=vmax, cmap="inferno"
        )
        ax.set_title(f"cell {u}", fontsize=8)
        ax.tick_params(labelsize=6)
        if k % cols == 0:
            ax.set_ylabel("y (m)", fontsize=7)
        if k // cols == rows - 1 or k + cols >= len(chosen):
            ax.set_xlabel("x (m)", fontsize=7)
    fig.colorbar(image, ax=axes, shrink=0.8, label=label)
    if title:
        fig.suptitle(title)
    return _finish(fig, path, fmt)


def save_population_vector(
    rates: np.ndarray,
    path: Path,
    *,
    dt: float,
    centres: np.ndarray | None = None,
    positions: np.ndarray | None = None,
    at: int = -1,
    title: str | None = None,
) -> Path:
    """The population's rates over time (`rates`: steps × cells, as a trace channel
    `cells.<name>` gives; rows `dt` s apart) as an image with a colour bar; with the
    cells' `centres` (cells × 2, m), also the population vector at row `at`: each cell
    at its centre coloured by its rate, the robot's position (`positions`, steps × 2)
    marked."""
    path, fmt = figure_path(path)
    rates = _array(rates, "rates", "(steps, cells)")
    if rates.ndim != 2 or 0 in rates.shape:
        raise parameter_error(
            "rates", f"must be (steps, cells), at least one of each, got shape {rates.shape}"
        )
    dt = positive(dt, "dt")
    steps, cells = rates.shape
    row_at = _index(at)
    if row_at is None or not -steps <= row_at < steps:
        raise parameter_error(
            "at", f"must be a row of rates, an integer in [{-steps}, {steps}), got {at!r}"
        )
    if centres is not None:
        c = _array(centres, "centres", f"({cells}, 2)")
        if c.shape != (cells, 2):
            raise parameter_error("centres", f"must be ({cells}, 2), got shape {c.shape}")
    if positions is not None:
        p = _array(positions, "positions", f"({steps}, 2)")
        if p.ndim != 2 or p.shape[0] != steps or p.shape[1] < 2:
            raise parameter_error(
                "positions", f"must be ({steps}, 2), a row per row of rates, got shape {p.shape}"
            )
    plt = _pyplot()
    panels = 2 if centres is not None else 1
    fig, axes = plt.subplots(
        1, panels, figsize=(5.5 * panels, 3.6), dpi=110, squeeze=False, layout="constrained"
    )
    ax = axes[0, 0]
    im = ax.imshow(
        rates.T,
        aspect="auto",
        origin="lower",
        interpolation="nearest",
        extent=(0.0, steps * dt, -0.5, cells - 0.5),
        cmap="inferno",
    )
    ax.set_xlabel("time (s)")
    ax.set_ylabel("cell")
    fig.colorbar(im, ax=ax, label="rate (Hz)")
    if centres is not None:
        ax2 = axes[0, 1]
        row = rates[row_at]
        sc = ax2.scatter(c[:, 0], c[:, 1], c=row, s=30, cmap="inferno", vmin=0.0)
        if positions is not None:
            here = p[row_at]
            ax2.plot(here[0], here[1], "c*", ms=14, label="robot")
            ax2.legend(loc="upper right", fontsize=7)
        ax2.set_aspect("equal")
        ax2.set_xlabel("x (m)")
        ax2.set_ylabel("y (m)")
        t = (row_at % steps) * dt
        ax2.set_title(f"population vector at t = {t:.2f} s")
        fig.colorbar(sc, ax=ax2, label="rate (Hz)")
    if title:
        fig.suptitle(title)
    return _finish(fig, path, fmt)
