"""Property tests of every `World` binding that takes numbers: any numbers give either a
clean `AnimatError` naming the argument, or a world whose robot stays finite and in the
free space for 100 steps of any commands."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import animat

SETTINGS = settings(
    max_examples=30,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

# Any float: huge, tiny, negative, zero, infinite, NaN, and ordinary ones.
anything = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-10.0, 10.0),
    st.sampled_from([1e39, 1e300, -1e300, 1e-300, 0.0, -0.0, 1e9, -1e9]),
)
in_room = st.floats(-1.0, 7.0)
# Ten commands, driven ten times over: 100 steps (drawing 100 costs hypothesis more
# than stepping them).
commands = st.lists(st.tuples(anything, anything), min_size=10, max_size=10)
# Grid resolutions: the refused ones (too fine for the cell bound, or not positive) and
# the coarse ones; the ones just above the bound are left out only because each such
# grid of 4 M cells takes seconds to build.
resolutions = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).filter(lambda r: not 0.0 < r < 0.05),
    st.sampled_from([1e-300, 1e-4, 1e-3]),
)

ROOM = """
[arena]
size = [6.0, 5.0]
[[walls]]
from = [3.0, 0.0]
to = [3.0, 3.0]
[[landmarks]]
kind = "pillar"
at = [1.5, 3.5]
radius = 0.2
color = "#d02020"
[robot]
start = [1.0, 1.0, 0.0]
max_speed = 10.0
max_turn = 720.0
camera = { columns = 32, rows = 8, fov = 360.0, vfov = 60.0, height = 0.3, range = 20.0 }
"""

PERSON = ROOM + "[person]\nstart = [5.0, 4.0]\nspeed = 2.0\n[ceiling_camera]\n"


def room(person: bool = False, dt: float = 0.05) -> animat.World:
    return animat.World(animat.Arena.parse(PERSON if person else ROOM), dt=dt)


def refused(e: animat.AnimatError, *fields: str) -> None:
    assert isinstance(e, animat.ParameterError), e
    assert e.field in fields, f"{e.field!r} not in {fields}: {e}"


def sound(world: animat.World, steps: list[tuple[float, float]]) -> None:
    """Steps `world` 100 times with any commands: non-finite ones are refused; after each
    step the pose is finite and free."""
    for v, turn in (steps * 10)[:100]:
        try:
            world.step(v, turn)
        except animat.AnimatError as e:
            refused(e, "forward", "turn")
            assert not (math.isfinite(v) and math.isfinite(turn)), e
        x, y, h = world.pose
        assert all(math.isfinite(c) for c in (x, y, h)), world.pose
        assert world.is_free(x, y), world.pose
    assert math.isfinite(world.sense().compass)


@SETTINGS
@given(anything, commands)
def test_any_time_step(dt, steps):
    try:
        world = room(dt=dt)
    except animat.AnimatError as e:
        refused(e, "dt")
        assert not 1e-3 <= dt <= 1.0
        return
    assert 1e-3 <= dt <= 1.0
    sound(world, steps)


@SETTINGS
@given(anything, anything, anything, commands)
def test_any_teleport(x, y, heading, steps):
    world = room()
    try:
        world.teleport(x, y, heading)
    except animat.AnimatError as e:
        refused(e, "x", "y", "heading", "x, y")
    else:
        assert world.pose[:2] == (float(np.float32(x)), float(np.float32(y)))
        assert -math.pi <= world.pose[2] <= math.pi
    sound(world, steps)


@SETTINGS
@given(st.one_of(anything, in_room), st.one_of(anything, in_room))
def test_any_point_is_free_or_not(x, y):
    world = room()
    try:
        free = world.is_free(x, y)
    except animat.AnimatError as e:
        refused(e, "x", "y")
        assert not (math.isfinite(x) and math.isfinite(y))
        return
    assert isinstance(free, bool)
    if free:
        world.teleport(x, y, 0.0)


@SETTINGS
@given(
    st.tuples(st.one_of(anything, in_room), st.one_of(anything, in_room)),
    st.tuples(st.one_of(anything, in_room), st.one_of(anything, in_room)),
    resolutions,
)
def test_any_grid_query(a, b, resolution):
    world = room()
    fields = ("resolution", "a[0]", "a[1]", "b[0]", "b[1]", "goal", "goal[0]", "goal[1]", "path")
    calls = [
        (lambda: world.geodesic_distance(a, b, resolution=resolution), lambda d: d >= 0.0),
        (lambda: world.distance_field(a, resolution=resolution), lambda f: f.size <= 1 << 22),
        (lambda: world.free_space(resolution=resolution), lambda f: f.size <= 1 << 22),
        (
            lambda: world.coverage(np.array([a, b]), resolution=resolution),
            lambda c: 0.0 <= c <= 1.0,
        ),
    ]
    for call, sane in calls:
        try:
            out = call()
        except animat.AnimatError as e:
            refused(e, *fields)
            continue
        assert sane(out), out


PERSON_SETTINGS = settings(SETTINGS, max_examples=20)


@PERSON_SETTINGS
@given(
    st.tuples(st.one_of(anything, in_room), st.one_of(anything, in_room)),
    st.tuples(st.one_of(anything, in_room), st.one_of(anything, in_room)),
    st.one_of(anything, st.floats(0.0, 0.5)),
    st.one_of(st.none(), anything),
    commands,
)
@example(  # the person pinned the robot against the wall, 5.6 mm inside it (fixed)
    (0.0, 0.0),
    (0.0, 0.0),
    0.0,
    None,
    [(0.0, 0.0), (0.0, 5.5), (0.0, -13.0), (1.0, 13.0), (0.0, 13.0)]
    + [(0.0, 13.0), (0.0, 1.25), (0.0, 0.5), (0.0, -13.0), (-10.0, -13.0)],
)
def test_any_obstacle(start, end, thickness, height, steps):
    world = room(person=True)
    try:
        world.add_obstacle(start, end, thickness=thickness, height=height)
    except animat.AnimatError as e:
        fields = ("start[0]", "start[1]", "end[0]", "end[1]", "start", "end")
        refused(e, *fields, "thickness", "height", "start, end")
    sound(world, steps)


@PERSON_SETTINGS
@given(st.one_of(anything, in_room), st.one_of(anything, in_room), commands)
def test_any_person_command(x, y, steps):
    world = room(person=True)
    for call in (world.set_person_stand, world.set_person_target, world.ceiling_project):
        try:
            call(x, y)
        except animat.AnimatError as e:
            refused(e, "x", "y", "x, y")
    sound(world, steps)
    px, py, _ = world.person_pose
    assert math.isfinite(px) and math.isfinite(py)
