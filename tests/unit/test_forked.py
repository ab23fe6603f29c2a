"""skijump.tools.forked: a call run in a forked child gives back its result, its OSError as it was
(errno, message, file name), or any other failure named; waiting twice gives the same answer."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest

from skijump.tools.forked import ChildFailed, Forked


def test_the_result_comes_back_from_the_child_and_the_child_has_its_own_pid() -> None:
    here = os.getpid()
    child = Forked(lambda: (os.getpid(), [1.5, "two"]))
    (pid, value) = child.wait()
    assert pid != here and value == [1.5, "two"]
    assert child.wait() == (pid, value)  # waited for once, answered again


def test_an_os_error_keeps_its_errno_and_file_name(tmp_path: Path) -> None:
    missing = tmp_path / "no" / "such" / "dir" / "file"
    child = Forked(lambda: missing.write_bytes(b"x"))
    with pytest.raises(OSError) as info:
        child.wait()
    assert info.value.errno == errno.ENOENT and info.value.filename == str(missing)


def test_any_other_failure_is_named() -> None:
    def fail() -> None:
        raise KeyError("speed_deck")

    with pytest.raises(ChildFailed, match="KeyError: 'speed_deck'"):
        Forked(fail).wait()


def test_a_child_that_dies_without_a_report_is_said_to() -> None:
    with pytest.raises(ChildFailed, match="status 9 without a report"):
        Forked(lambda: os.kill(os.getpid(), 9)).wait()
