"""A node's teardown ends the process, with the node's exit code, even when a ROS call blocks
while holding the GIL."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import time

from skijump.nodes.runtime import TEARDOWN_BACKSTOP_S, TEARDOWN_LIMIT_S

# The executor's shutdown sleeps in libc through ctypes.PyDLL, which keeps the GIL (as a blocked
# pybind11 call does): the limit's threading.Timer cannot run, only faulthandler's thread can.
CHILD = textwrap.dedent("""
    import ctypes
    from skijump.nodes import runtime

    class BlockedExecutor:
        def shutdown(self, timeout_sec):
            ctypes.PyDLL(None).sleep(60)

    runtime._teardown(None, BlockedExecutor(), None, 3)
""")


def test_a_teardown_blocked_holding_the_gil_ends_at_the_backstop_with_its_code_and_the_stacks() -> None:
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, timeout=60)
    wall = time.monotonic() - t0
    limit = TEARDOWN_LIMIT_S + 1.5 * TEARDOWN_BACKSTOP_S  # when the C library's timer exits
    # the blocked call lasts 60 s; the process must end at the backstop (plus interpreter start-up
    # and imports, a few seconds on a busy machine), never by the call returning
    assert limit <= wall < limit + 15, wall
    assert proc.returncode == 3, proc.stderr  # the code the node gave, not faulthandler's 1
    assert "Timeout" in proc.stderr and "in shutdown" in proc.stderr, proc.stderr  # where it hung
    assert "did not finish" not in proc.stderr  # the timer never ran: the GIL was held
