"""Removing the Fast DDS shared-memory files a run leaves in ``/dev/shm``.

Fast DDS's shared-memory transport keeps, per participant and per port, files named
``fastrtps_*`` (segments, ports, their lock files) that every process using them maps or holds
open; a SIGKILLed process cannot remove its own, and some port files outlive even a clean exit.
A file is a leftover when no live process maps it or holds it open (``/proc/*/maps``,
``/proc/*/fd``).

:func:`clean_leftovers` removes only leftovers owned by this user, created since a given time and
at least ``MIN_AGE_S`` old (a process that has just created a file maps it a moment later), so a
live run on the machine never loses a file.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

SHM_DIR = Path("/dev/shm")
MIN_AGE_S = 1.0
PREFIXES = ("fastrtps_", "sem.fastrtps_")


def in_use(shm_dir: Path = SHM_DIR) -> set[str]:
    """Names of files in ``shm_dir`` that a live process (readable by this user) maps or has open."""
    used: set[str] = set()
    prefix = str(shm_dir) + "/"
    for pid in (p for p in os.listdir("/proc") if p.isdigit()):
        try:
            with open(f"/proc/{pid}/maps", encoding="utf-8", errors="replace") as f:
                used.update(w[len(prefix):] for line in f for w in line.split()[5:6] if w.startswith(prefix))
            for fd in os.listdir(f"/proc/{pid}/fd"):
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
                if target.startswith(prefix):
                    used.add(target[len(prefix):])
        except OSError:  # the process ended meanwhile, or is not ours to read
            continue
    return used


def clean_leftovers(since: float, shm_dir: Path = SHM_DIR, wait_young: bool = False) -> list[str]:
    """Remove this user's Fast DDS files in ``shm_dir`` created at or after ``since`` (wall time, s)
    that no live process uses; returns the names removed. ``wait_young``: first wait until the
    youngest such file is ``MIN_AGE_S`` old (a node stopping can create a port file in its last
    moments: it opens the port of a peer already gone to say goodbye), instead of leaving it."""
    now, uid = time.time(), os.getuid()
    try:
        names = sorted(n for n in os.listdir(shm_dir) if n.startswith(PREFIXES))
    except OSError:
        return []
    candidates, youngest = [], None
    for name in names:
        try:
            st = (shm_dir / name).stat()
        except OSError:
            continue
        if st.st_uid != uid or st.st_ctime < since:
            continue
        if now - st.st_ctime >= MIN_AGE_S:
            candidates.append(name)
        else:
            youngest = st.st_ctime if youngest is None else max(youngest, st.st_ctime)
    if wait_young and youngest is not None:
        time.sleep(max(0.0, youngest + MIN_AGE_S - time.time()))
        return clean_leftovers(since, shm_dir)
    if not candidates:
        return []
    used = in_use(shm_dir)
    removed = []
    for name in candidates:
        if name not in used:
            try:
                (shm_dir / name).unlink()
                removed.append(name)
            except OSError:
                pass
    return removed
