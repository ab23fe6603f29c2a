"""Clean-up of Fast DDS shared-memory leftovers (skijump.tools.shm), on a directory of its own."""

from __future__ import annotations

import mmap
import time
from pathlib import Path

import skijump.tools.shm as shm


def test_only_unused_files_of_the_run_that_are_old_enough_are_removed(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(shm, "MIN_AGE_S", 0.0)
    old = tmp_path / "fastrtps_port7001"
    old.write_bytes(b"x")
    since = time.time() + 0.01
    time.sleep(0.05)  # ctime resolution: the files below are created after `since`
    zombie, lock = tmp_path / "fastrtps_0123456789abcdef", tmp_path / "fastrtps_0123456789abcdef_el"
    sem = tmp_path / "sem.fastrtps_port7411_mutex"
    mapped, held, other = tmp_path / "fastrtps_port7413", tmp_path / "fastrtps_port7413_el", tmp_path / "notes.txt"
    for f in (zombie, lock, sem, mapped, held, other):
        f.write_bytes(b"\0" * 4096)
    # held open and mapped by this process, as a node holds its lock file and maps its port
    with held.open("rb"), mapped.open("r+b") as f, mmap.mmap(f.fileno(), 0):
        removed = shm.clean_leftovers(since, tmp_path)
        assert sorted(removed) == sorted(p.name for p in (zombie, lock, sem))
        assert mapped.exists() and held.exists()  # in use by a live process (this one)
    assert old.exists() and other.exists()  # older than the run, or not Fast DDS's
    assert shm.clean_leftovers(since, tmp_path) == [mapped.name, held.name]  # no longer in use


def test_files_younger_than_the_minimum_age_are_kept(tmp_path: Path) -> None:
    young = tmp_path / "fastrtps_port7001"
    young.write_bytes(b"x")  # just created: its process may not have mapped it yet
    assert shm.clean_leftovers(0.0, tmp_path) == [] and young.exists()


def test_a_file_too_young_to_judge_is_left_or_waited_for(tmp_path: Path, monkeypatch) -> None:
    # a file created a moment ago may be about to be mapped by its maker: it is not removed at once;
    # with wait_young (the launcher, every node gone) the call waits until it is MIN_AGE_S old
    monkeypatch.setattr(shm, "MIN_AGE_S", 0.3)
    since = time.time() - 0.01
    young = tmp_path / "fastrtps_port7415"
    young.write_bytes(b"\0" * 64)
    assert shm.clean_leftovers(since, tmp_path) == [] and young.exists()
    t0 = time.monotonic()
    assert shm.clean_leftovers(since, tmp_path, wait_young=True) == [young.name]
    assert not young.exists() and time.monotonic() - t0 < 1.0  # waited no longer than MIN_AGE_S (+ slack)
