"""Running an experiment from its configuration: `configure` builds and checks the whole
configuration (defaults < a TOML file < keywords < `--set` paths), `run` runs it into a
run folder that appears whole (`config.toml`, `arena.toml`, `summary.json`, figures, the
recording), and `Run` is what an experiment's body is given: the resolved arena, the
split seeds, the brain, progress reporting and the folder."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from animat._animat import AnimatIOError, Arena, ParameterError, Trace, World
from animat.brains import NATIVE, brain_class, build_brain, full_params
from animat.config import (
    Config,
    dumps,
    load_toml,
    merge,
    parameter_error,
    parse_value,
    set_path,
    validation_error,
)
from animat.experiments.common import resolve_arena, split_seed
from animat.experiments.registry import EXPERIMENTS, Experiment
from animat.runfolder import RunFolder, atomic_write, check_target
from animat.sim import simulate

__all__ = ["Run", "configure", "run"]


def _experiment(name: Any) -> Experiment:
    if name not in EXPERIMENTS:
        known = ", ".join(sorted(EXPERIMENTS))
        raise parameter_error("experiment", f"no experiment {name!r}; the experiments are {known}")
    return EXPERIMENTS[name]


def check_sets(sets: Any) -> list[str]:
    """`sets` as a list of `key.path=value` strings; a lone string (which would be read
    letter by letter) or an item that is not a string is a `ParameterError` on `sets`."""
    hint = "give a list of 'key=value' strings"
    if isinstance(sets, (str, bytes)):
        raise parameter_error("sets", f"{hint}, e.g. [{sets!r}], got the string {sets!r}")
    if not isinstance(sets, Iterable) or isinstance(sets, Mapping):
        raise parameter_error("sets", f"{hint}, got {sets!r}")
    items = list(sets)
    for k, item in enumerate(items):
        if not isinstance(item, str):
            raise parameter_error(f"sets[{k}]", f"{hint}, got {item!r}")
    return items


def _beside(given: dict[str, Any], folder: Path) -> dict[str, Any]:
    """A configuration file's arena file, read beside the file when it is there: a run
    folder's `config.toml` names its own `arena.toml`, wherever the run is repeated from."""
    arena = given.get("arena")
    if (
        isinstance(arena, str)
        and not arena.startswith("generated:")
        and not Path(arena).is_absolute()
    ):
        if (folder / arena).is_file():
            return {**given, "arena": str(folder / arena)}
    return given


def _as_saved(cfg: Config[Any]) -> Config[Any]:
    """The configuration a run folder keeps: an arena read from a file is the folder's
    own copy, `arena.toml` (the source may move or change; presets and generated arenas
    are named, as they are rebuilt bit for bit)."""
    text = str(cfg.arena)
    if not text.startswith("generated:") and Path(text).is_file():
        return cfg.model_copy(update={"arena": "arena.toml"})
    return cfg


def configure(
    experiment: str | None = None,
    *,
    config: str | Path | dict[str, Any] | None = None,
    sets: Sequence[str] = (),
    **keywords: Any,
) -> Config[Any]:
    """The whole configuration of a run, checked: the experiment's defaults, then the
    tables of `config` (a TOML file or a dict), then `keywords` (nested dicts, as the
    TOML tables are), then `sets` (`"brain.vigilance=0.9"`). Every bad value is a
    `ParameterError` naming its path."""
    if not isinstance(keywords.get("arena", ""), (str, Path)):
        raise parameter_error(
            "arena",
            "must be a preset name, an arena TOML file or generated:KIND:SEED; save an "
            f"Arena object with path.write_text(arena.to_toml()), got {keywords['arena']!r}",
        )
    if isinstance(keywords.get("arena"), Path):
        keywords["arena"] = str(keywords["arena"])
    sets = check_sets(sets)
    if isinstance(config, Config):  # a configuration made before, as its tables
        config = config.model_dump(mode="json")
    if config is not None and not isinstance(config, (str, Path, Mapping)):
        raise parameter_error(
            "config", f"must be a TOML file's path or a dict of its tables, got {config!r}"
        )
    given: dict[str, Any] = {}
    if config is not None:
        given = load_toml(config) if isinstance(config, (str, Path)) else dict(config)
        if isinstance(config, (str, Path)):
            given = _beside(given, Path(config).parent)
    given = merge(given, keywords)
    for item in sets:
        path, eq, text = item.partition("=")
        if not path.strip():
            raise parameter_error("set", f"takes key.path=value, got {item!r}")
        if not eq:
            raise parameter_error(item, "a --set takes key.path=value")
        set_path(given, path.strip(), parse_value(text.strip()))
    name = experiment if experiment is not None else given.get("experiment")
    if experiment is not None and given.get("experiment", experiment) != experiment:
        raise parameter_error(
            "experiment", f"the configuration is for {given['experiment']!r}, not {experiment!r}"
        )
    exp = _experiment(name)
    layered = merge(
        {"experiment": exp.name, "arena": exp.arena, "brain": {"class": exp.brain}, "protocol": {}},
        given,
    )
    try:
        cfg = Config[exp.protocol].model_validate(layered)  # type: ignore[name-defined]
    except ValidationError as e:
        raise validation_error(e) from None
    brain = full_params(cfg.brain, default=exp.brain)
    cls = brain_class(brain["class"])
    missing = [m for m in exp.interface if not callable(getattr(cls, m, None))]
    if missing:
        raise parameter_error(
            "brain.class",
            f"{brain['class']} has no {', '.join(missing)}, which {exp.name} calls "
            f"(a brain for {exp.name} needs: step, {', '.join(exp.interface)})",
        )
    try:
        resolve_arena(cfg.arena)
    except ParameterError as e:
        # Named `arena` here; the inner field stays in the message where it says more
        # (a generated arena's keyword, `cell`), not where it repeats it (`name`, `arena`).
        message, field = str(e), getattr(e, "field", None)
        if field in ("name", "arena") and message.startswith(f"{field}: "):
            message = message[len(field) + 2 :]
        raise parameter_error("arena", message) from None
    except AnimatIOError as e:  # a file named as the arena that cannot be read
        raise parameter_error("arena", str(e)) from None
    return cfg.model_copy(update={"brain": brain})


class Progress:
    """Progress bars on a terminal (stderr), one per phase; silent when off."""

    def __init__(self, on: bool | None) -> None:
        self.on = sys.stderr.isatty() if on is None else bool(on)

    @contextlib.contextmanager
    def phase(self, name: str, total: int, unit: str = "step") -> Iterator[Any]:
        """A bar for `total` units of phase `name`; yields a callable `update(done)` that
        takes the units done so far."""
        if not self.on:
            yield lambda done: None
            return
        from tqdm import tqdm

        with tqdm(total=total, unit=unit, desc=name, leave=False, dynamic_ncols=True) as bar:
            last = [0]

            def update(done: int) -> None:
                bar.update(done - last[0])
                last[0] = done

            yield update


class Run:
    """What an experiment's body is given."""

    def __init__(
        self,
        config: Config[Any],
        *,
        out: str | Path | None,
        progress: bool | None,
        spawn: bool,
        connect: str | None,
    ) -> None:
        self.config = config
        """The whole configuration, every default filled in."""
        self.experiment = _experiment(config.experiment)
        """The experiment being run."""
        self.protocol = config.protocol
        """The configuration's protocol section (the experiment's own model)."""
        self.arena: Arena = resolve_arena(config.arena)
        """The configured arena."""
        self.world_seed, self.brain_seed, protocol_seed = split_seed(config.seed)
        self.rng = np.random.default_rng(protocol_seed)
        """The protocol's generator (starts, goals), from its own stream of the run seed."""
        self.progress = Progress(progress)
        """The progress bars (`phase(name, total)`)."""
        self.spawn = spawn
        """Whether the recording is also streamed to a new Rerun viewer."""
        self.connect = connect
        """The gRPC URL of a running Rerun viewer to stream to, or None."""
        self.folder = RunFolder(out) if out is not None else None
        """The run folder being written, or None (no `out`)."""

    @property
    def recording(self) -> bool:
        """Whether a recording is made (into the folder, or streamed to a viewer)."""
        to_file = self.folder is not None and self.config.record.recording
        return to_file or self.spawn or self.connect is not None

    @property
    def recording_path(self) -> Path | None:
        """Where the recording file goes, if one is written."""
        if self.folder is None or not self.config.record.recording:
            return None
        return self.folder.file("recording.rrd")

    def camera_every(self, default: int) -> int:
        """Steps between recorded panoramas: the configuration's, or `default`."""
        every = self.config.record.camera_every
        return default if every is None else every

    def world(self, arena: Arena | None = None) -> World:
        """A world of the run's arena (or `arena`), seeded with the run's world seed."""
        return World(arena or self.arena, seed=self.world_seed, dt=self.config.dt)

    def brain(self, **overrides: Any) -> Any:
        """The configured brain, seeded with the run's brain seed; `overrides` are laid
        over its parameters."""
        spec = merge(self.config.brain, overrides)
        return build_brain(spec, self.brain_seed, default=self.experiment.brain)

    def build(self, name: str, **params: Any) -> Any:
        """Another brain (a contrast, a baseline), seeded with the run's brain seed."""
        return build_brain({"class": name, **params}, self.brain_seed, default=name)

    def is_native(self, brain: Any) -> bool:
        """Whether `brain` is one of animat's native brains."""
        return type(brain) in NATIVE.values()

    def simulate(
        self, world: World, brain: Any, steps: int, *, phase: str, **options: Any
    ) -> Trace:
        """`animat.simulate` with a progress bar named `phase` (none for an empty name)."""
        if not self.progress.on or not phase or steps < 2000:
            return simulate(world, brain, steps, progress=False, **options)
        from animat import _animat

        chunk = max(500, min(5000, steps // 100 or 1))
        with self.progress.phase(phase, steps) as update:
            return _animat.simulate(world, brain, steps, progress=update, chunk=chunk, **options)

    @property
    def figures_on(self) -> bool:
        """Whether figures are saved (a run folder, and `record.figures` not `none`):
        protocols skip drawing them otherwise."""
        return self.folder is not None and self.config.record.figures != "none"

    def figure(self, fig: Any, name: str) -> Path | None:
        """Saves a matplotlib figure as `figures/NAME.<format>` (atomically, at the
        configured dpi) and closes it; nothing when figures are off or there is no
        folder."""
        import matplotlib.pyplot as plt

        rec = self.config.record
        if self.folder is None or rec.figures == "none":
            plt.close(fig)
            return None
        path = self.folder.file(f"figures/{name}.{rec.figures}")
        if fig.get_layout_engine() is None:  # a figure laid out otherwise keeps its layout
            with contextlib.suppress(Exception):
                fig.tight_layout()
        atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=rec.dpi, format=rec.figures))
        plt.close(fig)
        return path


def run(
    experiment: str | None = None,
    *,
    config: str | Path | dict[str, Any] | Config[Any] | None = None,
    sets: Sequence[str] = (),
    out: str | Path | None = None,
    progress: bool | None = None,
    spawn: bool = False,
    connect: str | None = None,
    **keywords: Any,
) -> dict[str, Any]:
    """Runs an experiment and returns its summary; with `out`, writes its run folder
    (`config.toml` repeats the run: `animat run --config OUT/config.toml`).

    `config`, `sets` and `keywords` are as for `configure` (or give a `Config`). `out` is
    checked before any simulation. `progress=None` shows bars on a terminal; `spawn` and
    `connect` also stream the recording to a Rerun viewer.
    """
    if isinstance(config, Config):
        if experiment is not None and experiment != config.experiment:
            raise parameter_error(
                "experiment",
                f"the configuration is for {config.experiment!r}, not {experiment!r}; "
                "give one of them (or configure the experiment you name)",
            )
        if keywords or sets:
            cfg = configure(config=config.model_dump(mode="json"), sets=sets, **keywords)
        else:
            cfg = config
    else:
        cfg = configure(experiment, config=config, sets=sets, **keywords)
    if connect is not None:  # before anything runs (Rerun's sink refused it at the end)
        from animat.recording._common import check_connect

        check_connect(connect)
    if out is not None:
        check_target(out)
    r = Run(cfg, out=out, progress=progress, spawn=spawn, connect=connect)
    try:
        summary = r.experiment.body(r)
        if r.folder is not None:
            r.folder.write_text("config.toml", dumps(_as_saved(cfg)))
            r.folder.write_text("arena.toml", r.arena.to_toml())
            r.folder.write_json("summary.json", summary)
    except BaseException:
        if r.folder is not None:
            r.folder.discard()
        raise
    if r.folder is not None:
        r.folder.commit()
    return summary
