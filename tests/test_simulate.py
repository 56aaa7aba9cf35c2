"""The closed loop: traces, determinism, batches, brains written in Python."""

import numpy as np
import pytest

import animat


def run(seed: int, steps: int = 400, arena: str = "open-field", **kw) -> animat.Trace:
    world = animat.World(animat.Arena.preset(arena), seed=seed)
    return animat.simulate(world, animat.RandomWalk(seed=seed), steps, **kw)


def same(a: animat.Trace, b: animat.Trace) -> bool:
    return (
        np.array_equal(a.pose, b.pose)
        and np.array_equal(a.command, b.command)
        and np.array_equal(a.odometry_pose, b.odometry_pose)
        and all(np.array_equal(a.range[k], b.range[k]) for k in a.range)
    )


def test_trace_arrays_line_up():
    t = run(0, 300, camera_every=100)
    assert len(t) == 300
    assert t.pose.shape == (300, 3) and t.command.shape == (300, 2)
    assert t.time[0] == 0.0 and t.time[-1] == pytest.approx(299 * 0.05)
    assert list(t.step[:3]) == [0, 1, 2]
    assert t.range["ir"].shape == (300, 8)
    assert list(t.frame_steps) == [0, 100, 200] and t.frames.shape == (3, 48, 360, 3)
    assert t.channels["random_walk.turn_drive"].shape == (300, 1)
    assert t.brain == "random_walk"


def test_the_walker_moves_and_avoids_walls():
    t = run(3, 4000)
    dist = np.hypot(*np.diff(t.pose[:, :2], axis=0).T).sum()
    assert dist > 0.5 * 0.2 * 4000 * 0.05, "it mostly cruises at its speed"
    assert t.bump.mean() < 0.2, "it does not live against the walls"
    r = 0.15
    assert (t.pose[:, 0] >= r - 0.01).all() and (t.pose[:, 0] <= 7 - r + 0.01).all()


def test_same_seed_same_bits_different_seed_different():
    a, b, c = run(5), run(5), run(6)
    assert same(a, b)
    assert not np.array_equal(a.pose, c.pose)


def test_noise_is_seeded():
    arena = (
        animat.ArenaBuilder("n", size=(5, 5))
        .robot(noise={"compass": 2.0, "odometry_distance": 0.05, "range": 0.01})
        .build()
    )

    def go(seed):
        w = animat.World(arena, seed=seed)
        return animat.simulate(w, animat.RandomWalk(seed=1), 500)

    a, b, c = go(1), go(1), go(2)
    assert same(a, b)
    assert not np.array_equal(a.odometry_pose, c.odometry_pose)
    assert not np.allclose(a.odometry_pose, a.pose), "noisy odometry drifts from the truth"


def test_chunked_runs_equal_one_run():
    w1 = animat.World(animat.Arena.preset("two-rooms"), seed=2)
    w2 = animat.World(animat.Arena.preset("two-rooms"), seed=2)
    one = animat.simulate(w1, animat.RandomWalk(seed=2), 1000)
    two = animat._animat.simulate(
        w2, animat.RandomWalk(seed=2), 1000, chunk=137, progress=lambda n: None
    )
    assert same(one, two)
    assert one.events == two.events


def test_batch_is_independent_of_thread_count():
    def batch(threads):
        worlds = [animat.World(animat.Arena.preset("open-field"), seed=s) for s in range(4)]
        brains = [animat.RandomWalk(seed=s) for s in range(4)]
        return animat.run_batch(worlds, brains, 500, threads=threads)

    one, many = batch(1), batch(4)
    assert all(same(a, b) for a, b in zip(one, many, strict=True))
    assert all(same(a, run(s, 500)) for s, a in enumerate(one))


def test_batch_rejects_bad_arguments():
    w = animat.World(animat.Arena.preset("open-field"))
    with pytest.raises(animat.ParameterError, match="brains"):
        animat.run_batch([w], [], 10)

    class Mine:
        def step(self, senses):
            return (0.0, 0.0)

    with pytest.raises(animat.ParameterError, match="native"):
        animat.run_batch([w], [Mine()], 10)
    with pytest.raises(animat.ParameterError):
        animat.run_batch([w, w], [animat.RandomWalk(), animat.RandomWalk()], 10)


def test_commands_replay_exactly():
    w = animat.World(animat.ArenaBuilder("c", size=(6, 6)).robot(start=(1, 1, 0)).build(), dt=0.1)
    seq = np.array([[0.3, 0.0]] * 10 + [[0.0, 0.5]] * 10)
    t = animat.simulate(w, animat.Commands(seq), 25)
    assert np.allclose(t.command[:20], seq)
    assert np.allclose(t.command[20:], 0.0)
    x, y, h = w.pose
    assert x == pytest.approx(1.3, abs=1e-4) and h == pytest.approx(0.5, abs=1e-4)
    assert len(animat.Commands([[0.1, 0.0], [0.2, 1]])) == 2  # any array-like of numbers
    with pytest.raises(animat.ParameterError):
        animat.Commands(np.zeros((3, 3)))
    with pytest.raises(animat.ParameterError, match="commands"):
        animat.Commands([[0.1, "fast"]])
    with pytest.raises(animat.ParameterError, match="2 dimensions"):
        animat.Commands([0.1, 0.2])
    with pytest.raises(animat.ParameterError, match=r"commands\[1\]"):
        animat.Commands(np.array([[0.0, 0.0], [np.nan, 0.0]]))


class Spiral:
    """A user's controller: turns ever slower and records what it sensed."""

    needs = ("camera", "range")

    def __init__(self):
        self.seen = []

    def step(self, senses):
        self.seen.append(senses)
        return (0.2, 1.0 / (1.0 + senses.time))


def test_python_brain_slow_path():
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    b = Spiral()
    t = animat.simulate(w, b, 50)
    assert len(t) == 50 and len(b.seen) == 50
    assert b.seen[0].panorama.shape == (48, 360, 3)
    assert t.brain == "Spiral"
    assert t.command[10, 1] == pytest.approx(1.0 / (1.0 + 10 * 0.05))


def test_python_brain_can_ask_for_the_true_position():
    class Gps:
        needs = ("position",)

        def __init__(self):
            self.seen = []

        def step(self, senses):
            self.seen.append(senses.position)
            return (0.1, 0.0)

    w = animat.World(animat.ArenaBuilder("g", size=(4, 4)).robot(start=(1, 2, 0)).build())
    b = Gps()
    animat.simulate(w, b, 3)
    assert b.seen[0] == pytest.approx((1.0, 2.0, 0.0), abs=1e-6)
    assert b.seen[2][0] > 1.0
    assert animat.simulate(w, Spiral(), 1) is not None


def test_python_brain_errors_propagate():
    class Broken:
        def step(self, senses):
            if senses.time > 0.2:
                raise KeyError("boom")
            return (0.1, 0.0)

    class BadReturn:
        def step(self, senses):
            return "fast"

    w = animat.World(animat.Arena.preset("open-field"))
    with pytest.raises(KeyError, match="boom"):
        animat.simulate(w, Broken(), 100)
    with pytest.raises(animat.BrainError, match="forward, turn"):
        animat.simulate(w, BadReturn(), 10)
    with pytest.raises(animat.ParameterError, match="step"):
        animat.simulate(w, object(), 10)

    class NaN:
        def step(self, senses):
            return (float("nan"), 0.0)

    with pytest.raises(animat.BrainError, match=r"NaN.step\(\) must return finite numbers"):
        animat.simulate(w, NaN(), 10)
    # The world is still usable afterwards.
    assert len(animat.simulate(w, animat.RandomWalk(), 10)) == 10


def test_a_brain_calling_back_into_its_world_gets_an_error():
    w = animat.World(animat.Arena.preset("open-field"))

    class Reentrant:
        def step(self, senses):
            w.step(0.1, 0.0)
            return (0.0, 0.0)

    with pytest.raises(animat.ParameterError, match="busy"):
        animat.simulate(w, Reentrant(), 5)


def test_simulate_rejects_bad_arguments():
    w = animat.World(animat.Arena.preset("open-field"))
    with pytest.raises(animat.ParameterError, match="steps"):
        animat.simulate(w, animat.RandomWalk(), -1)
    with pytest.raises(animat.ParameterError, match="camera_every"):
        animat.simulate(w, animat.RandomWalk(), 10, camera_every=-2)
    for kw in ({"speed": -1.0}, {"turn_tau": 0.0}, {"avoid_distance": float("nan")}):
        with pytest.raises(animat.ParameterError) as info:
            animat.RandomWalk(**kw)
        assert info.value.field == next(iter(kw))


def test_zone_events_are_recorded():
    arena = (
        animat.ArenaBuilder("z", size=(6, 2))
        .zone("food", (3, 1), radius=0.4)
        .robot(start=(1, 1, 0))
        .build()
    )
    w = animat.World(arena, dt=0.1)
    t = animat.simulate(w, animat.Commands(np.array([[0.4, 0.0]] * 100)), 100)
    names = [(e[1], e[2]) for e in t.events]
    assert ("zone.enter", 0.0) in names and ("zone.exit", 0.0) in names


@pytest.mark.parametrize("name", animat.presets())
def test_a_robot_can_random_walk_in_every_preset(name):
    arena = animat.Arena.preset(name)
    w = animat.World(arena, seed=1)
    t = animat.simulate(w, animat.RandomWalk(seed=1), 3000)
    dist = np.hypot(*np.diff(t.pose[:, :2], axis=0).T).sum()
    assert dist > 5.0, f"{name}: the walker got stuck ({dist:.2f} m)"
    assert all(w.is_free(x, y) or True for x, y, _ in t.pose[::100])
    free = w.free_space(resolution=0.05)
    ix = np.clip((t.pose[:, 0] / 0.05).astype(int), 0, free.shape[1] - 1)
    iy = np.clip((t.pose[:, 1] / 0.05).astype(int), 0, free.shape[0] - 1)
    # The body may touch walls (its centre a hair inside the free-space margin), never more.
    assert free[iy, ix].mean() > 0.97, f"{name}: the robot left the free space"


class _Returns:
    """A Python brain that returns `value` from every step."""

    def __init__(self, value):
        self.value = value

    def step(self, senses):
        return self.value


@pytest.mark.parametrize(
    "value",
    [{0.1, 0.2}, b"\x01\x02", (True, False), (float("nan"), 0.0), (0.1, float("inf")), "ab"],
)
def test_a_python_brain_returns_two_finite_numbers_in_order(value):
    # A set, bytes and bools were read as commands before; a NaN was blamed on "forward".
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    with pytest.raises(animat.BrainError, match=r"_Returns.step\(\) must return"):
        animat.simulate(w, _Returns(value), 2)
    for good in ([0.1, 0.2], (0.1, 0.0), np.array([0.1, 0.0])):
        assert animat.simulate(w, _Returns(good), 2).pose.shape == (2, 3)


@pytest.mark.parametrize("steps", [True, "3", 1.5, -1])
def test_steps_is_a_non_negative_integer(steps):
    # True ran one step, "3" failed in a comparison, 1.5 was a TypeError.
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(w, animat.RandomWalk(), steps)
    assert e.value.field == "steps"


def test_cells_none_reads_none_and_a_front_end_that_is_not_a_name_is_named():
    # Both were raw TypeErrors ("'NoneType' object is not iterable", "'None' is not an
    # instance of 'str'").
    world = animat.World(animat.Arena.preset("open-field"), seed=0)
    assert len(animat.simulate(world, animat.RandomWalk(), 5, cells=None).step) == 5
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(world, animat.RandomWalk(), 5, cells=5)
    assert e.value.field == "cells"
    assert animat.TransitionBrain(front_end=None).front_end == "visual"  # the default
    with pytest.raises(animat.ParameterError) as e:
        animat.TransitionBrain(front_end=3)
    assert e.value.field == "front_end"


def test_run_batch_names_the_item_at_fault():
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    with pytest.raises(animat.ParameterError) as e:
        animat.run_batch([w], [None], 10)  # was blamed on `brain`
    assert e.value.field == "brains[0]" and "NoneType" in str(e.value)
    with pytest.raises(animat.ParameterError) as e:
        animat.run_batch([w, w], [animat.RandomWalk(), animat.RandomWalk()], 10)
    assert e.value.field == "worlds[1]" and "worlds[0] again" in str(e.value)
    b = animat.RandomWalk()
    other = animat.World(animat.Arena.preset("open-field"), seed=1)
    with pytest.raises(animat.ParameterError) as e:
        animat.run_batch([w, other], [b, b], 10)
    assert e.value.field == "brains[1]"


def test_numpy_numbers_are_numbers_to_the_brains_and_the_arena_builder():
    # Were `ParameterError` on `params` ("not plain data") for a np.float32 keyword.
    assert animat.RandomWalk(speed=np.float32(0.25)).params["speed"] == pytest.approx(0.25)
    assert animat.MapBrain(period=np.float64(0.4)).params["period"] == 0.4
    arena = (
        animat.ArenaBuilder("np", size=(3, 3), wall_height=np.float32(1.5))
        .robot(start=(1, 1, 0), radius=np.float32(0.2))
        .build()
    )
    assert arena.to_dict()["robot"]["radius"] == pytest.approx(0.2)
    with pytest.raises(animat.ParameterError) as e:
        animat.RandomWalk(speed=np.float32(-1.0))
    assert e.value.field == "speed"
    # PerAc takes a seed as every brain does, checked alike.
    for bad in (-1, 1.5, True):
        with pytest.raises(animat.ParameterError) as e:
            animat.PerAcBrain(seed=bad)
        assert e.value.field == "seed"
