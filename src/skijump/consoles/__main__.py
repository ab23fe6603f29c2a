"""``python -m skijump.consoles pilot|lso ...``: the same as ``./skijump console pilot|lso ...``."""

from __future__ import annotations

import argparse
import sys

from skijump.consoles.cli import add_console_arguments, cmd_console
from skijump.errors import SkijumpError


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="skijump console", description="human-in-the-loop consoles")
    add_console_arguments(p)
    args = p.parse_args(argv)
    try:
        return cmd_console(args)
    except SkijumpError as exc:
        print(f"skijump console: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
