"""A sweep's plan: its seeds, its grid of parameter values and their product, bounded
before anything is built (`animat sweep --seeds`, `--grid`), and whether a folder's
`sweep.json` is the same sweep."""

from __future__ import annotations

import itertools
import json
import math
import operator
import socket
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from animat._animat import AnimatError
from animat.config import parameter_error, parse_value

__all__ = [
    "MAX_RUNS",
    "MAX_SEEDS",
    "check_reachable",
    "parse_grid",
    "parse_seeds",
    "plan",
    "read_definition",
    "same_sweep",
]


#: The most seeds of one sweep (each is at least one run folder).
MAX_SEEDS = 100_000
#: The most runs of one sweep: grid points × seeds.
MAX_RUNS = 1_000_000
#: How long to wait for a Ray cluster's head to answer (s): `ray.init` itself retries
#: an unreachable address for minutes.
CONNECT_TIMEOUT = 5.0


def _integer(v: Any) -> int:
    """An integer (a numpy one too), not a bool or a float (1.5 is no seed)."""
    if isinstance(v, bool):
        raise TypeError(v)
    return operator.index(v)


def parse_seeds(text: str | Iterable[int]) -> list[int]:
    """`"0:32"` (a range), `"0,3,7"` or `"5"`, or an iterable of integers; at most
    `MAX_SEEDS` seeds, each in [0, 2^64)."""
    if isinstance(text, range) and len(text) > MAX_SEEDS:  # counted before it is built
        raise parameter_error("seeds", f"at most {MAX_SEEDS:,} seeds in one sweep, got {text!r}")
    if not isinstance(text, str):
        try:
            seeds = [_integer(s) for s in text]
        except TypeError:
            raise parameter_error(
                "seeds", f"must be integers, A:B, a list a,b,c or one seed, got {text!r}"
            ) from None
    else:
        try:
            if ":" in text:
                a, b = (int(v) for v in text.split(":"))
                seeds = None
            else:
                seeds = [int(s) for s in text.split(",") if s.strip()]
        except ValueError:
            raise parameter_error(
                "seeds", f"must be A:B, a list a,b,c or one seed, got {text!r}"
            ) from None
        if seeds is None:  # a range: counted before it is built
            if b - a > MAX_SEEDS:
                raise parameter_error(
                    "seeds", f"at most {MAX_SEEDS:,} seeds in one sweep, got {text!r}"
                )
            seeds = list(range(a, b))
    if not seeds or any(not 0 <= s < 2**64 for s in seeds):
        raise parameter_error("seeds", f"must be one or more seeds in [0, 2^64), got {text!r}")
    if len(set(seeds)) < len(seeds):
        twice = next(s for k, s in enumerate(seeds) if s in seeds[:k])
        raise parameter_error("seeds", f"seed {twice} appears more than once")
    if len(seeds) > MAX_SEEDS:
        raise parameter_error(
            "seeds", f"at most {MAX_SEEDS:,} seeds in one sweep, got {len(seeds):,}"
        )
    return seeds


def parse_grid(items: Sequence[str] | dict[str, Sequence[Any]]) -> dict[str, list[Any]]:
    """`["brain.vigilance=0.8,0.9"]` (or a dict of path to values) as path → values."""
    if isinstance(items, dict):
        grid = {}
        for k, v in items.items():
            if isinstance(v, (str, bytes, dict)) or not isinstance(v, Iterable):
                raise parameter_error(f"grid.{k}", f"must be a list of values, got {v!r}")
            grid[str(k)] = [_plain(x) for x in v]
    elif isinstance(items, str) or not isinstance(items, Iterable):
        raise parameter_error("grid", f"must be key.path=v1,v2,... items or a dict, got {items!r}")
    else:
        grid = {}
        for item in items:
            path, eq, text = str(item).partition("=")
            if not eq or not path.strip():
                raise parameter_error("grid", f"takes key.path=v1,v2,..., got {item!r}")
            if path.strip() in grid:  # a second item would silently replace the first
                raise parameter_error(
                    f"grid.{path.strip()}", "is given twice; give its values once"
                )
            values = parse_value(f"[{text}]")
            if not isinstance(values, list):
                values = [parse_value(v.strip()) for v in text.split(",")]
            grid[path.strip()] = values
    for path, values in grid.items():
        if not values:
            raise parameter_error(f"grid.{path}", "has no values")
        if path == "seed" or path.startswith("seed."):
            raise parameter_error(f"grid.{path}", "a sweep's seeds are its seeds (--seeds)")
    return grid


def _plain(v: Any) -> Any:
    """A numpy scalar as the Python number it holds (the configuration's TOML takes no
    numpy types)."""
    return v.item() if hasattr(v, "item") and getattr(v, "shape", None) == () else v


def plan(grid: dict[str, list[Any]], seeds: Sequence[int]) -> list[tuple[int, dict[str, Any], int]]:
    """Every (point index, point, seed) of the sweep, points in grid order."""
    keys = list(grid)
    runs = math.prod(len(v) for v in grid.values()) * len(seeds)
    if runs > MAX_RUNS:
        raise parameter_error(
            "grid", f"{runs:,} runs (grid points × seeds); one sweep takes at most {MAX_RUNS:,}"
        )
    points = [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*grid.values())]
    return [(i, p, s) for i, p in enumerate(points) for s in seeds]


def check_reachable(address: str | None, timeout: float = CONNECT_TIMEOUT) -> None:
    """Refuses a Ray address (`HOST:PORT` or `ray://HOST:PORT`) whose head does not accept
    a connection within `timeout` s, as a `ParameterError` naming `backend`. `None`,
    `auto` and `local` are Ray's own and pass."""
    if address is None or address in ("auto", "local"):
        return
    where = address.removeprefix("ray://")
    host, _, port = where.rpartition(":")
    host = host.strip("[]")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise parameter_error(
            "backend", f"a Ray address is HOST:PORT or ray://HOST:PORT, got {address!r}"
        )
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as e:
        raise parameter_error(
            "backend", f"no Ray cluster answers at {address!r} within {timeout:g} s ({e})"
        ) from None


def read_definition(path: Path) -> Any:
    """The sweep a folder's `sweep.json` holds (a file that is not JSON holds none)."""
    try:
        return json.loads(path.read_text())
    except (ValueError, OSError):
        raise parameter_error(
            "out", f"{path} is not a sweep's definition (not JSON); choose another --out"
        ) from None


def same_sweep(known: Any, definition: dict[str, Any], base: Any) -> bool:
    """Whether a folder's `sweep.json` content `known` is the sweep `definition`: the
    same experiment, grid, seeds and base configuration, and fixed `sets` that configure
    a run alike (the same items in another order are the same sweep)."""
    from animat.experiments.runner import configure

    mine = json.loads(json.dumps(definition))
    if known == mine:
        return True
    if not isinstance(known, dict) or not isinstance(known.get("sets"), list):
        return False
    if any(known.get(k) != mine[k] for k in ("experiment", "grid", "seeds", "config")):
        return False

    def resolved(sets: list[Any]) -> Any:
        run = configure(mine["experiment"], config=base, sets=[str(x) for x in sets], seed=0)
        return run.model_dump(mode="json")

    try:
        return resolved(known["sets"]) == resolved(mine["sets"])
    except AnimatError:
        return False
