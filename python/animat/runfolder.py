"""The run folder: `config.toml`, `summary.json`, `recording.rrd`, `figures/*`.

A run folder appears whole or not at all. It is written in a hidden staging folder beside
its target (`.animat-staging-<pid>-<id>`) and moved into place by `commit()`, with a
manifest (`.animat-run.json`: every file and its size). An earlier run folder at the
target is replaced whole: it is moved aside, the new one moved in, the old one removed. So
a run killed at any moment leaves the target absent, the previous whole run, or the new
whole run, and never mixes the two. A folder that is not empty and not an animat run
folder is refused. A failed run (an exception, a full disk) removes its staging folder;
a killed one leaves it behind, and the next run folder made in that parent removes it.

Experiments are wrapped by `staged`, which checks `out` before any simulation and commits
the folder the experiment made when it returns (or removes it when it raises).
"""

from __future__ import annotations

import contextlib
import contextvars
import functools
import json
import math
import os
import shutil
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from animat._animat import AnimatIOError

__all__ = [
    "MANIFEST",
    "RunFolder",
    "atomic_write",
    "check_target",
    "file_in_the_way",
    "flat_table",
    "is_run_folder",
    "staged",
    "toml_table",
]

#: The manifest every committed run folder holds: its files and their sizes.
MANIFEST = ".animat-run.json"
_STAGING = ".animat-staging-"
_OLD = ".animat-old-"


def _io_error(path: Path | str, why: str, field: str = "out") -> AnimatIOError:
    """An `AnimatIOError` about `path`, on the argument `field` that named it (a run or
    sweep folder's `out`, unless told)."""
    e = AnimatIOError(f"{path}: {why}")
    e.field = field
    return e


def file_in_the_way(path: Path | str) -> Path | None:
    """The nearest existing ancestor of `path` when it is a file, not a folder (the
    folder `path` needs cannot be made there: mkdir says only "File exists")."""
    for up in Path(path).absolute().parents:
        if up.exists():
            return None if up.is_dir() else up
    return None


def atomic_write(path: Path | str, write: Callable[[Path], Any], *, field: str = "out") -> Path:
    """Writes a file whole or not at all: `write(tmp)` fills a temporary file beside
    `path`, which is then renamed onto it; a failure removes the temporary file and
    leaves any earlier `path` as it was. A failure is an `AnimatIOError` on `field`, the
    argument that named the file or its folder."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write(tmp)
        os.replace(tmp, path)
    except OSError as e:
        with contextlib.suppress(OSError):  # there may be no folder to hold it
            tmp.unlink(missing_ok=True)
        if isinstance(e, AnimatIOError):
            raise
        blocker = file_in_the_way(path)
        if blocker is not None:
            why = f"cannot write it: {blocker} is a file, not a folder"
            raise _io_error(path, why, field) from None
        # Named by the file asked for, not by its temporary twin.
        raise _io_error(path, f"cannot write it ({e.strerror or e})", field) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        if isinstance(v, float) and not math.isfinite(v):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if v is None:
        return '""'
    return json.dumps(str(v))


def flat_table(d: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested dict (e.g. a brain's `params`) flattened to `outer_inner` keys."""
    flat: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, dict):
            flat.update(flat_table(v, f"{prefix}{k}_"))
        else:
            flat[f"{prefix}{k}"] = v
    return flat


def toml_table(name: str, values: dict[str, Any]) -> str:
    """A flat TOML table of scalars and lists."""
    lines = [f"[{name}]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in values.items()]
    return "\n".join(lines) + "\n"


def is_run_folder(path: Path | str) -> bool:
    """Whether `path` is a folder an animat run wrote (it has a manifest, or, from before
    manifests, both `config.toml` and `summary.json`)."""
    p = Path(path)
    if (p / MANIFEST).is_file():
        return True
    return (p / "config.toml").is_file() and (p / "summary.json").is_file()


def check_target(path: Path | str) -> Path:
    """Checks that a run folder can be written at `path`, before any work is done:
    raises `AnimatIOError` naming the path when it is a file, a folder that is neither
    empty nor a run folder, a name too long, or a place that cannot be written."""
    p = Path(path)
    parent = p.absolute().parent
    try:
        limit = os.pathconf(parent if parent.exists() else "/", "PC_NAME_MAX")
    except (OSError, ValueError):
        limit = 255
    if any(len(part.encode()) > limit for part in p.parts):
        raise _io_error(p, f"a name in the path is longer than {limit} bytes")
    try:
        if p.exists() and not p.is_dir():
            raise _io_error(p, "is a file, not a run folder")
        if p.is_dir() and any(p.iterdir()) and not is_run_folder(p):
            raise _io_error(
                p,
                "is a folder that holds other files, not an animat run folder; "
                "choose another --out",
            )
    except OSError as e:
        if isinstance(e, AnimatIOError):
            raise
        raise _io_error(p, f"cannot be used ({e.strerror or e})") from None
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        blocker = file_in_the_way(p)
        if blocker is not None:
            why = f"cannot be created: {blocker} is a file, not a folder"
            raise _io_error(p, why) from None
        raise _io_error(parent, f"cannot be created ({e.strerror or e})") from None
    if not os.access(parent, os.W_OK | os.X_OK):
        raise _io_error(parent, "is not writable")
    return p


def _remove_stale(parent: Path) -> None:
    """Removes the staging and old folders left in `parent` by killed runs."""
    for child in parent.glob(".animat-*-*"):
        if not child.is_dir() or not child.name.startswith((_STAGING, _OLD)):
            continue
        try:
            pid = int(child.name.split("-")[2])
        except (IndexError, ValueError):
            continue
        if pid == os.getpid():
            continue
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            shutil.rmtree(child, ignore_errors=True)
        except PermissionError:
            pass  # another user's live process


class RunFolder:
    """A run's output folder, staged until `commit()`.

    `path` is where files are written now (the staging folder); `target` is where the
    run folder appears on `commit()`. Use it as a context manager (commit on success,
    discard on an exception) or through `staged`.
    """

    def __init__(self, path: os.PathLike[str] | str) -> None:
        self.target = check_target(path)
        parent = self.target.absolute().parent
        _remove_stale(parent)
        self.path = parent / f"{_STAGING}{os.getpid()}-{uuid.uuid4().hex[:8]}"
        try:
            (self.path / "figures").mkdir(parents=True)
        except OSError as e:
            raise _io_error(self.target, f"cannot be written ({e.strerror or e})") from None
        self.committed = False
        collecting = _OPEN.get()
        if collecting is not None:
            collecting.append(self)

    def __enter__(self) -> RunFolder:
        return self

    def __exit__(self, kind: Any, value: Any, tb: Any) -> None:
        if kind is None:
            self.commit()
        else:
            self.discard()

    def file(self, name: str) -> Path:
        """Path of a file in the (staging) folder."""
        return self.path / name

    def write_text(self, name: str, text: str) -> Path:
        """Writes a text file atomically."""
        return atomic_write(self.path / name, lambda tmp: tmp.write_text(text))

    def write_json(self, name: str, data: Any) -> Path:
        """Writes JSON atomically (non-finite numbers become null)."""

        def clean(x: Any) -> Any:
            if isinstance(x, float) and not math.isfinite(x):
                return None
            if isinstance(x, dict):
                return {k: clean(v) for k, v in x.items()}
            if isinstance(x, (list, tuple)):
                return [clean(v) for v in x]
            return x

        return self.write_text(name, json.dumps(clean(data), indent=2, sort_keys=True) + "\n")

    def discard(self) -> None:
        """Removes the staging folder; an earlier run folder at the target stays."""
        if not self.committed:
            shutil.rmtree(self.path, ignore_errors=True)

    def commit(self) -> Path:
        """Moves the staged folder into place (with its manifest), replacing an earlier
        run folder whole; returns the target."""
        if self.committed:
            return self.target
        try:
            self._commit()
        except OSError as e:
            self.discard()
            raise _io_error(self.target, f"could not be written ({e.strerror or e})") from None
        self.committed = True
        return self.target

    def _commit(self) -> None:
        figures = self.path / "figures"
        if figures.is_dir() and not any(figures.iterdir()):
            figures.rmdir()
        files = {
            str(f.relative_to(self.path)): f.stat().st_size
            for f in sorted(self.path.rglob("*"))
            if f.is_file()
        }
        manifest = json.dumps({"files": files}, indent=1, sort_keys=True) + "\n"
        atomic_write(self.path / MANIFEST, lambda tmp: tmp.write_text(manifest))
        _sync_tree(self.path)
        target = self.target
        old = None
        if target.exists():
            check_target(target)  # still a run folder (or empty) at the moment of the swap
            old = target.absolute().parent / f"{_OLD}{os.getpid()}-{uuid.uuid4().hex[:8]}"
            os.replace(target, old)
        try:
            os.replace(self.path, target)
        except OSError:
            if old is not None:
                os.replace(old, target)  # the earlier run stays where it was
            raise
        _sync_dir(target.absolute().parent)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)


def _sync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _sync_tree(root: Path) -> None:
    """Flushes every file and folder under `root` to disk, so a crash after the rename
    cannot leave a run folder with empty files."""
    for f in root.rglob("*"):
        if f.is_file():
            with open(f, "rb+") as h:
                os.fsync(h.fileno())
        elif f.is_dir():
            _sync_dir(f)
    _sync_dir(root)


_OPEN: contextvars.ContextVar[list[RunFolder] | None] = contextvars.ContextVar(
    "animat_run_folders", default=None
)

F = TypeVar("F", bound=Callable[..., Any])


def staged(experiment: F) -> F:
    """Wraps an experiment whose keyword `out` names its run folder: `out` is checked
    before the experiment starts, and the folder the experiment writes is committed when
    it returns, discarded when it raises."""

    @functools.wraps(experiment)
    def run(*args: Any, **kwargs: Any) -> Any:
        out = kwargs.get("out")
        if out is not None:
            check_target(out)
        folders: list[RunFolder] = []
        token = _OPEN.set(folders)
        try:
            result = experiment(*args, **kwargs)
        except BaseException:
            for f in folders:
                f.discard()
            raise
        finally:
            _OPEN.reset(token)
        for f in folders:
            f.commit()
        return result

    return run  # type: ignore[return-value]
