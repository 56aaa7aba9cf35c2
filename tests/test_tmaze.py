"""`animat run t-maze` (paper 001, Sec. 6): the arm with food and water wins."""

from __future__ import annotations

import json
import math

from animat.cli import main
from animat.experiments.tmaze import Essentials, arm_of, tmaze


def test_essentials_port_of_eq4() -> None:
    e = Essentials()
    e.set_levels(50.0, 50.0)
    assert e.seeking == [False, False]
    e.step(False, False, 1.0)
    assert math.isclose(e.level[0], 50.0 * math.exp(-(0.003 + 0.0003)), rel_tol=1e-12)
    e.set_levels(25.0, 25.0)
    assert e.seeking == [True, True]
    assert math.isclose(e.motivation(0), (70.0 - 25.0) / 60.0)
    # On food: n refills towards 100; eating induces thirst (h falls faster).
    h0 = e.level[1]
    e.step(True, False, 1.0)
    assert e.level[0] > 25.0 and e.level[1] < h0 * math.exp(-(0.003 + 0.0003))
    # Hysteresis: still seeking between LT and HT, off past HT.
    e.set_levels(25.0, 25.0)
    while e.level[0] < 60.0:
        e.step(True, True, 0.1)
    assert e.seeking[0]
    while e.level[0] <= 70.0:
        e.step(True, True, 0.1)
    assert not e.seeking[0] and e.motivation(0) == 0.0


def test_arms() -> None:
    assert arm_of(0.5, 3.7) == "left" and arm_of(5.5, 3.7) == "right"
    assert arm_of(3.0, 3.7) is None and arm_of(3.0, 1.0) is None


def test_both_arm_preferred() -> None:
    s = tmaze(episodes=12, seed=1, explore_iterations=2000)
    assert s["tmaze.both_arm"] == "left"
    assert s["tmaze.zones_discovered"] == 3
    assert s["tmaze.both_arm_fraction_last_quarter"] > 0.5
    assert s["tmaze.both_arm_fraction_all"] > 0.5
    assert s["tmaze.satisfied_rate"] > 0.5


def test_cli_run_folder(tmp_path) -> None:
    out = tmp_path / "tm"
    assert main(["run", "t-maze", "--out", str(out), "--episodes", "4", "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["experiment"] == "t-maze" and summary["arena"] == "t-maze"
    assert (out / "config.toml").exists() and (out / "figures" / "crossings.png").exists()
