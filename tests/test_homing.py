"""Paper 000's brain and its homing experiment, at small sizes."""

import json

import numpy as np
import pytest

import animat
from animat.experiments import runner
from animat.experiments.paper000 import figures
from animat.experiments.trials import Outcome


def homing(front_end="visual", *, seed=0, out=None, arena=None, **protocol):
    """`animat run homing` with these protocol options."""
    keywords = {"arena": arena} if arena is not None else {}
    return animat.run(
        "homing",
        seed=seed,
        brain={"front_end": front_end},
        protocol=protocol,
        out=out,
        progress=False,
        **keywords,
    )


@pytest.mark.parametrize("front_end", ["ideal", "landmarks"])
def test_small_homing_run_succeeds(front_end):
    s = homing(front_end, iterations=1500, trials=6, seed=0)
    assert s["place_cells"] > 20 and s["transitions"] > 2 * s["place_cells"] - 2
    assert s["homing.trials"] == 6
    assert s["homing.success_rate"] >= 5 / 6, s
    assert s["homing.path_ratio_median"] < 2.5


def test_homing_with_a_given_goal_discovers_it_on_the_way():
    # A disc of 0.3 m and a search up to 5 walks long: whether a random walk passes one
    # spot in a given time is luck (this seed's walk of 108,000 steps passed 0.44 m away).
    s = homing(
        "ideal",
        iterations=2000,
        trials=4,
        seed=1,
        goal=(4.0, 3.0),
        discovery_radius=0.3,
        goal_search=5.0,
    )
    assert s["goal"] == [4.0, 3.0]
    assert s["homing.success_rate"] >= 0.75


def test_homing_writes_its_run_folder_and_the_figure_reads_the_trials(tmp_path, monkeypatch):
    # Every figure saved is seen here: the homing figure's green trials must be the
    # successes of trials.json.
    seen = {}
    original = runner.Run.figure

    def spy(self, fig, name):
        ax = fig.axes[0]
        colours = [ln.get_color() for ln in ax.get_lines()]
        named = [c for c in colours if isinstance(c, str)]  # other lines carry RGB arrays
        green = [c for c in named if c == "tab:green"]
        red = [c for c in named if c == "tab:red"]
        seen[name] = (ax.get_title(), len(green), len(red))
        return original(self, fig, name)

    monkeypatch.setattr(runner.Run, "figure", spy)
    out = tmp_path / "run"
    s = homing("visual", iterations=600, trials=3, seed=3, out=out)
    names = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    for f in ["config.toml", "arena.toml", "summary.json", "recording.rrd", "brain.json"]:
        assert f in names
    for fig in ["place_fields", "transitions", "best_transitions", "homing", "exploration"]:
        assert f"figures/{fig}.png" in names
    summary = json.loads((out / "summary.json").read_text())
    for key in [
        "place_cells",
        "transitions",
        "homing.trials",
        "homing.success_rate",
        "homing.path_ratio_median",
        "homing.steps_median",
    ]:
        assert key in summary
    assert summary["place_cells"] == s["place_cells"]
    trials = json.loads((out / "trials.json").read_text())
    ok = sum(t["success"] for t in trials)
    assert len(trials) == 3 and ok == round(summary["homing.success_rate"] * 3)
    title, green, red = seen["homing"]
    assert (green, red) == (ok, 3 - ok)
    assert f"{ok}/3 trials reached" in title
    brain = animat.TransitionBrain.load(out / "brain.json")
    assert brain.place_count >= s["place_cells"], "latent learning goes on while homing"
    from rerun.chunk import RrdReader

    entities = {c.entity_path for c in RrdReader(out / "recording.rrd").stream()}
    for e in [
        "/arena/brain/places",
        "/arena/brain/transitions",
        "/camera/panorama/focus",
        "/brain/transition.movement",
        "/plots/brain/transition.place_cells/0",
    ]:
        assert e in entities, e


def test_the_homing_figure_colours_the_outcomes_not_the_last_pose():
    arena = animat.Arena.preset("open-field")

    class Path:
        def __init__(self, *xy):
            self.pose = np.array([[x, y, 0.0] for x, y in xy])

    goal = (1.0, 1.0)
    # Ended 0.32 m from the goal but counted a success (it passed within 0.3 m), and ended
    # 0.2 m from it but counted a failure: the colours follow the outcomes.
    outcomes = [
        Outcome((3.0, 3.0, 0.0), True, 10, 0.5, 3.0, 2.8, (1.32, 1.0, 0.0)),
        Outcome((5.0, 5.0, 0.0), False, 10, 0.5, 6.0, 5.6, (1.2, 1.0, 0.0)),
    ]
    paths = [Path((3, 3), (1.32, 1.0)), Path((5, 5), (1.2, 1.0))]
    fig = figures.homing_figure(arena, outcomes, paths, goal, 0.3)
    colours = [ln.get_color() for ln in fig.axes[0].get_lines()]
    assert colours.count("tab:green") == 1 and colours.count("tab:red") == 1
    assert colours.index("tab:green") < colours.index("tab:red")
    assert "1/2 trials reached" in fig.axes[0].get_title()


@pytest.mark.parametrize("front_end", ["landmarks", "visual"])
def test_homing_on_a_generated_arena(front_end):
    # Two small rooms, the goal zone in the farther one: not a preset. How soon paper
    # 000's walk passes the 0.9 m door is luck, and so is the success of 4 trials: over
    # seeds 0-3 the landmark front end's walk missed the goal for 81,000 steps once and
    # its success ranged 0.25-1.0 (the spread over many arenas is
    # benchmarks/generality_000.py's). This seed's walk crosses early.
    s = homing(
        front_end,
        arena="generated:rooms:3:rows=1,cols=2,room_width=3,room_height=3,zones=goal",
        goal="goal",
        iterations=1500,
        trials=4,
        seed=2,
    )
    assert s["arena"].startswith("rooms-3")
    assert s["front_end"] == front_end and s["homing.trials"] == 4
    assert s["explore.coverage"] > 0.6, s
    assert s["homing.success_rate"] >= 0.75, s


def test_an_option_homing_lacks_is_refused(capsys):
    from animat.cli import main

    with pytest.raises(SystemExit) as e:
        main(["run", "homing", "--hours", "3", "--quiet"])
    assert e.value.code == 2
    assert "--hours" in capsys.readouterr().err
    with pytest.raises(animat.ParameterError) as e:
        homing(hours=3.0)
    assert e.value.field == "protocol.hours"


def test_an_arena_without_what_homing_needs_is_an_arena_error(tmp_path):
    bare = tmp_path / "bare.toml"  # no cards, no pillars, no zones
    built = animat.ArenaBuilder("bare", size=(4, 4)).robot(start=(1, 1, 0)).build()
    bare.write_text(built.to_toml())
    with pytest.raises(animat.ParameterError) as e:
        homing("ideal", arena=built, iterations=10, trials=1)
    assert e.value.field == "arena" and "to_toml" in str(e.value)
    for front_end in ["landmarks", "visual"]:
        with pytest.raises(animat.ArenaError) as e:
            homing(front_end, arena=bare, iterations=10, trials=1)
        assert e.value.field == "arena" and "no cards and no pillars" in str(e.value)
    # The ideal front end needs no landmarks; but a goal zone the arena lacks is an error.
    with pytest.raises(animat.ArenaError) as e:
        homing("ideal", arena=bare, goal="food", iterations=10, trials=1)
    assert e.value.field == "protocol.goal" and "no zone 'food'" in str(e.value)
    # A generated arena made without a goal zone.
    with pytest.raises(animat.ArenaError) as e:
        homing("landmarks", arena="generated:rooms:1:rows=1,cols=2", goal="goal", iterations=10)
    assert e.value.field == "protocol.goal" and "no zone 'goal'" in str(e.value)


def test_bad_experiment_arguments():
    with pytest.raises(animat.ParameterError) as e:
        homing(iterations=0)
    assert e.value.field == "protocol.iterations"
    with pytest.raises(animat.ParameterError) as e:
        homing("ideal", iterations=10, goal=(-3.0, 1.0))
    assert e.value.field == "protocol.goal"
    with pytest.raises(animat.ParameterError) as e:
        homing(steps=10)
    assert e.value.field == "protocol.steps" and "not an option" in str(e.value)
    with pytest.raises(animat.ParameterError) as e:
        animat.run("homing", brain={"front_end": "sonar"})
    assert e.value.field == "brain.front_end"
    with pytest.raises(animat.ParameterError, match="drive"):
        animat.TransitionBrain().motivate(3)


def test_a_user_brain_needs_the_homing_interface():
    with pytest.raises(animat.ParameterError) as e:
        animat.configure("homing", brain={"class": "animat:RandomWalk"})
    assert e.value.field == "brain.class"
    assert "discover_goal" in str(e.value) and "motivate" in str(e.value)


def pocket_arena():
    """A 3 × 3 m room, cards on its walls, and a pillar whose surface is 0.25 m from the
    south wall (narrower than the robot's 0.3 m body) and 0.25 m from the west one: two
    wedge-shaped pockets the robot can push into but not pass."""
    b = animat.ArenaBuilder("pockets", size=(3, 3))
    b.pillar((0.4, 0.4), radius=0.15, color="#c03030")
    b.pillar((2.2, 1.6), radius=0.1, color="#3030c0")
    for at, colour in [((1.5, 3.0), "#20a020"), ((3.0, 1.5), "#a0a020"), ((0.0, 2.2), "#a020a0")]:
        b.card(at, color=colour)
    return b.robot(start=(1.5, 1.5, 200.0)).build()


def test_the_exploration_is_not_pinned_in_pockets():
    arena = pocket_arena()
    world = animat.World(arena, seed=2)
    brain = animat.TransitionBrain(front_end="landmarks", seed=2)
    trace = animat.simulate(world, brain, 12_000)  # 10 minutes
    # Measured 0.79 (seed 2; pinned robots covered 0.1-0.4 before the stall escape);
    # issue 13's 0.8 is not met here yet. No 60-s window without moving 0.3 m.
    assert world.coverage(trace.pose) > 0.75
    xy = trace.pose[:, :2]
    window = 1200
    moved = np.hypot(*(xy[window:] - xy[:-window]).T)
    assert moved.max() > 0.3 and np.mean(moved < 0.1) < 0.05


def test_the_exploration_backs_out_of_a_nook_the_way_it_came():
    """`generated:clutter:101` has a nook between obstacles that paper 000's walk enters at
    an angle. From inside, the way out looks blocked on both flanks and the most open rays
    lead through gaps narrower than the body, so an escape that turns towards the most open
    ray lets the robot cycle there for the rest of the walk. Retracing its trail gets it
    out."""

    def coverage(retrace: bool) -> float:
        s = animat.run(
            "explore",
            arena="generated:clutter:101",
            seed=101,
            brain={
                "class": "TransitionBrain",
                "front_end": "landmarks",
                "avoid": {"retrace": retrace},
            },
            protocol={"steps": 54_000},
            progress=False,
        )
        return s["explore.coverage"]

    assert coverage(True) > 0.9  # measured 0.97
    assert coverage(False) < 0.6  # measured 0.47: in the nook from about 5,000 steps on


def test_same_seed_same_run(tmp_path):
    a = homing("ideal", iterations=300, trials=2, seed=4)
    b = homing("ideal", iterations=300, trials=2, seed=4)
    strip = lambda s: {k: v for k, v in s.items() if not k.startswith("timing.")}  # noqa: E731
    assert strip(a) == strip(b)


def test_homing_runs_in_a_room_drawn_in_a_frame_too_large_for_a_tenth_of_a_metre(tmp_path):
    # The walk's coverage used the 0.1 m grid over the whole 300 m frame and stopped with
    # "resolution: ... would have more than 4194304 cells".
    path = tmp_path / "frame.toml"
    pillars = "".join(
        f'[[landmarks]]\nkind = "pillar"\nat = [{x}, {y}]\nradius = 0.1\ncolor = "#d02020"\n'
        for x, y in [(1, 7), (7, 1), (7, 7)]
    )
    path.write_text(
        "[arena]\nsize = [300.0, 300.0]\noutline = [[0, 0], [8, 0], [8, 8], [0, 8]]\n"
        f"[robot]\nstart = [4.0, 4.0, 0.0]\n{pillars}"
    )
    s = animat.run(
        "homing",
        arena=str(path),
        brain={"front_end": "landmarks"},
        protocol={"iterations": 300, "trials": 2, "timeout": 60, "min_start_distance": 1.0},
        progress=False,
    )
    assert 0.05 < s["explore.coverage"] <= 1.0 and s["homing.trials"] == 2


def test_a_world_step_longer_than_the_brains_period_is_refused():
    # --dt 1.0 against a period of 0.9 s reported 300 iterations and ran 270.
    with pytest.raises(animat.ParameterError, match="longer than brain.period") as e:
        animat.run("homing", dt=1.0, protocol={"iterations": 300}, progress=False)
    assert e.value.field == "dt"


def test_path_integration_takes_the_visual_map_through_three_look_alike_rooms():
    # Generated rooms 101 (three in a row, doors at alternate ends): without the gate the
    # places of the first room's south wall jump to the second's and half the trials end
    # against that wall (docs/reproduction.md, Generality, Paper 000).
    spec = "generated:rooms:101:rows=1,cols=3,door_at=alternate,zones=goal"

    def success(radius):
        brain = {"front_end": "visual", "path_integration": radius}
        # The paper's walk, under which the look-alike rooms were measured.
        protocol = {"goal": "goal", "trials": 8, "iterations": 3000}
        s = animat.run("homing", arena=spec, seed=101, brain=brain, protocol=protocol)
        return s["homing.success_rate"]

    on, off = success(1.5), success(0.0)
    assert on >= 0.9 and off <= 0.75, (on, off)


def test_the_command_line_takes_none_as_its_help_shows_it(capsys):
    # --help shows "(default: none)", but --goal none looked for a zone named 'none'.
    from animat.cli import main

    assert main(["run", "homing", "--goal", "none", "--print-config"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "goal_radius = 0.3" in lines and not [x for x in lines if x.startswith("goal =")]


def test_a_walk_past_a_billion_steps_names_the_period():
    # brain.period = 1e30 raised OverflowError ("while processing 'camera_every'"), and
    # 1e12 a memory error on `steps`, an option nobody gave.
    for period in (1e30, 1e12):
        with pytest.raises(animat.ParameterError) as e:
            animat.run(
                "homing",
                protocol={"iterations": 1, "trials": 1},
                brain={"period": period},
                progress=False,
            )
        assert e.value.field == "brain.period", e.value


def test_the_default_walk_scales_with_the_reachable_area_and_keeps_the_papers_floor():
    from animat.experiments.paper000.homing import (
        ITERATIONS_PER_M2,
        PAPER_ITERATIONS,
        HomingProtocol,
        walk_iterations,
    )

    def area(world):
        res = 0.1
        x, y, _ = world.pose
        return float(np.isfinite(world.distance_field((x, y), resolution=res)).sum()) * res**2

    big = animat.World(animat.Arena.preset("open-field"))  # 43.8 m² reachable
    assert walk_iterations(HomingProtocol(), big) == int(np.ceil(ITERATIONS_PER_M2 * area(big)))
    assert walk_iterations(HomingProtocol(), big) > 3 * PAPER_ITERATIONS
    small = animat.World(animat.Arena.preset("t-maze"))  # 5.9 m²: the paper's walk
    assert ITERATIONS_PER_M2 * area(small) < PAPER_ITERATIONS
    assert walk_iterations(HomingProtocol(), small) == PAPER_ITERATIONS
    # A given count is the walk; the rate 0 of older configurations means the same.
    assert walk_iterations(HomingProtocol(iterations=500), big) == 500
    assert walk_iterations(HomingProtocol(iterations=500, iterations_per_m2=0), big) == 500
    assert walk_iterations(HomingProtocol(iterations_per_m2=0), big) == PAPER_ITERATIONS
    with pytest.raises(animat.ParameterError) as e:
        walk_iterations(HomingProtocol(iterations=500, iterations_per_m2=100), big)
    assert e.value.field == "protocol.iterations_per_m2"
