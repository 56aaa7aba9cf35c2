"""One configuration model for every experiment.

An experiment's whole configuration is one typed, nested description::

    experiment = "homing"
    arena = "open-field"          # a preset, an arena TOML file, generated:KIND:SEED[:k=v,...]
    seed = 0
    dt = 0.05

    [brain]                       # the brain's class and its own parameters, nested as in Rust
    class = "TransitionBrain"
    front_end = "visual"
    vigilance = 0.25
    [brain.map]
    gamma0 = 0.1

    [protocol]                    # the experiment's trials, timeouts, phases, goal
    trials = 16

    [record]                      # what the run folder holds
    recording = true
    figures = "png"

The same description is read from TOML (`load`), from `--set key.path=value` on the
command line (`set_path`, `parse_value`) and from Python keywords (nested dicts), and is
validated with the field's path in every error (`protocol.trials: must be greater than 0,
got -1`; brain parameters are checked by the brain itself, in Rust:
`brain.map.gamma0: must be in [0, 1), got 2`). `dumps` writes it back whole, every default
filled in; a run folder's `config.toml` repeats the run bit for bit.
"""

from __future__ import annotations

import copy
import tomllib
from pathlib import Path
from typing import Any, Generic, Literal, TypeVar

import tomli_w
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from animat._animat import ParameterError

__all__ = [
    "Config",
    "Protocol",
    "Record",
    "dumps",
    "load_toml",
    "merge",
    "parameter_error",
    "parse_value",
    "set_path",
    "toml_value",
    "validation_error",
]


class Protocol(BaseModel):
    """Base of every experiment's protocol section: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Record(BaseModel):
    """What a run folder holds besides `config.toml` and `summary.json`."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    recording: bool = Field(True, description="write recording.rrd (Rerun)")
    figures: Literal["png", "svg", "pdf", "none"] = Field(
        "png", description="the figures' format, or none"
    )
    dpi: int = Field(200, ge=30, le=1200, description="raster figures' resolution (dots/inch)")
    camera_every: int | None = Field(
        None,
        ge=0,
        description="steps between panoramas in the recording (default: the experiment's)",
    )


P = TypeVar("P", bound=Protocol)


class Config(BaseModel, Generic[P]):
    """An experiment's whole configuration."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    experiment: str = Field(description="the experiment's name (animat run --help lists them)")
    arena: str = Field(
        description=("a preset name, an arena TOML file, or generated:KIND:SEED[:key=value,...]")
    )
    seed: int = Field(0, ge=0, lt=2**64, description="the run seed")
    dt: float = Field(0.05, gt=0, le=1, description="the time step (s)")
    brain: dict[str, Any] = Field(
        default_factory=dict,
        description="class (a brain's name or module:Class) and its parameters, nested",
    )
    protocol: P
    record: Record = Field(default_factory=Record)


def _path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


#: The names pydantic gives the members of a union in an error's location, besides those
#: with brackets (`tuple[float, float]`, `list[float]`, `function-after[...]`).
_MEMBER_TAGS = {"str", "int", "float", "bool", "none", "bytes", "list", "dict", "tuple", "set"}


def _member(part: Any) -> bool:
    """Whether a location's part names a union's member (not a field, key or index)."""
    return isinstance(part, str) and ("[" in part or part in _MEMBER_TAGS)


def parameter_error(field: str, message: str) -> ParameterError:
    """A `ParameterError` about `field` (a dotted path)."""
    e = ParameterError(f"{field}: {message}" if field else message)
    e.field = field
    return e


def validation_error(e: ValidationError, prefix: str = "") -> ParameterError:
    """The first error of a pydantic `ValidationError` as a `ParameterError` naming its
    path (under `prefix`): an option's own path, never a union member's type (an error in
    one of `tuple[float, float] | str`'s members is the option's), and for a model's own
    check that raised an `AnimatError`, the field and message it gave."""
    errors = e.errors()
    err = errors[0]
    cause = (err.get("ctx") or {}).get("error")
    if err["type"] == "value_error" and getattr(cause, "field", None):
        out = ParameterError(str(cause))
        out.field = cause.field
        return out
    loc, kind = tuple(err["loc"]), err["type"]
    tags = [k for k, part in enumerate(loc) if _member(part)]
    if kind == "extra_forbidden" and tags and tags[-1] == len(loc) - 1:
        tags.pop()  # the unknown key itself, as given
    inner: tuple[Any, ...] = ()
    given = err.get("input", ...)
    if tags:
        loc, inner = loc[: tags[0]], tuple(x for x in loc[tags[0] + 1 :] if not _member(x))
        # The whole value given for the union, as its shallowest member's error has it.
        whole = [x for x in errors if len(x["loc"]) == len(loc) + 1 and x["loc"][:-1] == loc]
        given = whole[0].get("input", given) if whole else given
    field = _path(tuple(x for x in (prefix, *loc) if x != ""))
    if kind == "extra_forbidden":
        message = "is not an option here"
    elif kind == "missing":
        message = "is required"
    else:
        msg = err["msg"]
        message = msg[0].lower() + msg[1:] if msg else "is not valid"
        message = message.replace("input should be", "must be").removeprefix("value error, ")
    if inner:
        message = f"item {_path(inner)} {message}"
    if given is not ... and (tags or kind not in ("extra_forbidden", "missing")):
        message += f", got {given!r}"
    return parameter_error(field, message)


def parse_value(text: str) -> Any:
    """A `--set` value: a TOML value (`0.9`, `true`, `[1, 2]`, `"x"`, `{a = 1}`), or the
    text itself when it is not one (`two-rooms`)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def toml_value(value: Any) -> str:
    """`value` as TOML text, the inverse of `parse_value` (a table inline: `{a = 1}`)."""
    if isinstance(value, dict):
        items = ", ".join(f"{_key(k)} = {toml_value(v)}" for k, v in value.items())
        return "{" + items + "}" if items else "{}"
    return tomli_w.dumps({"v": value}).partition("=")[2].strip()


def _key(k: Any) -> str:
    """A TOML key: bare when it can be, quoted otherwise."""
    k = str(k)
    bare = k and all(c.isalnum() or c in "-_" for c in k) and k.isascii()
    return k if bare else tomli_w.dumps({"v": k}).partition("=")[2].strip()


def set_path(d: dict[str, Any], path: str, value: Any) -> None:
    """Sets `d[a][b][c] = value` for `path` "a.b.c", making the tables on the way."""
    if not path or any(not part for part in path.split(".")):
        raise parameter_error(path, "is not a key path (use key.path=value)")
    *tables, last = path.split(".")
    node = d
    for k, part in enumerate(tables):
        nxt = node.setdefault(part, {})
        if not isinstance(nxt, dict):
            raise parameter_error(".".join(tables[: k + 1]), "is a value, not a table")
        node = nxt
    node[last] = value


def merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """`base` with `over` laid onto it: tables merge key by key, anything else replaces."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def load_toml(path: str | Path) -> dict[str, Any]:
    """A configuration file's tables (not yet validated)."""
    p = Path(path)
    if p.is_dir():
        raise parameter_error("config", f"{p} is a directory, not a configuration file")
    try:
        return tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise parameter_error("config", f"{p}: no such file") from None
    except UnicodeDecodeError:
        raise parameter_error("config", f"{p}: not TOML (not UTF-8 text)") from None
    except tomllib.TOMLDecodeError as e:
        raise parameter_error("config", f"{p}: not TOML: {e}") from None


def _plain(x: Any) -> Any:
    """TOML has no null: drop None values (they mean the default)."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items() if v is not None}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    return x


def dumps(config: Config[Any]) -> str:
    """The configuration as TOML, every default filled in."""
    d = config.model_dump(mode="json")
    head = {k: d[k] for k in ("experiment", "arena", "seed", "dt")}
    tables = {k: d[k] for k in ("brain", "protocol", "record")}
    return tomli_w.dumps(_plain({**head, **tables}))
