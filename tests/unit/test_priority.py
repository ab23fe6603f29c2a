"""Real-time scheduling of the critical path (skijump.nodes.priority): which kinds take it, that it
covers every thread of a process and is given up, and that a process without the permission runs at
normal priority and says why. Each case runs in a fresh interpreter, so the test process's own
scheduling is never changed."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from skijump.nodes.priority import CRITICAL_KINDS
from skijump.record.steptable import STAGES


def _child(code: str) -> str:
    res = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    return res.stdout.strip()


def test_the_kinds_on_the_critical_path_are_the_stages_that_wait_for_inputs() -> None:
    # the chain of the step table: the aircraft's state to the airwake, pilot and LSO, theirs back to
    # the aircraft; every stage with inputs is on it, the carrier (no inputs: it works ahead) and the
    # recorder (read by no one) are not
    assert CRITICAL_KINDS == {st.node for st in STAGES if st.inputs} == {"aircraft", "airwake", "pilot", "lso"}


@pytest.mark.skipif(not hasattr(os, "sched_setscheduler"), reason="SCHED_FIFO is Linux's")
def test_realtime_covers_every_thread_and_is_given_up(realtime_allowed: bool) -> None:
    if not realtime_allowed:
        pytest.skip("this process may not use SCHED_FIFO (needs root or CAP_SYS_NICE)")
    out = _child("""
        import os, threading
        from skijump.nodes.priority import scheduling, use_normal, use_realtime
        stop = threading.Event()
        threading.Thread(target=stop.wait).start()  # a thread that exists before the switch
        def policies():
            return sorted({(os.sched_getscheduler(int(t)), os.sched_getparam(int(t)).sched_priority)
                           for t in os.listdir("/proc/self/task")})
        said = use_realtime(3)
        print(len(os.listdir("/proc/self/task")), policies() == [(os.SCHED_FIFO, 3)], said, "|", scheduling())
        use_normal()
        print(policies() == [(os.SCHED_OTHER, 0)], scheduling())
        stop.set()
    """)
    first, second = out.splitlines()
    assert first == "2 True SCHED_FIFO priority 3 | SCHED_FIFO priority 3"
    assert second == "True normal scheduling"


@pytest.mark.skipif(not hasattr(os, "sched_setscheduler"), reason="SCHED_FIFO is Linux's")
def test_without_the_permission_a_process_keeps_normal_scheduling_and_says_why(realtime_allowed: bool) -> None:
    if os.geteuid() != 0 and realtime_allowed:
        pytest.skip("this user may use SCHED_FIFO and cannot drop the permission (not root)")
    out = _child("""
        import os, resource
        from skijump.nodes.priority import scheduling, use_realtime
        if os.geteuid() == 0:  # drop to an unprivileged user with no real-time allowance
            resource.setrlimit(resource.RLIMIT_RTPRIO, (0, 0))
            os.setgid(65534)
            os.setuid(65534)
        print(use_realtime(1))
        print(scheduling())
    """)
    said, now = out.splitlines()
    assert said.startswith("normal scheduling (SCHED_FIFO priority 1 was refused") and "CAP_SYS_NICE" in said
    assert "clock.realtime_priority: 0" in said  # how to say it is not wanted
    assert now == "normal scheduling"


def test_priority_0_leaves_the_scheduling_as_it_is() -> None:
    out = _child("""
        import os
        from skijump.nodes.priority import use_realtime
        before = os.sched_getscheduler(0)
        print(use_realtime(0), os.sched_getscheduler(0) == before)
    """)
    assert out == "normal scheduling (clock.realtime_priority is 0) True"
