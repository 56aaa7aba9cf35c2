"""What the logging modules share: the two timelines and the draw order of the arena view."""

from __future__ import annotations

import shutil
import sys
import warnings
from pathlib import Path

import numpy as np
import rerun as rr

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


def _indexes(steps: np.ndarray, times: np.ndarray) -> list[rr.TimeColumn]:
    return [
        rr.TimeColumn("step", sequence=np.asarray(steps, dtype=np.int64)),
        rr.TimeColumn("time", duration=np.asarray(times, dtype=np.float64)),
    ]


def _viewer() -> str | None:
    """The Rerun viewer: on PATH, or beside the interpreter (a virtual environment's
    `bin/`, where rerun-sdk installs it, need not be on PATH)."""
    found = shutil.which("rerun")
    if found:
        return found
    beside = Path(sys.executable).with_name("rerun")
    return str(beside) if beside.is_file() else None


def spawn_viewer(rec: rr.RecordingStream, port: int) -> bool:
    """Starts a viewer for `rec` on `port`; without one, warns and goes on (the run and
    its recording file are not lost). Returns whether a viewer was started."""
    exe = _viewer()
    if exe is None:
        warnings.warn(
            "no Rerun viewer found on PATH or beside the interpreter; the run goes on "
            "without one (open its recording.rrd later)",
            RuntimeWarning,
            stacklevel=3,
        )
        return False
    try:
        rr.spawn(port=port, connect=False, recording=rec, executable_path=exe)
    except Exception as e:  # the viewer failed to start: keep the run
        warnings.warn(f"could not start the Rerun viewer {exe}: {e}", RuntimeWarning, stacklevel=3)
        return False
    return True


def check_connect(url: object) -> None:
    """Refuses a `connect` URL Rerun would not stream to, as a `ParameterError` on
    `connect`, before anything runs (Rerun's gRPC sink raised a bare RuntimeError, after
    the run). Parsing the URL opens no connection."""
    from animat.config import parameter_error

    example = "rerun+http://127.0.0.1:9876/proxy"
    if not isinstance(url, str):
        raise parameter_error("connect", f"must be a URL string such as {example}, got {url!r}")
    try:
        rr.GrpcSink(url)
    except (RuntimeError, ValueError) as e:
        reason = str(e).removeprefix(f"invalid endpoint {url!r}: ")
        reason = reason.removeprefix(f'invalid endpoint "{url}": ')
        raise parameter_error(
            "connect",
            f"{url!r} is not a Rerun gRPC URL ({reason}); give one such as {example} "
            "(its path is /proxy)",
        ) from None
