"""`animat run danger`: paper 001, Section 6.1, Figs. 12–13.

Three motivations (food, water, rest at the nest) in the `danger` preset, whose two
dangerous areas lie across the direct routes from the nest. The same animat (same
seeds) lives twice: with the negative reward in the dangerous areas (dR/dt < 0, so the
links learned there are reinforced less and paths through them look longer) and
without. Summary: `danger.occupancy_ratio`, the time spent in the dangerous areas with
the negative reward over the time without (below 1: avoidance, Fig. 13).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from animat._animat import Arena, ParameterError, SurvivalBrain, World
from animat.experiments.common import resolve_arena, split_seed
from animat.experiments.life import NEEDS, Life, live, summary_params, zone_indices
from animat.runfolder import RunFolder, flat_table, toml_table

__all__ = ["danger"]


def _in_danger(arena: Arena, xy: np.ndarray) -> np.ndarray:
    inside = np.zeros(len(xy), dtype=bool)
    for z in arena.to_dict().get("zones", []):
        if z["kind"] != "danger":
            continue
        (cx, cy) = z["at"]
        if z.get("size") is not None:
            w, h = z["size"]
            inside |= (np.abs(xy[:, 0] - cx) <= w / 2) & (np.abs(xy[:, 1] - cy) <= h / 2)
        else:
            inside |= np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) <= z["radius"]
    return inside


def danger(
    *,
    arena: str | Path | Arena = "danger",
    hours: float = 2.0,
    seed: int = 0,
    explore_s: float = 600.0,
    explore_max_s: float = 7200.0,
    out: str | Path | None = None,
    dt: float = 0.05,
    progress: bool | None = None,
    brain_params: dict[str, Any] | None = None,
    **_ignored: Any,
) -> dict[str, Any]:
    """Run the experiment; write the run folder to `out` if given; return the summary."""
    arena = resolve_arena(arena)
    kinds = zone_indices(arena)
    if not kinds["danger"]:
        raise ParameterError(f"arena: {arena.name!r} has no zone of kind 'danger'")
    world_seed, brain_seed, _ = split_seed(seed)
    t0 = time.perf_counter()
    lives: dict[str, Life] = {}
    brains: dict[str, SurvivalBrain] = {}
    for case in ("with", "without"):
        world = World(arena, seed=world_seed, dt=dt)
        brain = SurvivalBrain(
            food=kinds["food"],
            water=kinds["water"],
            nest=kinds["nest"],
            danger=kinds["danger"] if case == "with" else [],
            seed=brain_seed,
            **(brain_params or {}),
        )
        lives[case] = live(
            world, brain, hours=hours, explore_s=explore_s, explore_max_s=explore_max_s, dt=dt
        )
        brains[case] = brain
    occupancy = {}
    for case, life in lives.items():
        alive = life.alive.astype(bool)
        occupancy[case] = (
            float(_in_danger(arena, life.pose[alive, :2]).mean()) if alive.any() else 0.0
        )
    e = brains["with"].params["essentials"]
    summary: dict[str, Any] = {
        "experiment": "danger",
        "arena": arena.name,
        "seed": seed,
        "danger.hours": hours,
        "danger.occupancy_with": occupancy["with"],
        "danger.occupancy_without": occupancy["without"],
        "danger.occupancy_ratio": (
            occupancy["with"] / occupancy["without"] if occupancy["without"] > 0 else None
        ),
    }
    for case, life in lives.items():
        comfort = life.comfort(e["lt"], e["ht"])
        summary[f"danger.{case}.time_alive_s"] = life.time_alive_s
        summary[f"danger.{case}.deaths"] = int(life.died)
        for n in NEEDS:
            summary[f"danger.{case}.comfort_fraction.{n}"] = comfort[n]
    summary["timing.total_s"] = time.perf_counter() - t0
    if progress:
        print(
            f"danger: time in the dangerous areas {occupancy['with']:.3f} with the negative "
            f"reward, {occupancy['without']:.3f} without "
            f"(ratio {summary['danger.occupancy_ratio']})"
        )
    if out is None:
        return summary
    folder = RunFolder(out)
    config = toml_table(
        "experiment",
        {"name": "danger", "hours": hours, "seed": seed, "dt": dt, "explore_s": explore_s},
    )
    config += "\n" + toml_table("essentials", summary_params(brains["with"]))
    config += "\n" + toml_table(
        "brain", {"kind": "survival", **flat_table(brains["with"].params["map"])}
    )
    config += "\n# The arena, every default filled in:\n" + arena.to_toml()
    folder.write_text("config.toml", config)
    _figure(folder, arena, lives)
    brains["with"].save(folder.file("brain_with.json"))
    brains["without"].save(folder.file("brain_without.json"))
    folder.write_json("summary.json", summary)
    return summary


def _figure(folder: RunFolder, arena: Arena, lives: dict[str, Life]) -> None:
    """Fig. 13: the occupancy of the arena without and with the negative reward."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    w, h = arena.size
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6))
    for ax, case in zip(axes, ("without", "with"), strict=True):
        life = lives[case]
        xy = life.pose[life.alive.astype(bool), :2]
        hist, _, _ = np.histogram2d(
            xy[:, 0], xy[:, 1], bins=[int(w * 5), int(h * 5)], range=[[0, w], [0, h]]
        )
        ax.imshow(np.log1p(hist.T), origin="lower", extent=(0, w, 0, h), cmap="magma")
        for z in arena.to_dict().get("zones", []):
            if z["kind"] == "danger" and z.get("size") is not None:
                (cx, cy), (zw, zh) = z["at"], z["size"]
                ax.add_patch(
                    Rectangle((cx - zw / 2, cy - zh / 2), zw, zh, fill=False, ec="cyan", lw=1.5)
                )
        label = "a) without" if case == "without" else "b) with"
        ax.set_title(f"{label} the negative reward")
        ax.set_aspect("equal")
    fig.suptitle("Occupancy, log scale (paper 001, Fig. 13); cyan: dangerous areas")
    fig.tight_layout()
    fig.savefig(folder.file("figures/occupancy.png"), dpi=120)
    plt.close(fig)
