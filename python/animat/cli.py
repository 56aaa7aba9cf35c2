"""The `animat` command line: list and draw arenas, run experiments into run folders, from
their configuration (`--config`, `--set key.path=value`, and each protocol option as a
flag), and sweep them over parameters and seeds."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

from animat._animat import AnimatError, __version__, presets

__all__ = ["main", "parser"]


def _arenas(args: argparse.Namespace) -> int:
    from animat._animat import Arena

    for name in presets():
        a = Arena.preset(name)
        w, h = a.size
        d = a.to_dict()
        print(
            f"{name:16s} {w:g} × {h:g} m, {len(d['walls'])} walls, "
            f"{len(d['landmarks'])} landmarks, {len(a.zone_kinds)} zones"
        )
    return 0


def _show(args: argparse.Namespace) -> int:
    from animat.config import parameter_error
    from animat.experiments.common import resolve_arena
    from animat.plots import save_arena

    if not str(args.arena).strip():
        raise parameter_error("arena", "names no arena (a preset, a TOML file or generated:...)")
    arena = resolve_arena(args.arena)
    if args.out is not None and not args.out.strip():
        raise parameter_error("out", "must name an image file, got ''")
    out = Path(args.out or f"{arena.name}.png")
    if out.is_dir() or out.suffix.lower() not in (".png", ".svg", ".pdf"):
        raise parameter_error("out", f"must be a .png, .svg or .pdf file, got {str(out)!r}")
    save_arena(arena, out)
    print(f"wrote {out}")
    return 0


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


class _Unset:
    """A flag given as `none` (as `--help` shows an option whose default is none)."""

    def __repr__(self) -> str:
        return "none"


#: `none` on the command line: the option's value is None (TOML has no null).
NONE = _Unset()


def _flag_value(text: str) -> Any:
    """A flag's value: a TOML value, `x,y` for a pair (`food,water` for two names), `none`
    for none, or the text itself."""
    from animat.config import parse_value

    if text.strip() == "none":
        return NONE
    v = parse_value(text)
    if isinstance(v, str) and "," in v and not v.startswith("["):
        pair = parse_value(f"[{v}]")
        if isinstance(pair, list):
            return pair
        return [parse_value(item.strip()) for item in v.split(",")]
    return v


def _default_out(cfg: Any) -> Path:
    """`runs/EXPERIMENT-ARENA-seedS`, plus the options that differ from the defaults."""
    import re

    from animat.experiments.registry import EXPERIMENTS

    exp = EXPERIMENTS[cfg.experiment]
    stem = re.sub(r"[^A-Za-z0-9_.=-]+", "_", Path(str(cfg.arena)).stem)
    changed = [
        f"{k}={v}"
        for k, v in cfg.protocol.model_dump().items()
        if v != exp.protocol.model_fields[k].default
    ]
    tail = ("-" + "-".join(changed)) if changed else ""
    name = re.sub(r"[^A-Za-z0-9_.=,-]+", "_", f"{cfg.experiment}-{stem}-seed{cfg.seed}{tail}")
    return Path("runs") / name[:200]


def _run(args: argparse.Namespace) -> int:
    from animat.config import dumps
    from animat.experiments.runner import configure, run

    keywords: dict[str, Any] = {}
    for key in ("arena", "seed", "dt"):
        if getattr(args, key, None) is not None:
            keywords[key] = getattr(args, key)
    protocol = {
        k[len("p_") :]: None if v is NONE else v
        for k, v in vars(args).items()
        if k.startswith("p_") and v is not None
    }
    if protocol:
        keywords["protocol"] = protocol
    if args.figures is not None:
        keywords["record"] = {"figures": args.figures}
    from animat.config import parameter_error

    for item in args.set or ():
        # --seed and a --set of the seed: one would silently win over the other.
        if "seed" in keywords and item.partition("=")[0].strip() == "seed":
            raise parameter_error("seed", f"given twice: --seed and --set {item}")
    if args.out is not None and not args.out.strip():
        raise parameter_error("out", "must name a run folder, got ''")
    cfg = configure(args.experiment, config=args.config, sets=args.set or (), **keywords)
    if args.print_config:
        sys.stdout.write(dumps(cfg))
        return 0
    out = Path(args.out) if args.out else _default_out(cfg)
    summary = run(
        config=cfg, out=out, progress=not args.quiet, spawn=args.spawn, connect=args.connect
    )
    if not args.quiet:
        print(json.dumps(summary, indent=2, sort_keys=True))
    print(f"run folder: {out}")
    if (out / "recording.rrd").exists():
        print(f"open the recording with: rerun {out / 'recording.rrd'}")
    return 0


def _add_common(p: argparse.ArgumentParser, *, experiment: Any | None) -> None:
    g = p.add_argument_group("configuration")
    g.add_argument(
        "--config", metavar="TOML", help="a configuration file (a run folder's config.toml)"
    )
    g.add_argument(
        "--set",
        action="append",
        metavar="KEY.PATH=VALUE",
        help="set any option by its path, e.g. brain.vigilance=0.9 or protocol.trials=32 "
        "(repeatable)",
    )
    g.add_argument(
        "--print-config", action="store_true", help="print the whole configuration and stop"
    )
    arena = experiment.arena if experiment else "the experiment's"
    g.add_argument(
        "--arena",
        help=f"preset, arena TOML file, or generated:KIND:SEED[:k=v,...] (default: {arena})",
    )
    g.add_argument("--seed", type=int, help="the run seed (default: 0)")
    g.add_argument("--dt", type=float, help="the time step in seconds (default: 0.05)")
    g.add_argument(
        "--figures",
        choices=["png", "svg", "pdf", "none"],
        help="the figures' format (default: png)",
    )
    o = p.add_argument_group("output")
    o.add_argument("--out", help="run folder (default: runs/EXPERIMENT-ARENA-seedS[-changes])")
    o.add_argument("--spawn", action="store_true", help="also stream to a new Rerun viewer")
    o.add_argument(
        "--connect", metavar="URL", help="also stream to a running Rerun viewer (gRPC URL)"
    )
    o.add_argument("-q", "--quiet", action="store_true", help="no progress, no summary print")


def _experiment_help(exp: Any) -> str:
    """The epilog of `animat run EXPERIMENT --help`: what it needs, its brain's options."""
    from animat.brains import full_params

    lines = [
        f"needs from the arena: {exp.needs}",
        f"brain: {exp.brain} (brain.class = NAME or package.module:Class; "
        f"a brain needs step{''.join(', ' + m for m in exp.interface)})",
        "brain options (--set brain.PATH=VALUE):",
    ]

    def walk(d: dict[str, Any], prefix: str) -> None:
        for k, v in d.items():
            if isinstance(v, dict):
                walk(v, f"{prefix}{k}.")
            elif k != "class":
                lines.append(f"  brain.{prefix}{k} = {json.dumps(v)}")

    try:
        walk(full_params({}, default=exp.brain), "")
    except AnimatError:
        pass
    return "\n".join(lines)


def _experiment_parser(sub: Any, exp: Any) -> None:
    p = sub.add_parser(
        exp.name,
        help=exp.summary,
        description=f"{exp.summary}" + (f" (paper {exp.paper})" if exp.paper else ""),
        epilog=_experiment_help(exp),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    g = p.add_argument_group("protocol (also --set protocol.NAME=VALUE)")
    for name, field in exp.protocol.model_fields.items():
        default = field.default
        shown = json.dumps(default) if default is not None else "none"
        g.add_argument(
            _flag(name),
            dest=f"p_{name}",
            type=_flag_value,
            metavar="VALUE",
            help=f"{field.description or name} (default: {shown})",
        )
    _add_common(p, experiment=exp)
    p.set_defaults(func=_run, experiment=exp.name)


def parser() -> argparse.ArgumentParser:
    """The argument parser of `animat`."""
    from animat.experiments import EXPERIMENTS

    p = argparse.ArgumentParser(
        prog="animat", description="A laboratory for bio-inspired robot navigation."
    )
    p.add_argument("--version", action="version", version=f"animat {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    a = sub.add_parser(
        "arenas", help="list the preset arenas", description="List the preset arenas."
    )
    a.set_defaults(func=_arenas)
    s = sub.add_parser(
        "show",
        help="draw an arena from above to a PNG",
        description="Draw an arena (preset, TOML file or generated:KIND:SEED) from above.",
    )
    s.add_argument("arena", help="preset name, arena TOML file, or generated:KIND:SEED")
    s.add_argument("--out", help="image path, .png/.svg/.pdf (default: ARENA.png)")
    s.set_defaults(func=_show)
    r = sub.add_parser(
        "run",
        help="run an experiment into a run folder",
        description=(
            "Run an experiment; writes config.toml, arena.toml, summary.json, "
            "recording.rrd and figures/. `animat run EXPERIMENT --help` lists its options; "
            "`animat run --config RUN/config.toml` repeats a run."
        ),
    )
    exps = r.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    for name in sorted(EXPERIMENTS):
        _experiment_parser(exps, EXPERIMENTS[name])
    _add_common(r, experiment=None)
    r.set_defaults(func=_run, experiment=None)
    from animat.sweep import add_parser as add_sweep

    add_sweep(sub)
    from animat.compare.cli import add_parser as add_compare

    add_compare(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `animat` command."""
    try:
        args = parser().parse_args(argv)
        if args.command == "run" and args.experiment is None and not args.config:
            print("animat: error: give an EXPERIMENT or --config FILE", file=sys.stderr)
            return 2
        return args.func(args)
    except AnimatError as e:
        print(f"animat: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (`animat arenas | head -1`): stop quietly, as Unix tools do.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except KeyboardInterrupt:
        print("animat: interrupted", file=sys.stderr)
        return 130
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"animat: error: {where}{e.strerror or e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
