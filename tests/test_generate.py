"""Generated arena families: valid over many seeds, deterministic, sized as asked."""

import math

import numpy as np
import pytest

import animat
from animat.arenas import FAMILIES, generate
from animat.cli import main
from animat.experiments.common import resolve_arena

SEEDS = range(200)
RES = 0.1  # grid of the connectivity checks (m)


def start_cell(world: animat.World, res: float = RES) -> tuple[int, int]:
    x, y, _ = world.pose
    return int(y / res), int(x / res)


def unreached(free: np.ndarray, starts: list[tuple[int, int]]) -> np.ndarray:
    """Free cells a 4-connected flood fill from each start misses; `free` is (seeds, ny, nx)."""
    reached = np.zeros_like(free)
    for k, (iy, ix) in enumerate(starts):
        reached[k, iy, ix] = True
    frontier = reached.copy()
    while frontier.any():
        grow = np.zeros_like(free)
        grow[:, 1:] |= frontier[:, :-1]
        grow[:, :-1] |= frontier[:, 1:]
        grow[:, :, 1:] |= frontier[:, :, :-1]
        grow[:, :, :-1] |= frontier[:, :, 1:]
        frontier = grow & free & ~reached
        reached |= frontier
    return free & ~reached


def walls_on_line(arena: animat.Arena, x: float, *, vertical: bool = True) -> list[tuple]:
    """The intervals of the walls along the line x = `x` (y = `x` when not `vertical`)."""
    k = 0 if vertical else 1
    return sorted(
        (min(w["from"][1 - k], w["to"][1 - k]), max(w["from"][1 - k], w["to"][1 - k]))
        for w in arena.to_dict()["walls"]
        if w["from"][k] == w["to"][k] == pytest.approx(x)
    )


def gaps(intervals: list[tuple[float, float]], lo: float, hi: float) -> list[tuple[float, float]]:
    """The parts of [lo, hi] no interval covers."""
    out, at = [], lo
    for a, b in intervals:
        if min(a, hi) > at + 1e-6:
            out.append((at, min(a, hi)))
        at = max(at, b)
    if hi > at + 1e-6:
        out.append((at, hi))
    return out


@pytest.mark.parametrize("kind", sorted(FAMILIES))
def test_every_family_is_valid_over_200_seeds(kind):
    arenas = [generate(kind, seed) for seed in SEEDS]
    worlds = [animat.World(a) for a in arenas]
    for a, w in zip(arenas, worlds, strict=True):
        assert animat.Arena.from_dict(a.to_dict()) == a  # cards on wall faces, all in range
        assert w.is_free(*w.pose[:2])
        assert len(a.to_dict()["landmarks"]) >= 4
    free = np.stack([w.free_space(resolution=RES) for w in worlds])
    missed = unreached(free, [start_cell(w) for w in worlds])
    if kind != "clutter":
        assert not missed.any()
        return
    # Clutter's only unreachable free space is a pocket behind a pillar in a corner.
    w, h = arenas[0].size
    _, iy, ix = np.nonzero(missed)
    x, y = (ix + 0.5) * RES, (iy + 0.5) * RES
    assert np.all((np.minimum(x, w - x) < 0.45) & (np.minimum(y, h - y) < 0.45))
    assert missed.sum() * RES**2 < 0.05 * len(arenas)


@pytest.mark.parametrize("kind", sorted(FAMILIES))
def test_same_seed_same_arena_other_seed_another(kind):
    a = generate(kind, 7, zones=("food", "water"))
    assert a.to_toml() == generate(kind, 7, zones=("food", "water")).to_toml()
    assert a.to_toml() != generate(kind, 8, zones=("food", "water")).to_toml()
    assert animat.Arena.parse(a.to_toml()) == a


@pytest.mark.parametrize("seed", range(5))
def test_three_rooms_in_a_row_with_alternating_doors(seed):
    a = generate("rooms", seed, rows=1, cols=3, loops=0, door_at="alternate", pillars=0)
    assert a.size == (10.5, 3.5)
    # Each wall between two rooms has one 0.9 m door: the first at its north end, the
    # second at its south end, so the way from the first room to the third zigzags.
    north = gaps(walls_on_line(a, 3.5), 0.0, 3.5)
    south = gaps(walls_on_line(a, 7.0), 0.0, 3.5)
    assert north == [pytest.approx((2.6, 3.5))]
    assert south == [pytest.approx((0.0, 0.9))]
    w = animat.World(a)
    straight = math.dist((1.0, 1.0), (9.5, 3.0))
    assert w.geodesic_distance((1.0, 1.0), (9.5, 3.0)) > straight + 2.0


@pytest.mark.parametrize("door_at", ["random", "middle"])
def test_three_rooms_in_a_row_have_one_door_each(door_at):
    for seed in range(10):
        a = generate("rooms", seed, rows=1, cols=3, door_at=door_at, door=1.2)
        for x in (3.5, 7.0):
            (door,) = gaps(walls_on_line(a, x), 0.0, 3.5)
            assert door[1] - door[0] == pytest.approx(1.2)
            if door_at == "middle":
                assert (door[0] + door[1]) / 2 == pytest.approx(1.75)


def open_sides(world: animat.World, rows: int, cols: int, cell: float) -> list[tuple]:
    """Pairs of neighbouring maze cells whose shared side the robot can stand in the middle of."""
    out = []
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols and world.is_free((c + 1) * cell, (r + 0.5) * cell):
                out.append(((r, c), (r, c + 1)))
            if r + 1 < rows and world.is_free((c + 0.5) * cell, (r + 1) * cell):
                out.append(((r, c), (r + 1, c)))
    return out


def doors(arena: animat.Arena, rows: int, cols: int, w: float, h: float) -> list[tuple]:
    """(room, room, door width) of every gap in a wall between two rooms."""
    out = []
    for vertical, lines, cells, step, along in (
        (True, cols, rows, w, h),
        (False, rows, cols, h, w),
    ):
        for k in range(1, lines):
            walls = walls_on_line(arena, k * step, vertical=vertical)
            for i in range(cells):
                for a, b in gaps(walls, i * along, (i + 1) * along):
                    rooms = ((i, k - 1), (i, k)) if vertical else ((k - 1, i), (k, i))
                    out.append((*rooms, b - a))
    return out


def components(n: int, edges: list[tuple[int, int]]) -> int:
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for a, b in edges:
        parent[root(a)] = root(b)
    return len({root(i) for i in range(n)})


def test_rooms_sizes_and_counts_as_asked():
    for seed in range(10):
        a = generate("rooms", seed, rows=2, cols=3, room_width=3.0, room_height=2.5, loops=2,
                     pillars=4, cards=2)  # fmt: skip
        d = a.to_dict()
        assert a.size == (9.0, 5.0)
        pillars = [lm for lm in d["landmarks"] if lm["kind"] == "pillar"]
        cards = [lm for lm in d["landmarks"] if lm["kind"] == "card"]
        assert len(pillars) == 4
        assert len({(int(p["at"][1] // 2.5), int(p["at"][0] // 3.0)) for p in pillars}) == 4
        assert len(cards) >= 6 * 4  # at least one card on every face (a door may split one)
        found = doors(a, 2, 3, 3.0, 2.5)
        assert len(found) == 6 - 1 + 2 and all(d == pytest.approx(0.9) for *_, d in found)
        assert components(6, [(r * 3 + c, s * 3 + t) for (r, c), (s, t), _ in found]) == 1


def test_a_single_room_has_no_inner_wall_four_cards_and_one_pillar():
    for seed in range(5):
        d = generate("rooms", seed, rows=1, cols=1).to_dict()
        kinds = [lm["kind"] for lm in d["landmarks"]]
        assert d["walls"] == [] and kinds.count("card") == 4 and kinds.count("pillar") == 1


def test_maze_is_perfect_then_looped_and_sized_as_asked():
    for seed in range(10):
        for loops in (0, 4):
            a = generate("maze", seed, rows=5, cols=7, cell=1.2, loops=loops, pillars=4,
                         region=3, cards=2, algorithm=("dfs", "prim")[seed % 2])  # fmt: skip
            assert a.size == pytest.approx((8.4, 6.0))
            passages = open_sides(animat.World(a), 5, 7, 1.2)
            assert len(passages) == 5 * 7 - 1 + loops  # a spanning tree, plus the loops
            edges = [(r * 7 + c, s * 7 + t) for (r, c), (s, t) in passages]
            assert components(35, edges) == 1
            marks = a.to_dict()["landmarks"]
            assert sum(lm["kind"] == "pillar" for lm in marks) == 4
            cards = [lm["at"] for lm in marks if lm["kind"] == "card"]
            regions = [(int(y // 3.6), int(x // 3.6)) for x, y in np.clip(cards, 0, [8.39, 5.99])]
            assert sorted(set(regions)) == [(r, c) for r in range(2) for c in range(3)]
            assert all(regions.count(g) == 2 for g in set(regions))


def test_maze_corridors_are_a_cell_less_a_wall_wide():
    for seed in range(3):
        a = generate("maze", seed, cell=1.0, wall_thickness=0.1, pillars=0)
        free = animat.World(a).free_space(resolution=0.02)
        # Across a corridor the robot's centre sweeps 0.9 − 2 × 0.15 = 0.6 m: no free run
        # along a row or a column of cell middles is narrower, and some are that narrow.
        runs = []
        for i in range(6):
            middle = int((i + 0.5) / 0.02)
            for line in (free[middle], free[:, middle]):
                edges = np.flatnonzero(np.diff(np.r_[0, line.astype(int), 0]))
                runs += list((edges[1::2] - edges[::2]) * 0.02)
        assert min(runs) >= 0.58 and min(runs) <= 0.62


def nearest_face_gap(arena: animat.Arena, x: float, y: float, r: float) -> float:
    """Free distance from a pillar to the nearest outer wall face or box face (m)."""
    w, h = arena.size
    best = min(x - r, w - x - r, y - r, h - y - r)
    for wall in arena.to_dict()["walls"]:
        (ax, ay), (zx, zy) = wall["from"], wall["to"]
        dx, dy = zx - ax, zy - ay
        u = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        d = math.hypot(x - ax - u * dx, y - ay - u * dy) - wall["thickness"] / 2 - r
        best = min(best, d)
    return best


def test_clutter_sizes_counts_and_narrow_gaps():
    for seed in range(20):
        a = generate("clutter", seed, width=7.0, height=4.0, pillars=5, boxes=3, narrow=4,
                     cards=9)  # fmt: skip
        d = a.to_dict()
        assert a.size == (7.0, 4.0)
        assert len(d["walls"]) == 3
        pillars = [lm for lm in d["landmarks"] if lm["kind"] == "pillar"]
        assert len(pillars) == 9
        on_outer = [
            lm
            for lm in d["landmarks"]
            if lm["kind"] == "card"
            and min(lm["at"][0], 7.0 - lm["at"][0], lm["at"][1], 4.0 - lm["at"][1]) < 1e-6
        ]
        assert len(on_outer) == 9
        narrow = [nearest_face_gap(a, *p["at"], p["radius"]) for p in pillars]
        tight = [g for g in narrow if g < 2 * 0.15]
        assert len(tight) == 4 and min(tight) > 0.5 * 0.3


def visible(world: animat.World, x: float, y: float) -> set[int]:
    world.teleport(x, y, 0.0)
    return set(world.sense(camera=False, range=False).landmark_ids.tolist())


def test_every_room_and_maze_region_sees_several_cues():
    for seed in range(10):
        a = generate("rooms", seed, rows=2, cols=3)
        w = animat.World(a)
        for r in range(2):
            for c in range(3):
                spots = [
                    ((c + fx) * 3.5, (r + fy) * 3.5) for fx in (0.3, 0.5, 0.7) for fy in (0.4, 0.6)
                ]
                x, y = next(s for s in spots if w.is_free(*s))
                assert len(visible(w, x, y)) >= 3
        a = generate("maze", seed)
        w = animat.World(a)
        for r0 in range(0, 6, 2):
            for c0 in range(0, 6, 2):
                seen = set().union(
                    *(visible(w, c + 0.5, r + 0.5) for r in (r0, r0 + 1) for c in (c0, c0 + 1))
                )
                assert len(seen) >= 3
        a = generate("clutter", seed)
        w = animat.World(a)
        assert len(visible(w, *w.pose[:2])) >= 5


@pytest.mark.parametrize("kind", sorted(FAMILIES))
def test_zones_far_apart_in_the_reachable_free_space(kind):
    for seed in range(5):
        a = generate(kind, seed, zones={"food": 1, "water": 1, "nest": 1}, zone_radius=0.25)
        zones = a.to_dict()["zones"]
        assert [z["kind"] for z in zones] == ["food", "water", "nest"]
        w = animat.World(a)
        fields = [w.distance_field(p) for p in [w.pose[:2], *(tuple(z["at"]) for z in zones)]]

        def geodesic(i: int, z: dict, fields=fields) -> float:  # from start (0) or zone i - 1
            x, y = z["at"]
            return fields[i][int(y / 0.1), int(x / 0.1)]

        # The first is about as far from the start as the free space reaches; all of them
        # are well away from the start and from each other (even through a wall).
        far = fields[0][np.isfinite(fields[0])].max()
        assert geodesic(0, zones[0]) > 0.7 * far
        for i, z in enumerate(zones):
            assert z["radius"] == 0.25 and w.is_free(*z["at"])
            assert geodesic(0, z) > 1.5
            for j in range(i + 1, len(zones)):
                assert math.dist(z["at"], zones[j]["at"]) >= 0.5
                assert geodesic(i + 1, zones[j]) > 1.5


def test_the_goal_lands_in_the_farthest_room():
    for seed in range(10):
        a = generate("rooms", seed, rows=2, cols=3, zones=("goal",))
        w = animat.World(a)
        field = w.distance_field(w.pose[:2])
        ny, nx = field.shape
        rooms = np.add.outer(
            (np.arange(ny) + 0.5) * 0.1 // 3.5 * 3, (np.arange(nx) + 0.5) * 0.1 // 3.5
        )
        reach = np.where(np.isfinite(field), field, -1)
        farthest = max(range(6), key=lambda k: reach[rooms == k].max())
        gx, gy = a.to_dict()["zones"][0]["at"]
        assert int(gy // 3.5) * 3 + int(gx // 3.5) == farthest


@pytest.mark.parametrize("kind", sorted(FAMILIES))
def test_a_random_walk_runs_in_every_family(kind):
    for seed in range(3):
        a = generate(kind, seed)
        w = animat.World(a, seed=seed)
        trace = animat.simulate(w, animat.RandomWalk(seed=seed), 3000)
        assert len(trace) == 3000 and np.isfinite(trace.pose).all()
        assert w.coverage(trace.pose) > 0.02
        width, height = a.size
        x, y = trace.pose[:, 0], trace.pose[:, 1]
        assert x.min() > 0.1 and y.min() > 0.1 and x.max() < width - 0.1 and y.max() < height - 0.1


def test_resolve_arena_reads_the_generated_form():
    assert resolve_arena("generated:maze:4") == generate("maze", 4)
    a = resolve_arena("generated:rooms:3:rows=1,cols=3,door_at=alternate,zones=food+water")
    assert a == generate("rooms", 3, rows=1, cols=3, door_at="alternate", zones=("food", "water"))
    assert a.zone_kinds == ["food", "water"]
    assert resolve_arena("generated:clutter:2:width=4.5") == generate("clutter", 2, width=4.5)


@pytest.mark.parametrize(
    "spec, field",
    [
        ("generated:maze", "arena"),
        ("generated:maze:x", "arena"),
        ("generated:maze:-1", "arena"),
        ("generated:maze:²", "arena"),
        ("generated:maze:1:rows", "arena"),
        ("generated:maze:1:rows=", "arena"),
        ("generated:maze:1:rows=2,rows=3", "arena"),
        ("generated:maze:1:rows=2:cols=3", "arena"),
        ("generated:blob:1", "kind"),
        ("generated:maze:1:rows=1.5", "rows"),
        ("generated:maze:1:rows=99", "rows"),
        ("generated:maze:1:width=5", "width"),
        ("generated:rooms:1:door_at=left", "door_at"),
        ("generated:rooms:1:zones=cake", "zones"),
    ],
)
def test_a_malformed_spec_is_a_parameter_error(spec, field):
    with pytest.raises(animat.ParameterError, match=field) as e:
        resolve_arena(spec)
    assert e.value.field == field


@pytest.mark.parametrize(
    "kind, keywords, field",
    [
        ("rooms", {"door": 0.3}, "door"),  # under 2.5 robot radii
        ("rooms", {"door": 0.5, "robot_radius": 0.25}, "door"),
        ("rooms", {"door": 3.4}, "door"),
        ("rooms", {"rows": 1, "cols": 3, "loops": 1}, "loops"),
        ("rooms", {"rows": 0}, "rows"),
        ("rooms", {"rows": True}, "rows"),
        ("rooms", {"rows": float("inf")}, "rows"),
        ("rooms", {"cols": "3"}, "cols"),
        ("rooms", {"room_width": float("nan")}, "room_width"),
        ("rooms", {"pillars": 5}, "pillars"),
        # No floor for a pillar 0.7 m clear of walls this thick (numpy's error before).
        ("rooms", {"wall_thickness": 0.5, "room_width": 2, "room_height": 2}, "pillars"),
        ("maze", {"cell": 0.45}, "cell"),
        ("maze", {"loops": 26}, "loops"),  # a 6 × 6 perfect maze has 25 walls inside
        ("maze", {"algorithm": "kruskal"}, "algorithm"),
        ("clutter", {"boxes": 30, "width": 2.0, "height": 2.0}, "boxes"),
        ("clutter", {"colour": "red"}, "colour"),
        ("clutter", {"zones": {"food": -1}}, "zones.food"),
        ("clutter", {"zones": 3}, "zones"),
    ],
)
def test_bad_keywords_are_parameter_errors_naming_them(kind, keywords, field):
    with pytest.raises(animat.ParameterError) as e:
        generate(kind, 0, **keywords)
    assert e.value.field == field and str(e.value).startswith(f"{field}:")


def test_a_room_whose_pillar_leaves_no_start_is_an_error_not_a_hang():
    # One 2 x 2 m room, its pillar 0.7 m clear of the walls, a robot of radius 0.3: seed 0
    # finds a corner for the start, seeds 1-4 none (generate looped for ever there).
    small = {"rows": 1, "cols": 1, "room_width": 2, "room_height": 2, "robot_radius": 0.3}
    assert generate("rooms", 0, **small).to_dict()["robot"]["radius"] == 0.3
    for seed in (1, 4):
        with pytest.raises(animat.ParameterError) as e:
            generate("rooms", seed, **small)
        assert e.value.field == "robot_radius" and "pillars=0" in str(e.value)
    assert generate("rooms", 1, **small, pillars=0)


def test_whole_floats_count_as_integers_and_ints_as_lengths():
    assert generate("rooms", 1, rows=2.0, room_width=3) == generate(
        "rooms", 1, rows=2, room_width=3.0
    )
    assert generate("maze", np.int64(2), rows=np.int32(4)) == generate("maze", 2, rows=4)


def test_bad_kind_and_seed():
    with pytest.raises(animat.ParameterError, match="unknown arena family"):
        generate("cave", 0)
    for seed in (-1, 1.5, True, "3", 2**64, 10**30):
        with pytest.raises(animat.ParameterError) as e:
            generate("maze", seed)
        assert e.value.field == "seed"


def test_show_draws_a_generated_arena(tmp_path):
    out = tmp_path / "rooms.png"
    assert main(["show", "generated:rooms:3", "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000


def test_presets_are_only_the_toml_files():
    assert "generate" not in animat.presets()
    assert {"open-field", "two-rooms", "t-maze"} <= set(animat.presets())


def test_a_bad_generated_arena_in_a_run_names_its_keyword():
    # The run named only `arena`, dropping which keyword of the spec was wrong.
    with pytest.raises(animat.ParameterError, match=r"^arena: cell: corridors") as e:
        animat.run("explore", arena="generated:maze:5:cell=0.6,robot_radius=0.25")
    assert e.value.field == "arena"
