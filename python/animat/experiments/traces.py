"""Joining the traces of an experiment's phases into one (for one recording)."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["JoinedTrace", "concat_traces"]


class JoinedTrace:
    """A trace-like object (the attributes of `animat.Trace`) made of several traces."""

    def __init__(self, **fields: Any) -> None:
        self._steps: dict[str, np.ndarray] = fields.pop("channel_step_map")
        self.__dict__.update(fields)

    def __len__(self) -> int:
        return len(self.step)

    def channel_steps(self, name: str) -> np.ndarray:
        """Steps at which channel `name` was written."""
        return self._steps[name]


def concat_traces(traces: list[Any]) -> JoinedTrace:
    """One trace-like object holding `traces` one after the other (same world).

    Step indices keep counting across phases (the world's step counter does), so the
    phases follow each other on the recording's `step` timeline.
    """
    if not traces:
        raise ValueError("concat_traces: no traces")
    first = traces[0]

    def cat(name: str) -> np.ndarray:
        return np.concatenate([getattr(t, name) for t in traces])

    ranges = {k: np.concatenate([t.range[k] for t in traces if k in t.range]) for k in first.range}
    frames = [t.frames for t in traces if len(t.frames)]
    channels: dict[str, Any] = {}
    steps: dict[str, np.ndarray] = {}
    for name in first.channels:
        rows: list[np.ndarray] = []
        at: list[np.ndarray] = []
        for t in traces:
            if name not in t.channels:
                continue
            c = t.channels[name]
            rows.extend(list(c) if isinstance(c, list) else list(np.asarray(c)))
            at.append(t.channel_steps(name))
        widths = {len(r) for r in rows}
        channels[name] = np.vstack(rows).astype(np.float32) if len(widths) == 1 else rows
        steps[name] = np.concatenate(at)
    return JoinedTrace(
        brain=first.brain,
        dt=first.dt,
        step=cat("step"),
        time=cat("time"),
        pose=cat("pose"),
        odometry_pose=cat("odometry_pose"),
        command=cat("command"),
        bump=cat("bump"),
        range=ranges,
        range_angles=dict(first.range_angles),
        range_max=dict(first.range_max),
        frame_steps=np.concatenate([t.frame_steps for t in traces]),
        frames=np.concatenate(frames) if frames else first.frames,
        channels=channels,
        events=[e for t in traces for e in t.events],
        channel_step_map=steps,
    )
