"""Lockstep protocol logic, free of ROS: the clock's bookkeeping and a participant's step gate.

Protocol (carried over ROS 2 by ``skijump.nodes.clock`` and ``skijump.nodes.participant``):

1. Every participant registers by name before the first tick; the clock knows the expected names
   from the scenario and starts only when all of them have registered.
2. The clock publishes *grants* on a reliable, transient-local topic (message type ``Tick``): tick
   g allows every step up to g (sim time t_k = k * dt, exact in integer nanoseconds). Grants are
   cumulative: a later one supersedes an earlier one, so none needs to arrive individually.
3. A participant computes step k once it holds a grant of at least k and every input it declared
   for step k (each message carries its step): the data dependencies of the step table alone order
   the computation, so within a grant a node steps as soon as its inputs are there, and the results
   are the same whatever the grant. It acknowledges (cumulatively: "every step up to k done") its
   first step, every ``ACK_EVERY``-th step, the step at its grant, its final step, a step after
   which it asks to end the run, and a step done ``ACK_QUIET_FRACTION`` of the clock's timeout
   (wall time) or more after its last acknowledgement (a slow participant is never silent that long).
4. The clock grants up to ``GRANT_WINDOW`` steps beyond the step every participant has
   acknowledged, tick 0 alone first (every node's first step loads its compiled code); paced at
   ``rate`` x real time, only the ticks that are due (:class:`Pacer`); paused, none (``step N``: N
   more). Step N (t_N = end time) is final, its grant says so: participants flush and exit after
   acknowledging it.
5. A participant may ask, in the acknowledgement of step k, to end the run: step k+1 becomes final,
   and the clock grants it as final (lowering a grant already sent: a participant that has passed
   it has nothing left to do, as the final step runs only the carrier, which works ahead anyway).
6. A participant that has not acknowledged the grant and has been silent for the timeout ends the
   run with an error naming it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from skijump.errors import LockstepError
from skijump.units import NS_PER_S


def dt_to_ns(dt_s: float) -> int:
    """The macro step in whole nanoseconds (sim times are exact multiples of it)."""
    dt_ns = round(dt_s * NS_PER_S)
    if dt_ns <= 0:
        raise LockstepError(f"macro step {dt_s} s is shorter than 1 ns")
    return dt_ns


def step_count(end_time_s: float, dt_ns: int) -> int:
    """Number of macro steps N so that t_N is the first step time at or after the end time."""
    end_ns = round(end_time_s * NS_PER_S)
    return -(-end_ns // dt_ns)


# steps the clock grants beyond the step every participant has done: how far the fastest may run
# ahead of the slowest (each held input waits at most this long; the data topics keep twice as many
# samples, skijump.record.qos.DATA); two acknowledgement periods, so a grant seldom runs out
GRANT_WINDOW = 128
# a participant acknowledges every ACK_EVERY-th step (and its first, final and granted steps), and
# sends its bundle with each acknowledgement: the clock's grants then advance by about this much
# each, one grant, a few acknowledgements and a bundle per participant every ACK_EVERY steps instead
# of a tick to and an acknowledgement from every participant each step (the cadence measured best
# in docs/performance.md: 8 steps gave a real-time factor ~20 % lower, 128 no better)
ACK_EVERY = 64
# a participant that is computing acknowledges at least this fraction of the clock's timeout (wall
# time) after its last acknowledgement, however slowly its steps go: the clock takes a participant
# silent for the timeout for a stuck one
ACK_QUIET_FRACTION = 0.25


@dataclass
class ClockCore:
    """Bookkeeping of the lockstep clock: registrations, grants, acknowledgements, pause and step
    budget. Wall times (``now``, s, monotonic) are passed in, for the timeout."""

    expected: tuple[str, ...]
    dt_ns: int
    final_step: int
    window: int = GRANT_WINDOW
    registered: set[str] = field(default_factory=set)
    step: int = -1  # highest step granted
    acked: dict[str, int] = field(default_factory=dict)  # participant -> every step up to it done
    heard: dict[str, float] = field(default_factory=dict)  # participant -> wall time of its last acknowledgement
    granted_at: float = 0.0  # wall time of the last grant
    final_sent: bool = False  # the final step was granted, as final
    paused: bool = False
    budget: int | None = None  # steps still allowed while paused by step-N

    def register(self, name: str) -> tuple[bool, str]:
        if name in self.registered:
            return True, f"{name!r} was already registered"  # a repeated request (a reply was lost)
        if self.step >= 0:
            return False, f"the run has started (step {self.step}); {name!r} cannot join now"
        if name not in self.expected:
            return False, f"{name!r} is not a participant of this scenario (expected: {', '.join(self.expected)})"
        self.registered.add(name)
        self.acked[name] = -1
        return True, "registered"

    @property
    def all_registered(self) -> bool:
        return self.registered == set(self.expected)

    def missing(self) -> list[str]:
        return sorted(set(self.expected) - self.registered)

    @property
    def done_step(self) -> int:
        """The step every participant has done (-1: not step 0 yet)."""
        return min(self.acked.values(), default=-1)

    @property
    def awaited_step(self) -> int:
        """The step every participant is to acknowledge: the latest grant (the final step at most)."""
        return min(self.step, self.final_step)

    def pending(self) -> list[str]:
        """Participants that have not acknowledged the latest grant."""
        target = self.awaited_step
        return sorted(n for n in self.registered if self.acked[n] < target)

    def overdue(self, now: float, limit: float) -> list[str]:
        """Pending participants silent for more than ``limit`` s since the later of the last grant
        and their last acknowledgement."""
        return [n for n in self.pending() if now - max(self.granted_at, self.heard.get(n, 0.0)) > limit]

    def time_ns(self, step: int) -> int:
        return step * self.dt_ns

    def grantable(self) -> int:
        """The highest step that may be granted now, pacing aside (``step`` when none more may)."""
        if not self.all_registered or self.finished:
            return self.step
        done = self.done_step
        upto = min(self.final_step, done + self.window if done >= 0 else 0)  # tick 0 alone first
        if self.paused:
            upto = min(upto, self.step + (self.budget or 0))
        return max(upto, self.step)

    def needs_final_grant(self) -> bool:
        """The final step was lowered to or below a grant already sent (an early end)."""
        return not self.final_sent and self.step >= self.final_step

    def grant(self, upto: int, now: float) -> tuple[int, bool]:
        """Grant every step up to ``upto``; the (step, final) the grant message says."""
        if self.finished or upto > self.final_step or (upto <= self.step and not self.needs_final_grant()):
            raise LockstepError(f"step {upto} cannot be granted now (granted {self.step}, final {self.final_step})")
        if self.budget is not None and upto > self.step:
            self.budget -= upto - self.step
        self.step = max(self.step, upto)
        self.granted_at = now
        final = upto == self.final_step
        self.final_sent = self.final_sent or final
        return upto, final

    def ack(self, name: str, step: int, now: float, end_run: bool = False) -> None:
        """Record that ``name`` has done every step up to ``step`` (and, with ``end_run``, asks
        that step + 1 be the final one)."""
        if name not in self.registered:
            raise LockstepError(f"acknowledgement from unregistered participant {name!r}")
        if step > self.step:
            raise LockstepError(f"{name!r} acknowledged step {step} before tick {step} was sent (now {self.step})")
        self.heard[name] = now
        if end_run and step + 1 < self.final_step:
            self.final_step = step + 1
            self.final_sent = False  # the final grant goes out again, lowered
        self.acked[name] = max(self.acked[name], step)

    @property
    def finished(self) -> bool:
        return self.final_sent and self.done_step >= self.final_step

    def pause(self) -> None:
        self.paused = True
        self.budget = None

    def resume(self) -> None:
        self.paused = False
        self.budget = None

    def step_n(self, n: int) -> None:
        """While paused, allow n more steps to be granted, then stay paused."""
        self.paused = True
        self.budget = n


@dataclass
class Pacer:
    """Wall-clock schedule of a paced run: tick k is due at ``start + (k - origin) * dt / rate``.

    Each deadline is computed from the origin (tick 0 at the run's start, or the first tick after a
    resume), never by adding a period to the previous deadline, so timer latency and slow steps do
    not accumulate: a run that fell behind catches up by sending the overdue ticks at once. Wall
    times in seconds of a monotonic clock."""

    dt_ns: int
    rate: float  # sim seconds per wall second
    start: float | None = None  # wall time tick ``origin`` went out (None: not started)
    origin: int = 0

    def begin(self, step: int, now: float) -> None:
        """Tick ``step`` goes out at ``now``: the schedule restarts from it (run start, resume)."""
        self.start, self.origin = now, step

    def due(self, step: int) -> float:
        """Wall time at which tick ``step`` is due."""
        if self.start is None:
            raise LockstepError("the paced schedule has not started")
        return self.start + (step - self.origin) * self.dt_ns / (self.rate * NS_PER_S)

    def due_through(self, now: float) -> int:
        """The highest step whose deadline is at or before ``now``."""
        if self.start is None:
            raise LockstepError("the paced schedule has not started")
        # 1e-9 of a step: a timer that fires at a deadline must find that step due despite rounding
        return self.origin + int((now - self.start) * self.rate * NS_PER_S / self.dt_ns + 1e-9)

    def lag(self, step: int, now: float) -> float:
        """How late tick ``step`` is at ``now``, s (0 while it is not yet due)."""
        return max(0.0, now - self.due(step))

    def steps_behind(self, step: int, now: float) -> int:
        """Ticks, ``step`` included, whose deadline has passed at ``now`` without them going out."""
        late = self.lag(step, now)
        return 0 if late <= 0 else 1 + int(late * self.rate * NS_PER_S // self.dt_ns)


def ack_due(step: int, granted: int, final: bool, end_run: bool, quiet_s: float = 0.0, timeout_s: float = math.inf) -> bool:
    """Whether a participant acknowledges the step it has just done (see the protocol, 3.);
    ``quiet_s``: wall time since its last acknowledgement, s; ``timeout_s``: the clock's timeout, s."""
    return (step == 0 or final or end_run or step >= granted or step % ACK_EVERY == ACK_EVERY - 1
            or quiet_s >= ACK_QUIET_FRACTION * timeout_s)


@dataclass
class StepGate:
    """A participant's view: releases step k when it is granted and every declared input for k is held.

    Inputs are identified by name; each message carries the step it belongs to (its ``step``
    field). ``lag`` lets an input for step k be the message of step k - lag; an input is awaited
    at the final step only if declared ``on_final``. ``extra(step)`` may add a condition, checked
    before the inputs (e.g. a number of messages announced by another input, which may also tell
    that the step is final: :meth:`end_at`).
    """

    final_step: int
    inputs: dict[str, tuple[int, bool]] = field(default_factory=dict)  # name -> (lag, on_final)
    last_step: int = -1
    granted: int = -1
    held: dict[str, dict[int, Any]] = field(default_factory=dict)
    extra: Callable[[int], bool] | None = None
    final_known: bool = False  # the final step was granted as final (or found from the data)

    def declare(self, name: str, lag: int = 0, on_final: bool = False) -> None:
        self.inputs[name] = (lag, on_final)
        self.held[name] = {}

    def grant_problem(self, step: int, final: bool) -> str | None:
        """Why a grant cannot be this run's (None if it can be)."""
        if step > self.final_step:  # a final grant may only lower the final step (an early end)
            return f"a grant of step {step}, beyond the final step {self.final_step}"
        return None

    def on_grant(self, step: int, final: bool) -> bool:
        """Record a grant; True if it allows something new. A final grant may lower an earlier one
        (the run ends early); the caller checked :meth:`grant_problem`."""
        if final:
            new = not self.final_known or self.granted != step
            self.end_at(step)
            self.granted = step
            return new
        if step <= self.granted:
            return False  # an older grant, or the same again
        self.granted = step
        return True

    def end_at(self, step: int) -> None:
        """Step ``step`` is the final one."""
        self.final_step, self.final_known = step, True

    def unawaited(self, name: str, step: int) -> bool:
        """Whether the message of input ``name`` for ``step`` (its step field) belongs to the final
        step, which does not await that input: a producer that did not know yet that the run ends
        there (an early end) made it, and no step will read it."""
        lag, on_final = self.inputs[name]
        return self.final_known and not on_final and step + lag == self.final_step

    @property
    def finished(self) -> bool:
        """The final step is known and done (or passed: a node that works ahead)."""
        return self.final_known and self.last_step >= self.final_step

    def on_input(self, name: str, step: int, msg: object) -> None:
        if step in self.held[name]:
            raise LockstepError(f"input {name!r} for step {step} arrived twice")
        self.held[name][step] = msg

    def ready(self) -> bool:
        k = self.last_step + 1
        if k > self.granted or (self.final_known and k > self.final_step):
            return False
        if self.extra is not None and not self.extra(k):
            return False
        final = k >= self.final_step
        for name, (lag, on_final) in self.inputs.items():
            if (on_final or not final) and k - lag >= 0 and (k - lag) not in self.held[name]:
                return False
        return True

    def take(self) -> tuple[tuple[int, bool], dict[str, object | None]]:
        """Consume the next step (call it when :meth:`ready`) and its inputs: ((step, final),
        inputs by name; None for inputs not held: before step 0, or not awaited at the final
        step). Every input's message of the step leaves the gate, awaited or not, so that nothing
        older is ever held (a message for a step already taken is never accepted: the caller's
        check)."""
        k = self.last_step + 1
        final = k >= self.final_step
        got: dict[str, object | None] = {}
        for name, (lag, on_final) in self.inputs.items():
            msg = self.held[name].pop(k - lag, None)
            got[name] = msg if on_final or not final else None
        self.last_step = k
        return (k, final), got


def unique_names(names: Iterable[str]) -> list[str]:
    """The names, checking no name repeats (participant names must be unique)."""
    seen: list[str] = []
    for n in names:
        if n in seen:
            raise LockstepError(f"participant name {n!r} is used twice")
        seen.append(n)
    return seen


@dataclass
class Foreign:
    """Messages that no participant of this run could have sent (an impossible step, an unknown
    name, an out-of-range value, a conflicting second message for a step): dropped and counted.
    ``note`` returns the line to log for the first ``LOUD`` of them and every ``EVERY``-th after."""

    LOUD = 10
    EVERY = 100
    count: int = 0

    def note(self, topic: str, why: str) -> str | None:
        self.count += 1
        if self.count <= self.LOUD or self.count % self.EVERY == 0:
            return f"dropped a foreign message on {topic} ({self.count} so far): {why}"
        return None
