"""The `rooms` family: a grid of rooms joined by doors (a spanning tree, plus loops)."""

from __future__ import annotations

import numpy as np

from animat.arenas._parts import WALL_COLOR, Builder, Param, Plan, Styles, cards_along, error

PARAMS = {
    "rows": Param(2, 1, 8),
    "cols": Param(2, 1, 8),
    "room_width": Param(3.5, 2.0, 15.0),
    "room_height": Param(3.5, 2.0, 15.0),
    "wall_thickness": Param(0.1, 0.02, 0.5),
    "door": Param(0.9, 0.1, 14.0),
    "door_at": Param("random", choices=("random", "alternate", "middle")),
    "loops": Param(0, 0, 112),
    "cards": Param(1, 1, 4),
    "pillars": Param(None, 0, 64, integer=True),  # None: two, or one in a single room
}
#: A pillar keeps this much floor (m) between itself and every wall face of its room.
PILLAR_CLEARANCE = 0.7
#: A random door keeps this much wall (m) between itself and the room's corners.
DOOR_MARGIN = 0.2
CARD_WIDTH = 0.6
#: Random draws of a start point in one room before the next room is tried.
START_TRIES = 10_000


def _start(
    rng: np.random.Generator,
    p: dict,
    robot_radius: float,
    pillars: list[tuple[float, float, float]],
) -> tuple[float, float]:
    """The start: anywhere in a random room, clear of its walls and its pillar by 0.25 m; the
    other rooms in turn if that one has no such floor."""
    rows, cols, t = p["rows"], p["cols"], p["wall_thickness"]
    w, h = p["room_width"], p["room_height"]
    first = int(rng.integers(rows * cols))
    m = t / 2 + robot_radius + 0.25
    rooms = [first] + [k for k in range(rows * cols) if k != first] if 2 * m < min(w, h) else []
    for room in rooms:
        r, c = divmod(room, cols)
        for _ in range(START_TRIES):
            x = float(rng.uniform(c * w + m, (c + 1) * w - m))
            y = float(rng.uniform(r * h + m, (r + 1) * h - m))
            if all(np.hypot(x - px, y - py) > pr + robot_radius + 0.25 for px, py, pr in pillars):
                return x, y
    raise error(
        "robot_radius",
        f"a robot of radius {robot_radius:g} m finds no start 0.25 m clear of the walls and "
        f"pillars in rooms of {w:g} × {h:g} m; give a smaller robot, larger rooms or pillars=0",
    )


def _tree_and_loops(rows: int, cols: int, loops: int, rng: np.random.Generator) -> list[tuple]:
    """The walls that get a door: a random spanning tree of the rooms (Kruskal), then loops."""
    edges = [("v", r, c) for r in range(rows) for c in range(cols - 1)]
    edges += [("h", r, c) for r in range(rows - 1) for c in range(cols)]
    parent = list(range(rows * cols))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    tree, rest = [], []
    for k in rng.permutation(len(edges)):
        e = edges[int(k)]
        a = e[1] * cols + e[2]
        b = a + 1 if e[0] == "v" else a + cols
        if root(a) != root(b):
            parent[root(a)] = root(b)
            tree.append(e)
        else:
            rest.append(e)
    if loops > len(rest):
        raise error("loops", f"a {rows} × {cols} grid has room for at most {len(rest)} extra doors")
    return tree + rest[:loops]


def layout(rng: np.random.Generator, p: dict, name: str, robot_radius: float) -> Plan:
    """Rooms of `room_width` × `room_height` m in `rows` × `cols`, walls `wall_thickness` m thick.

    Every room is reachable: a random spanning tree of the room grid gets a door of `door` m
    (default 0.9, at least 2.5 robot radii), and `loops` more walls get one too. `door_at`
    places each door: `random` along its wall, `middle`, or `alternate`: at the high end of
    even walls along a row or column of rooms and the low end of odd ones (three rooms in a
    row with `rows=1, cols=3, door_at="alternate"` make the robot zigzag). Each wall face of
    a room carries `cards` cue cards; `pillars` rooms get a pillar landmark.
    """
    rows, cols, t, door = p["rows"], p["cols"], p["wall_thickness"], p["door"]
    w, h = p["room_width"], p["room_height"]
    if door < 2.5 * robot_radius:
        raise error("door", f"must be at least 2.5 robot radii ({2.5 * robot_radius:g} m)")
    widest = min(w, h) - t - 2 * DOOR_MARGIN
    if door > widest:
        raise error("door", f"must be at most {widest:g} m in these rooms, got {door:g}")
    n_pillars = min(2, rows * cols) if p["pillars"] is None else p["pillars"]
    if n_pillars > rows * cols:
        raise error("pillars", f"at most one per room ({rows * cols})")
    size = (cols * w, rows * h)
    b = Builder(name, size=size)
    styles = Styles(rng)

    # Door interval along each door wall: the wall runs from v0 to v1 (room corners), less
    # half a wall where another wall meets it.
    doors: dict[tuple, tuple[float, float]] = {}
    for e in _tree_and_loops(rows, cols, p["loops"], rng):
        axis, r, c = e
        k, n, side = (r, rows, h) if axis == "v" else (c, cols, w)
        lo = k * side + (t / 2 if k > 0 else 0.0)
        hi = (k + 1) * side - (t / 2 if k < n - 1 else 0.0)
        if p["door_at"] == "middle":
            d0 = (lo + hi - door) / 2
        elif p["door_at"] == "alternate":
            d0 = hi - door if (c if axis == "v" else r) % 2 == 0 else lo
        else:
            d0 = float(rng.uniform(lo + DOOR_MARGIN, hi - DOOR_MARGIN - door))
        doors[e] = (d0, d0 + door)

    # Interior walls: one per shared room side, split by its door; an end meeting another
    # wall reaches half a thickness past the corner so junctions are solid.
    walls = [("v", r, c) for r in range(rows) for c in range(cols - 1)]
    walls += [("h", r, c) for r in range(rows - 1) for c in range(cols)]
    for e in walls:
        axis, r, c = e
        k, n, side = (r, rows, h) if axis == "v" else (c, cols, w)
        lo = k * side - (t / 2 if k > 0 else 0.0)
        hi = (k + 1) * side + (t / 2 if k < n - 1 else 0.0)
        pieces = [(lo, doors[e][0]), (doors[e][1], hi)] if e in doors else [(lo, hi)]
        for s0, s1 in pieces:
            if s1 - s0 < 0.01:
                continue
            if axis == "v":
                x = (c + 1) * w
                b.wall((x, s0), (x, s1), color=WALL_COLOR, thickness=t)
            else:
                y = (r + 1) * h
                b.wall((s0, y), (s1, y), color=WALL_COLOR, thickness=t)

    # Cards: on each side of each room, on the face minus its door.
    for r in range(rows):
        for c in range(cols):
            x0 = c * w + (t / 2 if c > 0 else 0.0)
            x1 = (c + 1) * w - (t / 2 if c < cols - 1 else 0.0)
            y0 = r * h + (t / 2 if r > 0 else 0.0)
            y1 = (r + 1) * h - (t / 2 if r < rows - 1 else 0.0)
            sides = {
                "S": (("h", r - 1, c), y0, (x0, x1), False),
                "N": (("h", r, c), y1, (x0, x1), False),
                "W": (("v", r, c - 1), x0, (y0, y1), True),
                "E": (("v", r, c), x1, (y0, y1), True),
            }
            for label, (edge, at, (s0, s1), vertical) in sides.items():
                spans = [(s0, s1)]
                if edge in doors:
                    spans = [(s0, doors[edge][0]), (doors[edge][1], s1)]
                spans.sort(key=lambda s: s[0] - s[1])  # longest first
                left = p["cards"]
                for u0, u1 in spans:
                    a, z = ((at, u0), (at, u1)) if vertical else ((u0, at), (u1, at))
                    left -= cards_along(
                        b,
                        styles,
                        rng,
                        a,
                        z,
                        left,
                        width=CARD_WIDTH,
                        min_width=0.3,
                        name=f"r{r}c{c}-{label}",
                    )

    # Pillars: one in each of `pillars` rooms, clear of the walls.
    pillars: list[tuple[float, float, float]] = []
    for room in sorted(rng.choice(rows * cols, size=n_pillars, replace=False).tolist()):
        r, c = divmod(room, cols)
        radius = float(rng.uniform(0.1, 0.15))
        m = t / 2 + PILLAR_CLEARANCE + radius
        if 2 * m >= min(w, h):
            raise error(
                "pillars",
                f"rooms of {w:g} × {h:g} m with walls {t:g} m thick leave no floor for a "
                f"pillar {PILLAR_CLEARANCE:g} m clear of the walls; give pillars=0 or larger rooms",
            )
        x = float(rng.uniform(c * w + m, (c + 1) * w - m))
        y = float(rng.uniform(r * h + m, (r + 1) * h - m))
        b.pillar((x, y), radius=radius, name=f"r{r}c{c}-pillar", **styles.pillar())
        pillars.append((x, y, radius))

    x, y = _start(rng, p, robot_radius, pillars)
    heading = float(rng.integers(360))

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        col = np.clip((np.asarray(x) // w).astype(int), 0, cols - 1)
        row = np.clip((np.asarray(y) // h).astype(int), 0, rows - 1)
        return row * cols + col

    return Plan(b, (x, y, heading), region)
