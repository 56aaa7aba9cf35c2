"""What the logging modules share: the two timelines and the draw order of the arena view."""

from __future__ import annotations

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
