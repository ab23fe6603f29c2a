"""Argument types shared by the command-line tools."""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable

from skijump.errors import ConfigError


def _int_in(text: str, lo: int, hi: int, rule: str) -> int:
    """``text`` as an integer in [lo, hi] (argparse's type error, ending in ``rule``, if it is not)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"{value} is out of range; {rule}")
    return value


def domain_id(text: str) -> int:
    """argparse type: a ROS_DOMAIN_ID in [0, 232]."""
    return _int_in(text, 0, 232, "ROS_DOMAIN_ID must be in [0, 232]")


def bounded_int(lo: int, hi: int) -> Callable[[str], int]:
    """argparse type: an integer in [lo, hi]."""
    return lambda text: _int_in(text, lo, hi, f"it must be in [{lo}, {hi}]")


def default_domain() -> int:
    """$ROS_DOMAIN_ID, or 0 when unset."""
    raw = os.environ.get("ROS_DOMAIN_ID", "0") or "0"
    try:
        return domain_id(raw)
    except argparse.ArgumentTypeError as exc:
        raise ConfigError("ROS_DOMAIN_ID", str(exc)) from None


def add_set_argument(p: argparse.ArgumentParser) -> None:
    """``--set KEY=VALUE`` (repeatable), collected in ``args.sets``."""
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                   help="override a scenario value by its dotted key (repeatable), e.g. --set seed=3 "
                   "--set aircraft.mass_kg=34000 --set lso.policy=bow_down; validated like the file")


def parse_sets(texts: list[str]) -> list[tuple[str, object]]:
    """The (dotted key, value) pairs of ``--set`` options."""
    from skijump.sim.scenario import parse_set

    return [parse_set(t) for t in texts]
