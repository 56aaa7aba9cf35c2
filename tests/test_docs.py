"""The documentation cannot rot: every Python block of the README and of the site's pages
runs, every figure a page shows is drawn by its code, every command line it shows parses,
and the site builds strictly with every link inside it resolving."""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from io import StringIO
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(ROOT / "tools"))

import docs_exec  # noqa: E402
import docs_links  # noqa: E402

PAGES = [ROOT / "README.md", *sorted(DOCS.rglob("*.md"))]
RUNNABLE = [p for p in PAGES if any(b.runs for b in docs_exec.blocks(p.read_text()))]


def _name(page: Path) -> str:
    return str(page.relative_to(ROOT))


@pytest.fixture(scope="session")
def outputs(tmp_path_factory: pytest.TempPathFactory):
    """Runs a page once per session, in a folder of its own under one root (laid out as
    the docs, which the site build reads with ANIMAT_DOCS_OUTPUTS)."""
    root = tmp_path_factory.mktemp("docs-outputs")
    done: dict[Path, dict[str, Path]] = {}

    def run(page: Path) -> dict[str, Path]:
        if page not in done:
            rel = page.relative_to(DOCS) if page.is_relative_to(DOCS) else Path("_root") / page.name
            with redirect_stdout(StringIO()):
                done[page] = docs_exec.run_page(page, root / rel)
        return done[page]

    run.root = root  # type: ignore[attr-defined]
    return run


def test_the_pages_have_code_to_run():
    names = {_name(p) for p in RUNNABLE}
    assert "README.md" in names
    assert {
        "docs/tutorials/getting-started.md",
        "docs/tutorials/arenas.md",
        "docs/tutorials/own-brain.md",
        "docs/tutorials/sweeps.md",
        "docs/tutorials/ratinabox.md",
        "docs/tutorials/cells.md",
        "docs/tutorials/gym.md",
        "docs/comparison.md",
        *(f"docs/papers/paper00{k}.md" for k in range(4)),
    } <= names


@pytest.mark.parametrize("page", RUNNABLE, ids=_name)
def test_page_runs_and_draws_what_it_shows(page: Path, outputs):
    shown = outputs(page)
    for src in docs_exec.images(page.read_text()):
        if not (page.parent / src).is_file():
            assert src in shown, src
            assert shown[src].stat().st_size > 1000, f"{src} is empty"


def _commands(page: Path) -> list[str]:
    """The `animat ...` command lines of a page's `sh` blocks (continuations joined)."""
    out = []
    for block in docs_exec.blocks(page.read_text()):
        if block.language not in ("sh", "bash", "console"):
            continue
        text = block.code.replace("\\\n", " ")
        for line in text.splitlines():
            words = shlex.split(line, comments=True)
            if words[:1] == ["animat"]:
                out.append(" ".join(shlex.quote(w) for w in words[1:]))
    return out


COMMANDS = [(p, c) for p in PAGES for c in _commands(p)]


@pytest.mark.parametrize(("page", "line"), COMMANDS, ids=[f"{_name(p)}:{c}" for p, c in COMMANDS])
def test_command_lines_parse(page: Path, line: str):
    """Every `animat ...` line the docs show is accepted by the command line's parser
    (parsed, not run). Lines for an experiment this checkout does not register are left
    out: the papers' experiments arrive package by package."""
    from animat.cli import parser
    from animat.experiments import EXPERIMENTS

    words = shlex.split(line)
    if words[:1] in (["run"], ["sweep"]) and len(words) > 1 and not words[1].startswith("-"):
        if words[1] not in EXPERIMENTS:
            pytest.skip(f"{words[1]} is not registered in this checkout")
    err = StringIO()
    try:
        with redirect_stdout(StringIO()), redirect_stderr(err):
            parser().parse_args(words)
    except SystemExit as e:
        assert e.code == 0, f"{_name(page)}: animat {line}\n{err.getvalue()}"


def test_link_checker_finds_broken_links_and_anchors(tmp_path: Path):
    (tmp_path / "a").mkdir()
    (tmp_path / "index.html").write_text(
        '<a href="a/">ok</a><a href="a/#here">ok</a><a href="b/">missing</a>'
        '<a href="a/#there">no anchor</a><a href="https://example.org/x">external</a>'
        '<img src="img.png"><a href="#top" id="top">self</a>'
    )
    (tmp_path / "a" / "index.html").write_text('<h2 id="here">Here</h2><a href="../">up</a>')
    assert docs_links.broken_links(tmp_path) == [
        "index.html: b/",
        "index.html: a/#there (no such anchor)",
        "index.html: img.png",
    ]


def test_site_builds_strictly_and_every_link_inside_resolves(tmp_path: Path, outputs):
    for page in RUNNABLE:
        if page.is_relative_to(DOCS):
            outputs(page)
    site = tmp_path / "site"
    env = {**os.environ, "ANIMAT_DOCS_OUTPUTS": str(outputs.root), "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "-d", str(site)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert (site / "tutorials" / "figures" / "walk.png").is_file()
    for page in ("native", "experiments", "cells", "gym", "compare"):
        assert (site / "reference" / "api" / page / "index.html").is_file(), page
    assert docs_links.broken_links(site) == []


def test_blocks_are_read_with_their_language_title_and_classes():
    text = (
        "text\n"
        "```python\nx = 1\n```\n"
        '```python title="m.py"\ndef f():\n    return 2\n```\n'
        "```{.python .no-run}\nimport nothing\n```\n"
        "!!! note\n    ```sh\n    animat arenas\n    ```\n"
        "````md\n```python\nnot a block of its own\n```\n````\n"
    )
    found = docs_exec.blocks(text)
    assert [(b.language, b.file, b.runs) for b in found] == [
        ("python", None, True),
        ("python", "m.py", False),
        ("python", None, False),
        ("sh", None, False),
        ("md", None, False),
    ]
    assert found[0].line == 3 and found[0].code == "x = 1\n"
    assert found[3].code == "animat arenas\n"
    with pytest.raises(docs_exec.DocError, match="never closed"):
        docs_exec.blocks("```python\nx = 1\n")


def test_a_failing_block_names_its_page_and_line(tmp_path: Path):
    page = tmp_path / "page.md"
    page.write_text(
        '```python title="helper.py"\nVALUE = 3\n```\n\n'
        "```python\nfrom helper import VALUE\nassert VALUE == 3\n```\n\n"
        "```python\nx = VALUE\nraise RuntimeError('boom')\n```\n"
    )
    with pytest.raises(docs_exec.DocError, match=r"page\.md:11: the block failed") as e:
        docs_exec.run_page(page, tmp_path / "work")
    assert "boom" in str(e.value) and 'page.md", line 12' in str(e.value)


def test_an_image_the_code_does_not_write_is_an_error(tmp_path: Path):
    page = tmp_path / "page.md"
    page.write_text(
        "```python\nopen('figures/a.png', 'wb').write(b'x' * 2000)\n```\n"
        "![a](figures/a.png)\n![b](figures/b.png)\n"
    )
    with pytest.raises(docs_exec.DocError, match="shows figures/b.png, which its code"):
        docs_exec.run_page(page, tmp_path / "work")
