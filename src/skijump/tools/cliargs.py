"""Argument types shared by the command-line tools."""

from __future__ import annotations

import argparse
import os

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


def default_domain() -> int:
    """$ROS_DOMAIN_ID, or 0 when unset."""
    raw = os.environ.get("ROS_DOMAIN_ID", "0") or "0"
    try:
        return domain_id(raw)
    except argparse.ArgumentTypeError as exc:
        raise ConfigError("ROS_DOMAIN_ID", str(exc)) from None
