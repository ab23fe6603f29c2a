"""The pilot console's keyboard, as a flight simulator's: hold a key to deflect the stick at a rate,
release it and the stick springs back to the trim; trim keys step the trim.

A terminal reports key presses only (no key releases): a held key arrives as its press, then after
the terminal's auto-repeat delay (typically 250-660 ms) as repeats some 30 times a second. A key
therefore counts as held until no press of it has come for ``repeat_gap_s`` once it repeats, or for
``repeat_delay_s`` after a lone press (a tap deflects the stick for that long).

Axes (units: stick in [-1, 1], the PilotInput convention: pitch aft (nose up) +, roll right +):
- pitch and roll: held toward +1 or -1 at ``rate`` per second; released, back to the trim at the
  same rate, never past it. Pitch trim steps by ``trim_step`` (``trim_up``/``trim_down``), ``trim``
  sets it to the stick's position; the roll trim is 0. When no key is held a trim step moves the
  stick with it.
- throttle: steps of ``throttle_step`` per press (a throttle stays where it is put).
- ``centre``: stick and pitch trim to 0, throttle kept.

Until the person acts the console follows the controls the simulation uses (``follow``): the trim is
then the stick the run uses (e.g. the scenario's pre-pull), so a released key returns there.
"""

from __future__ import annotations

import math

from skijump.sim.human import ConsoleStick

HOLD = {"pitch_up": ("pitch", 1), "pitch_down": ("pitch", -1), "roll_right": ("roll", 1), "roll_left": ("roll", -1)}
TRIM = {"trim_up": 1, "trim_down": -1}
THROTTLE = {"throttle_up": 1, "throttle_down": -1}


def _toward(x: float, target: float, step: float) -> float:
    return min(x + step, target) if target > x else max(x - step, target)


class _Axis:
    """One spring-loaded stick axis: value, trim, held direction and until when it counts as held (s);
    ``returning`` after a key is released, until the value is back at the trim (a joystick's position
    is left where the joystick put it)."""

    def __init__(self) -> None:
        self.value = self.trim = 0.0
        self.held, self.held_until, self.last_press, self.returning = 0, -math.inf, -math.inf, False

    def advance(self, t0: float, t1: float, rate: float) -> None:
        """Move from t0 to t1 (s): toward the held end while held, then back toward the trim."""
        if self.held:
            end = min(t1, self.held_until)
            self.value = _toward(self.value, float(self.held), rate * max(0.0, end - t0))
            if end >= t1:
                return
            self.held, self.returning, t0 = 0, True, end
        if self.returning:
            self.value = _toward(self.value, self.trim, rate * max(0.0, t1 - t0))
            self.returning = self.value != self.trim

    def set(self, value: float) -> None:
        """Put the axis at ``value`` (a joystick, a trim step, centre): not held, not returning."""
        self.value, self.held, self.returning = value, 0, False


class KeyboardStick(ConsoleStick):
    """Console controls from held keys (this module's docstring) and Joy messages (last event wins)."""

    def __init__(self, rate: float, trim_step: float, throttle_step: float, repeat_delay_s: float = 0.55,
                 repeat_gap_s: float = 0.12) -> None:
        super().__init__(trim_step, throttle_step)
        self.rate, self.repeat_delay_s, self.repeat_gap_s = rate, repeat_delay_s, repeat_gap_s
        self.axes = {"pitch": _Axis(), "roll": _Axis()}
        self.t = -math.inf  # time of the last update, s (monotonic)

    def follow(self, stick_pitch: float, stick_roll: float, throttle: float) -> None:
        super().follow(stick_pitch, stick_roll, throttle)
        if not self.touched:
            self.axes["pitch"].value = self.axes["pitch"].trim = stick_pitch
            self.axes["roll"].value = stick_roll

    def update(self, now: float) -> bool:
        """Advance the axes to ``now`` (s); True if the controls changed."""
        before = self.controls()
        if math.isfinite(self.t):
            for axis in self.axes.values():
                axis.advance(self.t, now, self.rate)
        self.t = now
        self.stick_pitch, self.stick_roll = self.axes["pitch"].value, self.axes["roll"].value
        return self.controls() != before

    def press(self, action: str, now: float) -> tuple[float, float, float]:
        """A key press at ``now`` (s): a hold, trim or throttle action (module docstring), or ``centre``."""
        self.update(now)
        self.touched = True
        pitch = self.axes["pitch"]
        if action in HOLD:
            name, direction = HOLD[action]
            axis = self.axes[name]
            repeating = axis.held == direction and now - axis.last_press <= self.repeat_delay_s
            axis.held, axis.last_press, axis.returning = direction, now, False
            axis.held_until = now + (self.repeat_gap_s if repeating else self.repeat_delay_s)
        elif action in TRIM:
            pitch.trim = max(-1.0, min(1.0, pitch.trim + TRIM[action] * self.stick_step))
            if not pitch.held:
                pitch.set(pitch.trim)
        elif action == "trim":
            pitch.trim = pitch.value
        elif action == "centre":
            for axis in self.axes.values():
                axis.trim = 0.0
                axis.set(0.0)
        elif action in THROTTLE:
            self.throttle = max(0.0, min(1.0, self.throttle + THROTTLE[action] * self.throttle_step))
        else:
            raise KeyError(action)
        self.stick_pitch, self.stick_roll = pitch.value, self.axes["roll"].value
        return self.controls()

    def joy(self, mapping, axes) -> tuple[float, float, float]:
        out = super().joy(mapping, axes)
        self.axes["pitch"].set(self.stick_pitch)
        self.axes["roll"].set(self.stick_roll)
        return out
