"""``python -m skijump.consoles pilot|lso ...``: the same as ``./skijump console pilot|lso ...``."""

import sys

from skijump.cli import main

if __name__ == "__main__":
    sys.exit(main(["console", *sys.argv[1:]]))
