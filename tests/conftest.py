"""Shared fixtures. Tests that start ROS 2 processes each get a DDS domain of their own."""

from __future__ import annotations

import itertools
import os

import pytest

_counter = itertools.count()


@pytest.fixture
def domain_id() -> int:
    """A ROS_DOMAIN_ID for one test: distinct within this pytest run and, through the process id,
    unlikely to meet another run's (concurrent pytest runs on the machine use other offsets)."""
    return 100 + (os.getpid() * 7 + next(_counter)) % 130
