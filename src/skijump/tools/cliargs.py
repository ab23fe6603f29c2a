"""Argument types shared by the command-line tools."""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable

from skijump.errors import ConfigError


def domain_id(text: str) -> int:
    """argparse type: a ROS_DOMAIN_ID in [0, 232]."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if not 0 <= value <= 232:
        raise argparse.ArgumentTypeError(f"{value} is out of range; ROS_DOMAIN_ID must be in [0, 232]")
    return value


def bounded_int(lo: int, hi: int) -> Callable[[str], int]:
    """argparse type: an integer in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is out of range; it must be in [{lo}, {hi}]")
        return value

    return parse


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
