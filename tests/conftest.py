"""Shared fixtures. Tests that start ROS 2 processes each get a DDS domain of their own."""

from __future__ import annotations

import itertools
import os
import threading
import time
from collections.abc import Iterator

import pytest

from skijump.tools.launcher import SAFE_DOMAIN_MAX
from skijump.tools.shm import clean_leftovers

_counter = itertools.count()
# the domain ids tests use: 1..SAFE_DOMAIN_MAX (101), those whose ports lie below Linux's ephemeral
# range (32768 and up; ROS 2's "About Domain ID"): above it a socket any process binds to port 0 can take one of
# the domain's well-known ports, and discovery then fails at random (seen: consoles and a second
# launcher that never met the run's nodes). 0 is left to the user's own runs.
DOMAINS = range(1, SAFE_DOMAIN_MAX + 1)


@pytest.fixture
def domain_id() -> int:
    """A ROS_DOMAIN_ID for one test: distinct within this pytest run (up to len(DOMAINS) tests) and,
    offset by the process id, unlikely to meet a concurrent pytest run's."""
    return DOMAINS[(os.getpid() * 7 + next(_counter)) % len(DOMAINS)]


@pytest.fixture
def far_domain_id(domain_id: int) -> int:
    """A second domain id for a test that runs two: half of DOMAINS away from ``domain_id`` (far
    from the ids of the tests around it in this pytest run)."""
    return DOMAINS[(DOMAINS.index(domain_id) + len(DOMAINS) // 2) % len(DOMAINS)]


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
