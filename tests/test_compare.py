"""`animat compare`: the table, the baselines, the Tartarus maze, reproducibility."""

import json
import math

import numpy as np
import pytest

import animat
from animat.compare import tartarus
from animat.compare.report import NONE, cell_text, learning_curves
from animat.compare.suite import METRICS, compare
from animat.experiments import run

HOMING = "generated:clutter:2:width=4,height=3,pillars=2,boxes=1,narrow=0"
ROOMS = "generated:rooms:1:rows=1,cols=2,room_width=2.5,room_height=2.5,zones=goal"
SMALL = {
    "homing": ["protocol.explore_s=30", "protocol.trials=2", "protocol.timeout_s=40"],
    "rooms": [
        "protocol.explore_s=30",
        "protocol.trials=2",
        "protocol.timeout_s=40",
        "protocol.min_start_distance=2",
    ],
}


def _small(tmp_path, name, brains, seeds="0:2", tasks=("homing", "rooms"), figures=False):
    return compare(
        tasks=tasks,
        brains=brains,
        seeds=seeds,
        arenas={t: [{"homing": HOMING, "rooms": ROOMS}[t]] for t in tasks},
        sets={t: SMALL[t] for t in tasks},
        workers=1,
        out=tmp_path / name,
        progress=False,
        figures=figures,
    )


def test_every_cell_is_filled_or_na_with_a_reason(tmp_path):
    brains = ["RandomWalk", "Oracle", "compare_helpers:Beeline", "HippocampusBrain"]
    table = _small(tmp_path, "small", brains, figures=True)
    cells = table.to_pylist()
    assert {(c["task"], c["entrant"]) for c in cells} == {
        (t, b) for t in ("homing", "rooms") for b in brains
    }
    for c in cells:
        if c["entrant"] == "HippocampusBrain":
            assert c["status"] == "n/a" and "plus maze" in c["reason"]
            continue
        assert c["status"] == "ok", c
        assert c["runs"] == 2 and c["failed"] == 0
        for m in METRICS:
            text = cell_text(c, m)
            plain = text[0].isdigit() or text.startswith("n/a (") or text == NONE.get(m)
            assert text and plain, (c["entrant"], m)
    board = (tmp_path / "small" / "leaderboard.md").read_text()
    assert "## homing" in board and "## rooms" in board
    assert "HippocampusBrain: n/a: decides only" in board
    for f in ("results.parquet", "results.csv", "runs.csv", "figures/success_rate.png"):
        assert (tmp_path / "small" / f).is_file(), f
    assert (tmp_path / "small" / "figures" / "path_ratio.png").is_file()
    assert (tmp_path / "small" / "figures" / "learning_curves.png").is_file()


def test_the_oracle_reaches_every_goal_on_a_near_shortest_path(tmp_path):
    cells = _small(tmp_path, "oracle", ["Oracle"]).to_pylist()
    for c in cells:
        assert c["success_rate.mean"] == 1.0, c
        assert 0.85 <= c["path_ratio.mean"] <= 1.25, c
    import pyarrow.parquet as pq

    per_run = pq.read_table(tmp_path / "oracle" / "runs.parquet").to_pylist()
    assert all(r["summary.blocked_fraction"] is not None for r in per_run)
    # The rooms task's starts are behind the wall: the straight line is blocked.
    assert any(r["summary.blocked_fraction"] > 0 for r in per_run if r["task"] == "rooms")


def test_random_walk_does_worse_than_every_learning_brain_on_homing():
    def homing(brain):
        return run(
            "compare-homing",
            arena="open-field",
            brain=brain,
            protocol={"explore_s": 600, "trials": 4, "timeout_s": 60, "min_start_distance": 1.0},
            progress=False,
        )

    walk = homing({"class": "RandomWalk"})["success_rate"]
    for brain in (
        {"class": "TransitionBrain", "front_end": "landmarks"},
        {"class": "MapBrain", "front_end": "landmarks", "motivations": 1},
        {"class": "PerAcBrain", "front_end": "landmarks", "motivations": 1},
    ):
        s = homing(brain)
        assert s["goal_learned"] and "goal" in s["interface"]
        assert s["success_rate"] > walk, (brain, s["success_rate"], walk)


def test_the_table_is_reproducible_from_its_configuration(tmp_path):
    a = _small(tmp_path, "a", ["RandomWalk", "Oracle"], seeds="3", tasks=("homing",))
    b = _small(tmp_path, "b", ["RandomWalk", "Oracle"], seeds="3", tasks=("homing",))

    def strip(table):
        return [
            {k: v for k, v in r.items() if not k.startswith("timing")} for r in table.to_pylist()
        ]

    assert strip(a) == strip(b)
    assert json.loads((tmp_path / "a" / "compare.json").read_text())["seeds"] == [3]
    with pytest.raises(animat.ParameterError, match="holds a different comparison"):
        _small(tmp_path, "a", ["Oracle"], seeds="3", tasks=("homing",))


def test_bad_names_are_errors_naming_the_field(tmp_path):
    with pytest.raises(animat.ParameterError, match="^tasks: no task 'swim'"):
        compare(tasks="swim", out=tmp_path / "x")
    with pytest.raises(animat.ParameterError, match="^brain.class: no brain 'Nope'"):
        compare(tasks="homing", brains="Nope", out=tmp_path / "x")
    with pytest.raises(animat.ParameterError, match="^arenas.rooms: is not one"):
        compare(tasks="homing", arenas={"rooms": [ROOMS]}, out=tmp_path / "x")
    with pytest.raises(animat.ArenaError, match="not a Tartarus maze"):
        run("compare-tartarus", arena="open-field", brain={"class": "RandomWalk"})
    with pytest.raises(animat.ArenaError, match="no zone 'goal'"):
        run("compare-rooms", arena="generated:clutter:0", brain={"class": "RandomWalk"})


def test_tartarus_mazes_follow_the_published_layouts():
    d = tartarus.data()
    assert len(d["configurations"]) == 25
    for k in (1, 13, 25):
        a = tartarus.arena(k)
        world = animat.World(a)
        module = 0.5
        assert a.size == (5.0, 5.0)
        blocked = np.asarray(d["configurations"][k - 1]["blocked"], dtype=bool)
        for r in range(10):
            for c in range(10):
                x, y = tartarus.cell_centre(r, c, module)
                assert world.is_free(x, y) != blocked[r, c], (k, r, c)
        goal = tartarus.cell_centre(*d["goal"], module)
        for s in tartarus.starts(k, module):
            assert math.isfinite(world.geodesic_distance(s, goal))
        assert (
            tartarus.published(k)["rat"]
            == d["proportion_reached"]["rat"]["by_configuration"][k - 1]
        )
    assert tartarus.time_limit(0.5) == pytest.approx(112.5)
    with pytest.raises(animat.ParameterError, match="configuration"):
        tartarus.arena(26)


def test_tartarus_task_reports_the_papers_measure_beside_its_numbers(tmp_path):
    s = run(
        "compare-tartarus",
        arena=tartarus.spec(1),
        brain={"class": "animat.compare.baselines:Oracle"},
        protocol={"explore_s": 0},
        progress=False,
    )
    assert s["trials"] == 10 and s["success_rate"] == 1.0
    assert s["configuration"] == 1 and s["published.rat"] == pytest.approx(0.4578)
    assert s["time_limit_s"] == pytest.approx(112.5)


def test_the_command_line_runs_a_comparison(tmp_path, capsys):
    from animat.cli import main

    out = tmp_path / "cli"
    argv = ["compare", "--tasks", "homing", "--brains", "Oracle,HippocampusBrain", "--seeds", "0"]
    argv += ["--arena", f"homing:{HOMING}", "--workers", "1", "--out", str(out), "--quiet"]
    for s in SMALL["homing"]:
        argv += ["--set", f"homing:{s}"]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "2 cells (1 measured, 1 n/a, 0 failed)" in printed
    assert (out / "leaderboard.md").is_file() and (out / "results.csv").is_file()
    assert main(["compare", "--tasks", "swim", "--out", str(out)]) == 2
    assert "tasks: no task 'swim'" in capsys.readouterr().err


def test_the_goal_moved_task_measures_the_switch(tmp_path):
    """The oracle goes to the new goal at once and never back to the old one; the random
    walk, which knows no goal, does worse; a TransitionBrain can run it too."""
    small = [
        "protocol.explore_s=40",
        "protocol.trials_before=1",
        "protocol.trials_after=3",
        "protocol.timeout_s=40",
        "protocol.move_distance=1.5",
        "protocol.min_start_distance=1.0",
        "protocol.reliable=2",
    ]
    arena = "generated:clutter:2:width=4,height=3,pillars=2,boxes=1,narrow=0"

    def moved(brain, extra=()):
        return run(
            "compare-goal-moved", arena=arena, brain=brain, sets=[*small, *extra], progress=False
        )

    oracle = moved({"class": "animat.compare.baselines:Oracle"})
    assert oracle["success_before"] == 1.0 and oracle["success_rate"] == 1.0
    assert oracle["reliable_after"] == 1
    assert oracle["old_goal_visits"] in (0.0, None)
    assert math.dist(oracle["goal"], oracle["moved_goal"]) >= 1.5 - 1e-9
    walk = moved({"class": "RandomWalk"})
    assert walk["success_rate"] < 1.0
    brain = moved({"class": "TransitionBrain", "front_end": "landmarks"})
    assert 0.0 <= brain["success_rate"] <= 1.0 and brain["trials"] == 3


def test_the_new_obstacle_task_puts_a_wall_across_the_way(tmp_path):
    """The wall lengthens the shortest way yet leaves start and goal connected; the oracle,
    which knows the true map, goes around it every time."""
    small = [
        "protocol.explore_s=40",
        "protocol.trials_before=1",
        "protocol.trials_after=2",
        "protocol.timeout_s=60",
        "protocol.min_start_distance=2.5",
        "protocol.obstacle_length=1.0",
    ]

    def task(brain):
        return run(
            "compare-new-obstacle", arena="open-field", brain=brain, sets=small, progress=False
        )

    oracle = task({"class": "animat.compare.baselines:Oracle"})
    assert oracle["detour_m"] > 0.05
    assert oracle["success_before"] == 1.0 and oracle["success_rate"] == 1.0
    a, b = oracle["obstacle"]
    assert math.dist(a, b) == pytest.approx(1.0)
    brain = task({"class": "TransitionBrain", "front_end": "landmarks"})
    assert brain["trials"] == 2 and 0.0 <= brain["success_rate"] <= 1.0


def test_learning_curves_are_the_fraction_of_runs_succeeding_at_each_trial():
    rows = [
        {"task": "t", "entrant": "a", "status": "ok", "summary.outcomes": [False, True, True]},
        {"task": "t", "entrant": "a", "status": "ok", "summary.outcomes": "[false, false]"},
        {"task": "t", "entrant": "b", "status": "failed", "summary.outcomes": None},
    ]
    curves = learning_curves(rows)
    assert list(curves) == ["t"] and list(curves["t"]) == ["a"]
    assert curves["t"]["a"].tolist() == [0.0, 0.5, 1.0]


def test_two_needs_alternates_the_motivating_need(tmp_path):
    """Each need's trials end at its own goal; a brain without motivations is n/a; the
    comparison gives the brains the two drives the task needs."""
    sets = ["protocol.explore_s=60", "protocol.trials=4", "protocol.timeout_s=60"]
    oracle = run(
        "compare-two-needs",
        brain={"class": "animat.compare.baselines:Oracle"},
        sets=sets,
        progress=False,
    )
    assert oracle["success_rate"] == 1.0 and oracle["trials"] == 4
    assert oracle["goals"][0] != oracle["goals"][1]
    with pytest.raises(animat.ParameterError, match="no motivations"):
        run(
            "compare-two-needs",
            brain={"class": "compare_helpers:Beeline"},
            sets=sets,
            progress=False,
        )
    table = compare(
        tasks=["two-needs"],
        brains=["TransitionBrain/landmarks", "MapBrain/landmarks", "SurvivalBrain"],
        seeds="0:1",
        sets={"two-needs": sets},
        workers=1,
        out=tmp_path / "needs",
        progress=False,
        figures=False,
    ).to_pylist()
    status = {c["entrant"]: c["status"] for c in table}
    assert status == {
        "TransitionBrain/landmarks": "ok",
        "MapBrain/landmarks": "ok",
        "SurvivalBrain": "ok",
    }, table


def test_the_ppo_entrant_observes_what_the_env_observes():
    """PPO acts in the trials on what it was trained on: its observation of the world's
    senses is the env's, bit for bit (stable-baselines3 itself is not needed here)."""
    from types import SimpleNamespace

    from animat.compare.adapters import adapter_class
    from animat.compare.rl import PPOAdapter, PPOPolicy
    from animat.gym import VectorNavigate

    assert adapter_class("animat.compare.rl:PPOPolicy") is PPOAdapter
    assert all(PPOAdapter.unable(t) is None for t in ("homing", "goal-moved", "two-needs"))
    goal = (1.5, 5.0)
    env = VectorNavigate(1, goal=goal, observations=("range", "goal_vector"))
    obs, _ = env.reset(seed=3)
    world = env.worlds[0]
    senses = world.sense(camera=False, landmarks=False)
    policy = PPOPolicy(seed=2**40)
    mine = policy.observation(SimpleNamespace(position=world.pose, range=senses.range), goal)
    np.testing.assert_allclose(mine["goal_vector"], obs["goal_vector"][0], atol=1e-5)
    np.testing.assert_array_equal(mine["range"], obs["range"][0])
    assert policy.step(senses) == (0.0, 0.0)  # untrained: stands still
    with pytest.raises(animat.ParameterError, match="timesteps"):
        PPOPolicy(timesteps=0)


def test_ppo_trains_on_after_a_change_and_one_network_per_need(monkeypatch):
    """PPO's re-learning: a moved goal or an added wall trains the acting network on (its
    budget counted), two needs train one network each and the motivation picks which acts.
    PPO itself is replaced by a recorder (stable-baselines3 is not needed here)."""
    import sys
    from types import ModuleType, SimpleNamespace

    from animat.compare.rl import PPOAdapter, PPOPolicy

    made: list = []

    class FakePPO:
        def __init__(self, policy, env, **kw):
            self.env, self.learned = env, []
            made.append(self)

        def set_env(self, env):
            self.env = env

        def learn(self, total_timesteps, reset_num_timesteps=True):
            self.learned.append((total_timesteps, reset_num_timesteps, self.env))

        def predict(self, obs, deterministic):
            return np.array([0.1 * (1 + made.index(self)), 0.0]), None

    fake = ModuleType("stable_baselines3")
    fake.PPO = FakePPO
    monkeypatch.setitem(sys.modules, "stable_baselines3", fake)
    monkeypatch.setattr(PPOPolicy, "_envs", lambda self, arena, goal, r, dt: (arena, goal))
    policy = PPOPolicy(seed=1, timesteps=1000, retrain_timesteps=300)
    run = SimpleNamespace(
        protocol=SimpleNamespace(goal_radius=0.3), config=SimpleNamespace(dt=0.05)
    )
    world = animat.World(animat.Arena.preset("open-field"))
    adapter = PPOAdapter(run, policy)
    adapter.set_goal(world, (1.5, 1.5), None)
    assert len(made) == 1 and made[0].learned[0][:2] == (1000, True)
    adapter.move_goal(world, (5.0, 5.0))
    assert len(made) == 1, "the goal moved: the same network trains on"
    assert made[0].learned[1][:2] == (300, False) and made[0].learned[1][2][1] == (5.0, 5.0)
    assert world.pose[:2] == pytest.approx((5.0, 5.0))
    adapter.world_changed(world, [((2.0, 3.0), (4.0, 3.0), 0.1)])
    arena, goal = made[0].learned[2][2]
    assert goal == (5.0, 5.0) and len(arena.to_dict()["walls"]) == 1
    assert adapter.training_steps() == 1600 and adapter.training_s() == pytest.approx(80.0)
    got = world.sense(camera=False, landmarks=False)
    senses = SimpleNamespace(position=world.pose, range=got.range)
    assert policy.step(senses) == pytest.approx((0.1, 0.0))

    needs = PPOAdapter(run, PPOPolicy(seed=1, timesteps=1000))
    made.clear()
    needs.set_needs(world, [((1.5, 1.5), 0), ((5.5, 5.5), 1)])
    assert len(made) == 2 and needs.training_steps() == 2000
    needs.motivate_need(world, 1)
    assert needs.brain.step(senses) == pytest.approx((0.2, 0.0))
    needs.motivate_need(world, 0)
    assert needs.brain.step(senses) == pytest.approx((0.1, 0.0))
    with pytest.raises(animat.ParameterError, match="goal"):
        needs.brain.act_for((3.0, 3.0))
    with pytest.raises(animat.ParameterError, match="retrain_timesteps"):
        PPOPolicy(retrain_timesteps=-1)


def test_an_arena_with_the_added_walls_is_the_world_with_the_obstacles():
    """PPO re-learns a new obstacle in envs of the arena with the wall added as its own:
    the free space there is the task world's after `add_obstacle`."""
    from animat.compare.rl import with_walls

    base = animat.Arena.preset("two-rooms")
    wall = ((1.0, 2.0), (3.0, 2.5), 0.1)
    mine = animat.World(with_walls(base, [wall]))
    theirs = animat.World(base)
    theirs.add_obstacle(wall[0], wall[1], thickness=wall[2])
    w, h = base.size
    points = [(x, y) for x in np.linspace(0.2, w - 0.2, 40) for y in np.linspace(0.2, h - 0.2, 25)]
    assert [mine.is_free(x, y) for x, y in points] == [theirs.is_free(x, y) for x, y in points]
    assert not mine.is_free(2.0, 2.25) and animat.World(base).is_free(2.0, 2.25)


def test_a_wall_through_a_pillar_is_cut_around_it_for_training():
    """The arena's validation refuses a wall through a pillar, which an added obstacle may
    cross: the training arena leaves out the stretch inside the pillar, and its free
    space is the task world's away from the pillar."""
    from animat.compare.rl import with_walls

    base = animat.Arena.preset("open-field")
    pillars = [lm for lm in base.to_dict()["landmarks"] if lm["kind"] == "pillar"]
    pillar = min(pillars, key=lambda lm: abs(lm["at"][0] - 3.5))
    (cx, cy), r = pillar["at"], pillar["radius"]
    wall = ((cx - 1.0, cy + 0.2), (cx + 1.0, cy - 0.1), 0.1)
    mine = animat.World(with_walls(base, [wall]))
    walls = mine.arena.to_dict()["walls"]
    assert len(walls) == 2, walls
    theirs = animat.World(base)
    theirs.add_obstacle(wall[0], wall[1], thickness=wall[2])
    points = [
        (x, y)
        for x in np.linspace(cx - 1.5, cx + 1.5, 31)
        for y in np.linspace(cy - 1.0, cy + 1.0, 21)
        if 0.2 < x < 6.8 and 0.2 < y < 6.8 and np.hypot(x - cx, y - cy) > r + 0.5
    ]
    assert [mine.is_free(x, y) for x, y in points] == [theirs.is_free(x, y) for x, y in points]


def test_every_task_runs_distinct_arenas():
    """A task's arenas, default and full, are each run once (a repeated arena would count
    twice in the means)."""
    from animat.compare.tasks import TASKS

    for task in TASKS.values():
        for arenas in (task.arenas, task.full):
            assert len(set(arenas)) == len(arenas), (task.name, arenas)
        assert set(task.arenas) <= set(task.full), task.name


@pytest.mark.parametrize(
    "options, field",
    [
        ({"arenas": {"homing": ["open-feld"]}}, "arenas.homing[0]"),
        ({"arenas": {"homing": []}}, "arenas.homing"),  # fell back to the defaults
        ({"arenas": {"homing": "open-field"}}, "arenas.homing"),  # read as "o", "p", ...
        ({"sets": {"homing": "protocol.trials=1"}}, "sets.homing"),
        ({"workers": -1}, "workers"),
        ({"figures": "no"}, "figures"),  # drew figures
        ({"seeds": "1,1"}, "seeds"),  # ran seed 1 twice into the mean
        ({"seeds": [1.5]}, "seeds"),  # became seed 1
        ({"backend": "rai"}, "backend"),
        ({"out": ""}, "out"),  # wrote into the current folder
    ],
)
def test_bad_options_are_refused_before_the_folder_is_written(tmp_path, options, field):
    out = tmp_path / "cmp"
    kw = {"tasks": "homing", "brains": "RandomWalk", "out": out, **options}
    with pytest.raises(animat.ParameterError) as e:
        compare(**kw)
    assert e.value.field == field
    # A failed call used to leave compare.json behind, and the corrected one then failed.
    assert not (out / "compare.json").exists()


def test_the_oracle_goes_round_a_new_obstacle_in_an_arena_too_large_for_a_fine_grid(tmp_path):
    # The tasks' 0.05 m grids over a 300 m square stopped every run with "resolution: ...
    # would have more than 4194304 cells"; they now coarsen as the protocols' (common.grid).
    path = tmp_path / "field.toml"
    path.write_text(
        # An 8 m room drawn in a 300 m frame: the grids span the frame.
        "[arena]\nsize = [300.0, 300.0]\noutline = [[0, 0], [8, 0], [8, 8], [0, 8]]\n"
        "[robot]\nstart = [5.0, 5.0, 0.0]\n"
    )
    small = [
        "protocol.explore_s=5",
        "protocol.trials_before=1",
        "protocol.trials_after=1",
        "protocol.timeout_s=60",
        "protocol.min_start_distance=2.5",
    ]
    oracle = run(
        "compare-new-obstacle",
        arena=str(path),
        brain={"class": "animat.compare.baselines:Oracle"},
        sets=small,
        progress=False,
    )
    assert oracle["success_before"] == 1.0 and oracle["success_rate"] == 1.0
    assert oracle["detour_m"] > 0.05


def test_a_goal_zone_the_robot_cannot_stand_in_names_what_named_it():
    from animat.compare.adapters import MapAdapter

    world = animat.World(animat.Arena.preset("open-field"))
    adapter = MapAdapter(None, animat.MapBrain())
    adapter.goal_field = "arena"  # the Tartarus maze's goal module
    with pytest.raises(animat.ArenaError) as e:
        adapter.set_goal(world, (0.0, 0.0), 0)  # the corner, inside the walls
    assert e.value.field == "arena"
