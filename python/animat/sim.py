"""`simulate`: run a brain in a world for N steps in Rust, with an optional progress bar."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

from animat import _animat
from animat.config import parameter_error

__all__ = ["simulate"]

#: Runs at least this long show a progress bar by default (when stderr is a terminal).
PROGRESS_THRESHOLD = 20_000


def simulate(
    world: _animat.World,
    brain: Any,
    steps: int,
    *,
    record_every: int = 1,
    camera_every: int = 0,
    record_range: bool = True,
    stop_at: tuple[float, float, float] | None = None,
    progress: bool | None = None,
    cells: Sequence[Any] = (),
) -> _animat.Trace:
    """Runs `brain` in `world` for `steps` steps (the loop in Rust) and returns the `Trace`.

    Args:
        world: The world to run in; it keeps its state (pose, time, noise stream) after
            the run, so successive calls continue one another.
        brain: A native brain (`RandomWalk`, `Commands`, `TransitionBrain`, ...) or any
            object with a `step(senses) -> (forward, turn)` method (the slow path: Python
            is called each step; it may declare `needs = ("range", ...)`, the senses it
            reads).
        steps: Number of steps of `world.dt` seconds each.
        record_every: Record a row (pose, command, range, the brain's exports) every this
            many steps; 0 records none, for runs of any length. Default 1.
        camera_every: Record a panorama every this many steps; 0 (the default) never.
        record_range: Record the range fans' readings (default True).
        stop_at: `(x, y, radius)` in metres: end the run once the robot is within
            `radius` of (x, y). Default None: run all `steps`.
        progress: Show a progress bar: None (the default) shows one for runs of at least
            `PROGRESS_THRESHOLD` steps when stderr is a terminal; True or False force it.
        cells: Populations of `animat.cells` whose rates are recorded in every row as the
            channel `cells.<name>`.

    Returns:
        The trace: row `k` holds what the brain sensed and the command it chose at the
        `k`-th recorded step.

    Raises:
        ParameterError: On a bad option (a negative stride, a bad `stop_at`), or a brain
            that refers to zones or senses the arena lacks.
        BrainError: When a Python brain returns something other than two finite
            numbers in order (a tuple, a list or an array). An exception a Python brain
            raises comes through as it was raised, with its traceback.
    """
    # A steps that is no integer is the native call's ParameterError, not a comparison's.
    long = type(steps) is int and steps >= PROGRESS_THRESHOLD
    show = progress if progress is not None else long and sys.stderr.isatty()
    options = {
        "record_every": record_every,
        "camera_every": camera_every,
        "record_range": record_range,
        "stop_at": stop_at,
        "cells": _cells(cells),
    }
    if not show:
        return _animat.simulate(world, brain, steps, **options)
    from tqdm import tqdm

    with tqdm(total=steps, unit="step", desc="simulate", leave=False) as bar:
        last = [0]

        def report(done: int) -> None:
            bar.update(done - last[0])
            last[0] = done

        chunk = max(500, min(5000, steps // 100 or 1))
        return _animat.simulate(world, brain, steps, progress=report, chunk=chunk, **options)


def _cells(cells: Any) -> list[Any]:
    """The cell populations to read: None reads none; anything else must be a sequence."""
    if cells is None:
        return []
    if isinstance(cells, (str, bytes)):  # a sequence of letters, not of populations
        raise parameter_error("cells", f"must be a sequence of cell populations, got {cells!r}")
    try:
        return list(cells)
    except TypeError:
        raise parameter_error(
            "cells", f"must be a sequence of cell populations, got {cells!r}"
        ) from None
