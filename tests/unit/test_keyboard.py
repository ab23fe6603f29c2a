"""The pilot console's keyboard (skijump.consoles.keyboard) with a made-up clock: a held key moves
the stick at the rate, a released key lets it spring back to the trim at the same rate and no
further, trim keys step the trim, and a joystick's position stays where the joystick put it."""

from __future__ import annotations

import pytest

from skijump.consoles.keyboard import KeyboardStick
from skijump.sim.human import JoyMapping

RATE, DELAY, GAP = 1.0, 0.5, 0.1  # stick per s; first-repeat window and repeat gap, s


def stick() -> KeyboardStick:
    s = KeyboardStick(rate=RATE, trim_step=0.1, throttle_step=0.05, repeat_delay_s=DELAY, repeat_gap_s=GAP)
    s.follow(-0.6, 0.0, 1.0)  # the run's controls: the scenario's pre-pull stick, full throttle
    s.update(0.0)
    return s


def hold(s: KeyboardStick, action: str, t0: float, seconds: float, repeat_hz: float = 30.0) -> float:
    """A key held from t0 for `seconds`: its press, then the terminal's repeats from DELAY on."""
    s.press(action, t0)
    last, t = t0, t0 + DELAY * 0.9  # auto-repeat starts after a delay shorter than the window
    while t <= t0 + seconds:
        s.press(action, t)
        last, t = t, t + 1.0 / repeat_hz
    return last


def test_holding_deflects_at_the_rate_and_release_returns_to_the_trim() -> None:
    s = stick()
    last = hold(s, "pitch_up", 0.0, 0.8)  # 0.8 s of aft stick
    s.update(last)
    assert s.controls()[0] == pytest.approx(-0.6 + RATE * last, abs=1e-12)  # linear in the hold time
    # still held until the repeat gap has passed without a repeat: then back to the trim at the rate
    s.update(last + GAP)
    peak = -0.6 + RATE * (last + GAP)
    assert s.controls()[0] == pytest.approx(peak, abs=1e-12)
    s.update(last + GAP + 0.1)
    assert s.controls()[0] == pytest.approx(peak - RATE * 0.1, abs=1e-12)
    s.update(last + 10.0)
    assert s.controls()[0] == -0.6  # exactly at the trim, not past it
    assert s.controls()[1:] == (0.0, 1.0)  # roll and throttle untouched


def test_a_long_hold_reaches_full_deflection_and_stays_there() -> None:
    s = stick()
    last = hold(s, "pitch_down", 0.0, 3.0)
    s.update(last)
    assert s.controls()[0] == -1.0  # clamped at full forward stick


def test_a_tap_deflects_for_the_repeat_window_then_springs_back() -> None:
    s = stick()
    s.press("roll_right", 1.0)
    s.update(1.0 + DELAY)
    assert s.controls()[1] == pytest.approx(RATE * DELAY, abs=1e-12)
    s.update(1.0 + 2 * DELAY)
    assert s.controls()[1] == pytest.approx(0.0, abs=1e-12)  # the roll trim is neutral


def test_trim_steps_move_the_trim_and_the_released_stick() -> None:
    s = stick()
    for _ in range(10):
        s.press("trim_up", 0.0)
    assert s.controls()[0] == pytest.approx(0.4, abs=1e-12)  # ten steps of 0.1 from the pre-pull -0.6
    last = hold(s, "pitch_down", 1.0, 0.3)
    s.update(last + 5.0)
    assert s.controls()[0] == pytest.approx(0.4, abs=1e-12)  # springs back to the new trim
    for _ in range(30):
        s.press("trim_up", 10.0)
    assert s.controls()[0] == 1.0  # the trim is clamped to the stick's range
    s.press("centre", 11.0)
    assert s.controls() == (0.0, 0.0, 1.0)


def test_throttle_steps_and_the_joystick_position_is_kept() -> None:
    s = stick()
    s.press("throttle_down", 0.0)
    assert s.controls()[2] == pytest.approx(0.95, abs=1e-12)
    s.joy(JoyMapping(axis_pitch=1, axis_roll=0, axis_throttle=-1, dead_zone=0.0), [0.25, -0.5])
    s.update(0.0)
    s.update(5.0)  # no spring on a joystick's position
    assert s.controls() == pytest.approx((0.5, -0.25, 0.95), abs=1e-12)  # ROS: forward + = nose down, left + = roll left


def test_follows_the_simulation_until_the_person_acts() -> None:
    s = stick()
    s.follow(0.7, 0.1, 0.5)
    s.update(1.0)
    assert s.controls() == (0.7, 0.1, 0.5)
    s.press("trim", 1.0)  # acted: the console's own state stands
    s.follow(-1.0, -1.0, 0.0)
    assert s.controls() == (0.7, 0.1, 0.5)
