"""``./skijump``: the project's one command-line tool.

    ./skijump run SCENARIO [--out DIR] [--domain-id N] [--only NAMES] [--network]
    ./skijump bench lockstep [--steps N]
    ./skijump check SCENARIO
    ./skijump clock pause|resume|step N|status [--domain-id N]

Every subcommand answers ``--help``. Errors are printed as one line naming what was wrong (exit
code 2 for bad input, 1 for a failed run), never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from skijump.errors import ConfigError, SkijumpError

ROOT = Path(__file__).resolve().parents[2]


def _domain_id(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if not 0 <= value <= 232:
        raise argparse.ArgumentTypeError(f"{value} is out of range; ROS_DOMAIN_ID must be in [0, 232]")
    return value


def _default_domain() -> int:
    raw = os.environ.get("ROS_DOMAIN_ID", "0") or "0"
    try:
        return _domain_id(raw)
    except argparse.ArgumentTypeError as exc:
        raise ConfigError("ROS_DOMAIN_ID", str(exc)) from None


def cmd_run(args: argparse.Namespace) -> int:
    from skijump.sim.scenario import load_scenario
    from skijump.tools.launcher import Launcher

    scenario = load_scenario(args.scenario)
    out = args.out or ROOT / "runs" / f"{scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}"
    domain = args.domain_id if args.domain_id is not None else _default_domain()
    only = [n for n in args.only.split(",") if n] if args.only else None
    launcher = Launcher(args.scenario.resolve(), scenario, out.resolve(), domain, only, args.network)
    code = launcher.run()
    launcher.say(f"outputs in {out}")
    return code


def cmd_check(args: argparse.Namespace) -> int:
    from skijump.sim.scenario import load_scenario

    cfg = load_scenario(args.scenario)
    print(f"{args.scenario}: valid scenario {cfg.name!r} ({len(cfg.nodes)} nodes, dt {cfg.sim.dt_s:g} s, end {cfg.sim.end_time_s:g} s)")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from skijump.tools import bench_lockstep

    return bench_lockstep.main(args)


def cmd_clock(args: argparse.Namespace) -> int:
    from skijump.tools import clockctl

    if args.domain_id is None:
        args.domain_id = _default_domain()
    if args.action == "step" and (args.n is None or args.n < 1):
        raise ConfigError("n", "step needs a number of steps N >= 1")
    return clockctl.main(args)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="skijump", description="Carrier-based aircraft ski-jump takeoff simulation (ROS 2 Jazzy).")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario: every node in its own process, in lockstep")
    run.add_argument("scenario", type=Path, help="scenario YAML file (e.g. scenarios/paper_sea_state_4.yaml)")
    run.add_argument("--out", type=Path, help="output directory (default runs/<name>-<time>)")
    run.add_argument("--domain-id", type=_domain_id, help="ROS_DOMAIN_ID for every node (default: $ROS_DOMAIN_ID or 0)")
    run.add_argument("--only", metavar="NAMES", help="comma-separated subset of nodes to start here (e.g. clock,carrier)")
    run.add_argument("--network", action="store_true", help="discover peers on the network, not only on this host")
    run.set_defaults(func=cmd_run)

    check = sub.add_parser("check", help="validate a scenario file and exit")
    check.add_argument("scenario", type=Path)
    check.set_defaults(func=cmd_check)

    clock = sub.add_parser("clock", help="control a running lockstep clock: pause, resume, step N, status")
    clock.add_argument("action", choices=["pause", "resume", "step", "status"])
    clock.add_argument("n", nargs="?", type=int, help="for step: how many steps to run before pausing again")
    clock.add_argument("--domain-id", type=_domain_id, help="ROS_DOMAIN_ID of the run (default: $ROS_DOMAIN_ID or 0)")
    clock.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the clock (default 10)")
    clock.set_defaults(func=cmd_clock)

    bench = sub.add_parser("bench", help="benchmarks that print figures")
    bench.add_argument("what", choices=["lockstep"], help="lockstep: steps/s with 1, 2, 4 participants vs an rclpy ping-pong")
    bench.add_argument("--steps", type=int, default=3000, help="lockstep steps per measurement (default 3000)")
    bench.add_argument("--seconds", type=float, default=3.0, help="ping-pong measurement time (default 3 s)")
    bench.add_argument("--domain-id", type=_domain_id, default=None, help="ROS_DOMAIN_ID to use (default: $ROS_DOMAIN_ID or 0)")
    bench.set_defaults(func=cmd_bench)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except ConfigError as exc:
        print(f"skijump: error: {exc}", file=sys.stderr)
        return 2
    except SkijumpError as exc:
        print(f"skijump: error: {exc}", file=sys.stderr)
        return int(getattr(exc, "code", 1))
    except KeyboardInterrupt:
        print("skijump: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
