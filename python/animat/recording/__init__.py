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
    brain/<name>                  BarChart: brain export ``<name>`` when wider than 8, or when
                                  its width changes between rows (each row its own bars)
    events                        TextLog: ``<name> = <value>`` (zone events name the zone)

Coordinates
-----------
The arena uses math coordinates (x east, y north, heading counter-clockwise from +x), and
everything under ``arena/`` is logged in them, unchanged: what is read back from the file is
the trace's own numbers. Rerun's 2-D views draw y downwards, so the ``arena`` entity carries
one static ``Transform3D`` (y -> h - y, h the arena height) that the top-down view (origin
``/``) applies for display only: the map shows north up, and the data stay in world
coordinates.

The default blueprint puts the top-down ``arena`` view (floor-coloured background) beside a
column holding the panorama, the time series under ``plots``, the event log and, if any, a
bar chart per wide brain export; the time panel shows the ``step`` timeline played at 1/dt.
"""

from __future__ import annotations

import os
import uuid
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from animat._animat import AnimatIOError
from animat.config import parameter_error
from animat.recording._arena import _log_arena
from animat.recording._blueprint import _default_blueprint
from animat.recording._common import check_connect, spawn_viewer
from animat.recording._inputs import _read_arena, _read_trace, _Run, _Scene
from animat.recording._motion import _log_motion
from animat.recording._plots import _log_channels, _log_events, _log_panoramas, _log_plots
from animat.runfolder import file_in_the_way

__all__ = ["record"]

_DEFAULT_PORT = 9876
_FLUSH_TIMEOUT_S = 120.0


def _writable(final: Path, tmp: Path) -> None:
    """Refuses a recording path that cannot be written, before anything is logged (Rerun's
    file sink reported it as a bare RuntimeError at the end)."""
    try:
        if final.is_dir():
            raise IsADirectoryError("is a directory")
        final.parent.mkdir(parents=True, exist_ok=True)
        tmp.open("xb").close()
    except OSError as e:
        blocker = file_in_the_way(final)
        why = f"{blocker} is a file, not a folder" if blocker is not None else e.strerror or e
        err = AnimatIOError(f"{final}: cannot write the recording here ({why})")
        err.field = "path"
        raise err from None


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
    extra: Callable[[rr.RecordingStream, Callable[[Any], Any]], None] | None = None,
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
        If no target is given or an option is bad (an ``animat.ParameterError`` naming
        it), or if ``trace`` or ``arena`` lack a field or have inconsistent shapes (the
        message names the field).
    animat.AnimatIOError
        If ``path`` cannot be written (checked before anything is logged).
    ConnectionError
        If streaming to a viewer was the only target and the viewer could not be reached.
    """
    if path is None and not spawn and connect is None:
        raise parameter_error("path", "record: give path=, spawn=True or connect=URL")
    if path is not None and not str(path).strip():
        raise parameter_error("path", f"must name an .rrd file, got {str(path)!r}")
    if panorama_every is not None:  # a numpy integer too, not a bool or a float
        integer = isinstance(panorama_every, (int, np.integer)) and not isinstance(
            panorama_every, (bool, np.bool_)
        )
        if not integer or panorama_every < 1:
            raise parameter_error(
                "panorama_every", f"must be an integer of at least 1, got {panorama_every!r}"
            )
        panorama_every = int(panorama_every)
    if connect is not None:
        check_connect(connect)
    if not isinstance(blueprint, (bool, rrb.Blueprint)) and blueprint is not None:
        raise parameter_error(
            "blueprint", f"must be True, False or a rerun Blueprint, got {blueprint!r}"
        )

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
        tmp = final.with_name(f"{final.name}.{uuid.uuid4().hex[:8]}.tmp")
        _writable(final, tmp)
        sinks.append(rr.FileSink(tmp))
    if spawn and spawn_viewer(rec, _DEFAULT_PORT):
        grpc_urls.append(f"rerun+http://127.0.0.1:{_DEFAULT_PORT}/proxy")
    if connect is not None and connect not in grpc_urls:
        grpc_urls.append(connect)
    sinks.extend(rr.GrpcSink(url) for url in grpc_urls)

    done = False
    try:
        rec.set_sinks(*sinks, default_blueprint=bp)
        _log_all(rec, run, scene, panorama_every)
        if extra is not None:
            # A brain's own entities, logged by the experiment in arena coordinates.
            extra(rec, scene.points)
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
            "Positions are in arena coordinates (m, y north); the view flips y for display "
            "only, so that north is up.",
        ]
    )
    rec.log("info", rr.TextDocument(text, media_type="text/markdown"), static=True)
