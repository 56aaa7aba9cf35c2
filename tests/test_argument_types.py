"""An argument of the wrong type is a ParameterError naming it, for every number, flag,
integer, index, world and arena argument of the native module (pyo3's own conversion
raised a bare TypeError, "must be real number, not str", naming nothing)."""

import numpy as np
import pytest

import animat
from animat import _animat

ARENA = animat.Arena.preset("open-field")
NETWORK = '[[areas]]\nname = "X"\nrows = 1\ncols = 1\nrole = "input"\n'


def world():
    return animat.World(ARENA, seed=1)


CASES = [
    ("dt", lambda: animat.World(ARENA, dt="x")),
    ("dt", lambda: animat.World(ARENA, dt=True)),
    ("arena", lambda: animat.World("open-field")),
    ("forward", lambda: world().step("fast", 0.0)),
    ("turn", lambda: world().step(0.1, None)),
    ("y", lambda: world().teleport(1.0, "1", 0.0)),
    ("x", lambda: world().is_free([1.0], 1.0)),
    ("camera", lambda: world().sense(camera="yes")),
    ("resolution", lambda: world().free_space(resolution="fine")),
    ("resolution", lambda: world().coverage(np.zeros((3, 2)), resolution=None)),
    ("world", lambda: animat.simulate("world", animat.RandomWalk(), 10)),
    ("record_every", lambda: animat.simulate(world(), animat.RandomWalk(), 10, record_every=2.5)),
    ("record_range", lambda: animat.simulate(world(), animat.RandomWalk(), 10, record_range=1)),
    ("drive", lambda: animat.TransitionBrain().motivate("hunger", 1.0)),
    ("level", lambda: animat.TransitionBrain().motivate(0, "high")),
    ("on", lambda: animat.TransitionBrain().set_learning("off")),
    ("zone", lambda: animat.TransitionBrain().set_goal_zone("goal")),
    ("i", lambda: animat.MapBrain().link_direction(0.5, 1)),
    ("world", lambda: animat.MapBrain().recognise(3)),
    ("repeat", lambda: animat.Commands([(0.1, 0.0)], repeat="yes")),
    ("num_envs", lambda: _animat.NavigateVector(ARENA, "4")),
    ("cells", lambda: animat.simulate(world(), animat.RandomWalk(), 10, cells="place")),
    ("worlds", lambda: animat.run_batch("worlds", [animat.RandomWalk()], 10)),
    ("brains", lambda: animat.run_batch([world()], animat.RandomWalk(), 10)),
    ("name", lambda: animat.simulate(world(), animat.RandomWalk(), 5).channel_steps(3)),
    ("area", lambda: animat.RateNetwork(NETWORK).set_input(0, [1.0])),
    ("values", lambda: animat.RateNetwork(NETWORK).set_input("X", "1.0")),
    ("reward", lambda: animat.RateNetwork(NETWORK).run(1, learn=True, reward=5)),
    ("source", lambda: animat.RateNetwork(NETWORK).weights(None, "X")),
]


@pytest.mark.parametrize("field,call", CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
def test_a_wrong_type_is_a_parameter_error_naming_the_argument(field, call):
    with pytest.raises(animat.ParameterError) as e:
        call()
    assert e.value.field == field
    assert str(e.value).startswith(f"{field}: must be ")


def test_the_types_a_user_passes_still_work():
    w = world()
    w.step(np.float32(0.1), np.int64(0))  # numpy scalars are numbers
    w.teleport(1, 2, 0)  # ints are numbers
    assert w.sense(camera=np.bool_(False)).panorama is None  # a numpy bool is a flag
    assert w.free_space(resolution=np.float64(0.5)).shape == (14, 14)
    trace = animat.simulate(w, animat.RandomWalk(), np.int64(20), record_every=np.int64(2))
    assert len(trace.pose) == 10


def test_an_integer_past_its_range_says_so():
    with pytest.raises(animat.ParameterError, match=r"record_every: must be an integer in"):
        animat.simulate(world(), animat.RandomWalk(), 10, record_every=2**70)
