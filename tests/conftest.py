"""Shared fixtures. Tests that start ROS 2 processes each get a DDS domain of their own."""

from __future__ import annotations

import itertools
import os
import threading
import time
from collections.abc import Iterator

import pytest

from skijump.tools.shm import clean_leftovers

_counter = itertools.count()


@pytest.fixture
def domain_id() -> int:
    """A ROS_DOMAIN_ID for one test: distinct within this pytest run and, through the process id,
    unlikely to meet another run's (concurrent pytest runs on the machine use other offsets)."""
    return 100 + (os.getpid() * 7 + next(_counter)) % 130


@pytest.fixture(scope="session")
def realtime_allowed() -> bool:
    """Whether this user may put a thread under SCHED_FIFO (root, CAP_SYS_NICE or an RLIMIT_RTPRIO):
    tried in a short-lived thread of its own, so no other thread's scheduling changes."""
    allowed: list[bool] = []

    def probe() -> None:
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(1))
            allowed.append(True)
        except (PermissionError, AttributeError):  # refused, or not Linux
            allowed.append(False)

    thread = threading.Thread(target=probe)
    thread.start()
    thread.join()
    return allowed[0]


@pytest.fixture(scope="session", autouse=True)
def _shared_memory_left_by_killed_nodes() -> Iterator[None]:
    """After the session, remove the Fast DDS files in /dev/shm that no live process uses, created
    during it: the launcher does so after each run, but a test that kills nodes it started itself
    (test_faults leaves a crashed run's on purpose, to start another over them) would leave them on
    the machine (~0.5 MB a participant)."""
    since = time.time()
    yield
    clean_leftovers(since)
