"""The panorama in the closed loop beside ViZDoom, in the same run, on one core.

    pip install vizdoom            # a benchmark-only dependency, not animat's
    .venv/bin/python benchmarks/bench_vizdoom.py [--seconds 5]

ViZDoom 1.3 renders its `basic` scenario at 160 × 120 RGB with the depth buffer, one
frame per action (`make_action`, then the state's screen and depth buffers). animat:
`simulate` with a `RandomWalk` and the camera every step in `open-field`, at its default
360 × 48 panorama and at 160 × 120 (a 90° field of view, ViZDoom's frame size). Both
pinned to one core. See docs/performance.md, "The panorama in the closed loop".
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("RAYON_NUM_THREADS", "1")

import animat  # noqa: E402


def vizdoom_fps(seconds: float) -> float | None:
    try:
        import vizdoom as vzd
    except ImportError:
        return None
    game = vzd.DoomGame()
    game.load_config(os.path.join(vzd.scenarios_path, "basic.cfg"))
    game.set_window_visible(False)
    game.set_screen_resolution(vzd.ScreenResolution.RES_160X120)
    game.set_screen_format(vzd.ScreenFormat.RGB24)
    game.set_depth_buffer_enabled(True)
    game.set_episode_timeout(10**9)
    game.init()
    actions = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        if game.is_episode_finished():
            game.new_episode()
        game.make_action(actions[n % 3])
        state = game.get_state()
        if state is not None:
            _ = state.screen_buffer, state.depth_buffer
        n += 1
    fps = n / (time.perf_counter() - t0)
    game.close()
    return fps


def animat_fps(columns: int, rows: int, fov: float, seconds: float) -> float:
    text = animat.Arena.preset("open-field").to_toml()
    text = text.replace("columns = 360", f"columns = {columns}").replace(
        "rows = 48", f"rows = {rows}"
    )
    text = text.replace("fov = 360.0", f"fov = {fov}")
    arena = animat.Arena.parse(text)
    world = animat.World(arena, seed=0)
    walk = animat.RandomWalk(seed=0)
    steps = 500
    best = 0.0
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end:
        t0 = time.perf_counter()
        animat.simulate(world, walk, steps, camera_every=1, progress=False)
        best = max(best, steps / (time.perf_counter() - t0))
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0)
    args = ap.parse_args()
    os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    rows = [
        ("animat 360 x 48 panorama (loop steps/s)", animat_fps(360, 48, 360.0, args.seconds)),
        ("animat 160 x 120, 90 deg (loop steps/s)", animat_fps(160, 120, 90.0, args.seconds)),
    ]
    doom = vizdoom_fps(args.seconds)
    rows.append(("ViZDoom 160 x 120 RGB + depth (frames/s)", doom))
    for name, v in rows:
        print(f"{name:44s} {'-' if v is None else f'{v:9.0f}'}")


if __name__ == "__main__":
    main()
