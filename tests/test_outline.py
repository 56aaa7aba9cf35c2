"""Polygon outlines from Python: an L-shaped room parses and round-trips, the robot is
stopped by its wall and sees it, its cut-off quadrant is never free space (nor is a room
sealed by walls), and bad outlines are refused naming the vertex."""

import math

import numpy as np
import pytest

import animat
from animat.arenas.outline import outer_ring
from animat.plots import draw_arena

L_ROOM = """
[arena]
name = "l-room"
size = [6.0, 6.0]
outline = [[0.0, 0.0], [6.0, 0.0], [6.0, 3.0], [3.0, 3.0], [3.0, 6.0], [0.0, 6.0]]

[[landmarks]]
kind = "card"
at = [4.5, 3.0]
width = 0.5
color = "#d02020"

[[zones]]
kind = "goal"
at = [5.0, 1.0]
radius = 0.3

[robot]
start = [1.0, 1.0, 0.0]
"""


@pytest.fixture
def l_room():
    return animat.Arena.parse(L_ROOM)


def test_an_outline_round_trips(l_room):
    again = animat.Arena.parse(l_room.to_toml())
    assert again.to_dict()["arena"]["outline"] == l_room.to_dict()["arena"]["outline"]
    assert len(l_room.to_dict()["arena"]["outline"]) == 6


def test_the_cut_quadrant_is_not_free_space(l_room):
    world = animat.World(l_room, seed=0)
    assert world.is_free(1.0, 5.0) and world.is_free(5.0, 1.0)
    assert not world.is_free(4.5, 4.5)
    free = world.free_space(resolution=0.1)
    ys, xs = np.nonzero(free)
    centres = np.stack([(xs + 0.5) * 0.1, (ys + 0.5) * 0.1], axis=1)
    assert not np.any((centres[:, 0] > 3.0) & (centres[:, 1] > 3.0))
    # The L's two 5.7 × 2.7 m arms overlapping in a 2.7 m square: 23.5 m² (the frame
    # less the robot's margin would be 32.5 m²).
    area = free.sum() * 0.01
    assert area == pytest.approx(5.7 * 2.7 * 2 - 2.7 * 2.7, abs=0.4)
    # Around the corner: the geodesic is longer than the straight line.
    d = world.geodesic_distance((5.0, 1.0), (1.0, 5.0))
    assert d > math.hypot(4.0, 4.0) + 0.1
    with pytest.raises(animat.ParameterError, match="not free space"):
        world.teleport(4.5, 4.5, 0.0)


def test_the_robot_is_stopped_by_the_outline_and_sees_its_card(l_room):
    world = animat.World(l_room, seed=0)
    world.teleport(4.5, 1.5, math.pi / 2)  # facing the edge y = 3 that carries the card
    for _ in range(200):
        world.step(0.3, 0.0)
    x, y, _ = world.pose
    assert y == pytest.approx(3.0 - 0.15, abs=0.01)
    image = world.render()
    centre = image[:, image.shape[1] // 2]
    # The card is red, the outer wall is not.
    assert np.any((centre[:, 0] > 150) & (centre[:, 1] < 80))


def test_a_room_sealed_by_walls_is_never_free():
    text = """
[arena]
size = [6.0, 3.0]

[[walls]]
from = [3.0, 0.0]
to = [3.0, 3.0]

[robot]
start = [1.0, 1.0, 0.0]
"""
    world = animat.World(animat.Arena.parse(text), seed=0)
    assert world.is_free(1.5, 1.5) and not world.is_free(4.5, 1.5)
    assert world.geodesic_distance((1.0, 1.0), (4.5, 1.5)) == math.inf
    assert world.free_space(resolution=0.1)[:, 31:].sum() == 0


@pytest.mark.parametrize(
    ("outline", "message"),
    [
        ("[[0.0, 0.0], [6.0, 0.0]]", "at least 3 vertices"),
        ("[[0.0, 0.0], [9.0, 0.0], [0.0, 6.0]]", r"arena\.outline\[1\]\[0\]"),
        ("[[0.0, 0.0], [6.0, 6.0], [6.0, 0.0], [0.0, 6.0]]", "not a simple polygon"),
        ("[[0.0, 0.0], [6.0, 0.0], [6.0, 0.0], [0.0, 6.0]]", r"arena\.outline\[2\]"),
    ],
)
def test_bad_outlines_are_refused_naming_the_vertex(outline, message):
    text = L_ROOM.replace(
        "[[0.0, 0.0], [6.0, 0.0], [6.0, 3.0], [3.0, 3.0], [3.0, 6.0], [0.0, 6.0]]", outline
    )
    with pytest.raises(animat.ArenaError, match=message):
        animat.Arena.parse(text)


def test_a_start_or_a_zone_outside_the_outline_is_refused():
    with pytest.raises(animat.ArenaError, match=r"robot\.start.*outside arena\.outline"):
        animat.Arena.parse(L_ROOM.replace("start = [1.0, 1.0, 0.0]", "start = [5, 5, 0]"))
    with pytest.raises(animat.ArenaError, match=r"zones\[0\]\.at"):
        animat.Arena.parse(L_ROOM.replace("at = [5.0, 1.0]", "at = [5.0, 5.0]"))


def test_the_outer_ring_is_counter_clockwise_and_offset_outwards(l_room):
    room = l_room.to_dict()["arena"]
    faces = outer_ring(room)
    ring = outer_ring(room, 0.1)
    assert faces.shape == (6, 2)
    # The reflex corner (3, 3) moves into the cut quadrant, the convex (0, 0) outwards.
    assert ring[3] == pytest.approx([3.1, 3.1])
    assert ring[0] == pytest.approx([-0.1, -0.1])
    # A rectangle without an outline gives its four corners.
    assert outer_ring({"size": [2.0, 1.0]}).tolist() == [[0, 0], [2, 0], [2, 1], [0, 1]]


def test_an_outlined_arena_is_drawn_and_recorded(l_room, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    draw_arena(ax, l_room)
    fig.savefig(tmp_path / "l.png")
    plt.close(fig)
    assert (tmp_path / "l.png").stat().st_size > 1000
    world = animat.World(l_room, seed=0)
    trace = animat.simulate(world, animat.RandomWalk(seed=0), 100)
    animat.record(trace, l_room, path=tmp_path / "l.rrd")
    assert (tmp_path / "l.rrd").stat().st_size > 1000
