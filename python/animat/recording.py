"""Log a run (a `Trace` and its `Arena`) to Rerun: an ``.rrd`` file, a spawned viewer, or both.

``record(trace, arena, path=...)`` writes one recording (its own ``rr.RecordingStream``, never
the global one) with two timelines: ``step`` (a sequence, the trace's step indices) and ``time``
(a duration, the trace's time in seconds). Everything that changes per step is sent in bulk with
``rr.send_columns``; there is no ``rr.log`` per step.

Entity tree
-----------
Static (logged once, ``static=True``)::

    info                          TextDocument: arena, brain, dt, number of steps and frames
    arena/walls                   LineStrips2D: outer wall (a closed rectangle drawn outside the
                                  inner faces x=0, x=w, y=0, y=h) and every [[walls]] segment,
                                  radius = half the thickness, each in its own colour
    arena/landmarks/pillars       Points2D: discs with the pillar radius and colour, labelled
    arena/landmarks/cards         LineStrips2D: a thick segment along the nearest wall face
    arena/zones                   Points2D (filled, semi-transparent discs) + Ellipses2D (their
                                  outlines) for disc zones, Boxes2D for rectangular zones;
                                  coloured by kind, labelled with the name (or the kind)
    arena/trajectory              LineStrips2D: the whole true path, thin and semi-transparent
    arena/odometry/trajectory     LineStrips2D: odometry's estimate of the path

Per step (``step`` and ``time``)::

    arena/robot                   Points2D: the body (robot radius and colour)
    arena/robot/heading           Arrows2D: from the centre, 2 × radius long
    arena/robot/range/<name>      LineStrips2D: k rays per step from the body surface to the
                                  reading (bright when something is hit, faint at max range)
    arena/odometry/pose           Points2D: odometry's pose estimate (faint disc)
    plots/command/forward         Scalars: forward command (m/s)
    plots/command/turn            Scalars: turn command (rad/s)
    plots/bump                    Scalars: 1 while touching an obstacle, else 0

At the trace's frame steps / channel steps / event steps::

    camera/panorama               Image: the panoramic camera frame (RGB)
    plots/brain/<name>/<i>        Scalars: brain export ``<name>``, element ``i`` (width <= 8)
    brain/<name>                  BarChart: brain export ``<name>`` when wider than 8
    events                        TextLog: ``<name> = <value>`` (zone events name the zone)

Coordinates
-----------
The arena uses math coordinates (x east, y north, heading counter-clockwise from +x), but
Rerun's 2-D views always draw y downwards and (as of rerun 0.41) cannot be told otherwise.
So everything under ``arena/`` is logged **with y flipped**: a point (x, y) is logged at
(x, h - y), where h is the arena height, and headings are negated. The picture is then the
usual map (north up); only the y values shown when hovering in the viewer are ``h - y``.

The default blueprint puts the top-down ``arena`` view (floor-coloured background) beside a
column holding the panorama, the time series under ``plots``, the event log and, if any, a
bar chart per wide brain export; the time panel shows the ``step`` timeline played at 1/dt.
"""

from __future__ import annotations

import math
import os
import uuid
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pyarrow as pa
import rerun as rr
import rerun.blueprint as rrb

__all__ = ["record"]

#: Brain exports at most this wide become one scalar series per element; wider ones a bar chart.
MAX_SERIES_WIDTH = 8

_DEFAULT_PORT = 9876
_FLUSH_TIMEOUT_S = 120.0

_ZONE_COLORS: dict[str, tuple[int, int, int]] = {
    "food": (44, 160, 44),
    "water": (31, 119, 180),
    "nest": (140, 86, 75),
    "danger": (214, 39, 40),
    "goal": (255, 191, 0),
    "platform": (148, 103, 189),
}
_ZONE_FILL_ALPHA = 60
_ZONE_LINE_ALPHA = 200

# Draw order (higher is on top) in the arena view.
_Z_ZONES = 1.0
_Z_ODOMETRY_TRAJECTORY = 2.0
_Z_TRAJECTORY = 3.0
_Z_WALLS = 5.0
_Z_LANDMARKS = 6.0
_Z_RAYS = 8.0
_Z_ODOMETRY = 9.0
_Z_ROBOT = 10.0
_Z_HEADING = 11.0

_CARD_RADIUS = 0.04  # half the drawn thickness of a card (m)


# --------------------------------------------------------------------------------------------
# Public entry point
# --------------------------------------------------------------------------------------------


def record(
    trace: Any,
    arena: Any,
    *,
    path: str | os.PathLike[str] | None = None,
    spawn: bool = False,
    connect: str | None = None,
    application_id: str = "animat",
    recording_id: str | None = None,
    panorama_every: int | None = None,
    blueprint: bool | rrb.Blueprint = True,
) -> Path | None:
    """Log a run to Rerun.

    Parameters
    ----------
    trace:
        What the run recorded (``animat.simulate``'s result, or any object with the same
        attributes: ``step``, ``time``, ``pose``, ``odometry_pose``, ``command``, ``bump``,
        ``range``, ``range_angles``, ``range_max``, ``frame_steps``, ``frames``, ``channels``,
        ``channel_steps(name)``, ``events``, ``brain``, ``dt``).
    arena:
        The arena the run took place in: an object with ``to_dict()`` (an ``animat.Arena``),
        or that dict itself.
    path:
        Save to this ``.rrd`` file. It is written next to its final place under a temporary
        name and then renamed, so a reader never sees a half-written file.
    spawn:
        Spawn a Rerun viewer (on port 9876) and stream to it.
    connect:
        Stream to a running viewer or proxy at this gRPC URL, e.g.
        ``"rerun+http://127.0.0.1:9876/proxy"``.
    application_id:
        Rerun application id; the viewer keeps one blueprint per application id.
    recording_id:
        Rerun recording id. ``None`` draws a fresh one, so two calls make two recordings
        (Rerun's own default would be one id per process, merging them).
    panorama_every:
        Log at most one camera frame per this many steps (``None``: every frame in the trace).
    blueprint:
        ``True`` for the default layout, ``False`` for none (the viewer's heuristics), or a
        ``rerun.blueprint.Blueprint`` of your own.

    Returns
    -------
    The path of the ``.rrd`` file, or ``None`` if only streaming to a viewer.

    Raises
    ------
    ValueError
        If no target is given, or if ``trace`` or ``arena`` lack a field or have inconsistent
        shapes (the message names the field).
    ConnectionError
        If streaming to a viewer was the only target and the viewer could not be reached.
    """
    if path is None and not spawn and connect is None:
        raise ValueError("record: give path=, spawn=True or connect=URL")
    if panorama_every is not None and int(panorama_every) < 1:
        raise ValueError(f"record: panorama_every must be >= 1, got {panorama_every!r}")
    if connect is not None and not isinstance(connect, str):
        raise ValueError(f"record: connect must be a URL string, got {connect!r}")

    run = _read_trace(trace)
    scene = _read_arena(arena)

    if blueprint is True:
        bp: rrb.Blueprint | None = _default_blueprint(run, scene)
    elif blueprint is False or blueprint is None:
        bp = None
    else:
        bp = blueprint

    rec = rr.RecordingStream(
        application_id,
        recording_id=recording_id if recording_id is not None else str(uuid.uuid4()),
        send_properties=True,
    )

    final: Path | None = None
    tmp: Path | None = None
    sinks: list[Any] = []
    grpc_urls: list[str] = []
    if path is not None:
        final = Path(path)
        final.parent.mkdir(parents=True, exist_ok=True)
        tmp = final.with_name(f"{final.name}.{uuid.uuid4().hex[:8]}.tmp")
        sinks.append(rr.FileSink(tmp))
    if spawn:
        rr.spawn(port=_DEFAULT_PORT, connect=False, recording=rec)
        grpc_urls.append(f"rerun+http://127.0.0.1:{_DEFAULT_PORT}/proxy")
    if connect is not None and connect not in grpc_urls:
        grpc_urls.append(connect)
    sinks.extend(rr.GrpcSink(url) for url in grpc_urls)

    done = False
    try:
        rec.set_sinks(*sinks, default_blueprint=bp)
        _log_all(rec, run, scene, panorama_every)
        grpc_error: RuntimeError | None = None
        try:
            rec.flush(timeout_sec=_FLUSH_TIMEOUT_S)
        except RuntimeError as e:  # rerun reports an unreachable gRPC sink this way
            if not grpc_urls:
                raise
            grpc_error = e
        rec.disconnect()
        done = True
        if tmp is not None and final is not None:
            os.replace(tmp, final)
            tmp = None
        if grpc_error is not None:
            msg = f"record: could not stream to {', '.join(grpc_urls)}: {grpc_error}"
            if final is None:
                raise ConnectionError(msg) from grpc_error
            warnings.warn(f"{msg} (the file {final} was written)", RuntimeWarning, stacklevel=2)
    finally:
        if not done:
            rec.disconnect()
        if tmp is not None:
            tmp.unlink(missing_ok=True)
    return final


# --------------------------------------------------------------------------------------------
# Reading and checking the inputs
# --------------------------------------------------------------------------------------------


@dataclass
class _Run:
    brain: str
    dt: float
    n: int
    step: npt.NDArray[np.int64]
    time: npt.NDArray[np.float64]
    pose: npt.NDArray[np.float64]
    odometry_pose: npt.NDArray[np.float64]
    command: npt.NDArray[np.float64]
    bump: npt.NDArray[np.bool_]
    range: dict[str, npt.NDArray[np.float32]]
    range_angles: dict[str, npt.NDArray[np.float32]]
    range_max: dict[str, float]
    frame_steps: npt.NDArray[np.int64]
    frames: npt.NDArray[np.uint8]
    channels: dict[str, tuple[npt.NDArray[np.int64], npt.NDArray[np.float32]]]
    events: list[tuple[int, str, float]]

    def times_at(self, steps: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        """The `time` of each step: the trace's own where it has the step, else via dt."""
        steps = np.asarray(steps, dtype=np.int64)
        if self.n == 0:
            return steps.astype(np.float64) * self.dt
        out = self.time[0] + (steps - self.step[0]).astype(np.float64) * self.dt
        order = np.argsort(self.step, kind="stable")
        sorted_steps = self.step[order]
        i = np.clip(np.searchsorted(sorted_steps, steps), 0, self.n - 1)
        hit = sorted_steps[i] == steps
        out[hit] = self.time[order[i[hit]]]
        return out


@dataclass
class _Scene:
    name: str
    width: float
    height: float
    wall_thickness: float
    wall_color: tuple[int, int, int]
    floor_color: tuple[int, int, int]
    walls: list[dict[str, Any]] = field(default_factory=list)
    landmarks: list[dict[str, Any]] = field(default_factory=list)
    zones: list[dict[str, Any]] = field(default_factory=list)
    robot_radius: float = 0.15
    robot_color: tuple[int, int, int] = (40, 70, 200)

    def flip(self, xy: npt.ArrayLike) -> npt.NDArray[np.float32]:
        """Arena (y up) to logged (y down) coordinates: (x, y) -> (x, h - y)."""
        a = np.array(xy, dtype=np.float64)
        a[..., 1] = self.height - a[..., 1]
        return a.astype(np.float32)


def _get(obj: Any, name: str) -> Any:
    try:
        return getattr(obj, name)
    except AttributeError:
        raise ValueError(f"record: trace has no attribute {name!r}") from None


def _array(value: Any, name: str, dtype: Any, shape: tuple[int | None, ...]) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError) as e:
        raise ValueError(f"record: trace.{name} is not an array of {np.dtype(dtype)}: {e}") from e
    if a.ndim != len(shape) or any(
        s is not None and s != d for s, d in zip(shape, a.shape, strict=False)
    ):
        want = "(" + ", ".join("*" if s is None else str(s) for s in shape) + ")"
        raise ValueError(f"record: trace.{name} has shape {a.shape}, expected {want}")
    return a


def _read_trace(trace: Any) -> _Run:
    step = _get(trace, "step")
    try:
        n = len(trace)
    except TypeError:
        n = len(step)
    step_a = _array(step, "step", np.int64, (n,))
    time_a = _array(_get(trace, "time"), "time", np.float64, (n,))
    pose = _array(_get(trace, "pose"), "pose", np.float64, (n, 3))
    odo = _array(_get(trace, "odometry_pose"), "odometry_pose", np.float64, (n, 3))
    command = _array(_get(trace, "command"), "command", np.float64, (n, 2))
    bump = _array(_get(trace, "bump"), "bump", np.bool_, (n,))
    try:
        dt = float(_get(trace, "dt"))
    except (TypeError, ValueError):
        raise ValueError(f"record: trace.dt is not a number: {trace.dt!r}") from None
    brain = str(_get(trace, "brain"))

    ranges: dict[str, np.ndarray] = {}
    angles: dict[str, np.ndarray] = {}
    maxes: dict[str, float] = {}
    range_d = _get(trace, "range")
    range_angles = _get(trace, "range_angles")
    range_max = _get(trace, "range_max")
    for label, mapping in (("range", range_d), ("angles", range_angles), ("max", range_max)):
        if not isinstance(mapping, Mapping):
            field_name = label if label == "range" else f"range_{label}"
            raise ValueError(
                f"record: trace.{field_name} is not a dict (got {type(mapping).__name__})"
            )
    for name, values in range_d.items():
        if name not in range_angles:
            raise ValueError(f"record: trace.range_angles has no entry {name!r}")
        if name not in range_max:
            raise ValueError(f"record: trace.range_max has no entry {name!r}")
        a = _array(range_angles[name], f"range_angles[{name!r}]", np.float32, (None,))
        ranges[name] = _array(values, f"range[{name!r}]", np.float32, (n, a.shape[0]))
        angles[name] = a
        try:
            maxes[name] = float(range_max[name])
        except (TypeError, ValueError):
            raise ValueError(f"record: trace.range_max[{name!r}] is not a number") from None

    frame_steps = _array(_get(trace, "frame_steps"), "frame_steps", np.int64, (None,))
    m = frame_steps.shape[0]
    frames = np.asarray(_get(trace, "frames"))
    if m == 0:
        frames = np.zeros((0, 0, 0, 3), dtype=np.uint8)
    else:
        if frames.dtype != np.uint8:
            raise ValueError(f"record: trace.frames has dtype {frames.dtype}, expected uint8")
        frames = _array(frames, "frames", np.uint8, (m, None, None, 3))

    channels: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    channels_d = _get(trace, "channels")
    if not isinstance(channels_d, Mapping):
        raise ValueError("record: trace.channels is not a dict")
    channel_steps = _get(trace, "channel_steps") if channels_d else None
    for name, data in channels_d.items():
        d = _array(data, f"channels[{name!r}]", np.float32, (None, None))
        try:
            s = channel_steps(name)  # type: ignore[misc]
        except Exception as e:  # any failure of the duck-typed accessor
            raise ValueError(f"record: trace.channel_steps({name!r}) failed: {e}") from e
        s = _array(s, f"channel_steps({name!r})", np.int64, (d.shape[0],))
        channels[str(name)] = (s, d)

    events: list[tuple[int, str, float]] = []
    for i, ev in enumerate(_get(trace, "events")):
        try:
            if isinstance(ev, Sequence) and not isinstance(ev, str):
                s_, name_, value_ = ev
            else:
                s_, name_, value_ = ev.step, ev.name, ev.value
            events.append((int(s_), str(name_), float(value_)))
        except (TypeError, ValueError, AttributeError):
            raise ValueError(
                f"record: trace.events[{i}] is not a (step, name, value) triple: {ev!r}"
            ) from None

    return _Run(
        brain=brain,
        dt=dt,
        n=n,
        step=step_a,
        time=time_a,
        pose=pose,
        odometry_pose=odo,
        command=command,
        bump=bump,
        range=ranges,
        range_angles=angles,
        range_max=maxes,
        frame_steps=frame_steps,
        frames=frames,
        channels=channels,
        events=events,
    )


def _rgb(value: Any, default: tuple[int, int, int]) -> tuple[int, int, int]:
    """``"#rrggbb"`` (or an RGB triple) to a tuple; anything unreadable gives ``default``."""
    if isinstance(value, str):
        s = value.strip().lstrip("#")
        if len(s) == 6:
            try:
                return (int(s[0:2], 16), int(s[2:4], 16), int(s[4:6], 16))
            except ValueError:
                return default
        return default
    if isinstance(value, Sequence) and len(value) >= 3:
        return (int(value[0]), int(value[1]), int(value[2]))
    return default


def _lighten(rgb: tuple[int, int, int], amount: float) -> tuple[int, int, int]:
    """Blend ``rgb`` towards white by ``amount`` (0: unchanged, 1: white)."""
    r, g, b = (round(c + (255 - c) * amount) for c in rgb)
    return (r, g, b)


def _read_arena(arena: Any) -> _Scene:
    if isinstance(arena, Mapping):
        d: Any = arena
    else:
        to_dict = getattr(arena, "to_dict", None)
        if to_dict is None:
            raise ValueError("record: arena has no to_dict() (give an animat.Arena or its dict)")
        d = to_dict()
    if not isinstance(d, Mapping) or not isinstance(d.get("arena"), Mapping):
        raise ValueError("record: arena.to_dict() has no 'arena' table")
    room = d["arena"]
    try:
        w, h = (float(v) for v in room["size"])
    except (KeyError, TypeError, ValueError):
        raise ValueError("record: arena 'arena.size' must be [width, height]") from None
    robot = d.get("robot") or {}
    return _Scene(
        name=str(room.get("name", "arena")),
        width=w,
        height=h,
        wall_thickness=float(room.get("wall_thickness", 0.1)),
        wall_color=_rgb(room.get("wall_color"), (200, 200, 200)),
        floor_color=_rgb(room.get("floor_color"), (110, 96, 80)),
        walls=[dict(x) for x in d.get("walls") or []],
        landmarks=[dict(x) for x in d.get("landmarks") or []],
        zones=[dict(x) for x in d.get("zones") or []],
        robot_radius=float(robot.get("radius", 0.15)),
        robot_color=_rgb(robot.get("color"), (40, 70, 200)),
    )


# --------------------------------------------------------------------------------------------
# Logging
# --------------------------------------------------------------------------------------------


class _ArrowBatch:
    """A ready-made Arrow array that `rr.ComponentColumn` can partition."""

    def __init__(self, array: pa.Array) -> None:
        self._array = array

    def as_arrow_array(self) -> pa.Array:
        return self._array


def _indexes(steps: np.ndarray, times: np.ndarray) -> list[rr.TimeColumn]:
    return [
        rr.TimeColumn("step", sequence=np.asarray(steps, dtype=np.int64)),
        rr.TimeColumn("time", duration=np.asarray(times, dtype=np.float64)),
    ]


def _log_all(rec: rr.RecordingStream, run: _Run, scene: _Scene, panorama_every: int | None) -> None:
    rec.send_recording_name(f"{scene.name} · {run.brain}" if run.brain else scene.name)
    _log_info(rec, run, scene)
    _log_arena(rec, scene)
    _log_motion(rec, run, scene)
    _log_plots(rec, run)
    _log_panoramas(rec, run, panorama_every)
    _log_channels(rec, run)
    _log_events(rec, run, scene)


def _log_info(rec: rr.RecordingStream, run: _Run, scene: _Scene) -> None:
    first = int(run.step.min()) if run.n else 0
    last = int(run.step.max()) if run.n else 0
    text = "\n".join(
        [
            f"# {scene.name}",
            "",
            f"- arena: **{scene.name}**, {scene.width:g} × {scene.height:g} m",
            f"- brain: **{run.brain}**",
            f"- dt: {run.dt:g} s; {run.n} steps ({first}…{last}); {run.frames.shape[0]} panoramas",
            f"- range fans: {', '.join(run.range) or 'none'}",
            f"- brain exports: {', '.join(run.channels) or 'none'}",
            "",
            "The arena view is drawn with y flipped (logged y = arena height − y) so that north "
            "is up.",
        ]
    )
    rec.log("info", rr.TextDocument(text, media_type="text/markdown"), static=True)


def _nearest_face(scene: _Scene, at: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The wall face nearest to ``at``: (foot point on the face, direction along, normal out)."""
    w, h = scene.width, scene.height
    # Outer wall: inner faces, with the normal pointing into the room.
    faces: list[tuple[np.ndarray, np.ndarray, np.ndarray, float]] = [
        (np.array([0.0, 0.0]), np.array([w, 0.0]), np.array([0.0, 1.0]), 0.0),
        (np.array([0.0, h]), np.array([w, h]), np.array([0.0, -1.0]), 0.0),
        (np.array([0.0, 0.0]), np.array([0.0, h]), np.array([1.0, 0.0]), 0.0),
        (np.array([w, 0.0]), np.array([w, h]), np.array([-1.0, 0.0]), 0.0),
    ]
    for wall in scene.walls:
        try:
            a = np.asarray(wall["from"], dtype=np.float64)
            b = np.asarray(wall["to"], dtype=np.float64)
        except (KeyError, TypeError, ValueError):
            continue
        t = float(wall.get("thickness", 0.1))
        faces.append((a, b, np.zeros(2), t / 2.0))  # normal: the side `at` is on
    best: tuple[float, np.ndarray, np.ndarray, np.ndarray] | None = None
    for a, b, normal, half in faces:
        ab = b - a
        length = float(np.hypot(*ab))
        if length == 0.0:
            continue
        d = ab / length
        u = float(np.clip(np.dot(at - a, d), 0.0, length))
        foot = a + u * d
        off = at - foot
        if half > 0.0 or not normal.any():
            nrm = np.array([-d[1], d[0]])
            side = 1.0 if np.dot(off, nrm) >= 0.0 else -1.0
            normal = side * nrm
            foot = foot + normal * half
        dist = float(np.hypot(*(at - foot)))
        if best is None or dist < best[0]:
            best = (dist, foot, d, normal)
    assert best is not None  # the outer wall always gives four faces
    return best[1], best[2], best[3]


def _log_arena(rec: rr.RecordingStream, scene: _Scene) -> None:
    w, h, t = scene.width, scene.height, scene.wall_thickness
    # Outer wall: a closed rectangle through the middle of the wall, outside the inner faces.
    o = t / 2.0
    strips = [scene.flip([[-o, -o], [w + o, -o], [w + o, h + o], [-o, h + o], [-o, -o]])]
    radii = [t / 2.0]
    colors = [scene.wall_color]
    for wall in scene.walls:
        strips.append(scene.flip([wall["from"], wall["to"]]))
        radii.append(float(wall.get("thickness", 0.1)) / 2.0)
        colors.append(_rgb(wall.get("color"), (128, 128, 128)))
    rec.log(
        "arena/walls",
        rr.LineStrips2D(strips, radii=radii, colors=colors, draw_order=_Z_WALLS),
        static=True,
    )

    pillars = [lm for lm in scene.landmarks if lm.get("kind", "pillar") != "card"]
    cards = [lm for lm in scene.landmarks if lm.get("kind") == "card"]
    if pillars:
        rec.log(
            "arena/landmarks/pillars",
            rr.Points2D(
                scene.flip([lm["at"] for lm in pillars]),
                radii=[float(lm.get("radius", 0.1)) for lm in pillars],
                colors=[_rgb(lm.get("color"), (128, 128, 128)) for lm in pillars],
                labels=[str(lm.get("name") or f"pillar {i}") for i, lm in enumerate(pillars)],
                draw_order=_Z_LANDMARKS,
            ),
            static=True,
        )
    if cards:
        card_strips = []
        for lm in cards:
            at = np.asarray(lm["at"], dtype=np.float64)
            foot, along, normal = _nearest_face(scene, at)
            centre = foot + normal * _CARD_RADIUS
            half = float(lm.get("width", 0.5)) / 2.0
            card_strips.append(scene.flip([centre - along * half, centre + along * half]))
        rec.log(
            "arena/landmarks/cards",
            rr.LineStrips2D(
                card_strips,
                radii=_CARD_RADIUS,
                colors=[_rgb(lm.get("color"), (128, 128, 128)) for lm in cards],
                labels=[str(lm.get("name") or f"card {i}") for i, lm in enumerate(cards)],
                draw_order=_Z_LANDMARKS,
            ),
            static=True,
        )

    discs = [z for z in scene.zones if z.get("size") is None]
    rects = [z for z in scene.zones if z.get("size") is not None]
    parts: list[Any] = []

    def kind_rgb(z: dict[str, Any]) -> tuple[int, int, int]:
        return _ZONE_COLORS.get(str(z.get("kind")), (127, 127, 127))

    def label(z: dict[str, Any]) -> str:
        return str(z.get("name") or z.get("kind") or "zone")

    if discs:
        centres = scene.flip([z["at"] for z in discs])
        r = np.array([float(z.get("radius") or 0.25) for z in discs], dtype=np.float32)
        parts.append(
            rr.Points2D(
                centres,
                radii=r,
                colors=[(*kind_rgb(z), _ZONE_FILL_ALPHA) for z in discs],
                labels=[label(z) for z in discs],
                draw_order=_Z_ZONES,
            )
        )
        parts.append(
            rr.Ellipses2D(
                centers=centres,
                half_sizes=np.stack([r, r], axis=1),
                colors=[(*kind_rgb(z), _ZONE_LINE_ALPHA) for z in discs],
                line_radii=rr.components.Radius.ui_points(1.0),
                draw_order=_Z_ZONES,
            )
        )
    if rects:
        parts.append(
            rr.Boxes2D(
                centers=scene.flip([z["at"] for z in rects]),
                sizes=[[float(s) for s in z["size"]] for z in rects],
                colors=[(*kind_rgb(z), _ZONE_LINE_ALPHA) for z in rects],
                labels=[label(z) for z in rects],
                draw_order=_Z_ZONES,
            )
        )
    if parts:
        rec.log("arena/zones", *parts, static=True)


def _log_motion(rec: rr.RecordingStream, run: _Run, scene: _Scene) -> None:
    if run.n == 0:
        return
    idx = _indexes(run.step, run.time)
    r = scene.robot_radius
    xy = run.pose[:, :2]
    heading = run.pose[:, 2]
    pos = scene.flip(xy)

    rec.log(
        "arena/trajectory",
        rr.LineStrips2D(
            [pos],
            radii=rr.components.Radius.ui_points(1.0),
            colors=[(*_lighten(scene.robot_color, 0.6), 160)],
            draw_order=_Z_TRAJECTORY,
        ),
        static=True,
    )
    odo = scene.flip(run.odometry_pose[:, :2])
    rec.log(
        "arena/odometry/trajectory",
        rr.LineStrips2D(
            [odo],
            radii=rr.components.Radius.ui_points(1.0),
            colors=[(230, 120, 20, 130)],
            draw_order=_Z_ODOMETRY_TRAJECTORY,
        ),
        static=True,
    )

    rec.log(
        "arena/robot",
        rr.Points2D.from_fields(radii=r, colors=[scene.robot_color], draw_order=_Z_ROBOT),
        static=True,
    )
    rec.send_columns("arena/robot", idx, rr.Points2D.columns(positions=pos), strict=True)

    rec.log(
        "arena/robot/heading",
        rr.Arrows2D.from_fields(
            radii=max(r * 0.08, 0.005), colors=[(255, 255, 255)], draw_order=_Z_HEADING
        ),
        static=True,
    )
    vec = np.stack([np.cos(heading), -np.sin(heading)], axis=1) * (2.0 * r)
    rec.send_columns(
        "arena/robot/heading",
        idx,
        rr.Arrows2D.columns(origins=pos, vectors=vec.astype(np.float32)),
        strict=True,
    )

    rec.log(
        "arena/odometry/pose",
        rr.Points2D.from_fields(radii=r, colors=[(230, 120, 20, 80)], draw_order=_Z_ODOMETRY),
        static=True,
    )
    rec.send_columns("arena/odometry/pose", idx, rr.Points2D.columns(positions=odo), strict=True)

    for name, values in run.range.items():
        angles = run.range_angles[name].astype(np.float64)
        k = angles.shape[0]
        if k == 0:
            continue
        max_range = run.range_max[name]
        d = values.astype(np.float64)
        d = np.where(np.isfinite(d), d, max_range)
        d = np.clip(d, 0.0, max(max_range, 0.0))
        theta = heading[:, None] + angles[None, :]
        u = np.stack([np.cos(theta), np.sin(theta)], axis=-1)  # (n, k, 2)
        start = xy[:, None, :] + r * u
        end = xy[:, None, :] + (r + d)[..., None] * u
        strips = scene.flip(np.stack([start, end], axis=2).reshape(run.n * k, 2, 2))
        hit = (d < max_range * 0.999).reshape(-1)
        colors = np.where(hit, np.uint32(0xFF3030E6), np.uint32(0xC8C8C85A))
        rec.log(
            f"arena/robot/range/{rr.escape_entity_path_part(name)}",
            rr.LineStrips2D.from_fields(
                radii=rr.components.Radius.ui_points(1.0), draw_order=_Z_RAYS
            ),
            static=True,
        )
        rec.send_columns(
            f"arena/robot/range/{rr.escape_entity_path_part(name)}",
            idx,
            rr.LineStrips2D.columns(strips=strips, colors=colors).partition(np.full(run.n, k)),
            strict=True,
        )


def _series(
    rec: rr.RecordingStream,
    entity: str,
    idx: list[rr.TimeColumn],
    values: np.ndarray,
    name: str,
    color: tuple[int, int, int] | None = None,
) -> None:
    style = (
        rr.SeriesLines(names=name) if color is None else rr.SeriesLines(names=name, colors=[color])
    )
    rec.log(entity, style, static=True)
    rec.send_columns(
        entity, idx, rr.Scalars.columns(scalars=values.astype(np.float64)), strict=True
    )


def _log_plots(rec: rr.RecordingStream, run: _Run) -> None:
    if run.n == 0:
        return
    idx = _indexes(run.step, run.time)
    _series(rec, "plots/command/forward", idx, run.command[:, 0], "forward (m/s)", (31, 119, 180))
    _series(rec, "plots/command/turn", idx, run.command[:, 1], "turn (rad/s)", (255, 127, 14))
    _series(rec, "plots/bump", idx, run.bump.astype(np.float64), "bump", (214, 39, 40))


def _log_panoramas(rec: rr.RecordingStream, run: _Run, panorama_every: int | None) -> None:
    m = run.frames.shape[0]
    if m == 0:
        return
    keep = np.arange(m)
    if panorama_every is not None and panorama_every > 1:
        chosen = []
        last: int | None = None
        for i in np.argsort(run.frame_steps, kind="stable"):
            s = int(run.frame_steps[i])
            if last is None or s - last >= panorama_every:
                chosen.append(i)
                last = s
        keep = np.sort(np.asarray(chosen, dtype=np.int64))
    frames = np.ascontiguousarray(run.frames[keep])
    steps = run.frame_steps[keep]
    _, rows, cols, _ = frames.shape
    fmt = rr.components.ImageFormat(
        width=cols, height=rows, color_model="RGB", channel_datatype="U8"
    )
    rec.log("camera/panorama", rr.Image.from_fields(format=fmt), static=True)
    rec.send_columns(
        "camera/panorama",
        _indexes(steps, run.times_at(steps)),
        rr.Image.columns(buffer=frames.reshape(len(keep), -1)),
        strict=True,
    )


def _tensor_rows(data: np.ndarray) -> pa.Array:
    """One 1-D float32 ``TensorData`` per row of ``data``, as one Arrow array (vectorised).

    ``rr.components.TensorDataBatch`` refuses batches, and building one row at a time costs
    ~0.2 ms a row; this builds the same array at once, and checks its first row against
    rerun's own encoding (falling back to row by row if they ever differ).
    """
    rows, width = data.shape
    data = np.ascontiguousarray(data, dtype=np.float32)
    ref = rr.components.TensorDataBatch(data[0]).as_arrow_array()
    struct_t = ref.type
    buffer_t = struct_t.field("buffer").type
    try:
        f32 = next(i for i, f in enumerate(buffer_t) if f.name == "F32")
        code = buffer_t.type_codes[f32]
        offsets = pa.array(np.arange(rows + 1, dtype=np.int32))
        shape = pa.ListArray.from_arrays(
            offsets, pa.array(np.full(rows, width, dtype=np.uint64)), type=struct_t.field(0).type
        )
        names = pa.nulls(rows, struct_t.field("names").type)
        children = [
            pa.ListArray.from_arrays(
                pa.array(np.arange(rows + 1, dtype=np.int32) * width),
                pa.array(data.reshape(-1)),
                type=f.type,
            )
            if i == f32
            else pa.array([], type=f.type)
            for i, f in enumerate(buffer_t)
        ]
        type_ids = pa.array(np.full(rows, code, dtype=np.int8))
        value_offsets = pa.array(np.arange(rows, dtype=np.int32))
        buffer = pa.Array.from_buffers(
            buffer_t,
            rows,
            [None, type_ids.buffers()[1], value_offsets.buffers()[1]],
            children=children,
        )
        out = pa.StructArray.from_arrays([shape, names, buffer], fields=list(struct_t))
        if out.slice(0, 1).equals(ref):
            return out
    except (StopIteration, KeyError, pa.ArrowException, ValueError, TypeError):
        pass
    return pa.concat_arrays([rr.components.TensorDataBatch(row).as_arrow_array() for row in data])


def _log_channels(rec: rr.RecordingStream, run: _Run) -> None:
    for name, (steps, data) in run.channels.items():
        rows, width = data.shape
        if rows == 0 or width == 0:
            continue
        idx = _indexes(steps, run.times_at(steps))
        part = rr.escape_entity_path_part(name)
        if width <= MAX_SERIES_WIDTH:
            for i in range(width):
                _series(rec, f"plots/brain/{part}/{i}", idx, data[:, i], f"{name}[{i}]")
        else:
            column = rr.ComponentColumn(
                rr.BarChart.descriptor_values(), _ArrowBatch(_tensor_rows(data))
            )
            rec.send_columns(f"brain/{part}", idx, [column], strict=True)


def _event_text(name: str, value: float, scene: _Scene) -> str:
    text = f"{name} = {value:g}"
    if name.startswith("zone.") and float(value).is_integer():
        z = int(value)
        if 0 <= z < len(scene.zones):
            zone = scene.zones[z]
            what = str(zone.get("kind", "zone"))
            if zone.get("name"):
                what += f" '{zone['name']}'"
            text += f" ({what})"
    return text


def _log_events(rec: rr.RecordingStream, run: _Run, scene: _Scene) -> None:
    if not run.events:
        return
    steps = np.array([e[0] for e in run.events], dtype=np.int64)
    text = [_event_text(name, value, scene) for _, name, value in run.events]
    rec.send_columns(
        "events",
        _indexes(steps, run.times_at(steps)),
        rr.TextLog.columns(text=text, level=["INFO"] * len(text)),
        strict=True,
    )


# --------------------------------------------------------------------------------------------
# Blueprint
# --------------------------------------------------------------------------------------------


def _default_blueprint(run: _Run, scene: _Scene) -> rrb.Blueprint:
    margin = max(scene.wall_thickness, 0.05) + 0.1
    top_down = rrb.Spatial2DView(
        origin="arena",
        name=f"arena: {scene.name}",
        background=list(scene.floor_color),
        visual_bounds=rrb.VisualBounds2D(
            x_range=[-margin, scene.width + margin], y_range=[-margin, scene.height + margin]
        ),
    )
    side: list[Any] = []
    shares: list[float] = []
    if run.frames.shape[0] > 0:
        side.append(rrb.Spatial2DView(origin="camera", name="panorama"))
        shares.append(1.0)
    side.append(rrb.TimeSeriesView(origin="plots", name="plots"))
    shares.append(2.0)
    wide = [name for name, (_, data) in run.channels.items() if data.shape[1] > MAX_SERIES_WIDTH]
    if wide:
        charts = [
            rrb.BarChartView(origin=f"brain/{rr.escape_entity_path_part(n)}", name=n) for n in wide
        ]
        side.append(charts[0] if len(charts) == 1 else rrb.Tabs(*charts))
        shares.append(1.0)
    if run.events:
        side.append(rrb.TextLogView(origin="events", name="events"))
        shares.append(0.7)
    fps = 1.0 / run.dt if run.dt > 0 and math.isfinite(run.dt) else None
    return rrb.Blueprint(
        rrb.Horizontal(top_down, rrb.Vertical(*side, row_shares=shares), column_shares=[3, 2]),
        rrb.TimePanel(timeline="step", fps=fps),
        collapse_panels=False,
    )
