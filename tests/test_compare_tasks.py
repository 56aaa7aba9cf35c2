"""The comparison tasks' set-ups: the new obstacle's wall, and errors naming each task's
own option."""

import math

import pytest

import animat
from animat._animat import Arena, World
from animat.compare.new_obstacle import across_the_way
from animat.experiments import run
from animat.experiments.common import geodesic


def _world_at(start, arena="open-field"):
    world = World(Arena.preset(arena))
    world.teleport(start[0], start[1], 0.0)
    return world


def test_the_new_wall_lengthens_the_way_where_the_staircase_of_cells_missed_it():
    # Seed 0's start and goal in open-field: the wall centred on the middle of the cells
    # down the distance field (a staircase) stood beside the straight way: detour 0.0 m.
    start, goal = (2.45, 4.95), (6.008, 6.103)
    world = _world_at(start)
    before = geodesic(world, start, goal)
    a, b = across_the_way(world, start, goal, 1.2)
    assert math.dist(a, b) == pytest.approx(1.2)
    # A 1.2 m wall square across the middle of this 3.7 m straight way adds ~0.19 m.
    assert geodesic(world, start, goal) - before > 0.15


def test_a_wall_at_the_arenas_edge_is_slid_in_to_fit():
    # Seed 2's way runs 0.3 m from open-field's east wall: every centred wall stuck out
    # (the run stopped, blaming the wall for cutting start and goal apart).
    start, goal = (6.55, 6.75), (6.784, 3.646)
    world = _world_at(start)
    before = geodesic(world, start, goal)
    a, b = across_the_way(world, start, goal, 1.2)
    assert max(a[0], b[0]) <= 7.0 and math.dist(a, b) == pytest.approx(1.2)
    assert geodesic(world, start, goal) - before > 0.3


def test_a_wall_that_fits_nowhere_says_why():
    start, goal = (1.0, 1.0), (5.0, 5.0)
    with pytest.raises(animat.ParameterError, match="sticks out of the arena") as e:
        across_the_way(_world_at(start), start, goal, 15.0)
    assert e.value.field == "protocol.obstacle_length"
    assert "cutting" not in str(e.value)


TWO_ZONES = """
[arena]
name = "two-zones"
size = [4.0, 3.0]

[[zones]]
kind = "food"
at = [0.02, 0.02]
radius = 0.05

[[zones]]
kind = "water"
at = [3.0, 2.0]
radius = 0.3

[robot]
start = [1.0, 1.0, 0.0]
radius = 0.15
"""


@pytest.mark.parametrize(
    ("arena", "needs", "field", "match"),
    [
        # The food zone lies in a corner the robot cannot reach.
        ("two-zones", "food,water", "protocol.needs[0]", "covers no free space"),
        ("two-zones", "water,honey", "protocol.needs[1]", "has no zone 'honey'"),
        ("open-field", "food,water", "protocol.needs[0]", "has no zone 'food'"),
    ],
)
def test_two_needs_names_the_need_the_arena_lacks(tmp_path, arena, needs, field, match):
    if arena == "two-zones":
        (tmp_path / "two.toml").write_text(TWO_ZONES)
        arena = str(tmp_path / "two.toml")
    a, b = needs.split(",")
    with pytest.raises(animat.ArenaError, match=match) as e:
        run(
            "compare-two-needs",
            arena=arena,
            brain={"class": "animat.compare.baselines:Oracle"},
            sets=[f'protocol.needs=["{a}", "{b}"]', "protocol.explore_s=1"],
            progress=False,
        )
    assert e.value.field == field
    assert str(e.value).startswith(f"{field}: ")


def test_a_goal_moved_farther_than_the_arena_allows_names_move_distance():
    with pytest.raises(animat.ArenaError, match="at least 20.0 m") as e:
        run(
            "compare-goal-moved",
            arena="open-field",
            brain={"class": "animat.compare.baselines:Oracle"},
            sets=[
                "protocol.explore_s=10",
                "protocol.trials_before=1",
                "protocol.timeout_s=5",
                "protocol.min_start_distance=0.5",
                "protocol.move_distance=20",
            ],
            progress=False,
        )
    assert e.value.field == "protocol.move_distance"
    assert str(e.value).startswith("protocol.move_distance: ")


class _Map:
    """A MapBrain's goal calls, recorded; `recognise` answers `recognition`."""

    def __init__(self, recognition):
        self.recognition, self.goals, self.places = recognition, [], []

    def recognise(self, world):
        return self.recognition

    def set_goal(self, place, motivation):
        self.goals.append((place, motivation))

    def learn_goal_place(self, world, motivation, goal):
        self.places.append(motivation)

    def motivate(self, motivation, level):
        pass


@pytest.mark.parametrize(("recognition", "goals"), [((0, 0.0), []), ((2, 0.4), [(2, 0)])])
def test_the_map_gets_a_goal_place_only_where_it_recognises_one(recognition, goals):
    # With every activity 0 the place-cell winner is still place 0: no recognition.
    from animat.compare.adapters import MapAdapter

    world = World(Arena.preset("open-field"))
    brain = _Map(recognition)
    MapAdapter(None, brain).set_goal(world, (3.5, 3.5), None)
    assert brain.goals == goals and set(brain.places) == {0}
    brain = _Map(recognition)
    MapAdapter(None, brain).set_needs(world, [((2.0, 2.0), 0), ((5.0, 5.0), 1)])
    assert brain.goals == [(p, k) for k in (0, 1) for p, _ in goals]
    assert set(brain.places) == {0, 1}


def test_the_tartarus_task_recognises_its_maze_and_names_the_arena_otherwise(tmp_path):
    # A file named "tartarus-maze" was a bare ValueError (int('maze')); an L-room named
    # "tartarus-3" ran, then failed naming "x, y"; open-field's error had no field.
    from animat.compare import tartarus

    ell = {
        "arena": {
            "size": [6.0, 6.0],
            "outline": [[0, 0], [6, 0], [6, 3], [3, 3], [3, 6], [0, 6]],
        },
        "robot": {"start": [1.0, 1.0, 0.0]},
        "landmarks": [{"kind": "pillar", "at": [1.0, 2.0], "radius": 0.1, "color": "#20d020"}],
    }
    square = {**ell, "arena": {"size": [5.0, 5.0]}}
    for name, d in (("tartarus-maze", ell), ("tartarus-3", ell), ("tartarus-0", square)):
        path = tmp_path / f"{name}.toml"
        path.write_text(Arena.from_dict({**d, "arena": {**d["arena"], "name": name}}).to_toml())
        with pytest.raises(animat.ArenaError, match="is not a Tartarus maze") as e:
            run("compare-tartarus", arena=str(path), brain={"class": "RandomWalk"})
        assert e.value.field == "arena"
    with pytest.raises(animat.ArenaError, match="is not a Tartarus maze") as e:
        run("compare-tartarus", arena="open-field", brain={"class": "RandomWalk"})
    assert e.value.field == "arena"
    # The family's mazes, and one saved from it, are recognised.
    assert tartarus.recognise(tartarus.arena(13)) == (13, 0.5)
    assert tartarus.recognise(tartarus.arena(4, 0.7)) == (4, pytest.approx(0.7))
    saved = tmp_path / "saved.toml"
    saved.write_text(tartarus.arena(2).to_toml())
    assert tartarus.recognise(Arena.load(str(saved))) == (2, 0.5)


@pytest.mark.parametrize("task", ["compare-two-needs", "compare-homing", "compare-new-obstacle"])
def test_a_brain_that_cannot_run_a_task_is_an_error_on_brain_class(task):
    # The message began "brain.class:", but the error's field was None.
    with pytest.raises(animat.ParameterError, match="cannot run") as e:
        run(task, brain={"class": "HippocampusBrain"}, protocol={"explore_s": 1}, progress=False)
    assert e.value.field == "brain.class"
    assert not str(e.value).startswith("brain.class: brain.class")


def test_the_command_line_takes_two_needs_as_a_list_of_names(capsys):
    # "protocol.needs: must be a valid tuple, got 'food,water'".
    from animat.cli import main

    argv = ["run", "compare-two-needs", "--needs", "water,food", "--print-config"]
    assert main(argv) == 0
    assert 'needs = [\n    "water",\n    "food",\n]' in capsys.readouterr().out
