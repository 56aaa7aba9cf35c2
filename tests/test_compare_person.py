"""`animat compare` with paper 002's FollowPersonBrain: a person walks the arena first."""

import numpy as np
import pytest
from test_compare import HOMING, SMALL

import animat
from animat.compare.person import ceiling_camera, with_person
from animat.compare.suite import compare
from animat.experiments import run
from animat.experiments.common import resolve_arena


def _homing(tmp_path, name, brains, seeds="0:2"):
    return compare(
        tasks=("homing", "two-needs"),
        brains=brains,
        seeds=seeds,
        arenas={"homing": [HOMING]},
        sets={"homing": SMALL["homing"]},
        workers=1,
        out=tmp_path / name,
        progress=False,
    )


def test_follow_person_runs_homing_after_a_person_walked_the_arena(tmp_path):
    cells = {
        (c["task"], c["entrant"]): c
        for c in _homing(tmp_path, "person", ["FollowPersonBrain", "RandomWalk"]).to_pylist()
    }
    c = cells[("homing", "FollowPersonBrain")]
    assert c["status"] == "ok" and c["runs"] == 2 and c["failed"] == 0, c
    assert c["interface"] == "explore,goal,reset"
    assert 0.0 <= c["success_rate.mean"] <= 1.0
    # The person's walk (30 s) is the brain's learning time.
    assert c["learning_min.mean"] is None or c["learning_min.mean"] >= 0.5
    na = cells[("two-needs", "FollowPersonBrain")]
    assert na["status"] == "n/a" and "no motivations" in na["reason"], na
    board = (tmp_path / "person" / "leaderboard.md").read_text()
    assert "FollowPersonBrain: n/a: walks to the one person" in board


def test_the_same_seed_gives_the_same_row(tmp_path):
    def row(name):
        (c,) = [
            {k: v for k, v in c.items() if not k.startswith("timing")}
            for c in _homing(tmp_path, name, ["FollowPersonBrain"], seeds="5").to_pylist()
            if c["task"] == "homing"
        ]
        return c

    a, b = row("a"), row("b")
    assert a == b and a["status"] == "ok"


def test_the_task_summary_measures_the_walk_to_the_person():
    s = run(
        "compare-homing",
        arena=HOMING,
        brain={"class": "FollowPersonBrain"},
        protocol={"explore_s": 30, "trials": 2, "timeout_s": 40},
        progress=False,
    )
    assert s["interface"] == "explore,goal,reset" and s["trials"] == 2
    # The person, the robot's size, covers the goal: the disc grows by its radius.
    assert s["goal_radius"] == pytest.approx(0.3 + 0.15)
    assert s["explore_min"] == pytest.approx(0.5) and s["explore_coverage"] > 0.1
    assert 0.0 <= s["success_rate"] <= 1.0 and s["memory_kb"] > 0


def test_the_added_person_and_camera_fit_any_arena():
    for name in (HOMING, "open-field", "generated:rooms:1:rows=1,cols=2,zones=goal"):
        arena = resolve_arena(name)
        out = with_person(arena, np.random.default_rng(0))
        d = out.to_dict()
        assert d["person"]["mode"] == "waypoints"
        assert d["person"]["radius"] == d["robot"]["radius"]
        assert any(r["name"] == "sonar" for r in d["robot"]["range"])
        world = animat.World(out)
        w, h = arena.size
        for x, y in ((0.01, 0.01), (w - 0.01, h - 0.01), (0.01, h - 0.01), (w / 2, h / 2)):
            u, v = world.ceiling_project(x, y)
            cw, ch = world.ceiling_image_size
            assert 0 <= u < cw and 0 <= v < ch, (name, x, y, u, v)
        # Seeded: the same stream gives the same person.
        assert with_person(arena, np.random.default_rng(0)) == out
    cam = ceiling_camera((7.0, 7.0))
    assert cam["focal"] / cam["height"] == pytest.approx(200 / 3)


def test_the_change_tasks_move_the_person_and_put_a_wall_across_its_way():
    moved = run(
        "compare-goal-moved",
        arena=HOMING,
        brain={"class": "FollowPersonBrain"},
        sets=[
            "protocol.explore_s=40",
            "protocol.trials_before=1",
            "protocol.trials_after=2",
            "protocol.timeout_s=40",
            "protocol.move_distance=1.5",
            "protocol.min_start_distance=1.0",
        ],
        progress=False,
    )
    assert moved["trials"] == 2 and 0.0 <= moved["success_rate"] <= 1.0
    assert np.hypot(*np.subtract(moved["goal"], moved["moved_goal"])) >= 1.5 - 1e-9
    wall = run(
        "compare-new-obstacle",
        arena="open-field",
        brain={"class": "FollowPersonBrain"},
        sets=[
            "protocol.explore_s=60",
            "protocol.trials_before=1",
            "protocol.trials_after=1",
            "protocol.timeout_s=60",
            "protocol.min_start_distance=2.5",
            "protocol.obstacle_length=1.0",
        ],
        progress=False,
    )
    # The wall stands between the robot's start and the person, who stands on the goal.
    assert wall["detour_m"] >= 0.0 and wall["trials"] == 1
    assert 0.0 <= wall["success_before"] <= 1.0


def test_an_image_size_that_is_not_the_cameras_is_refused_by_name():
    with pytest.raises(animat.ParameterError, match="^brain.image_size: is the ceiling camera's"):
        run(
            "compare-homing",
            arena=HOMING,
            brain={"class": "FollowPersonBrain", "image_size": [100, 100]},
            protocol={"explore_s": 5, "trials": 1, "timeout_s": 5},
            progress=False,
        )


def test_the_robot_standing_on_the_goal_is_moved_for_the_person():
    from animat.compare.person import _stand

    world = animat.World(with_person(resolve_arena("open-field"), np.random.default_rng(0)))
    world.teleport(2.0, 2.0, 0.0)
    _stand(world, (2.0, 2.0), 0.15)
    assert world.person_pose[:2] == pytest.approx((2.0, 2.0))
    assert np.hypot(world.pose[0] - 2.0, world.pose[1] - 2.0) > 0.3
    with pytest.raises(animat.ArenaError, match="^protocol.goal: the person cannot stand"):
        _stand(world, (0.05, 0.05), 0.15)
