"""Finds import cycles between the modules of Rust crates.

    python3 tools/module_cycles.py crates/world/src crates/brain/src ...

The modules of a crate are read from `lib.rs` along its `mod name;` declarations, as
rustc finds them (`#[path = "..."]` included). Module `m` depends on module `n` when its
code names `n` through a path: `crate::n::Item`, `super::Item`, `self::n`, or a `use` tree
such as `use crate::{n::Item, k}`. A path ending in a name that a module re-exports
(`pub use`) is followed to where the name comes from, so `crate::World` depends on `world`.
A path into an ancestor does not count: a child module always sits inside its parent.

Test code is left out: comments and strings, every item under `#[cfg(test)]` (so the test
modules it declares), and the files named `tests.rs` or `*_tests.rs` or lying in a
`tests/` folder. Each strongly connected component of more than one module is printed
with its edges, and the exit status is 1 if there is any.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

# Comments, strings and char literals, matched together so that `"//"` stays a string.
NOISE = re.compile(
    r"//[^\n]*|/\*.*?\*/|r(#*)\".*?\"\1|b?\"(?:\\.|[^\"\\])*\"|'(?:\\.|[^'\\])'", re.S
)
COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
CFG_TEST = re.compile(r"#\[cfg\(test\)\]")
VIS = r"(?:pub(?:\([^)]*\))?\s+)?"
USE = re.compile(rf"\b({VIS})use\s+([^;]+);")
PATH = re.compile(r"\b(?:crate|super|self)(?:\s*::\s*\w+)+")
MOD = re.compile(r"\bmod\s+(\w+)\s*;")
# `#[path = "file.rs"]`, maybe other attributes, then the `mod` it places.
PATH_ATTR = re.compile(rf'#\[path\s*=\s*"([^"]+)"\]\s*(?:#\[[^\]]*\]\s*)*{VIS}mod\s+(\w+)\s*;')


def is_test_file(rel: Path) -> bool:
    """Whether a file holds only tests, by its name or folder."""
    return rel.stem == "tests" or rel.stem.endswith("_tests") or "tests" in rel.parts[:-1]


def strip(text: str) -> str:
    """The code without comments, strings and `#[cfg(test)]` items (test modules among
    them, inline or declared)."""
    text = NOISE.sub(" ", text)
    out, i = [], 0
    while m := CFG_TEST.search(text, i):
        out.append(text[i : m.start()])
        j = m.end()
        # The item ends at its first `;` outside braces, or where its first block closes.
        depth = 0
        while j < len(text):
            if text[j] == "{":
                depth += 1
            elif text[j] == "}":
                depth -= 1
                if depth == 0:
                    break
            elif text[j] == ";" and depth == 0:
                break
            j += 1
        i = j + 1
    out.append(text[i:])
    return "".join(out)


def expand(tree: str) -> list[tuple[list[str], str]]:
    """The paths of a `use` tree, each with the name it binds: `a::{b, c as d}` gives
    `(['a', 'b'], 'b')` and `(['a', 'c'], 'd')`."""
    tree = re.sub(r"\s*(::|[{},])\s*", r"\1", tree.strip())
    if "{" not in tree:
        path, _, alias = tree.partition(" as ")
        segs = path.split("::")
        return [(segs, alias.strip() or segs[-1])]
    head, body = tree.split("{", 1)
    items, depth, start = [], 0, 0
    for k, ch in enumerate(body[: body.rfind("}")] + ","):
        depth += (ch == "{") - (ch == "}")
        if ch == "," and depth == 0:
            items.append(body[start:k])
            start = k + 1
    prefix = [s for s in head.split("::") if s]
    return [(prefix + p, n) for item in items if item for p, n in expand(item)]


class Crate:
    """The modules of one crate (from `lib.rs` along its `mod` declarations, `#[path]`
    included), what each re-exports, and the code of each."""

    def __init__(self, src: Path):
        self.code: dict[tuple[str, ...], str] = {}
        self.visit(src / "lib.rs", (), src, src)
        # Re-exported names: module -> name -> the absolute path it stands for.
        self.reexports: dict[tuple[str, ...], dict[str, list[str]]] = {m: {} for m in self.code}
        for m, text in self.code.items():
            for u in USE.finditer(text):
                for path, bound in expand(u.group(2)):
                    if u.group(1) and bound != "*":
                        self.reexports[m][bound] = self.absolute(m, path)

    def visit(self, file: Path, name: tuple[str, ...], folder: Path, src: Path) -> None:
        """Reads module `name` from `file`, then the children it declares (outside
        `#[cfg(test)]`), whose files lie in `folder` unless a `#[path]` says otherwise."""
        if not file.is_file() or is_test_file(file.relative_to(src)):
            return
        raw = file.read_text()
        self.code[name] = text = strip(raw)
        paths = {m: p for p, m in PATH_ATTR.findall(COMMENTS.sub(" ", raw))}
        for child in MOD.findall(text):
            if child in paths:
                f = file.parent / paths[child]
                sub = f.parent if f.name == "mod.rs" else f.parent / f.stem
            else:
                sub, f = folder / child, folder / f"{child}.rs"
                f = f if f.is_file() else sub / "mod.rs"
            self.visit(f, name + (child,), sub, src)

    def absolute(self, m: tuple[str, ...], path: list[str]) -> list[str]:
        """`path` as written in module `m` (after `crate`, `super` or `self`, or starting
        at a child of `m`), from the crate root."""
        if path[-1] == "self":  # `use a::{self, B}`
            path = path[:-1]
        if path[0] == "crate":
            return path[1:]
        base = list(m)
        if path[0] == "self":
            path = path[1:]
        while path and path[0] == "super":
            base, path = base[:-1], path[1:]
        return base + path

    def resolve(self, path: list[str], hops: int = 0) -> tuple[str, ...]:
        """The module that defines what `path` (absolute) names: its longest module
        prefix, or, when the next segment is a name that module re-exports, where that
        name leads."""
        k = max(k for k in range(len(path) + 1) if tuple(path[:k]) in self.code)
        module = tuple(path[:k])
        if k < len(path) and hops < 16 and (target := self.reexports[module].get(path[k])):
            return self.resolve(target + path[k + 1 :], hops + 1)
        return module

    def edges(self) -> dict[tuple[str, ...], set[tuple[str, ...]]]:
        """Module -> the modules it depends on (ancestors left out)."""
        graph: dict[tuple[str, ...], set[tuple[str, ...]]] = {}
        for m, text in self.code.items():
            paths = [p for u in USE.finditer(text) for p, _ in expand(u.group(2))]
            bare = USE.sub(" ", text)
            paths += [re.sub(r"\s+", "", p).split("::") for p in PATH.findall(bare)]
            deps = set()
            for p in paths:
                if p[0] in ("crate", "super", "self") or p[0] in self.child_names(m):
                    deps.add(self.resolve(self.absolute(m, p)))
            graph[m] = {d for d in deps if d != m and m[: len(d)] != d}
        return graph

    def child_names(self, m: tuple[str, ...]) -> set[str]:
        """The names of `m`'s child modules (a bare path may start with one)."""
        return {c[-1] for c in self.code if len(c) == len(m) + 1 and c[:-1] == m}


def cycles(graph: dict) -> list[list]:
    """The strongly connected components with more than one node (Tarjan, iterative)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is None:  # v is done: it roots a component, or its parent's low drops
                work.pop()
                if low[v] == index[v]:
                    comp = [v]
                    while (x := stack.pop()) != v:
                        comp.append(x)
                    on.difference_update(comp)
                    if len(comp) > 1:
                        out.append(sorted(comp))
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
            elif w not in index:
                index[w] = low[w] = len(index)
                stack.append(w)
                on.add(w)
                work.append((w, iter(sorted(graph[w]))))
            elif w in on:
                low[v] = min(low[v], index[w])
    return out


def label(m: tuple[str, ...]) -> str:
    """A module's path as Rust writes it (`lib` for the root)."""
    return "::".join(m) or "lib"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("src", nargs="+", type=Path, help="a crate's src/ folder")
    args = parser.parse_args()
    found = 0
    for src in args.src:
        graph = Crate(src).edges()
        for comp in cycles(graph):
            found += 1
            print(f"{src}: cycle among {', '.join(map(label, comp))}")
            for m in comp:
                inside = sorted(label(d) for d in graph[m] if d in comp)
                print(f"  {label(m)} -> {', '.join(inside)}")
    if found:
        print(f"module cycles: {found}")
        return 1
    print(f"module cycles: none in {len(args.src)} crate(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
