"""animat.cells: populations against a Python loop, spikes, errors, determinism, runs."""

import math

import numpy as np
import pytest

import animat
from animat import plots
from animat.cells import (
    BoundaryVectorCells,
    GridCells,
    HeadDirectionCells,
    ObjectVectorCells,
    PlaceCells,
    brain_rate_map,
    map_centres,
)


@pytest.fixture
def world(box):
    return animat.World(box, seed=0)


def populations(world):
    return [
        PlaceCells(world, n=20, widths=0.3, seed=1),
        PlaceCells(world, n=10, wall_geometry="line_of_sight", name="sight", seed=2),
        GridCells(world, n=12, seed=3),
        BoundaryVectorCells(world, n=8, seed=4),
        HeadDirectionCells(world, n=6),
        ObjectVectorCells(world, n=6, seed=5),
    ]


def some_points(maps, k=4):
    inside = np.argwhere(np.isfinite(maps[0]))
    return inside[np.linspace(0, len(inside) - 1, k).astype(int)]


def test_rate_maps_equal_a_loop_over_rates(world):
    res, heading = 0.1, 0.7
    for c in populations(world):
        maps = c.rate_map(world, res, heading=heading)
        assert maps.shape == (len(c), math.ceil(3.0 / res), math.ceil(4.0 / res)), c
        assert np.isnan(maps[:, 5, 20]).all()  # inside the wall at x = 2
        xs, ys = map_centres(maps, res)
        checked = 0
        for iy, ix in some_points(maps):
            try:
                world.teleport(float(xs[ix]), float(ys[iy]), heading)
            except animat.ArenaError:
                continue
            # The world holds positions in f32: the teleported pose is the centre to ~1e-7 m.
            np.testing.assert_allclose(c.rates(world), maps[:, iy, ix], rtol=1e-5, atol=1e-5)
            checked += 1
        assert checked >= 2, c


def test_maps_do_not_depend_on_threads(world):
    c = BoundaryVectorCells(world, n=5)
    np.testing.assert_array_equal(
        c.rate_map(world, 0.1, threads=1), c.rate_map(world, 0.1, threads=2)
    )


def test_spikes_average_the_rate(world):
    c = PlaceCells(world, n=5, max_fr=20.0, min_fr=1.0)
    r = c.rates(world).astype(np.float64)
    dt, bins = 0.01, 20_000
    counts = c.spikes(np.tile(r, (bins, 1)), dt=dt)
    assert counts.shape == (bins, 5) and counts.dtype == np.uint32
    measured = counts.mean(axis=0) / dt
    se = np.sqrt(r / (bins * dt))
    assert (np.abs(measured - r) <= 4 * se + 1e-9).all(), (measured, r)


def test_same_seed_same_bits(world):
    a, b = PlaceCells(world, n=30, seed=7), PlaceCells(world, n=30, seed=7)
    np.testing.assert_array_equal(a.centres, b.centres)
    assert not np.array_equal(a.centres, PlaceCells(world, n=30, seed=8).centres)
    r = np.full((100, 30), 5.0, np.float32)
    s1 = a.spikes(r, dt=0.1)
    np.testing.assert_array_equal(s1, b.spikes(r, dt=0.1))
    a.reset_spikes()
    np.testing.assert_array_equal(s1, a.spikes(r, dt=0.1))
    g1, g2 = GridCells(world, seed=1), GridCells(world, seed=1)
    np.testing.assert_array_equal(g1.rate_map(world, 0.2), g2.rate_map(world, 0.2))


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda w: PlaceCells(w, widths=-1.0), "widths"),
        (lambda w: PlaceCells(w, n=0), "n"),
        (lambda w: PlaceCells(w, description="square"), "description"),
        (lambda w: PlaceCells(w, min_fr=3.0, max_fr=1.0), "min_fr"),
        (lambda w: PlaceCells(w, centres=[(1.0, float("nan"))]), "centres[0][1]"),
        (lambda w: PlaceCells(w, bogus=1), ""),
        (lambda w: GridCells(w, gridscale=[0.3, -0.5, 0.8]), "gridscale"),
        (lambda w: BoundaryVectorCells(w, dtheta=0.0), "dtheta"),
        (lambda w: HeadDirectionCells(w, seed=-1), "seed"),
        (lambda w: HeadDirectionCells(w, angular_spread_degrees=float("inf")), "angular_spread"),
        (lambda w: ObjectVectorCells(w, object_tuning_type=[5]), "object_tuning_type"),
    ],
)
def test_bad_parameters_name_the_field(world, make, field):
    with pytest.raises(animat.ParameterError) as e:
        make(world)
    assert e.value.field.startswith(field), (e.value.field, str(e.value))
    if not field:
        assert "bogus" in str(e.value)


def test_bad_arguments_name_the_field(world):
    c = PlaceCells(world)
    for kw, field in [({"resolution": 0.0}, "resolution"), ({"heading": float("nan")}, "heading")]:
        with pytest.raises(animat.ParameterError) as e:
            c.rate_map(world, **kw)
        assert e.value.field == field
    n = len(c.rates(world))
    with pytest.raises(animat.ParameterError) as e:
        c.spikes(np.ones(n), dt=0.0)
    assert e.value.field == "dt"
    bad = np.ones(n)
    bad[1] = -1.0
    with pytest.raises(animat.ParameterError) as e:
        c.spikes(bad, dt=0.1)
    assert e.value.field == "rates[1]"


def test_attached_cells_record_their_rates_every_row(world):
    pc = PlaceCells(world, n=15, seed=1)
    hd = HeadDirectionCells(world, n=4)
    trace = animat.simulate(world, animat.RandomWalk(seed=2), 300, cells=[pc, hd])
    rates = np.asarray(trace.channels["cells.place"])
    assert rates.shape == (300, 15)
    assert np.asarray(trace.channels["cells.head_direction"]).shape == (300, 4)
    for k in (0, 137, 299):
        world.teleport(*trace.pose[k])
        np.testing.assert_allclose(pc.rates(world), rates[k], rtol=1e-6)
    plain = animat.simulate(world, animat.RandomWalk(seed=2), 10)
    assert not any(n.startswith("cells.") for n in plain.channels)
    sparse = animat.simulate(world, animat.RandomWalk(seed=2), 100, record_every=10, cells=[pc])
    assert np.asarray(sparse.channels["cells.place"]).shape == (10, 15)


def test_attached_cells_are_checked(world):
    a, b = PlaceCells(world, n=3), PlaceCells(world, n=4)
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(world, animat.RandomWalk(), 10, cells=[a, b])
    assert e.value.field == "cells[1].name"
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(world, animat.RandomWalk(), 10, cells=[a, "nope"])
    assert e.value.field == "cells[1]"


def test_brain_rate_maps_equal_the_brain_at_each_point(world):
    brain = animat.TransitionBrain(front_end="ideal", seed=0)
    animat.simulate(world, brain, 3000, record_every=0)
    assert brain.place_count > 0
    pose = world.pose
    maps = brain_rate_map(world, brain, 0.25)
    assert maps.shape[0] == brain.place_count
    np.testing.assert_allclose(world.pose, pose)
    xs, ys = map_centres(maps, 0.25)
    for iy, ix in some_points(maps, 3):
        world.teleport(float(xs[ix]), float(ys[iy]), 0.0)
        np.testing.assert_allclose(brain.place_activities(world), maps[:, iy, ix], rtol=1e-6)
    with pytest.raises(animat.ParameterError) as e:
        brain_rate_map(world, animat.RandomWalk(), 0.25)
    assert e.value.field == "brain"


def test_figures(world, tmp_path):
    pc = PlaceCells(world, n=8, seed=1)
    maps = pc.rate_map(world, 0.1)
    p = plots.save_rate_maps(maps, tmp_path / "maps.png", resolution=0.1, columns=4)
    assert p.stat().st_size > 0
    trace = animat.simulate(world, animat.RandomWalk(seed=1), 50, cells=[pc])
    q = plots.save_population_vector(
        np.asarray(trace.channels["cells.place"]),
        tmp_path / "pv.png",
        dt=trace.dt,
        centres=pc.centres,
        positions=trace.pose[:, :2],
    )
    assert q.stat().st_size > 0
    with pytest.raises(ValueError):
        plots.save_rate_maps(maps[0], tmp_path / "bad.png", resolution=0.1)


def test_threads_and_rates_shapes_are_checked(world):
    c = PlaceCells(world, n=5)
    # A million threads never finished; -1 was an OverflowError.
    for threads in (10**6, -1):
        with pytest.raises(animat.ParameterError) as e:
            c.rate_map(world, 0.5, threads=threads)
        assert e.value.field == "threads"
    # Rates for 3 cells given to 5 were drawn from.
    for shape in [(3,), (0,), (10, 3)]:
        with pytest.raises(animat.ParameterError, match="one rate per cell") as e:
            c.spikes(np.zeros(shape), dt=0.05)
        assert e.value.field == "rates"
    assert c.spikes(np.zeros((10, 5)), dt=0.05).shape == (10, 5)


def test_params_rebuild_the_same_head_direction_cells_and_bad_ranges_are_named(world):
    # HeadDirectionCells' params left out its seed: the rebuilt one spiked otherwise.
    h = HeadDirectionCells(world, n=4, seed=5)
    again = HeadDirectionCells(world, **h.params)
    rates = np.tile(h.rates(world), (200, 1)).astype(np.float64)
    np.testing.assert_array_equal(h.spikes(rates, dt=0.05), again.spikes(rates, dt=0.05))
    for kw, field, words in [
        ({"gridscale": (0.8, 0.3), "gridscale_distribution": "uniform"}, "gridscale[0]", "above"),
        ({"gridscale": (0.5, -0.1), "gridscale_distribution": "normal"}, "gridscale[1]", "least"),
    ]:
        with pytest.raises(animat.ParameterError) as e:
            GridCells(world, **kw)
        assert e.value.field == field and words in str(e.value) and len(str(e.value)) < 200
    with pytest.raises(animat.ParameterError) as e:
        PlaceCells(world, seed=2**70)  # blamed "params" before
    assert e.value.field == "seed"


def test_a_width_range_reaching_zero_is_refused_for_every_seed(world):
    # It was accepted for seeds 0 and 3 and refused for 1, 2, 4 and 5.
    for seed in range(6):
        with pytest.raises(animat.ParameterError) as e:
            BoundaryVectorCells(world, sigma_angle=(-10.0, 30.0), seed=seed)
        assert e.value.field == "sigma_angle"
    assert BoundaryVectorCells(world, sigma_angle=(10.0, 30.0), seed=0)


def test_given_centres_lie_in_the_arena_and_may_be_an_array(world):
    # A centre at (100, 100) in a 7 x 7 m arena was accepted; an array was a TypeError.
    with pytest.raises(animat.ParameterError) as e:
        PlaceCells(world, centres=[(100.0, 1.0)])
    assert e.value.field == "centres[0][0]"
    for bad in ([(1.0,)], "ab"):
        with pytest.raises(animat.ParameterError, match="centres"):
            PlaceCells(world, centres=bad)
    a = PlaceCells(world, centres=np.array([[1.0, 1.0], [2.0, 2.0]]))
    b = PlaceCells(world, centres=[(1.0, 1.0), (2.0, 2.0)])
    np.testing.assert_array_equal(a.rates(world), b.rates(world))


def test_a_population_given_twice_to_simulate_is_named(world):
    # It read "this cells is busy (a simulation is running with it)" before.
    p = PlaceCells(world, n=3)
    with pytest.raises(animat.ParameterError, match="is cells\\[0\\] again") as e:
        animat.simulate(world, animat.RandomWalk(), 3, cells=[p, p])
    assert e.value.field == "cells[1]"


def test_cells_are_read_only_in_a_world_of_their_arena(world):
    cells = populations(world)
    same = animat.World(world.arena, seed=9)  # another world, the same arena
    other = animat.World(animat.Arena.preset("two-rooms"), seed=0)
    for c in cells:
        assert c.rates(same).shape == (len(c),)
        for read in (lambda c=c: c.rates(other), lambda c=c: c.rate_map(other, 0.2)):
            with pytest.raises(animat.ParameterError) as e:
                read()
            assert e.value.field == "world" and "built for arena" in str(e.value)
    with pytest.raises(animat.ParameterError) as e:
        animat.simulate(other, animat.RandomWalk(seed=0), 3, cells=[cells[0]])
    assert e.value.field == "cells[0]"
    # An obstacle added since keeps the arena: its cells still read (and see the wall).
    world.add_obstacle((0.5, 0.5), (1.0, 0.5))
    assert cells[3].rates(world).shape == (8,)


def test_bad_figure_arguments_name_the_argument(world, tmp_path):
    # A 2-D maps was a ValueError, units=[100] an IndexError, resolution=0 a ValueError,
    # at=100 silently drew row 100 % steps, an unknown suffix matplotlib's ValueError after
    # drawing; and an .svg was written as a PNG.
    pc = PlaceCells(world, n=4, seed=1)
    maps = pc.rate_map(world, 0.25)
    rates = np.random.default_rng(0).random((20, 4))
    good = tmp_path / "m.png"
    for kw, field in (
        ({"maps": maps[0]}, "maps"),
        ({"units": [100]}, "units"),
        ({"units": [-1]}, "units"),
        ({"units": []}, "units"),
        ({"resolution": 0}, "resolution"),
        ({"columns": 0}, "columns"),
        ({"path": tmp_path / "m.xyz"}, "path"),
    ):
        args = {"maps": maps, "path": good, "resolution": 0.25, **kw}
        with pytest.raises(animat.ParameterError) as e:
            plots.save_rate_maps(args.pop("maps"), args.pop("path"), **args)
        assert e.value.field == field, str(e.value)
    for kw, field in (
        ({"at": 100}, "at"),
        ({"at": 1.5}, "at"),
        ({"dt": 0}, "dt"),
        ({"centres": pc.centres[:2]}, "centres"),
        ({"positions": np.zeros((3, 2))}, "positions"),
        ({"rates": rates[0]}, "rates"),
    ):
        args = {"rates": rates, "dt": 0.05, "centres": pc.centres, **kw}
        with pytest.raises(animat.ParameterError) as e:
            plots.save_population_vector(args.pop("rates"), tmp_path / "v.png", **args)
        assert e.value.field == field, str(e.value)
    assert list(tmp_path.iterdir()) == []
    svg = plots.save_rate_maps(maps, tmp_path / "m.svg", resolution=0.25, units=np.array([0, 1]))
    assert svg.read_bytes().lstrip().startswith(b"<?xml")
    v = plots.save_population_vector(rates, tmp_path / "v.pdf", dt=0.05, centres=pc.centres, at=-1)
    assert v.read_bytes().startswith(b"%PDF")


def test_given_centres_rebuild_from_params_and_n_must_agree(world):
    # `n` was dropped in silence, and `PlaceCells(world, **c.params)` refused "given".
    c = PlaceCells(world, centres=[(0.5, 0.5), (1.0, 1.0)], widths=0.3)
    again = PlaceCells(world, **c.params)
    assert np.array_equal(again.centres, c.centres) and len(again) == 2
    assert np.array_equal(again.rates(world), c.rates(world))
    assert len(PlaceCells(world, centres=[(0.5, 0.5)], n=1)) == 1
    with pytest.raises(animat.ParameterError) as e:
        PlaceCells(world, centres=[(0.5, 0.5), (1.0, 1.0)], n=5)
    assert e.value.field == "n" and "2 centres" in str(e.value)
