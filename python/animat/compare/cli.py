"""`animat compare` on the command line."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

__all__ = ["add_parser"]


def _per_task(items: list[str] | None, field: str) -> dict[str, list[str]]:
    """`TASK:VALUE` items (repeatable) as task → values."""
    from animat.config import parameter_error

    out: dict[str, list[str]] = {}
    for item in items or ():
        task, sep, value = item.partition(":")
        if not sep or not value:
            raise parameter_error(field, f"takes TASK:VALUE, got {item!r}")
        out.setdefault(task, []).append(value)
    return out


def _compare_cmd(args: argparse.Namespace) -> int:
    from animat.compare.suite import compare

    out = Path(args.out or "compare/default")
    table = compare(
        tasks=args.tasks,
        brains=args.brains,
        seeds=args.seeds,
        arenas=_per_task(args.arena, "arena") or None,
        full=args.full,
        sets=_per_task(args.set, "set") or None,
        workers=args.workers,
        backend=args.backend,
        out=out,
        progress=not args.quiet,
    )
    status = table.column("status").to_pylist()
    failed = sum(1 for s in status if s == "failed")
    print(
        f"{table.num_rows} cells ({status.count('ok')} measured, {status.count('n/a')} n/a, "
        f"{failed} failed): {out / 'leaderboard.md'}"
    )
    return 0 if failed == 0 else 1


def add_parser(sub: Any) -> None:
    """Adds `animat compare` to the command line."""
    from animat.compare import suite
    from animat.compare.tasks import TASKS

    p = sub.add_parser(
        "compare",
        help="every brain on the same tasks, with baselines, in one table",
        description=suite.__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="tasks: "
        + ", ".join(TASKS)
        + "\nentrants: "
        + ", ".join(suite.ENTRANTS)
        + ", Class/front_end, or package.module:Class",
    )
    p.add_argument(
        "--tasks",
        default="homing,rooms,tartarus",
        help=f"comma-separated tasks, of {', '.join(TASKS)} (default: homing,rooms,tartarus)",
    )
    p.add_argument(
        "--brains",
        default=None,
        help="comma-separated entrants (default: "
        + ",".join(suite.DEFAULT_BRAINS)
        + "; every entrant with --full)",
    )
    p.add_argument("--seeds", default="0:2", help="A:B, a,b,c or one seed (default: 0:2)")
    p.add_argument(
        "--arena",
        action="append",
        metavar="TASK:ARENA",
        help="an arena for a task, replacing its defaults (repeatable)",
    )
    p.add_argument(
        "--full", action="store_true", help="every arena of every task, every entrant (long)"
    )
    p.add_argument(
        "--set", action="append", metavar="TASK:KEY.PATH=VALUE", help="an option of a task's runs"
    )
    p.add_argument("--workers", type=int, default=None, help="parallel runs (default: the cores)")
    p.add_argument(
        "--backend", default="local", help="local (a process pool, default) or ray[=ADDRESS]"
    )
    p.add_argument("--out", help="the comparison's folder (default: compare/default)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=_compare_cmd)
