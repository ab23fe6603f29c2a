"""The lockstep protocol's bookkeeping, without ROS."""

from __future__ import annotations

import pytest

from skijump.errors import LockstepError
from skijump.record import qos
from skijump.sim.lockstep import ACK_EVERY, GRANT_WINDOW, ClockCore, Pacer, StepGate, ack_due, dt_to_ns, step_count


def test_step_times_are_exact_multiples_of_the_step() -> None:
    dt = dt_to_ns(0.01)
    assert dt == 10_000_000
    assert step_count(15.0, dt) == 1500
    assert step_count(15.001, dt) == 1501  # the first step time at or after the end
    core = ClockCore(("a",), dt, 1500)
    assert core.time_ns(1499) == 14_990_000_000  # no floating-point drift over the run


def test_clock_grants_a_window_beyond_the_step_every_participant_has_done() -> None:
    core = ClockCore(("a", "b"), 10, 100, window=8)
    assert core.register("a") == (True, "registered")
    assert not core.all_registered and core.grantable() == -1
    assert core.register("c")[0] is False
    core.register("b")
    assert core.grantable() == 0  # tick 0 alone first: every node's first step
    assert core.grant(0, now=1.0) == (0, False)
    assert core.grantable() == 0 and core.pending() == ["a", "b"]
    core.ack("a", 0, now=1.1)
    assert core.grantable() == 0 and core.pending() == ["b"]  # b has not done step 0
    core.ack("b", 0, now=1.2)
    assert core.grantable() == 8  # everyone did step 0: 8 steps beyond it
    core.grant(8, now=1.3)
    assert core.register("late")[0] is False  # no joining once started
    core.ack("a", 7, now=1.4)  # a is at 7; b still at 0: the window is counted from the slowest
    assert core.done_step == 0 and core.grantable() == 8
    core.ack("b", 5, now=1.5)
    assert core.done_step == 5 and core.grantable() == 13
    core.ack("b", 3, now=1.6)  # an older acknowledgement arriving late changes nothing
    assert core.done_step == 5
    with pytest.raises(LockstepError, match="acknowledged step 9 before tick 9"):
        core.ack("a", 9, now=1.7)


def _past_step_0(names: tuple[str, ...], final: int, window: int = 8, now: float = 0.0) -> ClockCore:
    """A clock whose participants all registered and did step 0 (acknowledged at ``now``)."""
    core = ClockCore(names, 10, final, window=window)
    for n in names:
        core.register(n)
    core.grant(0, now)
    for n in names:
        core.ack(n, 0, now)
    return core


def test_the_final_step_is_granted_as_final_and_the_run_finishes_when_all_did_it() -> None:
    core = _past_step_0(("a", "b"), 12)
    assert core.grant(core.grantable(), 0.0) == (8, False)
    core.ack("a", 8, 0.0)
    core.ack("b", 8, 0.0)
    assert core.grantable() == 12  # never beyond the final step
    assert core.grant(12, 0.0) == (12, True)
    assert not core.finished
    core.ack("a", 12, 0.0)
    assert not core.finished and core.pending() == ["b"]
    core.ack("b", 12, 0.0)
    assert core.finished and core.grantable() == 12
    with pytest.raises(LockstepError):
        core.grant(13, 0.0)


def test_a_participant_can_end_the_run_below_a_grant_already_sent() -> None:
    core = _past_step_0(("a", "b"), 100)
    core.grant(8, 0.0)
    core.ack("a", 4, 0.0, end_run=True)  # a's step 4 asks to end: step 5 is final
    assert core.final_step == 5 and core.needs_final_grant()
    assert core.grant(5, 0.0) == (5, True)  # the final grant lowers the grant of 8
    assert not core.needs_final_grant() and core.pending() == ["a", "b"]
    core.ack("b", 7, 0.0)  # b had passed step 5 (it works ahead): it is done too
    core.ack("a", 5, 0.0)
    assert core.finished


def test_an_early_end_after_the_final_step_was_granted_is_granted_again_lowered() -> None:
    core = _past_step_0(("a",), 12, window=32)
    assert core.grant(core.grantable(), 0.0) == (12, True)  # the window reaches the end time
    core.ack("a", 9, 0.0, end_run=True)
    assert core.needs_final_grant() and core.grant(10, 0.0) == (10, True)
    core.ack("a", 10, 0.0)
    assert core.finished
    gate = StepGate(final_step=12)
    gate.on_grant(12, True)
    assert gate.grant_problem(10, True) is None and gate.on_grant(10, True) and gate.final_step == 10
    assert gate.grant_problem(11, True) is not None  # never raised again


def test_a_silent_participant_is_overdue_and_named() -> None:
    core = _past_step_0(("a", "b"), 100, now=0.5)
    core.grant(8, 1.0)
    core.ack("a", 8, 2.0)
    core.ack("b", 3, 2.5)  # b is slow but alive
    assert core.overdue(now=3.4, limit=1.0) == []  # silent for 0.9 s only
    assert core.overdue(now=3.6, limit=1.0) == ["b"]  # a acknowledged the grant: not pending
    assert core.overdue(now=10.0, limit=1.0) == ["b"]


def test_pause_and_step_n_budget() -> None:
    core = ClockCore(("a",), 10, 100, window=8)
    core.register("a")
    core.pause()
    assert core.grantable() == -1  # started paused: not even tick 0
    core.step_n(2)
    assert core.grantable() == 0  # tick 0 alone first, then the rest of the budget
    core.grant(0, 0.0)
    core.ack("a", 0, 0.0)
    assert core.grantable() == 1  # one step of the budget left
    core.grant(1, 0.0)
    core.ack("a", 1, 0.0)
    assert core.grantable() == 1  # budget used: paused again
    core.resume()
    assert core.grantable() == 9


def test_gate_runs_granted_steps_as_their_inputs_arrive() -> None:
    gate = StepGate(final_step=10)
    gate.declare("deck")
    gate.declare("state", lag=1)
    gate.on_input("deck", 0, "d0")
    assert not gate.ready()  # not granted yet
    assert gate.on_grant(3, False)
    assert gate.ready()  # step 0 needs state of step -1: none
    (step, final), got = gate.take()
    assert (step, final) == (0, False) and got == {"deck": "d0", "state": None}
    assert gate.on_grant(2, False) is False  # an older grant changes nothing
    gate.on_input("deck", 1, "d1")
    gate.on_input("deck", 2, "d2")
    assert not gate.ready()  # waits for state of step 0
    gate.on_input("state", 0, "s0")
    assert gate.take()[1] == {"deck": "d1", "state": "s0"}
    assert not gate.ready()
    gate.on_input("state", 1, "s1")
    assert gate.take()[1] == {"deck": "d2", "state": "s1"}
    gate.on_input("deck", 3, "d3")
    gate.on_input("deck", 4, "d4")
    gate.on_input("state", 2, "s2")
    gate.on_input("state", 3, "s3")
    gate.take()
    assert not gate.ready()  # step 4 is not granted
    assert gate.held == {"deck": {4: "d4"}, "state": {3: "s3"}}  # only what later steps need
    with pytest.raises(LockstepError, match="arrived twice"):
        gate.on_input("deck", 5, "x")
        gate.on_input("deck", 5, "y")


def test_gate_at_the_final_step_awaits_and_hands_over_only_its_inputs() -> None:
    gate = StepGate(final_step=2)
    gate.declare("deck", on_final=True)
    gate.declare("wind")
    assert gate.grant_problem(3, False) is not None  # beyond the run
    gate.on_grant(2, True)
    for k in (0, 1):
        gate.on_input("deck", k, f"d{k}")
        gate.on_input("wind", k, f"w{k}")
        gate.take()
    gate.on_input("deck", 2, "d2")
    gate.on_input("wind", 2, "w2")  # sent by a node that did not know step 2 was final
    assert gate.ready()
    assert gate.take() == ((2, True), {"deck": "d2", "wind": None})
    assert gate.finished and not gate.ready()
    assert gate.held == {"deck": {}, "wind": {}}  # the final step's unawaited wind left the gate too


def test_the_final_steps_unawaited_inputs_are_told_apart_from_impossible_ones() -> None:
    # a run that ends early: the airwake computes the wind of the step that turns out final before
    # the final grant tells it so, and the recorder (which does not await wind there) may get it
    # after doing that step. That wind is nobody's mistake; a message of an earlier step, of an
    # input the final step awaits, or with a lag that puts it elsewhere, is no such message
    gate = StepGate(final_step=9000)
    gate.declare("deck", on_final=True)
    gate.declare("wind")
    gate.declare("late", lag=1)
    assert not gate.unawaited("wind", 2973)  # the final step is not known yet
    gate.end_at(2973)
    assert gate.unawaited("wind", 2973) and gate.unawaited("late", 2972)
    assert not gate.unawaited("deck", 2973) and not gate.unawaited("wind", 2972) and not gate.unawaited("late", 2973)


def test_a_final_grant_lowers_the_grant_and_ends_a_node_that_passed_it() -> None:
    gate = StepGate(final_step=100)
    gate.on_grant(8, False)
    for _ in range(7):
        gate.take()  # a node without inputs (the carrier) runs ahead to its grant
    assert gate.last_step == 6 and not gate.finished
    assert gate.grant_problem(5, True) is None
    gate.on_grant(5, True)
    assert gate.finished and not gate.ready()


def test_acknowledgements_every_few_steps_and_at_the_grant() -> None:
    n = 5 * ACK_EVERY  # a grant several acknowledgement periods ahead
    due = [k for k in range(n) if ack_due(k, granted=n - 1, final=False, end_run=False)]
    assert due[0] == 0 and due[-1] == n - 1 and all(b - a <= ACK_EVERY for a, b in zip(due, due[1:], strict=False))
    assert len(due) <= 2 + n // ACK_EVERY  # a few, not one a step
    assert ack_due(13, granted=13, final=False, end_run=False)  # caught up with the grant: says so
    assert ack_due(14, granted=40, final=True, end_run=False) and ack_due(14, granted=40, final=False, end_run=True)


def test_a_slow_participant_acknowledges_before_the_clock_takes_it_for_a_stuck_one() -> None:
    # one step every 0.7 s of wall time, far below its grant and the step cadence: only the time
    # since its last acknowledgement makes it acknowledge, often enough that it is never overdue
    timeout, t_step = 2.0, 0.7
    core = _past_step_0(("slow",), 1000, window=GRANT_WINDOW, now=0.0)
    core.grant(GRANT_WINDOW, 0.0)
    acked_at, acks = 0.0, 0
    for k in range(1, 40):
        now = k * t_step
        assert core.overdue(now, timeout) == [], (k, now)
        if ack_due(k, GRANT_WINDOW, False, False, now - acked_at, timeout):
            core.ack("slow", k, now)
            acked_at, acks = now, acks + 1
    assert acks == 39  # 0.7 s >= a quarter of the 2 s timeout: every step
    assert not ack_due(5, GRANT_WINDOW, False, False, quiet_s=0.49, timeout_s=2.0)  # mid-period and recent


def test_a_repeated_registration_is_accepted_even_after_the_start() -> None:
    """A participant whose reply was lost asks again; it must not be turned away."""
    core = ClockCore(("a", "b"), 10, 5)
    core.register("a")
    core.register("b")
    core.grant(0, 0.0)
    assert core.register("b") == (True, "'b' was already registered")
    assert core.register("c")[0] is False


def test_paced_deadlines_are_counted_from_the_start_and_do_not_drift() -> None:
    # 10 ms steps at half real time: tick k is due k * 20 ms after tick 0, whatever happened between
    pacer = Pacer(dt_to_ns(0.01), 0.5)
    with pytest.raises(LockstepError):
        pacer.due(1)  # no schedule before the first tick
    pacer.begin(0, now=100.0)
    assert pacer.due(0) == 100.0
    assert pacer.due(1) == pytest.approx(100.02, abs=1e-12)
    # k * dt / rate from the start, not a sum of k periods: after 360 000 steps (2 h of wall time)
    # the deadline is exact to the resolution of a float64 wall time (~1e-11 s at 7300 s)
    assert pacer.due(360_000) == pytest.approx(100.0 + 360_000 * 0.02, abs=1e-9)
    total = 100.0
    for _ in range(360_000):
        total += 0.01 / 0.5  # what adding one period per tick would give instead
    assert abs(total - (100.0 + 7200.0)) > abs(pacer.due(360_000) - 7300.0)


def test_a_late_tick_does_not_move_the_later_deadlines() -> None:
    pacer = Pacer(dt_to_ns(0.01), 1.0)
    pacer.begin(0, now=0.0)
    # tick 1 due at 0.010 s went out only at 0.250 s: ticks 2.. keep their places on the schedule
    assert pacer.lag(1, now=0.25) == pytest.approx(0.24)
    assert pacer.due(2) == pytest.approx(0.02)
    assert pacer.steps_behind(1, now=0.25) == 25  # ticks 1..25 (due at 0.01..0.25 s) are overdue
    assert pacer.steps_behind(2, now=0.015) == 0 and pacer.lag(2, now=0.015) == 0.0  # not yet due


def test_a_resume_restarts_the_schedule_from_its_tick() -> None:
    pacer = Pacer(dt_to_ns(0.01), 2.0)
    pacer.begin(0, now=10.0)
    pacer.begin(500, now=70.0)  # paused at step 499 for a minute: the pause is not owed back as a burst
    assert pacer.due(500) == 70.0
    assert pacer.due(600) == pytest.approx(70.0 + 100 * 0.01 / 2.0)
    assert pacer.steps_behind(500, now=70.0) == 0


def test_the_ticks_due_at_a_time_are_those_whose_deadline_passed() -> None:
    pacer = Pacer(dt_to_ns(0.01), 1.0)
    pacer.begin(1, now=5.0)
    assert pacer.due_through(5.0) == 1
    assert pacer.due_through(pacer.due(7)) == 7  # a timer firing at a deadline finds that tick due
    assert pacer.due_through(pacer.due(7) - 1e-4) == 6
    assert pacer.due_through(5.25) == 26  # 0.25 s late: ticks 2..26 are all due (caught up at once)


def test_a_data_topic_keeps_every_step_a_reader_may_not_have_taken_yet() -> None:
    # a producer runs at most GRANT_WINDOW steps beyond the step its slowest reader has done, so up
    # to GRANT_WINDOW + 1 of its samples are not taken yet: a shallower history would overwrite one
    assert qos.DATA.depth >= GRANT_WINDOW + 1
