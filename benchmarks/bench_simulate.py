"""Throughput of animat's closed loop and camera, on one core, against RatInABox's Agent.

Run from the repository root with the project's venv:

    .venv/bin/python benchmarks/bench_simulate.py                # prints the tables
    .venv/bin/python benchmarks/bench_simulate.py --json benchmarks/results.json

It pins itself to one core (where the OS allows) and sets RAYON_NUM_THREADS=1 before
importing animat. RatInABox (`pip install ratinabox`) is an optional, benchmark-only
dependency: without it, that row and the ratio are skipped. See docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from collections.abc import Callable
from importlib import metadata
from typing import Any

os.environ["RAYON_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402

import animat  # noqa: E402

ROOM = 7.0
CENTRE = (ROOM / 2, ROOM / 2)
WALL_COUNTS = (0, 10, 50, 200)
COLUMN_COUNTS = (90, 180, 360, 720, 1440)
DEFAULT_CAMERA = {
    "columns": 360,
    "rows": 48,
    "fov": 360.0,
    "vfov": 60.0,
    "height": 0.3,
    "range": 30.0,
}


def pin_to_one_core() -> str:
    """Pins this process to CPU 0 where the OS supports it; returns what was done."""
    if hasattr(os, "sched_setaffinity"):
        try:
            os.sched_setaffinity(0, {0})
            return "pinned to CPU 0"
        except OSError as e:
            return f"not pinned ({e})"
    return "not pinned (no sched_setaffinity on this OS)"


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def machine(pinning: str) -> dict[str, Any]:
    return {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "pinning": pinning,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "animat": animat.__version__,
        "ratinabox": version("ratinabox"),
    }


def best_time(fn: Callable[[], object], repeats: int) -> float:
    """The shortest wall-clock time (s) of `repeats` calls of `fn`."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


# --- animat ---------------------------------------------------------------------------


def open_field_world(seed: int = 0) -> animat.World:
    return animat.World(animat.Arena.preset("open-field"), seed=seed, dt=0.05)


def bench_simulate(steps: int, repeats: int, camera_every: int) -> float:
    """Steps/s of `simulate` with RandomWalk in open-field (best of `repeats`)."""
    world = open_field_world()
    brain = animat.RandomWalk(seed=0)
    animat.simulate(world, brain, min(steps, 500), camera_every=camera_every)  # warm-up
    t = best_time(
        lambda: animat.simulate(world, brain, steps, camera_every=camera_every, progress=False),
        repeats,
    )
    return steps / t


def bench_render(world: animat.World, n: int, repeats: int) -> float:
    """Panoramas/s of `world.render()` in a loop, including the copy into numpy."""
    world.render()  # warm-up

    def loop() -> None:
        for _ in range(n):
            world.render()

    return n / best_time(loop, repeats)


def bench_render_along_path(n: int, repeats: int) -> float:
    """Panoramas/s of `world.render()` at the poses of a RandomWalk path (teleport excluded).

    The robot sees more of the near walls and cards along a path than from the centre, so
    this is the ray-casting cost that `simulate(..., camera_every=1)` pays per step.
    """
    poses = animat.simulate(open_field_world(), animat.RandomWalk(seed=0), n).pose
    world = open_field_world()

    def teleport_only() -> None:
        for x, y, h in poses:
            world.teleport(x, y, h)

    def teleport_and_render() -> None:
        for x, y, h in poses:
            world.teleport(x, y, h)
            world.render()

    t = best_time(teleport_and_render, repeats) - best_time(teleport_only, repeats)
    return n / t


def room_builder(name: str, camera: dict[str, Any] | None = None) -> animat.ArenaBuilder:
    """A 7 x 7 m room with open-field's colours, cue cards and pillars, robot at the centre."""
    preset = animat.Arena.preset("open-field").to_dict()
    room = {k: v for k, v in preset["arena"].items() if k not in ("name", "size")}
    b = animat.ArenaBuilder(name, size=(ROOM, ROOM), **room)
    for lm in preset["landmarks"]:
        lm = dict(lm)
        kind, at, color = lm.pop("kind"), lm.pop("at"), lm.pop("color")
        if kind == "pillar":
            b.pillar(at, color=color, **lm)
        else:
            b.card(at, color=color, **lm)
    robot = dict(preset["robot"])
    robot["start"] = [CENTRE[0], CENTRE[1], 90.0]
    robot["camera"] = dict(camera or DEFAULT_CAMERA)
    return b.robot(**robot)


def arena_with_walls(n_walls: int, seed: int = 0) -> animat.Arena:
    """open-field's room plus `n_walls` random short interior segments (0.2-0.8 m).

    A candidate that the builder rejects (it overlaps the robot's start or a pillar)
    is dropped and another is drawn, so the arena has exactly `n_walls` walls.
    """
    rng = np.random.default_rng(seed)
    walls: list[tuple[tuple[float, float], tuple[float, float]]] = []
    tries = 0
    while len(walls) < n_walls:
        tries += 1
        if tries > 100 * (n_walls + 1):
            raise RuntimeError(f"could not place {n_walls} walls")
        p = rng.uniform(0.3, ROOM - 0.3, size=2)
        if np.hypot(*(p - CENTRE)) < 0.5:  # keep the start area clear
            continue
        length = rng.uniform(0.2, 0.8)
        angle = rng.uniform(0.0, np.pi)
        q = np.clip(p + length * np.array([np.cos(angle), np.sin(angle)]), 0.05, ROOM - 0.05)
        wall = ((float(p[0]), float(p[1])), (float(q[0]), float(q[1])))
        try:  # the builder checks a wall against the start and the pillars, not other walls
            room_builder("trial").wall(*wall, thickness=0.05).build()
        except animat.ArenaError:
            continue
        walls.append(wall)
    b = room_builder(f"walls-{n_walls}")
    for wall in walls:
        b.wall(*wall, thickness=0.05)
    return b.build()


def bench_walls(n_render: int, steps: int, repeats: int) -> list[dict[str, Any]]:
    rows = []
    for n in WALL_COUNTS:
        arena = arena_with_walls(n)
        world = animat.World(arena, seed=0, dt=0.05)
        pano = bench_render(world, n_render, repeats)
        brain = animat.RandomWalk(seed=0)
        world2 = animat.World(arena, seed=0, dt=0.05)
        animat.simulate(world2, brain, 500)
        t = best_time(lambda w=world2, b=brain: animat.simulate(w, b, steps), repeats)
        rows.append({"walls": n, "panoramas_per_s": pano, "steps_per_s": steps / t})
    return rows


def bench_columns(n_render: int, repeats: int) -> list[dict[str, Any]]:
    rows = []
    for cols in COLUMN_COUNTS:
        cam = dict(DEFAULT_CAMERA, columns=cols)
        world = animat.World(room_builder(f"cols-{cols}", cam).build(), seed=0, dt=0.05)
        assert world.render().shape == (48, cols, 3)
        # Fewer renders for wide panoramas keep the run short.
        n = max(50, n_render * 360 // cols)
        pano = bench_render(world, n, repeats)
        rows.append({"columns": cols, "rows": 48, "panoramas_per_s": pano})
    return rows


# --- RatInABox ------------------------------------------------------------------------


def bench_ratinabox(steps: int, repeats: int) -> float | None:
    """Steps/s of RatInABox's `Agent.update()` in a 7 x 7 m box, or None without it."""
    try:
        from ratinabox.Agent import Agent
        from ratinabox.Environment import Environment
    except ImportError:
        return None
    env = Environment(params={"dimensionality": "2D", "scale": ROOM})
    agent = Agent(env, params={"dt": 0.05})
    for _ in range(200):  # warm-up
        agent.update()

    def loop() -> None:
        for _ in range(steps):
            agent.update()

    return steps / best_time(loop, repeats)


# --- report ---------------------------------------------------------------------------


def table(headers: list[str], rows: list[list[str]], left: tuple[int, ...] = (0,)) -> str:
    """A plain-text table; the columns in `left` are left-aligned, the rest right-aligned."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]
    line = "  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True))
    sep = "  ".join("-" * w for w in widths)
    body = [
        "  ".join(
            c.ljust(w) if i in left else c.rjust(w)
            for i, (c, w) in enumerate(zip(r, widths, strict=True))
        )
        for r in rows
    ]
    return "\n".join([line, sep, *body])


def fmt(x: float | None) -> str:
    return "n/a" if x is None else f"{x:,.0f}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="PATH", help="also write the results as JSON here")
    ap.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    args = ap.parse_args(argv)

    pinning = pin_to_one_core()
    info = machine(pinning)
    q = args.quick
    steps = 2_000 if q else 20_000
    cam_steps = 200 if q else 2_000
    n_render = 200 if q else 2_000
    rat_steps = 1_000 if q else 10_000
    repeats = 3 if q else 5

    print("animat benchmark (RAYON_NUM_THREADS=1)")
    for k, v in info.items():
        print(f"  {k:10s} {v if v is not None else 'not installed'}")
    print(flush=True)

    t_start = time.perf_counter()
    no_cam = bench_simulate(steps, repeats, camera_every=0)
    cam = bench_simulate(cam_steps, 3, camera_every=1)
    render = bench_render(open_field_world(), n_render, 3)
    render_path = bench_render_along_path(n_render, 3)
    rat = bench_ratinabox(rat_steps, 3)
    ratio = None if rat is None else no_cam / rat
    walls = bench_walls(n_render // 2, steps // 2, 3)
    columns = bench_columns(n_render // 2, 3)
    elapsed = time.perf_counter() - t_start

    rows = [
        ["animat simulate, no camera", fmt(no_cam), "", f"best of {repeats} x {steps} steps"],
        ["animat simulate, camera_every=1", fmt(cam), fmt(cam), f"best of 3 x {cam_steps} steps"],
        ["animat world.render() loop", "", fmt(render), f"best of 3 x {n_render} renders"],
        [
            "animat world.render() along a path",
            "",
            fmt(render_path),
            f"{n_render} RandomWalk poses, teleport excluded",
        ],
        [
            "RatInABox Agent.update()",
            fmt(rat) if rat is not None else "not installed",
            "",
            f"best of 3 x {rat_steps} steps",
        ],
    ]
    print(table(["benchmark", "steps/s", "panoramas/s", "how"], rows, left=(0, 3)))
    if ratio is None:
        print("\nratinabox is not importable: the animat / RatInABox ratio is skipped")
    else:
        print(f"\nanimat (no camera) / RatInABox: {ratio:.1f}x  (target: >= 20x)")
    print(f"panoramas/s with camera_every=1: {cam:,.0f}  (target: >= 5,000 at 360 x 48)")
    print("\ncost vs interior walls (360 x 48 panorama; world step without camera):")
    print(
        table(
            ["walls", "panoramas/s", "us/panorama", "steps/s", "us/step"],
            [
                [
                    str(r["walls"]),
                    fmt(r["panoramas_per_s"]),
                    f"{1e6 / r['panoramas_per_s']:.1f}",
                    fmt(r["steps_per_s"]),
                    f"{1e6 / r['steps_per_s']:.2f}",
                ]
                for r in walls
            ],
        )
    )
    print("\ncost vs camera columns (48 rows, open-field's room):")
    print(
        table(
            ["columns", "panoramas/s", "us/panorama", "ns/column"],
            [
                [
                    str(r["columns"]),
                    fmt(r["panoramas_per_s"]),
                    f"{1e6 / r['panoramas_per_s']:.1f}",
                    f"{1e9 / r['panoramas_per_s'] / r['columns']:.0f}",
                ]
                for r in columns
            ],
        )
    )
    print(f"\n(ran in {elapsed:.0f} s)")

    if args.json:
        results = {
            "machine": info,
            "simulate_no_camera_steps_per_s": no_cam,
            "simulate_camera_steps_per_s": cam,
            "simulate_camera_panoramas_per_s": cam,
            "render_loop_panoramas_per_s": render,
            "render_along_path_panoramas_per_s": render_path,
            "ratinabox_steps_per_s": rat,
            "ratio_animat_over_ratinabox": ratio,
            "walls": walls,
            "columns": columns,
            "settings": {
                "steps": steps,
                "camera_steps": cam_steps,
                "renders": n_render,
                "ratinabox_steps": rat_steps,
                "repeats": repeats,
                "quick": q,
            },
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(results, f, indent=2)
            f.write("\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
