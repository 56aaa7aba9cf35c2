"""Time series, brain exports, events and camera panoramas."""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import rerun as rr

from animat.recording._common import _indexes
from animat.recording._inputs import _ChannelRows, _Run, _Scene

#: Brain exports at most this wide become one scalar series per element; wider ones, and those
#: whose width changes between rows, a bar chart.
MAX_SERIES_WIDTH = 8


def _bar_chart(data: _ChannelRows) -> bool:
    """Whether a brain export is logged as a bar chart (wide, or of changing width)."""
    return not isinstance(data, np.ndarray) or data.shape[1] > MAX_SERIES_WIDTH


class _ArrowBatch:
    """A ready-made Arrow array that `rr.ComponentColumn` can partition."""

    def __init__(self, array: pa.Array) -> None:
        self._array = array

    def as_arrow_array(self) -> pa.Array:
        return self._array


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


def _tensor_rows(data: _ChannelRows) -> pa.Array:
    """One 1-D float32 ``TensorData`` per row of ``data``, as one Arrow array (vectorised).

    ``data`` is a (rows, width) array or a list of 1-D rows, each then of its own width.
    ``rr.components.TensorDataBatch`` refuses batches, and building one row at a time costs
    ~0.2 ms a row; this builds the same array at once, and checks its first row against
    rerun's own encoding (falling back to row by row if they ever differ).
    """
    if isinstance(data, np.ndarray):
        rows, width = data.shape
        data = np.ascontiguousarray(data, dtype=np.float32)
        widths = np.full(rows, width, dtype=np.uint64)
        flat = data.reshape(-1)
    else:
        rows = len(data)
        widths = np.array([row.shape[0] for row in data], dtype=np.uint64)
        flat = np.concatenate(data).astype(np.float32, copy=False)
    value_ends = np.zeros(rows + 1, dtype=np.int32)
    value_ends[1:] = np.cumsum(widths)
    ref = rr.components.TensorDataBatch(data[0]).as_arrow_array()
    struct_t = ref.type
    buffer_t = struct_t.field("buffer").type
    try:
        f32 = next(i for i, f in enumerate(buffer_t) if f.name == "F32")
        code = buffer_t.type_codes[f32]
        offsets = pa.array(np.arange(rows + 1, dtype=np.int32))
        shape = pa.ListArray.from_arrays(offsets, pa.array(widths), type=struct_t.field(0).type)
        names = pa.nulls(rows, struct_t.field("names").type)
        children = [
            pa.ListArray.from_arrays(pa.array(value_ends), pa.array(flat), type=f.type)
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
        # A list of rows (the width changes) always has some: at least two widths differ.
        if isinstance(data, np.ndarray) and (data.shape[0] == 0 or data.shape[1] == 0):
            continue
        idx = _indexes(steps, run.times_at(steps))
        part = rr.escape_entity_path_part(name)
        if _bar_chart(data):
            column = rr.ComponentColumn(
                rr.BarChart.descriptor_values(), _ArrowBatch(_tensor_rows(data))
            )
            rec.send_columns(f"brain/{part}", idx, [column], strict=True)
        else:
            for i in range(data.shape[1]):
                _series(rec, f"plots/brain/{part}/{i}", idx, data[:, i], f"{name}[{i}]")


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
