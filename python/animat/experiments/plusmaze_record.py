"""The Rerun recording of `animat run plus-maze`: for every trial, the camera view of
each look, its C2 and IT, every hippocampal area as an image on the network's cycle
timeline, the summed Mhdg and the decoded direction."""

from __future__ import annotations

import os
import uuid
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["AREAS", "Recorder"]

#: The areas logged at every cycle.
AREAS = ["IT", "ANT", "ECII&III", "DG", "CA3", "CA1", "ECV", "Mhdg"]


class Recorder:
    """Logs as the experiment goes; `close()` writes the `.rrd` file atomically."""

    def __init__(
        self,
        path: str | os.PathLike[str] | None,
        *,
        spawn: bool = False,
        connect: str | None = None,
    ) -> None:
        import rerun as rr

        self.rr = rr
        self.rec = rr.RecordingStream(
            "animat", recording_id=str(uuid.uuid4()), send_properties=True
        )
        sinks: list[Any] = []
        self.final = Path(path) if path is not None else None
        self.tmp: Path | None = None
        if self.final is not None:
            self.final.parent.mkdir(parents=True, exist_ok=True)
            self.tmp = self.final.with_name(f"{self.final.name}.{uuid.uuid4().hex[:8]}.tmp")
            sinks.append(rr.FileSink(self.tmp))
        if spawn:
            rr.spawn(port=9876, connect=False, recording=self.rec)
            sinks.append(rr.GrpcSink("rerun+http://127.0.0.1:9876/proxy"))
        if connect is not None:
            sinks.append(rr.GrpcSink(connect))
        self.rec.set_sinks(*sinks)
        self.rec.send_recording_name("plus-maze · HippocampusBrain")

    def _at(self, cycle: int, trial: int) -> None:
        self.rec.set_time("cycle", sequence=int(cycle))
        self.rec.set_time("trial", sequence=int(trial))

    def view(self, brain: Any, image: np.ndarray, trial: int, what: str, heading: float) -> None:
        """One look (or the close view at the reward): the camera, C2, IT and the cycles."""
        rr = self.rr
        cycles = brain.take_cycles()
        first = cycles[0][0] if cycles else brain.cycle_count
        self._at(first, trial)
        self.rec.log("camera", rr.Image(np.ascontiguousarray(image)))
        self.rec.log("look", rr.TextLog(f"trial {trial}: {what}, heading {heading:.0f}°"))
        c2 = np.asarray(brain.c2, dtype=np.float32)
        side = int(np.ceil(np.sqrt(max(len(c2), 1))))
        grid = np.zeros(side * side, dtype=np.float32)
        grid[: len(c2)] = c2
        self.rec.log("vision/C2", rr.Tensor(grid.reshape(side, side)))
        for cycle, areas in cycles:
            self._at(cycle, trial)
            for name, act in areas.items():
                entity = "network/" + name.replace("&", "and")
                self.rec.log(entity, rr.Tensor(np.asarray(act, dtype=np.float32)))
            if "Mhdg" in areas:
                self.rec.log(
                    "motor/Mhdg", rr.BarChart(np.asarray(areas["Mhdg"], np.float32).ravel())
                )

    def decision(self, brain: Any, d: dict[str, Any], trial: int) -> None:
        rr = self.rr
        self._at(brain.cycle_count, trial)
        self.rec.log("motor/Mhdg_sum", rr.BarChart(np.asarray(d["mhdg"], np.float32)))
        if d["decoded"] is not None:
            self.rec.log("motor/decoded", rr.Scalars(float(d["decoded"])))
        self.rec.log("motor/chosen", rr.Scalars(float(d["heading"])))

    def outcome(self, brain: Any, trial: int, found: bool, end: str | None) -> None:
        rr = self.rr
        self._at(brain.cycle_count, trial)
        self.rec.log("reward", rr.Scalars(1.0 if found else -1.0))
        self.rec.log(
            "look", rr.TextLog(f"trial {trial}: {end} — {'found' if found else 'nothing'}")
        )

    def close(self) -> Path | None:
        self.rec.flush(timeout_sec=10.0)
        self.rec.disconnect()
        if self.tmp is not None and self.final is not None:
            os.replace(self.tmp, self.final)
        return self.final
