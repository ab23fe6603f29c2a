"""Pilot console: stick and throttle from the keyboard or a joystick, published on ``/pilot/console``.

Publishes a ``skijump_interfaces/PilotInput`` (source HUMAN, ``received`` = wall time of the key
press or Joy message, step 0) at every change; the pilot node of a ``source: human`` scenario
holds the latest and uses it at every step. ``sensor_msgs/Joy`` on ``/joy`` (any joystick driver,
e.g. ``ros2 run joy joy_node``) sets the axes through :class:`skijump.sim.human.JoyMapping`; the
keyboard works as a flight simulator's (:mod:`skijump.consoles.keyboard`): hold to deflect the stick
at a rate, release and it springs back to the trim; trim keys step the trim; +/- step the throttle.
Until the person acts the console follows the controls the simulation uses (``/pilot/input``), so
the trim starts at the stick the run uses (the scenario's pre-pull).

Shows live: airspeed, angle of attack, pitch, flight-path angle, height above the sea, load factor,
phase, ready status, deck pitch/roll/heave, the console's controls and those in use, the last event.
"""

from __future__ import annotations

import curses
import time
from typing import Any

from skijump.consoles.base import (
    PHASE_NAMES,
    Console,
    clock_line,
    deck_line,
    deg,
    link_line,
    now_ns,
    run_console,
    run_line,
    sim_time,
    wall_msg,
)
from skijump.consoles.keyboard import KeyboardStick
from skijump.nodes.auth import sign_console
from skijump.sim.human import JoyMapping

KEYS = {
    curses.KEY_UP: "pitch_down", ord("w"): "pitch_down",  # stick forward: nose down
    curses.KEY_DOWN: "pitch_up", ord("s"): "pitch_up",  # stick aft: nose up
    curses.KEY_LEFT: "roll_left", ord("a"): "roll_left",
    curses.KEY_RIGHT: "roll_right", ord("d"): "roll_right",
    ord("+"): "throttle_up", ord("="): "throttle_up",
    ord("-"): "throttle_down", ord("_"): "throttle_down",
    curses.KEY_NPAGE: "trim_up", ord("]"): "trim_up",  # trim aft (nose up)
    curses.KEY_PPAGE: "trim_down", ord("["): "trim_down",  # trim forward (nose down)
    ord("t"): "trim",  # trim at the stick's position
    ord("c"): "centre",
}
HELP = ["keys (hold): Up/w stick forward (nose down)  Down/s aft (nose up)  Left/a Right/d roll",
        "      trim: PgDn/] aft  PgUp/[ forward  t here    +/- throttle  c centre  q quit"]


class PilotConsole(Console):
    title = "pilot console"

    def __init__(self, node: Any, args: Any) -> None:
        super().__init__(node, args)
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import Joy
        from skijump_interfaces.msg import AircraftState, DeckState, PilotInput

        from skijump.nodes import topics

        self.PilotInput = PilotInput
        self.mapping = JoyMapping(axis_pitch=args.axis_pitch, axis_roll=args.axis_roll, axis_throttle=args.axis_throttle,
                                  invert_pitch=args.invert_pitch, invert_roll=args.invert_roll,
                                  invert_throttle=args.invert_throttle, dead_zone=args.dead_zone)
        self.stick = KeyboardStick(args.stick_rate, args.stick_step, args.throttle_step, args.key_repeat_delay,
                                   args.key_repeat_gap)
        self.aircraft = self.deck = self.in_use = None
        self.joy_count = 0
        self.last_source = "-"
        self.topic = topics.PILOT_CONSOLE  # signed for the run (skijump.nodes.auth.sign_console)
        self.pub = node.create_publisher(PilotInput, topics.PILOT_CONSOLE, topics.STATUS_QOS)
        sensor = qos_profile_sensor_data
        node.create_subscription(AircraftState, topics.AIRCRAFT_STATE, self._set("aircraft"), sensor)
        node.create_subscription(DeckState, topics.DECK_STATE, self._set("deck"), sensor)
        node.create_subscription(PilotInput, topics.PILOT_INPUT, self._on_in_use, sensor)
        node.create_subscription(Joy, topics.JOY, self._on_joy, sensor)

    def _set(self, attr: str):
        def store(msg: Any) -> None:
            setattr(self, attr, msg)

        return store

    def _on_in_use(self, msg: Any) -> None:
        self.in_use = msg
        with self.lock:
            self.stick.follow(msg.stick_pitch, msg.stick_roll, msg.throttle)

    def _on_joy(self, msg: Any) -> None:
        with self.lock:
            self.joy_count += 1
            self.stick.joy(self.mapping, msg.axes)
            self._publish("joystick")

    def _publish(self, source: str) -> None:
        """Send the console's controls (called with the lock held)."""
        p, r, th = self.stick.controls()
        msg = self.PilotInput(step=0, stick_pitch=p, stick_roll=r, throttle=th, source=self.PilotInput.SOURCE_HUMAN,
                              received=wall_msg(now_ns()))
        msg.header.frame_id = "body"
        if self.aircraft is not None:
            msg.header.stamp = self.aircraft.header.stamp  # the sim time the person was looking at
        self.pub.publish(sign_console(self.topic, msg, self.status))
        self.last_source = source

    def on_key(self, key: int) -> bool:
        if key in (ord("q"), ord("Q")):
            return False
        action = KEYS.get(key)
        if action is not None:
            with self.lock:
                self.stick.press(action, time.monotonic())
                self._publish("keyboard")
        return True

    def tick(self) -> None:
        """A held or released key moves the stick between key presses: publish as it moves."""
        with self.lock:
            if self.stick.update(time.monotonic()):
                self._publish("keyboard")

    def lines(self) -> list[str]:
        a, u = self.aircraft, self.in_use
        out = [f"skijump pilot console   ROS domain {self.args.domain_id}",
               clock_line(self.status, None if a is None else sim_time(a)),
               run_line(self.status, self.events),
               link_line("pilot node", self.pub, self.status) + f"   /joy messages: {self.joy_count}", ""]
        if a is None:
            out.append("AIRCRAFT  (no aircraft state yet)")
        else:
            phase = PHASE_NAMES[a.phase] if a.phase < len(PHASE_NAMES) else str(a.phase)
            out += [
                f"AIRCRAFT  phase {phase:9s}  ready {'yes' if a.ready else 'no '}",
                f"  airspeed         {a.airspeed:7.1f} m/s    angle of attack {deg(a.alpha):+6.2f} deg",
                f"  pitch            {deg(a.euler_inertial.y):+7.2f} deg    flight path     {deg(a.flight_path):+6.2f} deg",
                f"  height above sea {a.height_above_sea:7.2f} m      load factor     {a.load_factor:6.2f}",
            ]
        out.append(deck_line(self.deck, self.h_cm))
        out.append("")
        p, r, th = self.stick.controls()
        out.append(f"CONSOLE   stick pitch {p:+5.2f}  roll {r:+5.2f}  throttle {th:4.2f}   (last: {self.last_source})")
        if u is None:
            out.append("IN USE    (no pilot input seen yet)")
        else:
            src = "human" if u.source == u.SOURCE_HUMAN else "automatic"
            out.append(
                f"IN USE    stick pitch {u.stick_pitch:+5.2f}  roll {u.stick_roll:+5.2f}  throttle {u.throttle:4.2f}   ({src})"
            )
        e = self.event
        out.append("last event: -" if e is None else f"last event: {e.kind} at {sim_time(e):.2f} s {e.detail}".rstrip())
        out += ["", *HELP]
        return out


def main(args: Any) -> int:
    return run_console("skijump_pilot_console", PilotConsole, args)
