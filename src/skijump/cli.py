"""``./skijump``: the project's one command-line tool.

    ./skijump run SCENARIO [--out DIR] [--domain-id N] [--only NAMES] [--network] [--in-process] [--set KEY=VALUE]...
    ./skijump sweep SCENARIO --seeds A-B [--grid KEY=V1,V2,...]... [--set KEY=VALUE]... [--workers N | --scheduler URL] --out DIR
    ./skijump analyze BAG... --out DIR
    ./skijump replay BAG [--rate K | --asap] [--topics T...]
    ./skijump modes [--out DIR]
    ./skijump console pilot|lso [--domain-id N]
    ./skijump bench lockstep | run
    ./skijump bench lockstep [--steps N]
    ./skijump check SCENARIO [--set KEY=VALUE]...
    ./skijump env-plot SCENARIO [--out DIR]
    ./skijump bag info|recover BAG
    ./skijump clock pause|resume|step N|status [--domain-id N]

Every subcommand answers ``--help``. Errors are printed as one line naming what was wrong (exit
code 2 for bad input, 1 for a failed run), never a traceback.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from skijump.errors import ConfigError, SkijumpError
from skijump.tools.cliargs import default_domain, domain_id

ROOT = Path(__file__).resolve().parents[2]


def add_set_argument(p: argparse.ArgumentParser) -> None:
    """``--set KEY=VALUE`` (repeatable), collected in ``args.sets``."""
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                   help="override a scenario value by its dotted key (repeatable), e.g. --set seed=3 "
                   "--set aircraft.mass_kg=34000 --set lso.policy=bow_down; validated like the file")


def parse_sets(texts: list[str]) -> list[tuple[str, object]]:
    """The (dotted key, value) pairs of ``--set`` options."""
    from skijump.sim.scenario import parse_set

    return [parse_set(t) for t in texts]


def cmd_run(args: argparse.Namespace) -> int:
    from skijump.sim.scenario import load_scenario, scenario_document
    from skijump.tools.launcher import Launcher

    sets = parse_sets(args.sets)
    scenario = load_scenario(args.scenario, sets)
    out = (args.out or ROOT / "runs" / f"{scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}").resolve()
    if (out / "bag").exists():
        raise ConfigError("--out", f"{out} already holds a run (bag/); choose another directory")
    scenario_file = args.scenario.resolve()
    if sets and not args.in_process:  # the nodes read the effective scenario (overrides marked in it)
        import yaml

        out.mkdir(parents=True, exist_ok=True)
        scenario_file = out / "scenario.yaml"
        scenario_file.write_text(yaml.safe_dump(scenario_document(args.scenario, sets), sort_keys=False), encoding="utf-8")
    has_recorder = any(n.kind == "recorder" for n in scenario.nodes)
    if args.in_process:
        from skijump.tools.inprocess import run_in_process

        storage = next((n.storage for n in scenario.nodes if n.kind == "recorder"), "mcap")
        print(f"[launch] running {scenario.name} in-process (no ROS graph)", flush=True)
        result = run_in_process(scenario, out / "bag", storage)
        print(f"[launch] in-process run: {result.t[-1]:.2f} s simulated in {result.wall_time_s:.2f} s wall", flush=True)
    else:
        domain = args.domain_id if args.domain_id is not None else default_domain()
        only = [n for n in args.only.split(",") if n] if args.only else None
        peers = [p for p in (args.peers or "").split(";") if p]
        launcher = Launcher(scenario_file, scenario, out, domain, only, args.network, peers=peers)
        launcher.run()
        has_recorder = has_recorder and (only is None or any(n.kind == "recorder" and n.name in only for n in scenario.nodes))
    if has_recorder or args.in_process:
        from skijump.tools.analysis import analyze

        rows = analyze([out / "bag"], out)
        print(f"[launch] figures in {out / 'figures'}, summary in {out / 'summary.md'}", flush=True)
        for row in rows:
            print("[launch] " + ", ".join(f"{k}={_fmt(row.get(k))}" for k in SUMMARY_PREVIEW), flush=True)
    print(f"[launch] outputs in {out}", flush=True)
    return 0


SUMMARY_PREVIEW = ("release_time_s", "ramp_entry_time_s", "ramp_exit_time_s", "exit_speed_deck_mps",
                   "exit_airspeed_mps", "max_aoa_deg", "min_height_sea_m", "sink_below_lip_m")  # fmt: skip


def _fmt(v: object) -> str:
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def cmd_bag(args: argparse.Namespace) -> int:
    from skijump.tools.bag import open_bag, recover_bag

    if args.action == "recover":
        n = recover_bag(args.bag, "bag recovered after the recorder died")
        print(f"{args.bag}: recovered {n} message(s); marked incomplete")
        return 0
    bag = open_bag(args.bag)
    print(f"{bag.path}: {'complete' if bag.complete else 'INCOMPLETE'} ({bag.end_reason or 'no end reason'})")
    for topic, count in bag.counts.items():
        print(f"  {topic:24s} {bag.topics[topic]:40s} {count}")
    return 0


def cmd_env_plot(args: argparse.Namespace) -> int:
    from skijump.sim.scenario import load_scenario
    from skijump.tools.env_plot import plot_environment

    scenario = load_scenario(args.scenario)
    if not 1.0 <= args.duration <= 600.0:
        raise ConfigError("--duration", f"{args.duration:g} is out of range; allowed [1, 600] s")
    out = (args.out or ROOT / "runs" / f"env-{scenario.name}").resolve()
    for path in plot_environment(scenario, out, duration_s=args.duration):
        print(path)
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from skijump.sim.scenario import load_scenario

    cfg = load_scenario(args.scenario, parse_sets(args.sets))
    sim = cfg.sim
    print(f"{args.scenario}: valid scenario {cfg.name!r} ({len(cfg.nodes)} nodes, dt {sim.dt_s:g} s, end {sim.end_time_s:g} s)")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    if args.what == "physics":
        from skijump.tools import bench_physics

        return bench_physics.main(args)
    if args.what == "run":
        from skijump.tools import bench_run

        return bench_run.main(args, args.domain_id if args.domain_id is not None else default_domain())
    from skijump.tools import bench_lockstep

    return bench_lockstep.main(args)


def cmd_clock(args: argparse.Namespace) -> int:
    from skijump.tools import clockctl

    if args.domain_id is None:
        args.domain_id = default_domain()
    if args.action == "step" and (args.n is None or args.n < 1):
        raise ConfigError("n", "step needs a number of steps N >= 1")
    return clockctl.main(args)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="skijump", description="Carrier-based aircraft ski-jump takeoff simulation (ROS 2 Jazzy).")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario: every node in its own process, in lockstep")
    run.add_argument("scenario", type=Path, help="scenario YAML file (e.g. scenarios/paper_sea_state_4.yaml)")
    run.add_argument("--out", type=Path, help="output directory (default runs/<name>-<time>)")
    run.add_argument("--domain-id", type=domain_id, help="ROS_DOMAIN_ID for every node (default: $ROS_DOMAIN_ID or 0)")
    run.add_argument("--only", metavar="NAMES", help="comma-separated subset of nodes to start here (e.g. clock,carrier)")
    run.add_argument("--network", action="store_true", help="discover peers on the network, not only on this host")
    run.add_argument("--peers", metavar="HOSTS", help="static DDS peers, ';'-separated (ROS_STATIC_PEERS)")
    run.add_argument("--in-process", action="store_true", help="run every model in this one process (no ROS graph); same bag")
    add_set_argument(run)
    run.set_defaults(func=cmd_run)

    from skijump.tools import analysis, modes, replay, sweep

    sw = sub.add_parser("sweep", help="launch-window Monte Carlo: seeds x grid values, in-process runs on local cores or Dask")
    sweep.add_sweep_arguments(sw)
    sw.set_defaults(func=sweep.cmd_sweep)

    an = sub.add_parser("analyze", help="the paper's figures and a summary table from one or more bags")
    analysis.add_analyze_arguments(an)
    an.set_defaults(func=analysis.cmd_analyze)

    rp = sub.add_parser("replay", help="republish a bag's topics on ROS 2 with /clock")
    replay.add_replay_arguments(rp)
    rp.set_defaults(func=replay.cmd_replay)

    from skijump.consoles.cli import add_console_arguments, cmd_console

    console = sub.add_parser("console", help="human-in-the-loop consoles: pilot (stick, throttle) or lso (LAUNCH/HOLD/ABORT)")
    add_console_arguments(console)
    console.set_defaults(func=cmd_console)

    md = sub.add_parser("modes", help="run and compare Table 1's control modes B-, B+, C-, C+ (in-process)")
    modes.add_modes_arguments(md)
    md.set_defaults(func=modes.cmd_modes)

    bag = sub.add_parser("bag", help="inspect a bag (info), or recover one its recorder left open (recover)")
    bag.add_argument("action", choices=["info", "recover"])
    bag.add_argument("bag", type=Path, help="bag folder")
    bag.set_defaults(func=cmd_bag)

    env = sub.add_parser("env-plot", help="draw a scenario's deck profile, a sample of deck motion and airwake (PNG)")
    env.add_argument("scenario", type=Path)
    env.add_argument("--out", type=Path, help="output directory (default runs/env-<name>)")
    env.add_argument("--duration", type=float, default=120.0, help="seconds of deck motion to draw (default 120)")
    env.set_defaults(func=cmd_env_plot)

    check = sub.add_parser("check", help="validate a scenario file and exit")
    check.add_argument("scenario", type=Path)
    add_set_argument(check)
    check.set_defaults(func=cmd_check)

    clock = sub.add_parser("clock", help="control a running lockstep clock: pause, resume, step N, status")
    clock.add_argument("action", choices=["pause", "resume", "step", "status"])
    clock.add_argument("n", nargs="?", type=int, help="for step: how many steps to run before pausing again")
    clock.add_argument("--domain-id", type=domain_id, help="ROS_DOMAIN_ID of the run (default: $ROS_DOMAIN_ID or 0)")
    clock.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the clock (default 10)")
    clock.set_defaults(func=cmd_clock)

    bench = sub.add_parser("bench", help="benchmarks that print figures")
    bench.add_argument("what", choices=["lockstep", "run", "physics"],
                       help="lockstep: steps/s with 1, 2, 4 participants vs an rclpy ping-pong; "
                       "run: the default scenario's real-time factor distributed and in-process; "
                       "physics: the models alone in one process against JSBSim's F-16")
    bench.add_argument("scenario", nargs="?", type=Path, default=ROOT / "scenarios" / "paper_sea_state_4.yaml",
                       help="for run and physics: the scenario (default scenarios/paper_sea_state_4.yaml)")
    bench.add_argument("--steps", type=int, default=3000, help="lockstep steps per measurement (default 3000)")
    bench.add_argument("--seconds", type=float, default=3.0, help="ping-pong measurement time (default 3 s)")
    bench.add_argument("--domain-id", type=domain_id, default=None, help="ROS_DOMAIN_ID to use (default: $ROS_DOMAIN_ID or 0)")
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
