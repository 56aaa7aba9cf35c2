"""The run folder: `config.toml`, `summary.json`, `recording.rrd`, `figures/*.png`.

Files appear whole or not at all: each is written beside its target and renamed.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

__all__ = ["RunFolder", "flat_table", "toml_table"]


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


class RunFolder:
    """A run's output folder."""

    def __init__(self, path: os.PathLike[str] | str) -> None:
        self.path = Path(path)
        self.path.mkdir(parents=True, exist_ok=True)
        (self.path / "figures").mkdir(exist_ok=True)

    def file(self, name: str) -> Path:
        """Path of a file in the folder."""
        return self.path / name

    def write_text(self, name: str, text: str) -> Path:
        """Writes a text file atomically."""
        target = self.path / name
        tmp = target.with_name(target.name + ".tmp")
        tmp.write_text(text)
        os.replace(tmp, target)
        return target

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
