"""Paper 001, Section 6: `SurvivalBrain`, `animat run survival` and `animat run danger`."""

from __future__ import annotations

import json

import pytest

from animat import Arena, ArenaError, ParameterError, SurvivalBrain, World, simulate
from animat.cli import main
from animat.experiments import run
from animat.experiments.paper001.danger import FOLLOWING
from animat.experiments.paper001.life import zone_indices


def exit_code(argv: list[str]) -> int:
    """`animat ARGV`'s exit status (argparse exits on an unknown option)."""
    try:
        return main(argv)
    except SystemExit as e:
        return int(e.code or 0)


def survival(*, seed=0, out=None, **protocol):
    return run("survival", protocol=protocol, seed=seed, out=out)


def danger(*, seed=0, arena="danger", **protocol):
    return run("danger", arena=arena, protocol=protocol, seed=seed)


def test_needs_fall_and_motivations_follow() -> None:
    arena = Arena.preset("survival")
    k = zone_indices(arena)
    b = SurvivalBrain(food=k["food"], water=k["water"], nest=k["nest"], seed=1)
    assert b.drives == ["sated", "sated", "sated"]
    assert all(m < 0 for m in b.motivations)
    w = World(arena, seed=1)
    simulate(w, b, 4000)  # 200 s = 100 units of eq 4
    food, water, rest = b.levels
    # Off the sources for the whole run (the robot starts in the nest: rest refills).
    assert food < 100 * 0.75 and water < 100 * 0.75
    b.set_levels((20.0, 50.0, 80.0))
    assert b.drives == ["seeking", "off", "sated"]
    assert b.motivations[0] == pytest.approx(50 / 60)


def test_bad_parameters_name_the_field() -> None:
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(essentials={"lt": 80.0})
    assert e.value.field == "essentials.lt"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(levels=(5.0, 50.0, 50.0))
    assert e.value.field == "levels[0]"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(essentials={"food": {"alpha": -1.0}})
    assert e.value.field == "essentials.food.alpha"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(home=2.0)
    assert e.value.field == "home"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(stop_to_consume="yes")
    assert e.value.field == "stop_to_consume"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(essentials={"consume_while_seeking": 3})
    assert e.value.field == "essentials.consume_while_seeking"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(nonsense=1.0)
    assert e.value.field == "nonsense"


def test_survival_small_run_learns_every_source_and_saves_identical(tmp_path) -> None:
    s = survival(hours=0.25, seed=0, out=tmp_path / "s")
    assert all(v > 0 for v in s["survival.goals"].values()), s["survival.goals"]
    assert s["survival.time_alive_s"] > 0
    assert sum(v for k, v in s.items() if k.startswith("survival.visits.")) > 0
    for n in ("food", "water", "rest"):
        assert 0.0 <= s[f"survival.comfort_fraction.{n}"] <= 1.0
    assert (tmp_path / "s" / "figures" / "essentials.png").stat().st_size > 0
    assert (tmp_path / "s" / "figures" / "place_graph.png").stat().st_size > 0
    assert (tmp_path / "s" / "recording.rrd").stat().st_size > 0
    b = SurvivalBrain.load(tmp_path / "s" / "brain.json")
    assert SurvivalBrain.from_json(b.to_json()) == b
    assert b.place_count == s["survival.map_places"]


def test_survival_three_hours_without_dying() -> None:
    # Seed 1 of the default configuration (docs/reproduction.md: 19 of seeds 0-19 live).
    s = survival(hours=3.0, seed=1)
    assert s["survival.deaths"] == 0
    for n in ("food", "water", "rest"):
        assert s[f"survival.comfort_fraction.{n}"] > 0.6
    assert min(v for k, v in s.items() if k.startswith("survival.visits.")) >= 5


def test_survival_is_deterministic() -> None:
    a = survival(hours=0.1, seed=3)
    b = survival(hours=0.1, seed=3)
    a.pop("timing.total_s"), b.pop("timing.total_s")
    a.pop("timing.steps_per_s"), b.pop("timing.steps_per_s")
    assert a == b


def test_danger_runs_both_cases() -> None:
    s = danger(hours=0.25, lives=2, seed=0)
    assert 0.0 <= s["danger.occupancy_with"] <= 1.0
    assert 0.0 < s["danger.occupancy_without"] <= 1.0
    # Two lives per case, pooled: the pooled occupancy lies within the lives' range.
    for case in ("with", "without"):
        per_life = s[f"danger.{case}.occupancy_per_life"]
        assert len(per_life) == 2
        assert min(per_life) - 1e-12 <= s[f"danger.occupancy_{case}"] <= max(per_life) + 1e-12
        assert s[f"danger.{case}.time_alive_s"] > 0
        modes = s[f"danger.{case}.by_mode"]
        assert abs(sum(m["time_fraction"] for m in modes.values()) - 1.0) < 1e-9
        assert all(0.0 <= m["occupancy"] <= 1.0 for m in modes.values())
        # The map-following occupancy is the time-weighted mean of its modes'.
        following = [m for k, m in modes.items() if k in FOLLOWING]
        t = sum(m["time_fraction"] for m in following)
        mean = sum(m["time_fraction"] * m["occupancy"] for m in following) / t if t else 0.0
        assert abs(s[f"danger.{case}.occupancy_following_map"] - mean) < 1e-9


def test_negative_reward_weakens_the_links_made_in_danger() -> None:
    arena = Arena.preset("danger")
    k = zone_indices(arena)
    brains = []
    for zones in (k["danger"], []):
        b = SurvivalBrain(food=k["food"], water=k["water"], nest=k["nest"], danger=zones, seed=5)
        b.set_living(False)  # exploring: the movement does not depend on the weights
        simulate(World(arena, seed=5), b, 20000)
        brains.append(b.map_brain())
    with_, without = brains
    w = {tuple(p): x for p, x in zip(with_.link_pairs(), with_.link_weights(), strict=True)}
    wo = {tuple(p): x for p, x in zip(without.link_pairs(), without.link_weights(), strict=True)}
    # The same walk (exploring, the movement does not depend on the weights): every
    # link with the negative reward is one without, never stronger; the links made in
    # the dangerous areas are weaker or unlearned altogether, and only those.
    assert set(w) <= set(wo)
    assert all(w[p] <= wo[p] + 1e-7 for p in w)
    weaker = [p for p in wo if wo[p] - w.get(p, 0.0) > 0.05]
    assert 0 < len(weaker) < len(wo) / 2


def test_danger_needs_dangerous_zones() -> None:
    with pytest.raises(ArenaError, match="danger"):
        danger(arena="open-field", hours=0.1)
    with pytest.raises(ParameterError, match="lives"):
        danger(lives=0, hours=0.1)


def test_cli_survival(tmp_path) -> None:
    out = tmp_path / "sv"
    assert main(["run", "survival", "--hours", "0.1", "--out", str(out), "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["experiment"] == "survival" and "survival.deaths" in s
    # Only danger has lives: elsewhere the option is an error, not silently ignored.
    assert exit_code(["run", "survival", "--lives", "2", "--out", str(out), "--quiet"]) == 2
    # Nor has it a front end (homing, perac and detour do).
    args = ["run", "survival", "--front-end", "visual", "--out", str(out), "--quiet"]
    assert exit_code(args) == 2


def test_cli_danger_lives(tmp_path) -> None:
    out = tmp_path / "dg"
    args = ["run", "danger", "--hours", "0.05", "--lives", "1", "--out", str(out), "--quiet"]
    assert main(args) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["danger.lives"] == 1
    assert len(s["danger.with.occupancy_per_life"]) == 1


def test_params_round_trip_and_nest() -> None:
    k = zone_indices(Arena.preset("survival"))
    b = SurvivalBrain(
        food=k["food"], water=k["water"], nest=k["nest"], essentials={"lt": 25.0}, home=0.1
    )
    p = b.params
    assert p["food"] == k["food"] and p["essentials"]["lt"] == 25.0
    assert p["essentials"]["ht"] == SurvivalBrain().params["essentials"]["ht"]
    assert p["map"]["navigation"] == "potential" and p["map"]["front_end"] == "landmarks"
    c = SurvivalBrain(**p)
    assert c.params == p and c == b
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(essentials={"food": {"nonsense": 1}})
    assert e.value.field == "essentials.food.nonsense"
    with pytest.raises(ParameterError) as e:
        SurvivalBrain(map={"front_end": "visual", "navigation": "subgoals"})
    assert e.value.field == "map.front_end"


def test_zones_are_checked_against_the_arena_and_the_brain_stays_usable() -> None:
    arena = Arena.preset("survival")
    k = zone_indices(arena)
    b = SurvivalBrain(food=[999], water=k["water"], nest=k["nest"], seed=1)
    w = World(arena, seed=1)
    with pytest.raises(ParameterError) as e:
        simulate(w, b, 100)
    assert e.value.field == "food[0]" and "does not exist" in str(e.value)
    # A zone of another kind is no food either.
    b = SurvivalBrain(food=k["water"], water=k["water"], nest=k["nest"], seed=1)
    with pytest.raises(ParameterError) as e:
        simulate(w, b, 100)
    assert e.value.field == "food[0]" and "water zone" in str(e.value)
    # The failed run left the brain as it was, and usable.
    assert b.levels == (100.0, 100.0, 100.0)
    b.set_levels((50.0, 50.0, 50.0))
    assert b.drives == ["off", "off", "off"]
    good = SurvivalBrain(**{**b.params, "food": k["food"]})
    assert len(simulate(w, good, 100)) == 100


def test_corrupted_saves_are_refused_by_path() -> None:
    k = zone_indices(Arena.preset("survival"))
    b = SurvivalBrain(food=k["food"], water=k["water"], nest=k["nest"], seed=1)
    simulate(World(Arena.preset("survival"), seed=1), b, 2000)
    doc = json.loads(b.to_json())
    doc["params"]["essentials"]["viability"] = [50.0, 60.0]
    with pytest.raises(ParameterError) as e:
        SurvivalBrain.from_json(json.dumps(doc))
    assert e.value.field == "params.essentials.viability"
    doc = json.loads(b.to_json())
    doc["map"]["map"]["links"] = doc["map"]["map"]["links"][:1]
    with pytest.raises(ParameterError) as e:
        SurvivalBrain.from_json(json.dumps(doc))
    assert e.value.field == "map.map.links"


def test_a_source_the_robot_cannot_reach_is_an_arena_error(tmp_path):
    # The life ran blind for its hours (the food never found), where homing refused.
    d = Arena.preset("survival").to_dict()
    d["zones"][2].update(at=[6.97, 4.97], radius=0.05)  # in the corner, under the wall
    path = tmp_path / "corner.toml"
    path.write_text(Arena.from_dict(d).to_toml())
    with pytest.raises(ArenaError, match="needs a food zone the robot can reach"):
        run("survival", arena=str(path), protocol={"hours": 0.01}, seed=0)


def test_the_exploration_stops_at_explore_max_s():
    # It ran in whole bouts of 100 s: 200 s for explore_max_s = 120.
    s = run("survival", protocol={"hours": 0.01, "explore_s": 30, "explore_max_s": 50}, seed=0)
    assert 30 <= s["survival.explore_s"] <= 50


@pytest.mark.parametrize("name", ["survival", "danger", "t-maze"])
def test_a_world_step_longer_than_the_maps_period_is_refused(name):
    # It was accepted: the map iterated once a step, less often than at its period.
    with pytest.raises(ParameterError, match="longer than brain.map.period") as e:
        run(name, dt=1.0, protocol={"hours": 0.01})
    assert e.value.field == "dt"


NO_LANDMARKS = """
[arena]
name = "nolm"
size = [5.0, 5.0]
[[zones]]
kind = "food"
at = [1.0, 4.0]
radius = 0.3
[[zones]]
kind = "water"
at = [4.0, 1.0]
radius = 0.3
[[zones]]
kind = "nest"
at = [1.0, 1.0]
radius = 0.3
[[zones]]
kind = "danger"
at = [2.5, 4.0]
radius = 0.4
[robot]
start = [2.5, 2.5, 0.0]
"""


@pytest.mark.parametrize("name", ["survival", "danger"])
def test_an_arena_without_landmarks_is_an_arena_error_on_arena(name, tmp_path):
    # It was a ParameterError on map.front_end, from the brain's first step.
    path = tmp_path / "nolm.toml"
    path.write_text(NO_LANDMARKS)
    with pytest.raises(ArenaError, match="brain.map.front_end = landmarks") as e:
        run(name, arena=str(path), protocol={"hours": 0.01})
    assert e.value.field == "arena"


@pytest.mark.parametrize(
    "name, brain, field, match",
    [
        ("survival", {"food": [99]}, "brain.food[0]", "zone 99 does not exist"),
        ("survival", {"food": [1]}, "brain.food[0]", "zone 1 of 'survival' is a water zone"),
        ("survival", {"water": [1, 2]}, "brain.water[1]", "is a food zone, not a water"),
        ("danger", {"danger": [0]}, "brain.danger[0]", "is a nest zone, not a danger zone"),
    ],
)
def test_a_zone_list_names_the_brains_option(name, brain, field, match):
    # The field was the brain's own, food[0], from its first step.
    with pytest.raises(ParameterError, match=match) as e:
        run(name, brain=brain, protocol={"hours": 0.01})
    assert e.value.field == field
