"""``./skijump console pilot|lso``: arguments and entry point (wired into :mod:`skijump.cli`)."""

from __future__ import annotations

import argparse
from pathlib import Path

from skijump.tools.cliargs import default_domain, domain_id


def _fraction(lo: float, hi: float, hi_open: bool):
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (lo <= v < hi if hi_open else lo < v <= hi):
            raise argparse.ArgumentTypeError(f"{v} is out of range {'[' if hi_open else '('}{lo}, {hi}{')' if hi_open else ']'}")
        return v

    return parse


def add_console_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the ``pilot`` and ``lso`` sub-commands (and their options) to ``parser``."""
    sub = parser.add_subparsers(dest="console", required=True, metavar="CONSOLE")
    pilot = sub.add_parser(
        "pilot", help="pilot console: stick and throttle (keyboard or /joy) for a scenario with pilot source: human",
        description="Pilot console. Publishes the stick and throttle on /pilot/console (keys, or sensor_msgs/Joy on "
        "/joy from any joystick driver); shows airspeed, angle of attack, pitch, flight path, height above the sea, "
        "phase and deck motion live. Keys, held as a flight simulator's: Up/w stick forward (nose down), Down/s aft "
        "(nose up), Left/a Right/d roll, released the stick springs back to the trim; PgDn/] PgUp/[ trim aft/forward, "
        "t trim at the stick's position, +/- throttle, c centre, q quit. Joystick axes follow the ROS convention "
        "(stick forward and left positive).",
    )
    lso = sub.add_parser(
        "lso", help="LSO console: deck, LSO advice, LAUNCH/HOLD/ABORT for a scenario with lso source: human",
        description="LSO console. Shows the deck's pitch, roll and heave, the LSO model's prediction and advice and "
        "the aircraft's ready status; keys l LAUNCH, h HOLD, a ABORT, q quit (published on /lso/console). The run "
        "holds the aircraft until LAUNCH; a LAUNCH used stays in force; ABORT keeps it restrained for the run.",
    )
    for p in (pilot, lso):
        p.add_argument("--domain-id", type=domain_id, default=None,
                       help="ROS_DOMAIN_ID of the run (default: $ROS_DOMAIN_ID or 0)")
        p.add_argument("--scenario", type=Path, default=None, metavar="FILE",
                       help="the run's scenario, for the carrier's height at rest (heave); default: the deck data's")
    pilot.add_argument("--axis-pitch", type=int, default=1, metavar="I", help="Joy axis for stick pitch (default 1)")
    pilot.add_argument("--axis-roll", type=int, default=0, metavar="I", help="Joy axis for stick roll (default 0)")
    pilot.add_argument("--axis-throttle", type=int, default=-1, metavar="I",
                       help="Joy axis for the throttle, -1..1 -> 0..1 (default -1: none, keyboard throttle)")
    pilot.add_argument("--invert-pitch", action="store_true", help="stick forward gives nose up (flip the pitch axis)")
    pilot.add_argument("--invert-roll", action="store_true", help="flip the roll axis")
    pilot.add_argument("--invert-throttle", action="store_true", help="flip the throttle axis")
    pilot.add_argument("--dead-zone", type=_fraction(0.0, 1.0, True), default=0.1, metavar="D",
                       help="Joy dead zone in [0, 1): |axis| <= D reads 0, the rest rescaled (default 0.1)")
    pilot.add_argument("--stick-rate", type=_fraction(0.0, 20.0, False), default=1.5, metavar="R",
                       help="stick travel per second while a key is held, and back to the trim on release, "
                       "in (0, 20] (default 1.5: centre to full in 0.67 s)")
    pilot.add_argument("--stick-step", type=_fraction(0.0, 1.0, False), default=0.1, metavar="S",
                       help="pitch trim change per trim key press, in (0, 1] (default 0.1)")
    pilot.add_argument("--key-repeat-delay", type=_fraction(0.05, 2.0, False), default=0.55, metavar="S",
                       help="seconds a lone key press counts as held, to bridge the terminal's auto-repeat delay, "
                       "in (0.05, 2] (default 0.55)")
    pilot.add_argument("--key-repeat-gap", type=_fraction(0.02, 1.0, False), default=0.12, metavar="S",
                       help="seconds without a repeat after which a held key counts as released, in (0.02, 1] "
                       "(default 0.12; raise it when repeats come late or in bunches: a remote terminal, a busy machine)")
    pilot.add_argument("--throttle-step", type=_fraction(0.0, 1.0, False), default=0.05, metavar="S",
                       help="throttle change per key press (default 0.05)")


def cmd_console(args: argparse.Namespace) -> int:
    """Run the console chosen by ``args.console`` until the person quits."""
    if args.domain_id is None:
        args.domain_id = default_domain()
    if args.console == "pilot":
        from skijump.consoles import pilot

        return pilot.main(args)
    from skijump.consoles import lso

    return lso.main(args)
