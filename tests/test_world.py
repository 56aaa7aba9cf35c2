"""The world from Python: senses, steps, teleports, geodesic distances, bad values."""

import math

import numpy as np
import pytest

import animat


def test_senses_have_the_documented_shapes(box):
    w = animat.World(box)
    s = w.sense()
    assert s.panorama.shape == (48, 360, 3) and s.panorama.dtype == np.uint8
    assert s.depth.shape == (360,) and s.hit.shape == (360,)
    assert set(s.range) == {"ir"} and s.range["ir"].shape == (8,)
    assert s.range_angles["ir"][2] == pytest.approx(math.pi / 2)
    assert s.compass == pytest.approx(0.0)
    assert not s.bump
    assert list(s.zones) == []
    cheap = w.sense(camera=False)
    assert cheap.panorama is None and cheap.depth is None


def test_camera_middle_column_sees_the_wall_ahead(box):
    # From (1, 1) heading +x the interior wall at x = 2 (thickness 0.1) is 0.95 m ahead.
    w = animat.World(box)
    s = w.sense()
    mid = w.camera_azimuths.shape[0] // 2
    assert abs(w.camera_azimuths[mid]) < 0.01
    assert s.depth[mid] == pytest.approx(0.95, abs=1e-3)
    ents = {e["id"]: e for e in w.entities()}
    assert ents[int(s.hit[mid])]["kind"] == "wall"


def test_landmark_sensor_sees_the_card_and_the_pillar(box):
    w = animat.World(box)
    w.teleport(1.0, 2.5, 0.0)
    s = w.sense()
    ids = list(s.landmark_ids)
    assert 1 in ids  # the card on x = 0 at y = 1.5
    k = ids.index(1)
    expected = math.atan2(1.5 - 2.5, 0.0 - 1.0)
    assert s.landmark_azimuths[k] == pytest.approx(expected, abs=1e-5)
    assert s.landmark_distances[k] == pytest.approx(math.hypot(1.0, 1.0), abs=1e-5)


def test_zones_are_felt(box):
    w = animat.World(box)
    w.teleport(3.3, 0.7, 0.0)
    assert list(w.sense(camera=False).zones) == [0]
    assert box.zone_kinds == ["food"]


def test_step_moves_and_clamps(box):
    w = animat.World(box, dt=0.1)
    w.step(0.2, 0.0)
    x, y, h = w.pose
    assert x == pytest.approx(1.02, abs=1e-5) and y == pytest.approx(1.0, abs=1e-6)
    assert w.time == pytest.approx(0.1) and w.steps == 1
    w.step(100.0, 0.0)  # clamped to max_speed 0.5
    assert w.pose[0] == pytest.approx(1.07, abs=1e-4)


@pytest.mark.parametrize("args,field", [((math.nan, 0.0), "forward"), ((0.0, math.inf), "turn")])
def test_step_rejects_non_finite(box, args, field):
    w = animat.World(box)
    with pytest.raises(animat.ParameterError) as info:
        w.step(*args)
    assert info.value.field == field


def test_teleport_rejects_walls_and_outside(box):
    w = animat.World(box)
    for x, y in [(2.0, 1.0), (-1.0, 1.0), (3.2, 2.2), (0.05, 1.0)]:
        with pytest.raises(animat.ParameterError):
            w.teleport(x, y, 0.0)
    with pytest.raises(animat.ParameterError) as info:
        w.teleport(1.0, 1.0, math.nan)
    assert info.value.field == "heading"
    w.teleport(3.0, 0.5, 1.0)
    assert w.pose == pytest.approx((3.0, 0.5, 1.0), abs=1e-6)
    assert w.odometry_pose == pytest.approx((3.0, 0.5, 1.0), abs=1e-6)


def test_world_options_are_checked(box):
    for dt in (0.0, -0.1, math.nan, 5.0):
        with pytest.raises(animat.ParameterError) as info:
            animat.World(box, dt=dt)
        assert info.value.field == "dt"
    for seed in (-1, 2**64, 1.5, "seven"):
        with pytest.raises(animat.ParameterError) as info:
            animat.World(box, seed=seed)
        assert info.value.field == "seed"
    with pytest.raises(animat.ParameterError, match="seed"):
        animat.RandomWalk(seed=-3)


def test_geodesic_distance_goes_around_the_wall(box):
    w = animat.World(box)
    a, b = (1.0, 0.5), (3.0, 0.5)
    straight = 2.0
    d = w.geodesic_distance(a, b)
    # Around the wall's end (2, 1.8) plus the robot's radius and half the thickness.
    corner = (2.0, 1.8 + 0.15 + 0.05)
    closed = 2 * math.hypot(1.0, corner[1] - 0.5)
    assert d > straight * 1.5
    assert closed * 0.97 < d < closed * 1.06
    assert w.geodesic_distance((1.0, 2.5), (1.5, 2.5)) == pytest.approx(0.5, abs=1e-9)
    assert (
        math.isinf(w.geodesic_distance((1.0, 1.0), (2.0, 1.0)))
        or w.geodesic_distance((1.0, 1.0), (2.0, 1.0)) > 0
    )
    with pytest.raises(animat.ParameterError):
        w.geodesic_distance((1.0, 1.0), (math.nan, 1.0))
    with pytest.raises(animat.ParameterError):
        w.geodesic_distance(a, b, resolution=0.0)


def test_distance_field_and_free_space(box):
    w = animat.World(box)
    field = w.distance_field((3.3, 0.7), resolution=0.1)
    free = w.free_space(resolution=0.1)
    assert field.shape == free.shape == (30, 40)
    assert np.all(np.isinf(field[~free]))
    assert np.isfinite(field[free]).mean() > 0.99
    # Cell of (1.05, 0.55) is 18-ish cells around the wall: farther than the straight 2.25 m.
    assert field[5, 10] > 2.5
    with pytest.raises(animat.ParameterError, match="goal"):
        w.distance_field((-1.0, 1.0))


def test_coverage_of_a_path(box):
    w = animat.World(box)
    path = np.array([[1.0, 1.0], [1.0, 1.0]])
    small = w.coverage(path)
    line = np.column_stack([np.linspace(0.3, 1.7, 50), np.full(50, 1.0)])
    assert 0 < small < w.coverage(line) < 1
    with pytest.raises(animat.ParameterError):
        w.coverage(np.zeros((3, 1)))


def test_a_time_step_too_short_for_the_physics_is_refused(box):
    with pytest.raises(animat.ParameterError) as info:
        animat.World(box, dt=1e-300)
    assert info.value.field == "dt" and "at least 0.001 s" in str(info.value)
    animat.World(box, dt=1e-3).step(0.5, 0.0)


def test_huge_angles_are_wrapped_exactly(box_text):
    text = box_text.replace("start = [1.0, 1.0, 0.0]", "start = [1.0, 1.0, 1e300]")
    w = animat.World(animat.Arena.parse(text))
    exact = math.radians(math.remainder(1e300, 360.0))
    assert w.pose[2] == pytest.approx(exact, abs=1e-6)
    w.step(0.3, 0.0)
    assert all(math.isfinite(v) for v in w.pose)
    w.teleport(1.0, 1.0, 1e39)
    assert w.pose[2] == pytest.approx(math.remainder(1e39, 2 * math.pi), abs=1e-6)
    w.step(0.3, 0.1)
    assert all(math.isfinite(v) for v in w.pose)


def test_the_fastest_robot_never_leaves_the_room():
    text = "[arena]\nsize = [7.0, 7.0]\n[robot]\nstart = [3.5, 3.5, 0.0]\nmax_speed = 10.0\n"
    w = animat.World(animat.Arena.parse(text))
    for k in range(300):
        w.step(1e9, 0.3 if k < 3 else (k % 7) - 3.0)
        x, y, _ = w.pose
        assert 0.15 - 0.005 <= x <= 7.0 - 0.15 + 0.005, w.pose
        assert 0.15 - 0.005 <= y <= 7.0 - 0.15 + 0.005, w.pose
        assert w.is_free(x, y)


def test_grid_calls_cannot_allocate_without_bound(box):
    w = animat.World(box)
    for call in (
        lambda: w.free_space(resolution=1e-4),
        lambda: w.distance_field((1.0, 1.0), resolution=1e-4),
        lambda: w.geodesic_distance((1.0, 1.0), (3.0, 0.5), resolution=1e-4),
        lambda: w.coverage(np.array([[1.0, 1.0]]), resolution=1e-4),
    ):
        with pytest.raises(animat.ParameterError) as info:
            call()
        assert info.value.field == "resolution" and "cells" in str(info.value)


def test_obstacles_and_points_are_checked(box):
    w = animat.World(box)
    with pytest.raises(animat.ParameterError) as info:
        w.add_obstacle((1.0, 0.5), (1.0, 1.5))
    assert info.value.field == "start, end"
    with pytest.raises(animat.ParameterError) as info:
        w.add_obstacle((3.0, 0.5), (3.0, 1.5), thickness=0.001)
    assert info.value.field == "thickness" and "at least 0.02 m" in str(info.value)
    with pytest.raises(animat.ParameterError) as info:
        w.add_obstacle((3.0, 0.5), (3.0, 0.51))
    assert info.value.field == "end"
    with pytest.raises(animat.ParameterError) as info:
        w.add_obstacle((3.0, 0.5), (3.0, 1.5), color="\ud800")
    assert info.value.field == "color"
    for x, y in [(math.nan, 1.0), (1.0, math.inf)]:
        with pytest.raises(animat.ParameterError):
            w.is_free(x, y)


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda w: w.geodesic_distance((1.0, 1.0, 1.0), (2.0, 2.0)), "a"),
        (lambda w: w.geodesic_distance((1.0, 1.0), "xy"), "b"),
        (lambda w: w.geodesic_distance((1.0, 1.0), (1.0, 100.0)), "b[1]"),  # was inf
        (lambda w: w.distance_field((1.0,)), "goal"),
        (lambda w: w.add_obstacle((1.0, 1.0), (2.0,)), "end"),
        (lambda w: animat.simulate(w, animat.RandomWalk(), 5, stop_at=(1.0, 1.0)), "stop_at"),
        (lambda w: animat.SurvivalBrain(levels=(50.0, 50.0)), "levels"),
        (lambda w: animat.PerAcBrain().learn_place(w, 0, (1.0,)), "goal"),
    ],
)
def test_a_point_of_the_wrong_length_or_off_the_arena_is_a_parameter_error(call, field):
    # pyo3's tuple conversion raised a bare ValueError for these before.
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    with pytest.raises(animat.ParameterError) as e:
        call(w)
    assert e.value.field == field and ("numbers" in str(e.value) or "outside" in str(e.value))
    # Any sequence of the right length is a point.
    assert w.geodesic_distance(np.array([1.0, 1.0]), [2.0, 1.0]) == pytest.approx(1.0, abs=0.1)


@pytest.mark.parametrize("make", [animat.World, animat.TransitionBrain, animat.MapBrain])
def test_a_bool_is_not_a_seed(make):
    # World(seed=True) was seed 1 before.
    args = (animat.Arena.preset("open-field"),) if make is animat.World else ()
    with pytest.raises(animat.ParameterError) as e:
        make(*args, seed=True)
    assert e.value.field == "seed"


def test_the_protocols_grid_keeps_to_the_worlds_bound():
    from animat.experiments.common import GRID_CELLS, grid

    small = animat.Arena.preset("open-field")
    assert grid(small, 0.1) == 0.1 and grid(animat.World(small), 0.05) == 0.05
    big = animat.Arena.parse("[arena]\nsize = [300.0, 300.0]\n[robot]\nstart = [1.0, 1.0, 0.0]\n")
    world = animat.World(big)
    res = grid(big, 0.1)
    assert 0.146 < res < 0.148  # the finest grid of at most GRID_CELLS cells
    assert world.free_space(resolution=res).size <= GRID_CELLS
    with pytest.raises(animat.ParameterError, match=str(GRID_CELLS)):
        world.free_space(resolution=0.99 * res)


def test_explore_runs_in_an_arena_too_large_for_a_tenth_of_a_metre(tmp_path):
    # It stopped with "resolution: a 0.1 m grid ... would have more than 4194304 cells".
    path = tmp_path / "field.toml"
    path.write_text("[arena]\nsize = [300.0, 300.0]\n[robot]\nstart = [1.0, 1.0, 0.0]\n")
    s = animat.run("explore", arena=str(path), protocol={"steps": 200}, progress=False)
    assert 89_000 < s["explore.free_area_m2"] < 90_000 and 0 < s["explore.coverage"] < 1e-3


def test_the_thinnest_obstacle_the_protocols_assume_is_the_worlds():
    # experiments.common.MIN_FEATURE mirrors MIN_FEATURE in crates/world/src/limits.rs.
    from animat.experiments.common import MIN_FEATURE

    world = animat.World(animat.Arena.preset("open-field"), seed=0)
    world.add_obstacle((1.0, 1.0), (2.0, 1.0), thickness=MIN_FEATURE)
    with pytest.raises(animat.ParameterError):
        world.add_obstacle((1.0, 2.0), (2.0, 2.0), thickness=MIN_FEATURE * 0.9)
