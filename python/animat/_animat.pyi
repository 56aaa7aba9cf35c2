"""The native module `animat._animat`, compiled from Rust (`crates/py`).

Its classes and functions are re-exported by `animat` (`animat.World` is
`animat._animat.World`). These type stubs carry the documentation that the API reference
shows; `tests/test_stubs.py` keeps them in step with the module (names, members, their
kinds and parameters). Units: metres, seconds, radians (arena files use degrees).
"""

from collections.abc import Callable, Sequence
from os import PathLike
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

__version__: str
"""The package's version."""

class AnimatError(Exception):
    """The root of every error animat raises about its input or its state."""

    field: str
    """The field at fault, as a dotted path (`walls[2].to`, `brain.map.gamma1`), or an
    empty string when the error is about the whole input."""

class ArenaError(AnimatError, ValueError):
    """An arena description is wrong: a TOML syntax error, an unknown or duplicated key, a
    wrong type, a number out of its bound, overlapping or out-of-bounds items."""

class ParameterError(AnimatError, ValueError):
    """A parameter is wrong: out of its range, of the wrong type, an unknown keyword, a
    malformed saved brain, a configuration key that does not exist."""

class BrainError(AnimatError, RuntimeError):
    """A brain or a world failed while running (a Python brain that raised, a re-entrant
    call, an internal error reported instead of a crash)."""

class AnimatIOError(AnimatError, OSError):
    """A file could not be read or written (`Arena.load`, `save`, run folders)."""

def presets() -> list[str]:
    """The names of the preset arenas shipped with the package.

    Returns:
        The names, for `Arena.preset` (`"open-field"`, `"two-rooms"`, ...).
    """

class Arena:
    """An arena: the room, its walls, landmarks and zones, and the robot's description.

    Built from the TOML format (`parse`, `load`), a preset (`preset`), a dict shaped like
    the file (`from_dict`, what `animat.ArenaBuilder` makes) or a generated family
    (`animat.arenas.generate`). Every value is checked as it is read; arenas compare equal
    when their descriptions are equal.
    """

    @staticmethod
    def parse(text: str) -> Arena:
        """Parses an arena from TOML text.

        Args:
            text: The arena file's text (metres, degrees, `"#rrggbb"` colours).

        Returns:
            The arena, every default filled in.

        Raises:
            ArenaError: On a syntax error, an unknown or duplicated key, a wrong type, a
                number beyond its bound or an inconsistent layout; `.field` names it
                (`walls[2].to`).
        """
    @staticmethod
    def load(path: str | PathLike[str]) -> Arena:
        """Reads an arena file (TOML).

        Args:
            path: The file.

        Returns:
            The arena.

        Raises:
            AnimatIOError: When the file cannot be read.
            ArenaError: When its content is not a valid arena (as `parse`).
        """
    @staticmethod
    def preset(name: str) -> Arena:
        """One of the preset arenas.

        Args:
            name: A name from `animat.presets()` (`"open-field"`, `"two-rooms"`, ...).

        Returns:
            The arena.

        Raises:
            ArenaError: When there is no preset of that name.
        """
    @staticmethod
    def from_dict(data: dict[str, Any]) -> Arena:
        """Builds an arena from a dict shaped like the TOML file (what `ArenaBuilder`
        makes and `to_dict` returns).

        Args:
            data: The tables: `arena`, `walls`, `landmarks`, `zones`, `robot`, ...

        Returns:
            The arena.

        Raises:
            ArenaError: As `parse`, naming the field at fault.
        """
    def to_toml(self) -> str:
        """The arena as TOML text, every default filled in; `Arena.parse` reads it back
        into an equal arena."""
    def to_dict(self) -> dict[str, Any]:
        """The arena as a dict shaped like the TOML file, every default filled in."""
    @property
    def name(self) -> str:
        """The arena's name (`[arena] name`)."""
    @property
    def size(self) -> tuple[float, float]:
        """Width (along x) and height (along y) of the room (m)."""
    @property
    def zone_kinds(self) -> list[str]:
        """The kinds of the zones (`"food"`, `"goal"`, ...), in the file's order; a zone's
        index in this list is its index everywhere else (`Senses.zones`)."""
    def __eq__(self, other: object) -> bool: ...

class Senses:
    """Everything the robot sensed at one step.

    Angles are radians, counter-clockwise, relative to the heading; distances are
    metres. The dearer senses (camera, landmarks, range) are None or empty when not
    asked for (`World.sense` flags, a brain's `needs`).
    """

    @property
    def time(self) -> float:
        """Simulated time (s)."""
    @property
    def dt(self) -> float:
        """The time step (s)."""
    @property
    def compass(self) -> float:
        """Compass heading (rad), with its noise."""
    @property
    def odometry(self) -> npt.NDArray[np.float64]:
        """The last step's odometry: forward (m), leftward (m), rotation (rad)."""
    @property
    def odometry_pose(self) -> npt.NDArray[np.float64]:
        """Odometry's pose estimate: x, y (m), heading (rad)."""
    @property
    def range(self) -> dict[str, npt.NDArray[np.float32]]:
        """Range fans by name → distances from the body's surface (m); `max_range` when
        clear."""
    @property
    def range_angles(self) -> dict[str, npt.NDArray[np.float32]]:
        """Range fans by name → the rays' angles relative to the heading (rad)."""
    @property
    def landmark_ids(self) -> npt.NDArray[np.int64]:
        """Identities of the landmarks in line of sight (their index in the arena's
        `landmarks`)."""
    @property
    def landmark_azimuths(self) -> npt.NDArray[np.float32]:
        """Their azimuths relative to the heading (rad)."""
    @property
    def landmark_distances(self) -> npt.NDArray[np.float32]:
        """Their distances (m)."""
    @property
    def panorama(self) -> npt.NDArray[np.uint8] | None:
        """The camera image (rows × columns × 3, uint8), or None when not sensed. Column
        `j` of `C` looks at `+FOV/2 − (j + ½)·FOV/C`: the image's left is the robot's
        left; row 0 is the top."""
    @property
    def depth(self) -> npt.NDArray[np.float32] | None:
        """Per-column distance from the camera to the first hit (m, inf when nothing is in
        range), or None."""
    @property
    def hit(self) -> npt.NDArray[np.int32] | None:
        """Per-column entity id of the first hit (−1 for none; `World.entities` lists
        the ids), or None."""
    @property
    def bump(self) -> bool:
        """Whether the robot touches an obstacle."""
    @property
    def zones(self) -> npt.NDArray[np.int64]:
        """Indices of the zones the robot stands in (into `Arena.zone_kinds`)."""
    @property
    def position(self) -> tuple[float, float, float] | None:
        """The true pose (x, y, heading) for brains that need `"position"`, else None."""
    @property
    def camera_fov(self) -> float:
        """The camera's horizontal field of view (rad)."""
    @property
    def ceiling_person(self) -> tuple[float, float] | None:
        """The ceiling camera's detection of the person (u, v px), None when missed or
        without a ceiling camera."""
    @property
    def ceiling_robot(self) -> tuple[float, float] | None:
        """The ceiling camera's detection of the robot (u, v px), or None."""
    @property
    def ceiling_image_size(self) -> tuple[int, int] | None:
        """The ceiling image's (width, height) px, None without a ceiling camera."""

class World:
    """An arena with a robot in it: rapier2d physics, the panoramic camera, range
    sensors, compass, odometry and zones (and, when the arena has them, a walking person
    and a ceiling camera).

    Args:
        arena: The arena; the robot starts at its `[robot] start`.
        seed: Seeds the world's noise stream (the sensors' noise, the person's
            way-points): the same seed gives the same bits. None means 0.
        dt: The time step (s), in [0.001, 1]; default 0.05 (20 Hz).

    Raises:
        ParameterError: When `seed` is not an integer in [0, 2^64) or `dt` is out of
            its range.
    """

    def __init__(self, arena: Arena, *, seed: int | None = None, dt: float = 0.05) -> None: ...
    @property
    def arena(self) -> Arena:
        """The arena this world was built from."""
    @property
    def pose(self) -> tuple[float, float, float]:
        """The true pose: x, y (m), heading (rad, counter-clockwise from +x)."""
    @property
    def odometry_pose(self) -> tuple[float, float, float]:
        """Odometry's pose estimate: x, y (m), heading (rad)."""
    @property
    def time(self) -> float:
        """Simulated time (s)."""
    @property
    def steps(self) -> int:
        """Steps taken so far."""
    @property
    def dt(self) -> float:
        """The time step (s)."""
    @property
    def seed(self) -> int:
        """The seed of the world's noise stream."""
    @property
    def camera_azimuths(self) -> npt.NDArray[np.float32]:
        """The relative azimuth (rad) of each camera column."""
    def step(self, forward: float, turn: float) -> None:
        """Advances one step.

        Args:
            forward: Forward speed (m/s), clamped to ±`robot.max_speed`.
            turn: Turn rate (rad/s, counter-clockwise), clamped to ±`robot.max_turn`.
        """
    def teleport(self, x: float, y: float, heading: float) -> None:
        """Moves the robot to (x, y) (m) facing `heading` (rad) and stops it; odometry
        restarts there."""
    def is_free(self, x: float, y: float) -> bool:
        """Whether the robot fits with its centre at (x, y) (m), forgiving the 5 mm a
        robot pushed against a wall may sink into it."""
    def sense(self, *, camera: bool = True, landmarks: bool = True, range: bool = True) -> Senses:
        """Senses the world now, without stepping.

        Args:
            camera: Render the panorama (the dearest sense).
            landmarks: Run the landmark sensor.
            range: Cast the range fans.

        Returns:
            The senses; those not asked for are None or empty.
        """
    def render(self) -> npt.NDArray[np.uint8]:
        """The camera image now (rows × columns × 3, uint8), without drawing noise."""
    def geodesic_distance(
        self, a: tuple[float, float], b: tuple[float, float], *, resolution: float = 0.05
    ) -> float:
        """The shortest collision-free path length (m) from `a` to `b` for this robot.

        Args:
            a: Start (x, y) in metres.
            b: End (x, y) in metres.
            resolution: Grid step (m) of the search; default 0.05.

        Returns:
            The length (m); inf when `a` and `b` are not connected. The exact Euclidean
            distance when the straight segment is free. An end within two grid cells of
            the reachable free space (a zone's centre by a wall) is taken from its nearest
            free cell; an end farther from it gives inf.

        Raises:
            ParameterError: When the grid would exceed `MAX_GRID_CELLS`.
        """
    def distance_field(
        self, goal: tuple[float, float], *, resolution: float = 0.1
    ) -> npt.NDArray[np.float64]:
        """The geodesic distance (m) from every grid cell to `goal`.

        Args:
            goal: (x, y) in metres.
            resolution: Grid step (m); default 0.1.

        Returns:
            An (ny, nx) array, inf where unreachable or occupied; cell (i, j) is centred
            at ((j + ½)·resolution, (i + ½)·resolution).
        """
    def free_space(self, *, resolution: float = 0.1) -> npt.NDArray[np.bool_]:
        """Where the robot fits: an (ny, nx) bool array at `resolution` (m), laid out as
        `distance_field`."""
    def coverage(self, path: npt.ArrayLike, *, resolution: float = 0.1) -> float:
        """The fraction of the free space reachable from the path's start that the
        robot's body swept along `path`.

        Args:
            path: An (N, 2+) array of positions (m), e.g. `trace.pose`.
            resolution: Grid step (m); default 0.1.

        Returns:
            A fraction in [0, 1].
        """
    def entities(self) -> list[dict[str, Any]]:
        """The visible entities: dicts with `id`, `kind` and `label`; `Senses.hit` values
        refer to these ids."""
    @property
    def person_pose(self) -> tuple[float, float, float] | None:
        """The person's pose (x, y, direction of its last motion), or None without one."""
    @property
    def person_moving(self) -> bool:
        """Whether the person moved in the last step."""
    def set_person_stand(self, x: float, y: float) -> None:
        """Puts the person at (x, y) (m), standing still."""
    def set_person_target(self, x: float, y: float) -> None:
        """Sends the person to (x, y) (m) along a geodesic; it stands there once
        arrived."""
    def set_person_walking(self) -> None:
        """Lets the person walk to random reachable way-points again."""
    def add_obstacle(
        self,
        start: tuple[float, float],
        end: tuple[float, float],
        *,
        thickness: float = 0.1,
        height: float | None = None,
        blocks: str | None = None,
        color: str | None = None,
    ) -> int:
        """Adds an obstacle now, seen and felt from the next call on.

        Args:
            start: One end of its centre line (x, y), metres.
            end: The other end.
            thickness: Its thickness (m); default 0.1.
            height: Its height (m); None: the arena's wall height.
            blocks: `"all"` (None, the default) or `"robot"` (the person's planner
                ignores it).
            color: `"#rrggbb"`; None: `"#c03030"`.

        Returns:
            Its entity id (as in `entities()`).

        Raises:
            ParameterError: On a bad value, or an obstacle on the robot (or, blocking
                all, on the person).
        """
    def ceiling_project(self, x: float, y: float) -> tuple[float, float] | None:
        """The ceiling camera's noise-free image point (u, v px) of the floor point (x, y),
        or None without a ceiling camera (for evaluation, not for brains)."""
    @property
    def ceiling_image_size(self) -> tuple[int, int] | None:
        """The ceiling image's (width, height) in pixels, or None without a ceiling
        camera."""

class Trace:
    """What a run recorded; row `k` is the state the brain sensed at a recorded step and
    the command it chose (applied, clamped), before the world moved."""

    def __len__(self) -> int: ...
    @property
    def brain(self) -> str:
        """The brain's name."""
    @property
    def dt(self) -> float:
        """The time step (s)."""
    @property
    def step(self) -> npt.NDArray[np.int64]:
        """Step indices, (N,)."""
    @property
    def time(self) -> npt.NDArray[np.float64]:
        """Time (s), (N,)."""
    @property
    def pose(self) -> npt.NDArray[np.float64]:
        """True pose (x m, y m, heading rad), (N, 3)."""
    @property
    def odometry_pose(self) -> npt.NDArray[np.float64]:
        """Odometry's pose estimate, (N, 3)."""
    @property
    def command(self) -> npt.NDArray[np.float64]:
        """Applied command (forward m/s, turn rad/s), (N, 2)."""
    @property
    def bump(self) -> npt.NDArray[np.bool_]:
        """Whether the robot touched an obstacle, (N,)."""
    @property
    def range(self) -> dict[str, npt.NDArray[np.float32]]:
        """Range fans by name → (N, k) distances from the body's surface (m)."""
    @property
    def range_angles(self) -> dict[str, npt.NDArray[np.float32]]:
        """Range fans by name → (k,) ray angles (rad)."""
    @property
    def range_max(self) -> dict[str, float]:
        """Range fans by name → the largest reading (m)."""
    @property
    def frame_steps(self) -> npt.NDArray[np.int64]:
        """Steps of the recorded camera frames, (M,)."""
    @property
    def frames(self) -> npt.NDArray[np.uint8]:
        """Recorded camera frames, (M, rows, columns, 3)."""
    @property
    def channels(self) -> dict[str, npt.NDArray[np.float32] | list[npt.NDArray[np.float32]]]:
        """The brain's exports by name → (rows, width) float32 when every row has the same
        width, else a list of 1-D arrays."""
    def channel_steps(self, name: str) -> npt.NDArray[np.int64]:
        """The steps at which the export `name` was written."""
    @property
    def events(self) -> list[tuple[int, str, float]]:
        """Events as (step, name, value): zones entered and left, goals found, ..."""

class RandomWalk:
    """A smooth random walk that avoids walls: the turn rate follows an
    Ornstein–Uhlenbeck process, and range rays closer than `avoid.distance` turn it away
    and slow it down.

    Args:
        seed: Its own random stream's seed; None means 0.
        speed: Forward speed (m/s); default 0.2.
        turn_sigma: The random turn rate's standard deviation (rad/s); default 1.0.
        turn_tau: Its correlation time (s); default 1.0.
        avoid: The obstacle behaviour shared with the papers' brains, a dict:
            `distance` (m, 0.3), `turn` (rad/s, 3.0), `clear`, and the stall escape's
            `escape` (True), `stall_window` (s, 3), `stall_distance` (m, 0.08),
            `back_speed`, `back_time`, `escape_turn`, `turn_time`.

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming it.
    """

    def __init__(
        self,
        *,
        seed: int | None = None,
        speed: float = 0.2,
        turn_sigma: float = 1.0,
        turn_tau: float = 1.0,
        avoid: dict[str, Any] | None = None,
    ) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Its parameters, every default filled in: `RandomWalk(seed=w.seed, **w.params)`
        is the same walk (the seed is not a parameter)."""
    @property
    def seed(self) -> int:
        """Its seed."""
    def reset(self) -> None:
        """Restarts its random stream."""

class Commands:
    """Replays a sequence of commands, one per step.

    Args:
        commands: An (N, 2) array of forward speed (m/s) and turn rate (rad/s).
        repeat: Start over after the last command; by default the robot stands still
            after it.

    Raises:
        ParameterError: When `commands` is not an (N, 2) array of finite numbers.
    """

    def __init__(self, commands: npt.ArrayLike, *, repeat: bool = False) -> None: ...
    def __len__(self) -> int: ...
    def reset(self) -> None:
        """Rewinds to the first command."""

class PythonBrain(Protocol):
    """What `simulate` accepts besides the native brains: any object with `step`.

    It may also have `needs` (a collection of `"camera"`, `"landmarks"`, `"range"`,
    `"position"`: the senses it reads; default all but the true position), `reset()`
    and `name`.
    """

    def step(self, senses: Senses) -> tuple[float, float]:
        """The command for this step: (forward m/s, turn rad/s), any sequence of two
        numbers."""

def simulate(
    world: World,
    brain: RandomWalk | Commands | TransitionBrain | PerAcBrain | MapBrain | PythonBrain,
    steps: int,
    *,
    record_every: int = 1,
    camera_every: int = 0,
    record_range: bool = True,
    stop_at: tuple[float, float, float] | None = None,
    progress: Callable[[int], Any] | None = None,
    chunk: int = 2000,
    cells: Sequence[CellPopulation] = (),
) -> Trace:
    """Runs `brain` in `world` for `steps` steps in Rust and returns the `Trace`
    (`animat.simulate` adds a progress bar).

    Args:
        world: The world; it keeps its state after the run.
        brain: A native brain or any object with `step(senses)`.
        steps: Number of steps.
        record_every: Record a row every this many steps (0: none).
        camera_every: Record a panorama every this many steps (0: never).
        record_range: Record the range fans' readings.
        stop_at: (x, y, radius) in metres: stop once the robot is within `radius` of
            (x, y).
        progress: Called with the steps done between chunks.
        chunk: Steps per chunk when `progress` is given.
        cells: Cell populations whose rates are recorded every step into the trace, each
            built for `world`'s arena (another arena's is refused, naming `cells[i]`).

    Returns:
        The trace of the recorded steps.

    Raises:
        ParameterError: On a bad option, or a brain that refers to zones or sensors
            the arena lacks.
        BrainError: When a Python brain raises or returns no valid command.
    """

def run_batch(
    worlds: Sequence[World],
    brains: Sequence[RandomWalk | Commands | TransitionBrain | PerAcBrain | MapBrain],
    steps: int,
    *,
    threads: int = 0,
    record_every: int = 1,
    camera_every: int = 0,
    record_range: bool = True,
) -> list[Trace]:
    """Runs independent simulations in parallel with the GIL released: `worlds[i]` with
    `brains[i]` for `steps` steps. The result does not depend on the thread count.

    Args:
        worlds: The worlds.
        brains: One native brain per world.
        steps: Steps of each run.
        threads: At most this many threads (0: all cores; never more than there are
            worlds or cores).
        record_every: As for `simulate`.
        camera_every: As for `simulate`.
        record_range: As for `simulate`.

    Returns:
        One trace per world, in order.

    Raises:
        ParameterError: On a bad option, lengths that differ, a Python brain, or traces
            larger than memory allows.
    """

NAVIGATE_SENSES: list[str]

def decide(
    world: World,
    brain: RandomWalk
    | Commands
    | TransitionBrain
    | PerAcBrain
    | MapBrain
    | SurvivalBrain
    | FollowPersonBrain
    | PythonBrain,
) -> tuple[float, float]:
    """One decision of `brain` on what `world` senses now, without stepping the world:
    the (forward m/s, turn rad/s) command (`animat.gym.BrainPolicy` uses it)."""

class NavigateVector:
    """Many navigation tasks (`animat.gym`) stepped in Rust across cores, with the GIL
    released: each world's observations, rewards and flags are written into preallocated
    arrays. `animat.gym.VectorNavigate` is the Gymnasium face of it.
    """

    def __init__(self, arena: Arena, num_envs: int, *, threads: int = 0, **params: Any) -> None: ...
    def reset(self, seeds: npt.NDArray[np.uint64], mask: npt.NDArray[np.bool_]) -> None:
        """Resets the worlds where `mask` is set, each with its seed from `seeds`."""
    def step(
        self,
        actions: npt.NDArray[np.float32],
        reset_mask: npt.NDArray[np.bool_],
        seeds: npt.NDArray[np.uint64],
    ) -> None:
        """Applies `actions` (num_envs × 2: forward m/s, turn rad/s), then resets the worlds
        where `reset_mask` is set with their `seeds` (Gymnasium's autoreset)."""
    @property
    def observations(self) -> dict[str, npt.NDArray[Any]]:
        """The observation arrays by sense name, updated in place by `reset` and `step`."""
    @property
    def observation_bounds(self) -> dict[str, tuple[npt.NDArray[Any], npt.NDArray[Any]]]:
        """Each sense's (low, high) bounds, for the observation space."""
    @property
    def action_limits(self) -> tuple[float, float]:
        """The robot's (max forward speed m/s, max turn rate rad/s)."""
    @property
    def params(self) -> dict[str, Any]:
        """The task's parameters (goal, reward, time limit), nested as given."""
    @property
    def worlds(self) -> list[World]:
        """The worlds, one per env."""
    @property
    def num_envs(self) -> int:
        """The number of envs."""
    @property
    def threads(self) -> int:
        """The threads used to step (0 given: the machine's cores)."""
    @property
    def rewards(self) -> npt.NDArray[np.float64]:
        """Each env's reward of the last step."""
    @property
    def terminated(self) -> npt.NDArray[np.bool_]:
        """Whether each env reached its goal at the last step."""
    @property
    def truncated(self) -> npt.NDArray[np.bool_]:
        """Whether each env hit its time limit at the last step."""
    @property
    def bump(self) -> npt.NDArray[np.bool_]:
        """Whether each robot touches an obstacle."""
    @property
    def goal_distance(self) -> npt.NDArray[np.float64]:
        """Each robot's geodesic distance to its goal (m)."""
    @property
    def goals(self) -> npt.NDArray[np.float64]:
        """Each env's goal centre (x, y) in metres."""
    def goal_zone(self, index: int) -> dict[str, Any] | None:
        """The goal zone of env `index` as an arena zone dict, or None."""
    @property
    def episode_steps(self) -> npt.NDArray[np.uint64]:
        """Steps taken in each env's current episode."""

class TransitionBrain:
    """Paper 000 (Giovannangeli & Gaussier): place cells, transition cells, a cognitive
    map of transitions with drives, and sensory-motor learning of movements.

    Every parameter of the model is a keyword, nested as `params` lists them, in the
    units of the Rust fields: `period` (s), `vigilance`, `max_places`, `ideal_sigma` (m),
    `product` (`bins`, `sigma` in rad), `theta_r`, `lambda_t`, `s_b`, `map` (`gamma_t`,
    `gamma0`, `gamma1`, `gamma2`), `drives`, `n_m`, `motor_rate`, `speed` (m/s),
    `heading_gain` (1/s), `obstacle` (`"avoidance"` or `"reflex"`), `avoid` (`distance`
    and `margin` in m, `turn` in rad/s, `escape`, ...), `patience`, `wander` and `confirm`
    (iterations), `explore_turn` (rad), `contact_heading`, `path_integration` (m),
    `vision` (`dog`, `focus`, `view`, `landmarks`: the visual system), `cosine`.
    `TransitionBrain(**b.params)` builds `b` untrained.

    Args:
        seed: The exploration's random headings; None means 0.
        front_end: The place code: `"visual"` (the paper's visual system on the
            panorama), `"landmarks"` (the landmark sensor's identities and azimuths) or
            `"ideal"` (Gaussian cells of the true position); their defaults differ
            (the vigilance, the cosine).
        **params: The model's parameters, nested (`map={"gamma0": 0.2}`).

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming its
            path (`map.gamma1`).
    """

    def __init__(
        self, *, seed: int | None = None, front_end: str | None = None, **params: Any
    ) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust, every default filled in."""
    @property
    def front_end(self) -> str:
        """The place code: `"visual"`, `"landmarks"` or `"ideal"`."""
    @property
    def place_count(self) -> int:
        """Number of place cells."""
    @property
    def transition_count(self) -> int:
        """Number of transition cells."""
    @property
    def landmark_count(self) -> int:
        """Number of learned visual landmarks."""
    @property
    def synapse_count(self) -> int:
        """Number of synapses of the cognitive map."""
    @property
    def place(self) -> int | None:
        """The current place, or None."""
    @property
    def chosen(self) -> int | None:
        """The transition chosen at the last iteration, or None."""
    @property
    def goal_pending(self) -> bool:
        """Whether the goal zone set by `set_goal_zone` is still undiscovered."""
    def transition_pairs(self) -> npt.NDArray[np.int64]:
        """Every transition as (departure place, arrival place): an (nT, 2) array."""
    def gradient(self) -> npt.NDArray[np.float32]:
        """The goal gradient: the cognitive map's activity of each transition under the
        current motivations (eq 9 at its fixed point)."""
    def motivate(self, drive: int = 0, level: float = 1.0) -> None:
        """Sets the motivation of `drive` to `level` (0 switches it off)."""
    def discover_goal(self, world: World, drive: int = 0) -> None:
        """Discovers the goal of `drive` where the robot of `world` stands now."""
    def set_goal_zone(self, zone: int | None) -> None:
        """Discover drive 0's goal on first entering zone `zone` (an index into the
        arena's zones, checked when a simulation starts), or never (None)."""
    def set_learning(self, on: bool) -> None:
        """Switches learning on or off."""
    def place_activities(self, world: World) -> npt.NDArray[np.float32]:
        """Place-cell activities where the robot of `world` stands, without learning."""
    def reset(self) -> None:
        """Forgets the episode, keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> TransitionBrain:
        """A brain from `to_json()` text.

        Raises:
            ParameterError: Naming the first malformed or inconsistent field by its JSON
                path.
        """
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the whole state to a file (JSON), atomically.

        Raises:
            AnimatIOError: When the file cannot be written.
        """
    @staticmethod
    def load(path: str | PathLike[str]) -> TransitionBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks.

        Raises:
            AnimatIOError: When the file cannot be read.
            ParameterError: When its content is not a valid brain.
        """
    def __eq__(self, other: object) -> bool: ...

class PerAcBrain:
    """Paper 001's PerAc homing (Gaussier et al.): landmark-azimuth place cells learned
    around goals, each associated with the direction to its goal and a motivation (eq 2).

    Every parameter is a keyword, nested as `params` lists them, in the units of the Rust
    fields: `front_end` (`"landmarks"`, the landmark sensor, or `"visual"`, paper 000's
    visual system on the panorama), `place_cells` (`rt`, `max_cells`), `perac` (`k`,
    `places`, `radius` in m), `motivations`, `period` (s), `speed` (m/s), `heading_gain`
    (1/s), `reflex_distance` (m), `reflex_turn` (rad/s), `reflex_hold` (s).
    `PerAcBrain(**b.params)` builds `b` untaught.

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming its
            path.
    """

    def __init__(self, *, seed: int | None = None, **params: Any) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust, every default filled in."""
    @property
    def front_end(self) -> str:
        """Where eq 1's azimuths come from: `"landmarks"` or `"visual"`."""
    @property
    def place_count(self) -> int:
        """Number of place cells."""
    @property
    def motivation(self) -> list[float]:
        """The motivation levels Motiv_j."""
    @property
    def winner(self) -> int | None:
        """The winner place of the last iteration, or None."""
    @property
    def potential(self) -> float:
        """Eq 2's potential at the last iteration (0 before any)."""
    @property
    def direction(self) -> float | None:
        """The direction (absolute, rad) chosen at the last iteration, or None."""
    def motivate(self, motivation: int = 0, level: float = 1.0) -> None:
        """Sets the level of a motivation (0 switches it off)."""
    def learn_place(self, world: World, motivation: int, goal: tuple[float, float]) -> int:
        """Learns a place where the robot of `world` stands ("turn back and look"),
        associated with the direction from there to `goal` (x, y in m) and with
        `motivation`.

        Returns:
            The new place's index.
        """
    def evaluate(self, world: World) -> tuple[float, int | None, float | None]:
        """(potential, winner, direction in rad) where the robot of `world` stands, under
        the current motivations, without learning or changing the episode."""
    def reset(self) -> None:
        """Forgets the episode, keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> PerAcBrain:
        """A brain from `to_json()` text; a `ParameterError` names the first malformed or
        inconsistent field by its JSON path."""
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the whole state to a file (JSON), atomically."""
    @staticmethod
    def load(path: str | PathLike[str]) -> PerAcBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks."""
    def __eq__(self, other: object) -> bool: ...

class SurvivalBrain:
    """Paper 001's animat of Section 6: hunger, thirst and rest (eq 4) drive the
    cognitive map of places; sated goals repel; dangerous zones reinforce links less.

    Every other parameter is a keyword, nested as `params` lists them, in the units of
    the Rust fields: `food`, `water`, `nest`, `danger` (indices of the arena's zones of
    each kind, checked when a simulation starts), `map` (every `MapBrain` parameter),
    `essentials` (eq 4: `food`, `water` and `rest` each with `alpha`, `beta`, `gamma` per
    time unit and `max`, `min`; `mu`, `mu_prime`, `lt`, `ht`, `viability`,
    `consume_while_seeking`), `danger_reward` (dR/dt in a dangerous zone), `time_unit`
    (s per unit of eq 4), `look_back` (m), `stop_to_consume`, `home` (rest's motivation
    while no need is on). `SurvivalBrain(**b.params)` builds `b` newborn.

    Args:
        levels: The initial (food, water, rest) levels; None: all at the maximum.
        seed: The map's random headings; None means 0.
        **params: The parameters above, nested (`essentials={"lt": 25.0}`).

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming its
            path.
    """

    def __init__(
        self,
        *,
        levels: tuple[float, float, float] | None = None,
        seed: int | None = None,
        **params: Any,
    ) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust, every default filled in."""
    @property
    def levels(self) -> tuple[float, float, float]:
        """The (food, water, rest) levels."""
    def set_levels(self, levels: tuple[float, float, float]) -> None:
        """Sets the (food, water, rest) levels, each inside the viability range; the
        drives follow from LT."""
    @property
    def motivations(self) -> tuple[float, float, float]:
        """The signed motivations (food, water, rest): > 0 seeking, < 0 sated
        (repelling)."""
    @property
    def drives(self) -> list[str]:
        """The drives of food, water and rest: `"off"`, `"seeking"` or `"sated"`."""
    @property
    def alive(self) -> bool:
        """False once a level has left the viability range."""
    @property
    def place_count(self) -> int:
        """Number of places of the map."""
    @property
    def link_count(self) -> int:
        """Number of links of the map."""
    @property
    def goals(self) -> list[list[int]]:
        """The goal places of food, water and rest."""
    def map_brain(self) -> MapBrain:
        """A copy of the cognitive map as a `MapBrain` (its links, weights, goals)."""
    def set_living(self, living: bool) -> None:
        """Lets the needs run (True) or holds them with every motivation off (False: the
        map only explores and learns)."""
    @property
    def living(self) -> bool:
        """Whether the needs run."""
    def set_learning(self, on: bool) -> None:
        """Learning (recruitment, links, movement directions) on or off."""
    def reset(self) -> None:
        """Forgets the episode, keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> SurvivalBrain:
        """A brain from `to_json()` text; a `ParameterError` names the first malformed or
        inconsistent field by its JSON path."""
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the whole state to a file (JSON), atomically."""
    @staticmethod
    def load(path: str | PathLike[str]) -> SurvivalBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks."""
    def __eq__(self, other: object) -> bool: ...

class FollowPersonBrain:
    """Paper 002 (Yan, Weber & Wermter): particle filters on an uncalibrated ceiling
    camera, a growing neural gas learned from the person's movements, reward spreading,
    Sigma-Pi action codes, a ring neural field steering (eq 20) and the sonar
    interaction.

    Every other parameter is a keyword nested as `params` lists them: the loop's own
    (`forward`, `settle`, `near_person`, `arrive`, `learn_in_approach`, `reflex_exit`,
    `block_cone`, ...) and the kernels' under `kernels` (`kernels={"particles":
    {"particles": 500}, "gng": {"lambda": 50, "max_nodes": 300}}`); sizes are bounded (at
    most 10,000 particles and 10,000 neurons).

    Args:
        image_size: The ceiling image's (width, height) px (`World.ceiling_image_size`).
        seed: The particle filters' and the GNG's random stream; None means 0.
        **params: The parameters above, nested.

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming its
            path.
    """

    def __init__(
        self,
        image_size: Sequence[float] | None = None,
        *,
        seed: int | None = None,
        **params: Any,
    ) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust, every default filled in."""
    @property
    def mode(self) -> str:
        """`"mapping"` (the robot stands, the map learns) or `"approach"`."""
    def set_mode(self, mode: str) -> None:
        """Switches the phase (`"mapping"` or `"approach"`); the episode's state is
        reset."""
    @property
    def node_count(self) -> int:
        """Number of GNG neurons."""
    @property
    def edge_count(self) -> int:
        """Number of GNG links."""
    def nodes(self) -> npt.NDArray[np.float32]:
        """Neuron positions (slots × 2 px; dead slots are NaN)."""
    def edges(self) -> npt.NDArray[np.float32]:
        """Links as rows (i, j, c_ij)."""
    def reward(self) -> npt.NDArray[np.float32]:
        """The reward of every slot at the last step (eqs 6–7)."""
    def belief(self) -> npt.NDArray[np.float32]:
        """The belief of every slot at the last step (eq 9)."""
    def field_activity(self) -> npt.NDArray[np.float32]:
        """The ring field's potentials (36)."""
    def particles(self) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32]]:
        """The particles: (person, robot) positions as n × 2 px arrays."""
    def quantization_error(self, samples: list[tuple[float, float]]) -> float:
        """The GNG's quantization error over `samples` (px): the mean squared distance to
        the nearest neuron (px²)."""
    def reset(self) -> None:
        """Forgets the episode, keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> FollowPersonBrain:
        """A brain from `to_json()` text; a `ParameterError` names the first malformed or
        inconsistent field by its JSON path."""
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the whole state to a file (JSON), atomically."""
    @staticmethod
    def load(path: str | PathLike[str]) -> FollowPersonBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks."""
    def __eq__(self, other: object) -> bool: ...

class MapBrain:
    """Paper 001's cognitive map (Section 5): landmark-azimuth places linked by eq 3,
    max-rule goal diffusion and a chain of sub-goals followed with learned movements.

    Every parameter is a keyword, nested as `params` lists them, in the units of the Rust
    fields: `front_end` (`"landmarks"` or `"visual"`; not with `navigation="potential"`),
    `place_cells` (`rt`, `max_cells`), `map` (eq 3's `c`, `lambda` per iteration,
    `trace_tau` in iterations, `held`), `motivations`, `reward_rate`, `period` (s),
    `speed` (m/s), `heading_gain` (1/s), `reflex_distance` (m), `reflex_turn` (rad/s),
    `reflex_hold` (s), `avoidance_rt`, `patience` and `wander` (iterations), `both_ways`,
    `explore_turn`, `source_rt`, `homing_rt`, `stall_radius` (m), `navigation`
    (`"subgoals"`, `"potential"` or `"attraction"`) and `probe` (`directions`, `step` in
    m). `MapBrain(**b.params)` builds `b` untrained.

    Args:
        seed: The exploration's random headings; None means 0.
        **params: The parameters above, nested.

    Raises:
        ParameterError: On an unknown keyword or a value out of its range, naming its
            path.
    """

    def __init__(self, *, seed: int | None = None, **params: Any) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust, every default filled in."""
    @property
    def front_end(self) -> str:
        """Where eq 1's azimuths come from: `"landmarks"` or `"visual"`."""
    @property
    def place_count(self) -> int:
        """Number of places."""
    @property
    def goal_place_count(self) -> int:
        """Number of PerAc goal places (`learn_goal_place`)."""
    @property
    def link_count(self) -> int:
        """Number of links of the map."""
    @property
    def place(self) -> int | None:
        """The place recognised at the last iteration, or None."""
    @property
    def subgoal(self) -> int | None:
        """The current sub-goal, or None."""
    @property
    def goal_activity(self) -> float:
        """The goal activity of the current place at the last iteration."""
    @property
    def motivation(self) -> list[float]:
        """The motivation levels."""
    @property
    def goals(self) -> list[list[int]]:
        """The goal places of each motivation."""
    def motivate(self, motivation: int = 0, level: float = 1.0) -> None:
        """Sets the level of a motivation (0 switches it off)."""
    def set_goal(self, place: int, motivation: int = 0) -> None:
        """Marks `place` as a goal of `motivation`."""
    def learn_goal_place(self, world: World, motivation: int, goal: tuple[float, float]) -> int:
        """Learns a goal place where the robot of `world` stands (PerAc's "turn back
        and look"), associated with the direction from there to `goal` (x, y in m) and with
        `motivation`; in the goal's place the robot follows these places' direction
        instead of the plan.

        Returns:
            The goal place's index.
        """
    def set_goal_zone(self, zone: int | None, motivation: int = 0) -> None:
        """Standing in zone `zone` (an index into the arena's zones, checked when a
        simulation starts) marks the current place as a goal of `motivation` (None: no
        zone discovers goals any more)."""
    def set_learning(self, on: bool) -> None:
        """Learning (recruitment, links, movement directions) on or off."""
    def recognise(self, world: World) -> tuple[int | None, float]:
        """(place, activity): the most recognised place where the robot of `world`
        stands, without learning."""
    def link_pairs(self) -> npt.NDArray[np.int64]:
        """The links as an (n, 2) array of (from, to) places."""
    def link_weights(self) -> npt.NDArray[np.float32]:
        """The weights W of the links, in the order of `link_pairs`."""
    def goal_place_directions(self) -> list[tuple[int, float | None]]:
        """The PerAc goal places as (motivation, direction to the goal in rad)."""
    def link_direction(self, i: int, j: int) -> float | None:
        """The learned movement direction from place `i` to place `j` (rad), or None."""
    def goal_activities(self) -> npt.NDArray[np.float32]:
        """The goal activity of every place under the current motivations (max rule)."""
    def reset(self) -> None:
        """Forgets the episode, keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> MapBrain:
        """A brain from `to_json()` text; a `ParameterError` names the first malformed or
        inconsistent field by its JSON path."""
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the whole state to a file (JSON), atomically."""
    @staticmethod
    def load(path: str | PathLike[str]) -> MapBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks."""
    def __eq__(self, other: object) -> bool: ...

class HippocampusBrain:
    """Paper 003's nervous system (Huang, Tang & Tian 2014): HMAX and colour vision, HD
    cells, the rate-coded hippocampus of Tables A1–A3, Mhdg and its readout. It
    perceives (`view`), decides (`decide`) and learns (`reward`); the experiment drives
    the robot.

    Every other parameter is a keyword nested as `params` lists them: `prototypes` (HMAX
    prototypes, at most V1shape's units, sampled in equal shares from the first
    `prototype_views` images), `reset_per_view`, `shape_contrast`, `hmax={"s1": {...},
    "c1": {...}, "s2": {...}, "colour": {...}}`, `readout={"width": ..., "iterations":
    ...}`.

    Args:
        seed: The network's wiring and the prototypes' sampling; None means 0.
        network: The network description: None (the paper's, `paper003_network()`),
            TOML text, or a path to a TOML file.
        **params: The parameters above, nested.

    Raises:
        ParameterError: On an unknown keyword, a value out of its range or an invalid
            network description, naming its path.
    """

    def __init__(
        self,
        *,
        seed: int | None = None,
        network: str | PathLike[str] | None = None,
        **params: Any,
    ) -> None: ...
    @property
    def params(self) -> dict[str, Any]:
        """Every parameter, nested as in Rust; `HippocampusBrain(**b.params)` builds the
        same brain untrained (on the paper's network unless `network` is given)."""
    def view(self, image: npt.ArrayLike, compass: float, *, learn: bool = True) -> None:
        """One view: perceives `image` ((rows, columns, 3) uint8) at `compass` (rad), runs
        13 cycles with BCM learning (none if not `learn`: a probe) and adds Mhdg to the
        decision's sum."""
    def decide(self) -> dict[str, Any] | None:
        """Decodes the summed Mhdg and chooses among the views since the last decision.

        Returns:
            A dict (`decoded`: degrees or None, `choice`: the view's index, `heading`:
            degrees, `mhdg`: the summed Mhdg), or None when nothing was viewed. Clears
            the sum.
        """
    def reward(self, image: npt.ArrayLike, compass: float, found: bool) -> None:
        """At the end of the chosen arm: perceives `image` at `compass` (rad), then 13
        cycles of BCM and TD learning with a positive reward if `found`, else a negative
        one."""
    def activity(self, area: str) -> npt.NDArray[np.float32]:
        """The activity of an area, shaped (rows, columns)."""
    def weights(self, source: str, target: str) -> npt.NDArray[np.float32]:
        """The weights `source` → `target` as a dense (post, pre) matrix."""
    @property
    def area_names(self) -> list[str]:
        """The area names, in the description's order."""
    @property
    def c2(self) -> npt.NDArray[np.float32]:
        """The last C2 responses (one per prototype)."""
    @property
    def colour(self) -> npt.NDArray[np.float32]:
        """The last colour channels (R, G, B, Y over a grid)."""
    @property
    def mhdg_sum(self) -> npt.NDArray[np.float32]:
        """Σ Mhdg over the views since the last decision."""
    @property
    def decoded(self) -> float | None:
        """The last decoded direction (degrees), or None."""
    @property
    def prototype_count(self) -> int:
        """Number of HMAX prototypes sampled so far."""
    @property
    def views_seen(self) -> int:
        """Images perceived so far."""
    @property
    def area_count(self) -> int:
        """Areas of the network (including the input and theta areas)."""
    @property
    def neuron_count(self) -> int:
        """Units over all areas."""
    @property
    def synapse_count(self) -> int:
        """Synapses over all projections."""
    @property
    def cycle_count(self) -> int:
        """Network cycles run so far."""
    def set_recording(self, areas: list[str] | None) -> None:
        """Records the activity of `areas` after every network cycle (None: stop); read
        them with `take_cycles`."""
    def take_cycles(self) -> list[tuple[int, dict[str, npt.NDArray[np.float32]]]]:
        """The snapshots since the last call: (cycle count, {area: activity shaped (rows,
        columns)})."""
    def take_looks(self) -> list[dict[str, Any]]:
        """The views looked at since the last call (their direction, C2 and colour input)."""
    def trial(self) -> dict[str, Any]:
        """The last trial's outcome: the arm chosen, whether the platform was found, steps."""
    def begin_probe(self) -> None:
        """Starts a probe trial: the next decision is made without learning."""
    def reset(self) -> None:
        """Forgets the decision under way; keeps what was learned."""
    def to_json(self) -> str:
        """The whole state as JSON text."""
    @staticmethod
    def from_json(text: str) -> HippocampusBrain:
        """A brain from `to_json()` text; a `ParameterError` names the first malformed or
        inconsistent field by its JSON path."""
    def save(self, path: str | PathLike[str]) -> None:
        """Saves the learned state to a file (JSON), atomically."""
    @staticmethod
    def load(path: str | PathLike[str]) -> HippocampusBrain:
        """Loads a brain saved by `save`, checked as `from_json` checks."""
    def __eq__(self, other: object) -> bool: ...

class RateNetwork:
    """Paper 003's rate-coded network engine on any description (areas, projections,
    BCM/TD rules, theta): drive its input areas, run cycles, learn, read activities.

    Args:
        network: The description: None (the paper's, `paper003_network()`), TOML text,
            or a path to a TOML file.
        seed: The wiring's random stream; None means 0.

    Raises:
        ParameterError: When the description is invalid, naming its field.
    """

    def __init__(
        self, network: str | PathLike[str] | None = None, *, seed: int | None = None
    ) -> None: ...
    def set_input(self, area: str, values: list[float]) -> None:
        """Sets an input area's activity (values in its row-major order)."""
    def run(self, cycles: int = 1, *, learn: bool = False, reward: str | None = None) -> None:
        """Runs `cycles` cycles (eqs 2–5, at most 1,000,000 a call); with `learn`, one
        learning step after each, with `reward` (None, `"none"`, `"positive"`,
        `"negative"`); a reward other than none without `learn` is a `ParameterError`."""
    def reset_activity(self) -> None:
        """Silences every area (the weights are kept)."""
    def activity(self, area: str) -> npt.NDArray[np.float32]:
        """The activity of an area, shaped (rows, columns)."""
    def weights(self, source: str, target: str) -> npt.NDArray[np.float32]:
        """The weights `source` → `target` as a dense (post, pre) matrix."""
    @property
    def area_names(self) -> list[str]:
        """The area names, in the description's order."""
    @property
    def area_count(self) -> int:
        """Areas (including the input and theta areas)."""
    @property
    def neuron_count(self) -> int:
        """Units over all areas."""
    @property
    def synapse_count(self) -> int:
        """Synapses over all projections."""
    @property
    def cycle_count(self) -> int:
        """Cycles run so far."""

def paper003_network() -> str:
    """The paper's network description (Tables A1–A3, `paper003.toml`) as TOML text."""

class PlaceCells:
    """Place cells in the style of RatInABox's `PlaceCells`: `n` fields of `description`
    (gaussian, gaussian_threshold, diff_of_gaussians, top_hat, one_hot) of width `widths`
    (m), centred at `centres` or drawn (`place_cell_centres`), with walls taken into account
    by `wall_geometry` (euclidean, line_of_sight or geodesic). Rates in [min_fr, max_fr] (Hz).

    Raises:
        ParameterError: On a bad parameter, naming it.
    """

    def __init__(
        self,
        world: World,
        *,
        centres: Sequence[tuple[float, float]] | None = None,
        name: str = "place",
        n: int = 10,
        description: str = "gaussian",
        widths: float = 0.2,
        place_cell_centres: str = "uniform_jitter",
        wall_geometry: str = "geodesic",
        min_fr: float = 0.0,
        max_fr: float = 1.0,
        seed: int = 0,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The population's name (its trace channel is `cells.<name>`)."""
    @property
    def kind(self) -> str:
        """The cell type (`place`, `grid`, `boundary_vector`, `head_direction`, `object_vector`)."""
    @property
    def params(self) -> dict[str, Any]:
        """The parameters, defaults filled in: `type(p)(world, **p.params)` builds the
        same population."""
    def __len__(self) -> int: ...
    def rates(self, world: World) -> npt.NDArray[np.float32]:
        """The firing rates (Hz) at the robot's current pose in `world`, one per cell; a
        world of another arena than the one the cells were built for is a
        `ParameterError` on `world`."""
    def rate_map(
        self, world: World, resolution: float = 0.05, *, heading: float = 0.0, threads: int = 0
    ) -> npt.NDArray[np.float32]:
        """Every cell's rate over the reachable free space at `resolution` (m), facing
        `heading` (rad), computed in parallel in Rust on `threads` threads (0: all cores):
        an array (cells, rows, columns), NaN off the free space; `world` must be of the
        arena the cells were built for."""
    def spikes(self, rates: npt.NDArray[np.floating], *, dt: float) -> npt.NDArray[np.uint32]:
        """Poisson spike counts for `rates` (Hz) over `dt` (s), from the population's own
        seeded stream."""
    def reset_spikes(self) -> None:
        """Restarts the spike stream from its seed."""
    @property
    def centres(self) -> npt.NDArray[np.float64]:
        """The fields' centres (n × 2, m)."""

class GridCells:
    """Grid cells in the style of RatInABox's `GridCells`: `n` cells, each the sum of three
    cosines at 60° (`description`), of scale `gridscale` (m), `orientation` (rad) and
    `phase_offset`, drawn per module or uniformly. Rates in [min_fr, max_fr] (Hz).

    Raises:
        ParameterError: On a bad parameter, naming it.
    """

    def __init__(
        self,
        world: World,
        *,
        name: str = "grid",
        n: int = 30,
        gridscale: Sequence[float] = (0.3, 0.5, 0.8),
        gridscale_distribution: str = "modules",
        orientation: Sequence[float] = (0.0, 0.1, 0.2),
        orientation_distribution: str = "modules",
        phase_offset: Sequence[float] = ...,
        phase_offset_distribution: str = "uniform",
        description: str = "rectified_cosines",
        width_ratio: float = ...,
        min_fr: float = 0.0,
        max_fr: float = 1.0,
        seed: int = 0,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The population's name (its trace channel is `cells.<name>`)."""
    @property
    def kind(self) -> str:
        """The cell type (`place`, `grid`, `boundary_vector`, `head_direction`, `object_vector`)."""
    @property
    def params(self) -> dict[str, Any]:
        """The parameters, defaults filled in: `type(p)(world, **p.params)` builds the
        same population."""
    def __len__(self) -> int: ...
    def rates(self, world: World) -> npt.NDArray[np.float32]:
        """The firing rates (Hz) at the robot's current pose in `world`, one per cell; a
        world of another arena than the one the cells were built for is a
        `ParameterError` on `world`."""
    def rate_map(
        self, world: World, resolution: float = 0.05, *, heading: float = 0.0, threads: int = 0
    ) -> npt.NDArray[np.float32]:
        """Every cell's rate over the reachable free space at `resolution` (m), facing
        `heading` (rad), computed in parallel in Rust on `threads` threads (0: all cores):
        an array (cells, rows, columns), NaN off the free space; `world` must be of the
        arena the cells were built for."""
    def spikes(self, rates: npt.NDArray[np.floating], *, dt: float) -> npt.NDArray[np.uint32]:
        """Poisson spike counts for `rates` (Hz) over `dt` (s), from the population's own
        seeded stream."""
    def reset_spikes(self) -> None:
        """Restarts the spike stream from its seed."""

class BoundaryVectorCells:
    """Boundary vector cells in the style of RatInABox's: each fires when a wall lies at its
    preferred distance and direction (allocentric or egocentric), read along a fan of rays
    over the world's colliders, so walls occlude. Rates in [min_fr, max_fr] (Hz).

    Raises:
        ParameterError: On a bad parameter, naming it.
    """

    def __init__(
        self,
        world: World,
        *,
        name: str = "boundary_vector",
        n: int = 10,
        reference_frame: str = "allocentric",
        tuning_distance: Sequence[float] = (0.05, 0.3),
        tuning_distance_distribution: str = "uniform",
        sigma_distance: Sequence[float] = (0.08, 12.0),
        sigma_distance_distribution: str = "diverging",
        tuning_angle: Sequence[float] = (0.0, 360.0),
        tuning_angle_distribution: str = "uniform",
        sigma_angle: Sequence[float] = (10.0, 30.0),
        sigma_angle_distribution: str = "uniform",
        dtheta: float = 2.0,
        min_fr: float = 0.0,
        max_fr: float = 1.0,
        seed: int = 0,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The population's name (its trace channel is `cells.<name>`)."""
    @property
    def kind(self) -> str:
        """The cell type (`place`, `grid`, `boundary_vector`, `head_direction`, `object_vector`)."""
    @property
    def params(self) -> dict[str, Any]:
        """The parameters, defaults filled in: `type(p)(world, **p.params)` builds the
        same population."""
    def __len__(self) -> int: ...
    def rates(self, world: World) -> npt.NDArray[np.float32]:
        """The firing rates (Hz) at the robot's current pose in `world`, one per cell; a
        world of another arena than the one the cells were built for is a
        `ParameterError` on `world`."""
    def rate_map(
        self, world: World, resolution: float = 0.05, *, heading: float = 0.0, threads: int = 0
    ) -> npt.NDArray[np.float32]:
        """Every cell's rate over the reachable free space at `resolution` (m), facing
        `heading` (rad), computed in parallel in Rust on `threads` threads (0: all cores):
        an array (cells, rows, columns), NaN off the free space; `world` must be of the
        arena the cells were built for."""
    def spikes(self, rates: npt.NDArray[np.floating], *, dt: float) -> npt.NDArray[np.uint32]:
        """Poisson spike counts for `rates` (Hz) over `dt` (s), from the population's own
        seeded stream."""
    def reset_spikes(self) -> None:
        """Restarts the spike stream from its seed."""

class HeadDirectionCells:
    """Head-direction cells: von Mises tuning around preferred headings (rad). Rates in
    [min_fr, max_fr] (Hz).

    Raises:
        ParameterError: On a bad parameter, naming it.
    """

    def __init__(
        self,
        world: World,
        *,
        seed: int | None = None,
        name: str = "head_direction",
        n: int = 10,
        angular_spread_degrees: float = 45.0,
        min_fr: float = 0.0,
        max_fr: float = 1.0,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The population's name (its trace channel is `cells.<name>`)."""
    @property
    def kind(self) -> str:
        """The cell type (`place`, `grid`, `boundary_vector`, `head_direction`, `object_vector`)."""
    @property
    def params(self) -> dict[str, Any]:
        """The parameters, defaults filled in: `type(p)(world, **p.params)` builds the
        same population."""
    def __len__(self) -> int: ...
    def rates(self, world: World) -> npt.NDArray[np.float32]:
        """The firing rates (Hz) at the robot's current pose in `world`, one per cell; a
        world of another arena than the one the cells were built for is a
        `ParameterError` on `world`."""
    def rate_map(
        self, world: World, resolution: float = 0.05, *, heading: float = 0.0, threads: int = 0
    ) -> npt.NDArray[np.float32]:
        """Every cell's rate over the reachable free space at `resolution` (m), facing
        `heading` (rad), computed in parallel in Rust on `threads` threads (0: all cores):
        an array (cells, rows, columns), NaN off the free space; `world` must be of the
        arena the cells were built for."""
    def spikes(self, rates: npt.NDArray[np.floating], *, dt: float) -> npt.NDArray[np.uint32]:
        """Poisson spike counts for `rates` (Hz) over `dt` (s), from the population's own
        seeded stream."""
    def reset_spikes(self) -> None:
        """Restarts the spike stream from its seed."""

class ObjectVectorCells:
    """Object vector cells: each fires when one of the arena's landmarks lies at its
    preferred distance (m) and direction (rad). Rates in [min_fr, max_fr] (Hz).

    Raises:
        ParameterError: On a bad parameter, naming it.
    """

    def __init__(
        self,
        world: World,
        *,
        name: str = "object_vector",
        n: int = 10,
        reference_frame: str = "allocentric",
        object_tuning_type: Sequence[int] = (),
        walls_occlude: bool = True,
        tuning_distance: Sequence[float] = ...,
        tuning_distance_distribution: str = ...,
        sigma_distance: Sequence[float] = ...,
        sigma_distance_distribution: str = ...,
        tuning_angle: Sequence[float] = ...,
        tuning_angle_distribution: str = ...,
        sigma_angle: Sequence[float] = ...,
        sigma_angle_distribution: str = ...,
        min_fr: float = 0.0,
        max_fr: float = 1.0,
        seed: int = 0,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The population's name (its trace channel is `cells.<name>`)."""
    @property
    def kind(self) -> str:
        """The cell type (`place`, `grid`, `boundary_vector`, `head_direction`, `object_vector`)."""
    @property
    def params(self) -> dict[str, Any]:
        """The parameters, defaults filled in: `type(p)(world, **p.params)` builds the
        same population."""
    def __len__(self) -> int: ...
    def rates(self, world: World) -> npt.NDArray[np.float32]:
        """The firing rates (Hz) at the robot's current pose in `world`, one per cell; a
        world of another arena than the one the cells were built for is a
        `ParameterError` on `world`."""
    def rate_map(
        self, world: World, resolution: float = 0.05, *, heading: float = 0.0, threads: int = 0
    ) -> npt.NDArray[np.float32]:
        """Every cell's rate over the reachable free space at `resolution` (m), facing
        `heading` (rad), computed in parallel in Rust on `threads` threads (0: all cores):
        an array (cells, rows, columns), NaN off the free space; `world` must be of the
        arena the cells were built for."""
    def spikes(self, rates: npt.NDArray[np.floating], *, dt: float) -> npt.NDArray[np.uint32]:
        """Poisson spike counts for `rates` (Hz) over `dt` (s), from the population's own
        seeded stream."""
    def reset_spikes(self) -> None:
        """Restarts the spike stream from its seed."""

CellPopulation = (
    PlaceCells | GridCells | BoundaryVectorCells | HeadDirectionCells | ObjectVectorCells
)

def brain_rate_map(
    world: World,
    brain: TransitionBrain | PerAcBrain | MapBrain | FollowPersonBrain | HippocampusBrain,
    resolution: float = 0.05,
    *,
    heading: float = 0.0,
) -> npt.NDArray[np.float32]:
    """The activities of `brain`'s place-like units at every free point of `world` at
    `resolution` (m) and `heading` (rad): an array (units, rows, columns), NaN off the free
    space. The units: the place cells of TransitionBrain, PerAcBrain and MapBrain; the GNG
    neurons of FollowPersonBrain (eq 5, the robot seen by the ceiling camera where it
    stands; the arena needs the camera); CA1 of HippocampusBrain (the network settled on
    the view there, from rest, without learning, on a copy of the brain). The robot is put
    back where it stood by `World.teleport` (its pose to the physics' float32 precision,
    its odometry restarted there), so a run continued after the map is not the run that
    would have gone on without it."""
