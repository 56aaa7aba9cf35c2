"""`animat.record`: a run logged to an .rrd file and read back with rerun's own reader."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

import animat

STEPS = 300
CAMERA_EVERY = 50


@pytest.fixture(scope="module")
def arena() -> Any:
    return animat.Arena.preset("open-field")


@pytest.fixture(scope="module")
def trace(arena: Any) -> Any:
    world = animat.World(arena, seed=1)
    return animat.simulate(world, animat.RandomWalk(seed=1), STEPS, camera_every=CAMERA_EVERY)


@pytest.fixture(scope="module")
def rrd(trace: Any, arena: Any, tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("rrd")
    path = animat.record(trace, arena, path=folder / "run.rrd")
    assert path == folder / "run.rrd"
    return path


class Entity:
    """What the file holds for one entity path."""

    def __init__(self) -> None:
        self.static_rows = 0
        self.rows = 0
        self.steps: set[int] = set()
        self.batches: list[pa.RecordBatch] = []
        self.static: list[pa.RecordBatch] = []

    def static_value(self, name: str) -> Any:
        """The static value of a component (its one row)."""
        for rb in self.static:
            if name in rb.schema.names:
                return rb.column(name).to_pylist()[0]
        raise KeyError(name)

    def column(self, name: str) -> list[Any]:
        """All values of a column over the entity's temporal chunks, sorted by step."""
        rows = []
        for rb in self.batches:
            if name in rb.schema.names and "step" in rb.schema.names:
                steps, values = rb.column("step").to_pylist(), rb.column(name).to_pylist()
                rows.extend(zip(steps, values, strict=True))
        return [v for _, v in sorted(rows, key=lambda r: r[0])]


def read_rrd(path: Path) -> dict[str, Entity]:
    """Every entity of the file's (first) recording, keyed by path without the leading '/'."""
    reader = RrdReader(path)
    assert len(reader.recordings()) == 1
    out: dict[str, Entity] = defaultdict(Entity)
    for chunk in reader.stream():
        entity = out[chunk.entity_path.lstrip("/")]
        if chunk.is_static:
            entity.static_rows += chunk.num_rows
            entity.static.append(chunk.to_record_batch())
            continue
        entity.rows += chunk.num_rows
        rb = chunk.to_record_batch()
        entity.batches.append(rb)
        if "step" in rb.schema.names:
            entity.steps.update(rb.column("step").to_pylist())
    return dict(out)


def test_entities_steps_and_frames(rrd: Path) -> None:
    entities = read_rrd(rrd)
    for path in (
        "arena/walls",
        "arena/robot",
        "arena/robot/range/ir",
        "camera/panorama",
        "plots/command/forward",
    ):
        assert path in entities, f"{path} missing; the file has {sorted(entities)}"
    assert entities["arena/walls"].static_rows >= 1
    assert len(entities["arena/robot"].steps) == STEPS
    assert entities["arena/robot"].steps == set(range(STEPS))
    assert len(entities["arena/robot/range/ir"].steps) == STEPS
    assert entities["camera/panorama"].rows == STEPS // CAMERA_EVERY == 6
    assert entities["camera/panorama"].steps == set(range(0, STEPS, CAMERA_EVERY))


def test_no_tmp_file_left(rrd: Path) -> None:
    assert rrd.exists()
    assert [p.name for p in rrd.parent.iterdir()] == ["run.rrd"]


def test_no_tmp_file_left_in_tmp_path(trace: Any, arena: Any, tmp_path: Path) -> None:
    animat.record(trace, arena, path=tmp_path / "run.rrd")
    assert not list(tmp_path.glob("*.tmp"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.rrd"]


def test_blueprint_and_timelines(rrd: Path) -> None:
    reader = RrdReader(rrd)
    assert len(reader.blueprints()) == 1
    robot = read_rrd(rrd)["arena/robot"]
    names = robot.batches[0].schema.names
    assert "step" in names and "time" in names


def test_positions_are_logged_in_world_coordinates(rrd: Path, trace: Any, arena: Any) -> None:
    positions = np.array([p[0] for p in read_rrd(rrd)["arena/robot"].column("Points2D:positions")])
    assert positions.shape == (STEPS, 2)
    np.testing.assert_allclose(positions, trace.pose[:, :2], atol=1e-5)


def test_the_view_flips_y_for_display_only(rrd: Path, arena: Any) -> None:
    height = arena.to_dict()["arena"]["size"][1]
    flip = read_rrd(rrd)["arena"]
    (translation,) = flip.static_value("Transform3D:translation")
    assert translation == pytest.approx([0.0, height, 0.0])
    (m,) = flip.static_value("Transform3D:mat3x3")
    m = np.asarray(m, dtype=np.float64).reshape(3, 3)
    np.testing.assert_allclose(np.abs(m), np.eye(3))
    assert np.linalg.det(m) == pytest.approx(-1.0)


def test_heading_arrow_in_world_coordinates(rrd: Path, trace: Any, arena: Any) -> None:
    radius = arena.to_dict()["robot"]["radius"]
    vectors = np.array(
        [v[0] for v in read_rrd(rrd)["arena/robot/heading"].column("Arrows2D:vectors")]
    )
    heading = trace.pose[:, 2]
    expected = 2 * radius * np.stack([np.cos(heading), np.sin(heading)], axis=1)
    np.testing.assert_allclose(vectors, expected, atol=1e-5)


def test_static_arena(rrd: Path, arena: Any) -> None:
    d = arena.to_dict()
    entities = read_rrd(rrd)
    walls = entities["arena/walls"].static_value("LineStrips2D:strips")
    assert len(walls) == 1 + len(d["walls"])  # the outer wall, then each [[walls]] entry
    cards = [lm for lm in d["landmarks"] if lm["kind"] == "card"]
    pillars = [lm for lm in d["landmarks"] if lm["kind"] == "pillar"]
    strips = entities["arena/landmarks/cards"].static_value("LineStrips2D:strips")
    assert len(strips) == len(cards)
    for card, strip in zip(cards, strips, strict=True):
        (x0, y0), (x1, y1) = strip
        assert np.hypot(x1 - x0, y1 - y0) == pytest.approx(card["width"], abs=1e-4)
        centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
        assert np.hypot(*(centre - card["at"])) < 0.1  # on the wall face, just inside
    centres = entities["arena/landmarks/pillars"].static_value("Points2D:positions")
    assert len(centres) == len(pillars)
    assert "arena/zones" in entities


def test_rays_one_strip_per_reading(rrd: Path, trace: Any) -> None:
    strips = read_rrd(rrd)["arena/robot/range/ir"].column("LineStrips2D:strips")
    k = trace.range["ir"].shape[1]
    assert len(strips) == STEPS
    assert all(len(s) == k for s in strips)
    # Each ray runs from the body surface to the reading: its length is the reading.
    first = np.array(strips[0], dtype=np.float64)
    lengths = np.linalg.norm(first[:, 1] - first[:, 0], axis=1)
    np.testing.assert_allclose(lengths, trace.range["ir"][0], atol=1e-4)


def test_panorama_pixels_round_trip(rrd: Path, trace: Any) -> None:
    buffers = read_rrd(rrd)["camera/panorama"].column("Image:buffer")
    assert len(buffers) == 6
    first = np.asarray(buffers[0][0], dtype=np.uint8)
    np.testing.assert_array_equal(first, trace.frames[0].reshape(-1))


def test_panorama_every_subsamples(trace: Any, arena: Any, tmp_path: Path) -> None:
    # A numpy integer is an integer ("must be an integer of at least 1, got np.int64(100)").
    for every in (100, np.int64(100)):
        path = animat.record(trace, arena, path=tmp_path / "sub.rrd", panorama_every=every)
        assert read_rrd(path)["camera/panorama"].steps == {0, 100, 200}


def test_no_target_raises(trace: Any, arena: Any, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="give path=, spawn=True or connect=URL"):
        animat.record(trace, arena)
    assert not list(tmp_path.iterdir())


def _duck(trace: Any, **changes: Any) -> SimpleNamespace:
    """A duck-typed copy of `trace` with some fields replaced (or removed, given None)."""
    fields = {
        name: getattr(trace, name)
        for name in (
            "brain",
            "dt",
            "step",
            "time",
            "pose",
            "odometry_pose",
            "command",
            "bump",
            "range",
            "range_angles",
            "range_max",
            "frame_steps",
            "frames",
            "channels",
            "channel_steps",
            "events",
        )
    }
    fields.update(changes)
    return SimpleNamespace(**{k: v for k, v in fields.items() if v is not None})


def test_duck_typed_trace_is_accepted(trace: Any, arena: Any, tmp_path: Path) -> None:
    path = animat.record(_duck(trace), arena, path=tmp_path / "duck.rrd")
    assert len(read_rrd(path)["arena/robot"].steps) == STEPS


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("pose", lambda t: t.pose[:-1]),
        ("command", lambda t: t.command[:, :1]),
        ("bump", lambda t: t.bump[:10]),
        ("range", lambda t: {"ir": t.range["ir"][:, :3]}),
        ("frames", lambda t: t.frames[:2]),
    ],
)
def test_bad_trace_names_the_field(
    trace: Any, arena: Any, tmp_path: Path, field: str, value: Any
) -> None:
    bad = _duck(trace, **{field: value(trace)})
    with pytest.raises(ValueError, match=field):
        animat.record(bad, arena, path=tmp_path / "bad.rrd")
    assert not list(tmp_path.iterdir())


def test_missing_field_is_named(trace: Any, arena: Any, tmp_path: Path) -> None:
    bad = _duck(trace)
    del bad.odometry_pose
    with pytest.raises(ValueError, match="odometry_pose"):
        animat.record(bad, arena, path=tmp_path / "bad.rrd")


def test_channel_of_changing_width_is_a_bar_chart(trace: Any, arena: Any, tmp_path: Path) -> None:
    rows = [np.arange(1, w + 1, dtype=np.float32) * w for w in (1, 2, 3)]
    steps = np.array([3, 40, 200], dtype=np.int64)
    duck = _duck(trace, channels={"varying": rows}, channel_steps=lambda name: steps)
    path = animat.record(duck, arena, path=tmp_path / "varying.rrd")
    entities = read_rrd(path)
    assert not [e for e in entities if e.startswith("plots/brain/")]
    chart = entities["brain/varying"]
    assert chart.steps == {3, 40, 200}
    tensors = [row[0] for row in chart.column("BarChart:values")]
    assert [t["shape"] for t in tensors] == [[1], [2], [3]]
    for tensor, row in zip(tensors, rows, strict=True):
        np.testing.assert_array_equal(np.asarray(tensor["buffer"], dtype=np.float32), row)


@pytest.mark.parametrize(
    "options, field",
    [
        ({"panorama_every": 1.5}, "panorama_every"),  # was truncated to 1
        ({"panorama_every": float("nan")}, "panorama_every"),  # "cannot convert float NaN"
        ({"panorama_every": True}, "panorama_every"),
        ({"panorama_every": np.int64(0)}, "panorama_every"),
        ({"path": ""}, "path"),  # "PosixPath('.') has an empty name"
        ({"blueprint": "x"}, "blueprint"),  # an AttributeError
    ],
)
def test_bad_record_options_name_their_field(tmp_path, options, field):
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    trace = animat.simulate(w, animat.RandomWalk(), 5)
    kw = {"path": tmp_path / "r.rrd", **options}
    with pytest.raises(animat.ParameterError) as e:
        animat.record(trace, w.arena, **kw)
    assert e.value.field == field


def test_a_path_that_cannot_be_written_is_an_io_error_naming_it(tmp_path):
    # Rerun's file sink raised a bare RuntimeError after the whole run was logged.
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    trace = animat.simulate(w, animat.RandomWalk(), 5)
    (tmp_path / "a-file").write_text("")
    # A path under a file said "(File exists)".
    under_a_file = tmp_path / "a-file" / "r.rrd"
    for bad, why in ((under_a_file, "a-file is a file, not a folder"), (tmp_path, "")):
        with pytest.raises(animat.AnimatIOError, match=f"cannot write the recording.*{why}") as e:
            animat.record(trace, w.arena, path=bad)
        assert e.value.field == "path"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file"]
    assert animat.record(trace, w.arena, path=tmp_path / "new" / "r.rrd").stat().st_size > 0


def test_a_bad_connect_url_is_refused_before_anything_runs(tmp_path, monkeypatch):
    # Rerun's gRPC sink raised a bare RuntimeError ('invalid endpoint "bogus"'), and
    # animat.run only reached it after the whole simulation, losing the run folder.
    w = animat.World(animat.Arena.preset("open-field"), seed=0)
    trace = animat.simulate(w, animat.RandomWalk(), 5)
    for bad in ("not a url", "http://127.0.0.1:9876/proxy", "rerun+http://h:9876/x", 5):
        with pytest.raises(animat.ParameterError, match="rerun\\+http://127.0.0.1:9876/proxy") as e:
            animat.record(trace, w.arena, path=tmp_path / "r.rrd", connect=bad)
        assert e.value.field == "connect"
    from animat.experiments.runner import Run

    monkeypatch.setattr(Run, "simulate", lambda *a, **k: pytest.fail("the run started"))
    with pytest.raises(animat.ParameterError, match="not a Rerun gRPC URL") as e:
        animat.run("explore", connect="bogus", out=tmp_path / "run", progress=False)
    assert e.value.field == "connect"
    assert list(tmp_path.iterdir()) == []
