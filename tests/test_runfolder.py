"""Run folders appear whole or not at all, never mix runs, and refuse bad targets early."""

import errno
import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import animat
from animat.runfolder import MANIFEST, RunFolder, is_run_folder, staged

ANIMAT = [sys.executable, "-m", "animat"]


def whole(path: Path) -> bool:
    """Whether `path` is a committed run folder holding exactly its manifest's files."""
    manifest = json.loads((path / MANIFEST).read_text())["files"]
    found = {
        str(f.relative_to(path)): f.stat().st_size
        for f in path.rglob("*")
        if f.is_file() and f.name != MANIFEST
    }
    return found == manifest


@staged
def fake_experiment(*, out, files, fail_after=None, started=None):
    if started is not None:
        started.append(True)
    folder = RunFolder(out)
    for k, name in enumerate(files):
        if fail_after is not None and k == fail_after:
            raise RuntimeError("the experiment failed")
        folder.write_text(name, name * 10)
    return {"files": len(files)}


def leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith(".animat-"))


def test_a_run_folder_appears_whole_and_replaces_an_earlier_run(tmp_path):
    out = tmp_path / "run"
    fake_experiment(out=out, files=["config.toml", "summary.json", "old.txt"])
    assert whole(out) and is_run_folder(out)
    fake_experiment(out=out, files=["config.toml", "summary.json"])
    assert whole(out)
    assert not (out / "old.txt").exists(), "the earlier run's files do not mix with the new run's"
    assert leftovers(tmp_path) == []


def test_a_failed_run_leaves_the_earlier_run_and_no_staging(tmp_path):
    out = tmp_path / "run"
    fake_experiment(out=out, files=["config.toml", "summary.json"])
    before = (out / "summary.json").read_text()
    with pytest.raises(RuntimeError):
        fake_experiment(out=out, files=["config.toml", "summary.json"], fail_after=1)
    assert whole(out) and (out / "summary.json").read_text() == before
    assert leftovers(tmp_path) == []
    with pytest.raises(RuntimeError):
        fake_experiment(out=tmp_path / "fresh", files=["a"], fail_after=0)
    assert not (tmp_path / "fresh").exists()


def test_a_full_disk_does_not_lose_the_earlier_run(tmp_path, monkeypatch):
    out = tmp_path / "run"
    fake_experiment(out=out, files=["config.toml", "summary.json"])

    def full(self, name, text):
        raise OSError(errno.ENOSPC, "No space left on device", str(self.file(name)))

    monkeypatch.setattr(RunFolder, "write_text", full)
    with pytest.raises(OSError):
        fake_experiment(out=out, files=["config.toml"])
    assert whole(out)
    assert leftovers(tmp_path) == []


def test_bad_targets_are_refused_before_the_experiment_starts(tmp_path):
    started = []
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("keep me")
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    for target, words in [
        (other, "not an animat run folder"),
        (a_file, "is a file"),
        (tmp_path / ("x" * 300), "longer than"),
        (a_file / "under" / "run", "cannot be created: .*file.txt is a file, not a folder"),
    ]:
        with pytest.raises(animat.AnimatIOError, match=words) as e:
            fake_experiment(out=target, files=["a"], started=started)
        assert e.value.field == "out", "the argument, not the path (was the path's value)"
    with pytest.raises(animat.AnimatIOError, match="is a file") as e:
        animat.run("explore", out=a_file, sets=["protocol.steps=5"], progress=False)
    assert e.value.field == "out"
    assert started == [], "no work is done for a bad target"
    assert (other / "notes.txt").read_text() == "keep me"


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_a_read_only_parent_is_refused(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        with pytest.raises(animat.AnimatIOError, match="not writable"):
            fake_experiment(out=ro / "run", files=["a"])
    finally:
        ro.chmod(0o700)


def test_the_cli_ends_a_bad_out_with_one_line(tmp_path):
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    for out in [a_file, tmp_path / ("y" * 300)]:
        r = subprocess.run(
            [*ANIMAT, "run", "explore", "--steps", "10", "--out", str(out), "--quiet"],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert r.returncode != 0
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
        assert str(out) in lines[0]


def test_a_closed_pipe_is_not_an_error():
    r = subprocess.run(
        f"{sys.executable} -m animat arenas | head -1",
        shell=True,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.stdout.strip(), "the first line arrived"
    assert "BrokenPipe" not in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_spawn_without_a_viewer_keeps_the_recording(tmp_path, monkeypatch):
    import animat.recording._common as common

    monkeypatch.setattr(common, "_viewer", lambda: None)
    world = animat.World(animat.Arena.preset("open-field"), seed=0)
    trace = animat.simulate(world, animat.RandomWalk(seed=0), 50)
    with pytest.warns(RuntimeWarning, match="no Rerun viewer"):
        animat.record(trace, world.arena, path=tmp_path / "walk.rrd", spawn=True)
    assert (tmp_path / "walk.rrd").stat().st_size > 0


def test_a_killed_run_leaves_the_folder_absent_or_whole(tmp_path):
    """SIGKILL at random moments of real runs: the folder is always absent, the previous
    whole run, or the new whole run."""
    out = tmp_path / "run"
    rng = random.Random(12)
    cmd = [*ANIMAT, "run", "explore", "--steps", "1500", "--seed", "0", "--quiet"]
    # How long a whole run takes here, to kill at moments spread over it.
    t0 = time.monotonic()
    subprocess.run([*cmd, "--out", str(out)], check=True, capture_output=True, timeout=300)
    span = time.monotonic() - t0
    assert whole(out)
    seen_whole = 0
    for _ in range(5):
        proc = subprocess.Popen(
            [*cmd, "--out", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        time.sleep(rng.uniform(0.2, 1.0) * span)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
        if out.exists():
            assert whole(out), "a run folder is never half-written"
            seen_whole += 1
        visible = sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith("."))
        assert visible in ([], ["run"]), visible
    assert seen_whole > 0
    # The next run cleans what the killed ones left behind.
    subprocess.run([*cmd, "--out", str(out)], check=True, capture_output=True, timeout=300)
    assert whole(out) and leftovers(tmp_path) == []


def test_a_file_that_cannot_be_written_is_named_not_its_temporary_twin(tmp_path):
    # `animat show --out /proc/x.png` said "/proc/.x.png.33b5ec30.tmp: No such file".
    from animat.runfolder import atomic_write

    (tmp_path / "a-file").write_text("")
    target = tmp_path / "a-file" / "x.png"
    with pytest.raises(animat.AnimatIOError, match="cannot write it: .*a-file is a file") as e:
        atomic_write(target, lambda tmp: tmp.write_text("x"))
    assert e.value.field == "out"  # a run or sweep folder's file, unless told
    with pytest.raises(animat.AnimatIOError) as e:
        atomic_write(target, lambda tmp: tmp.write_text("x"), field="path")
    assert e.value.field == "path"
