"""Reading and checking `record`'s inputs: a trace into a `_Run`, an arena into a `_Scene`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

#: A brain export's rows: (rows, width) float32, or a list of 1-D float32 rows when its width
#: changes between rows (as ``Trace.channels`` gives such an export).
_ChannelRows = npt.NDArray[np.float32] | list[npt.NDArray[np.float32]]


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
    channels: dict[str, tuple[npt.NDArray[np.int64], _ChannelRows]]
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
    outline: list[list[float]] | None = None
    landmarks: list[dict[str, Any]] = field(default_factory=list)
    zones: list[dict[str, Any]] = field(default_factory=list)
    robot_radius: float = 0.15
    robot_color: tuple[int, int, int] = (40, 70, 200)

    def points(self, xy: npt.ArrayLike) -> npt.NDArray[np.float32]:
        """Arena coordinates as logged: unchanged (metres, y north), as float32."""
        return np.asarray(xy, dtype=np.float32)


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


def _channel_rows(data: Any, name: str) -> _ChannelRows:
    """A brain export as a (rows, width) array or, if its width changes, a list of 1-D rows.

    Only a list (or tuple) of 1-D rows that do not all have the same width is kept as a list;
    anything else must be a 2-D array, else the error names the field.
    """
    if isinstance(data, list | tuple) and data:
        try:
            rows = [np.asarray(row, dtype=np.float32) for row in data]
        except (TypeError, ValueError):
            rows = []
        if rows and all(r.ndim == 1 for r in rows) and len({r.shape[0] for r in rows}) > 1:
            return rows
    return _array(data, name, np.float32, (None, None))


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

    channels: dict[str, tuple[np.ndarray, _ChannelRows]] = {}
    channels_d = _get(trace, "channels")
    if not isinstance(channels_d, Mapping):
        raise ValueError("record: trace.channels is not a dict")
    channel_steps = _get(trace, "channel_steps") if channels_d else None
    for name, data in channels_d.items():
        d = _channel_rows(data, f"channels[{name!r}]")
        try:
            s = channel_steps(name)  # type: ignore[misc]
        except Exception as e:  # any failure of the duck-typed accessor
            raise ValueError(f"record: trace.channel_steps({name!r}) failed: {e}") from e
        s = _array(s, f"channel_steps({name!r})", np.int64, (len(d),))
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
        outline=[list(map(float, p)) for p in room["outline"]] if room.get("outline") else None,
        landmarks=[dict(x) for x in d.get("landmarks") or []],
        zones=[dict(x) for x in d.get("zones") or []],
        robot_radius=float(robot.get("radius", 0.15)),
        robot_color=_rgb(robot.get("color"), (40, 70, 200)),
    )
