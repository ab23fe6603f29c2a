"""Real-time scheduling of the processes on a step's critical path.

Every step waits on one chain of processes: the aircraft publishes its state, the airwake, pilot
and LSO compute their outputs from it, the aircraft integrates the next step from theirs, and the
acknowledgements go to the clock, which grants the next window. Under Linux's normal scheduler a
process woken by a message on that chain can wait for a core behind one that is not on it (the
recorder writing its bag, the carrier working ahead, any other program). Under ``SCHED_FIFO`` it
takes a core at once and keeps it until it waits again; the processes off the chain run whenever
the chain waits, which on 2 cores is most of the time (docs/performance.md: the default run 5.9 to
8.2x real time, medians of five alternating runs).

The scenario's ``clock.realtime_priority`` (1-49; 0: normal scheduling) is the ``SCHED_FIFO``
priority of the clock and of every participant on the chain (:func:`on_critical_path`), and in a
paced run of every participant (:func:`realtime_participant`); it stays
below the kernel's interrupt threads (priority 50), the network's among them, which deliver the
chain's messages between hosts.
A process takes it once its start-up is done (the clock when it starts listening for
registrations, a participant when the clock accepts it: numba's compilation and loading are
behind it), for all its threads (Fast DDS's receive threads are on the chain too), and gives it up
when it closes. It needs root, ``CAP_SYS_NICE`` or an ``RLIMIT_RTPRIO`` of at least the priority;
without, the process runs at normal priority and says so. The kernel's real-time throttling
(``/proc/sys/kernel/sched_rt_runtime_us``, 95 % of each second by default) leaves the other
processes the rest even if a real-time process never waits.
"""

from __future__ import annotations

import os

from skijump.record.steptable import PRODUCER, STAGES, in_bundles

# the node kinds on the chain: the producers of every stream a stage waits for within the step (one
# it reads from its topic, not from bundles: the carrier's are read in bundles, as it works ahead to
# the clock's grant; the recorder is on no one's path)
CRITICAL_KINDS: frozenset[str] = frozenset(PRODUCER[n].node for st in STAGES for n in st.inputs if not in_bundles(n, recorder=False))


def on_critical_path(kind: str) -> bool:
    """Whether a participant of node kind ``kind`` is on every step's critical path."""
    return kind in CRITICAL_KINDS


def realtime_participant(kind: str, paced: bool) -> bool:
    """Whether a participant of node kind ``kind`` takes the real-time priority: on the chain
    always; in a paced run every participant. There the schedule is the goal, not the rate: a
    participant off the chain still acknowledges every step, and one that waits for a core behind
    another program delays the clock's next grant (the carrier and the recorder behind one busy
    core put a 1x run 0.1-0.8 s behind its schedule, docs/performance.md), while a paced run uses
    a fraction of the cores, so the others are not starved."""
    return paced or on_critical_path(kind)


def _threads() -> list[int]:
    """The ids of this process's threads (Linux: /proc/self/task)."""
    try:
        return [int(t) for t in os.listdir("/proc/self/task")]
    except OSError:
        return [0]  # no /proc: the calling thread alone


def _set_all(policy: int, priority: int) -> None:
    for tid in _threads():
        try:
            os.sched_setscheduler(tid, policy, os.sched_param(priority))
        except ProcessLookupError:
            pass  # the thread ended meanwhile


def use_realtime(priority: int) -> str:
    """Put every thread of this process under ``SCHED_FIFO`` at ``priority`` (0: leave the
    scheduling as it is); what this process now runs under, in words, for its log."""
    if priority == 0:
        return "normal scheduling (clock.realtime_priority is 0)"
    if not hasattr(os, "sched_setscheduler"):
        return "normal scheduling (SCHED_FIFO is not available on this platform)"
    try:
        _set_all(os.SCHED_FIFO, priority)
    except PermissionError:
        _set_all(os.SCHED_OTHER, 0)  # threads already switched go back: all or none
        return (f"normal scheduling (SCHED_FIFO priority {priority} was refused: it needs root, CAP_SYS_NICE "
                f"or an RLIMIT_RTPRIO of {priority}; clock.realtime_priority: 0 says it is not wanted)")
    return f"SCHED_FIFO priority {priority}"


def use_normal() -> None:
    """Put every thread of this process back under normal scheduling (if it was changed)."""
    if hasattr(os, "sched_getscheduler") and os.sched_getscheduler(0) == os.SCHED_FIFO:
        _set_all(os.SCHED_OTHER, 0)


def scheduling() -> str:
    """The calling thread's scheduling policy and priority as the kernel reports them."""
    if not hasattr(os, "sched_getscheduler"):
        return "normal scheduling"
    policy = os.sched_getscheduler(0)
    if policy == os.SCHED_FIFO:
        return f"SCHED_FIFO priority {os.sched_getparam(0).sched_priority}"
    return "normal scheduling"
