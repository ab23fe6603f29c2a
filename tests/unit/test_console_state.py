"""The consoles' run-state line: waiting, running, paused, ended with the takeoff's outcome."""

from __future__ import annotations

from types import SimpleNamespace

from skijump.consoles.base import run_line, run_outcome


def status(state: int, message: str = "") -> SimpleNamespace:
    return SimpleNamespace(state=state, message=message)


def test_outcome_names_no_launch_no_takeoff_and_a_takeoff_with_its_times() -> None:
    assert run_outcome({}).startswith("no launch")
    assert run_outcome({"release": 6.72, "ramp_entry": 13.4}).startswith("launched at t_sim 6.72 s, no takeoff")
    took = run_outcome({"release": 6.72, "ramp_entry": 13.42, "ramp_exit": 14.92})
    assert took.startswith("took off") and "6.72" in took and "14.92" in took


def test_run_line_follows_the_clock_state() -> None:
    assert "waiting for the simulation" in run_line(None, {})
    assert run_line(status(0), {}).endswith("waiting for participants")
    assert run_line(status(1), {}).endswith("running") and run_line(status(2), {}).endswith("paused")
    assert run_line(status(3, "run complete"), {"release": 2.0}).startswith("RUN       ENDED: launched at t_sim 2.00 s")
    assert "FAILED: participant(s) lso did not" in run_line(status(4, "participant(s) lso did not ..."), {})
