"""``./skijump``: the project's one command-line tool.

    ./skijump run SCENARIO [--out DIR] [--domain-id N] [--only NAMES] [--network] [--key FILE] [--in-process] [--set KEY=VALUE]...
    ./skijump sweep SCENARIO --seeds A-B [--grid KEY=V1,V2,...]... [--set KEY=VALUE]... [--workers N | --scheduler URL] --out DIR
    ./skijump analyze BAG... --out DIR [--format png|pdf|svg] [--dpi N]
    ./skijump export BAG [--format csv|parquet] [--out FILE]
    ./skijump replay BAG [--rate K | --asap] [--topics T...] [--start S] [--end S] [--loop]
    ./skijump modes [--out DIR]
    ./skijump console pilot|lso [--domain-id N]
    ./skijump bench lockstep | run | physics | replay | clock
    ./skijump bench run [SCENARIO] [--pairs N]
    ./skijump bench lockstep [--steps N]
    ./skijump check SCENARIO [--set KEY=VALUE]...
    ./skijump key FILE
    ./skijump env-plot SCENARIO [--out DIR]
    ./skijump bag info BAG | recover BAG [--out DEST]
    ./skijump clock pause|resume|step N|status [--domain-id N]

Every subcommand answers ``--help``. Errors are printed as one line naming what was wrong (exit
code 2 for bad input, 1 for a failed run), never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path

from skijump.errors import BagError, ConfigError, SkijumpError
from skijump.tools.cliargs import add_set_argument, bounded_int, default_domain, domain_id, parse_sets

ROOT = Path(__file__).resolve().parents[2]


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
        from skijump.record.live import LiveView
        from skijump.tools.inprocess import run_in_process, start_in_process

        storage = next((n.storage for n in scenario.nodes if n.kind == "recorder"), "mcap")
        live = LiveView(args.foxglove_host, args.foxglove) if args.foxglove is not None else None
        if live is not None:
            print(f"[launch] live view on {live.url} (Foxglove: open connection, Foxglove WebSocket)", flush=True)
        print(f"[launch] running {scenario.name} in-process (no ROS graph)", flush=True)
        pending = None
        try:
            if live is None:  # the bag is written on the other core while the figures are drawn
                result, pending = start_in_process(scenario, out / "bag", storage)
            else:
                result = run_in_process(scenario, out / "bag", storage, live)
        finally:
            if live is not None:
                live.close()
        print(f"[launch] in-process run: {result.t[-1]:.2f} s simulated in {result.wall_time_s:.2f} s wall", flush=True)
    else:
        from skijump.record.live import parse_endpoint

        domain = args.domain_id if args.domain_id is not None else default_domain()
        only = [n for n in args.only.split(",") if n] if args.only else None
        peers = [p for p in (args.peers or "").split(";") if p]
        live_at = parse_endpoint(args.foxglove_host, args.foxglove) if args.foxglove is not None else None
        if live_at is not None and not any(n.kind == "recorder" and (only is None or n.name in only) for n in scenario.nodes):
            raise ConfigError("--foxglove", "the live view is served by the recorder: this run starts no recorder node here")
        launcher = Launcher(scenario_file, scenario, out, domain, only, args.network, peers=peers, key_file=args.key,
                            live=live_at)
        if live_at is not None:
            print(f"[launch] live view on ws://{live_at[0]}:{live_at[1]} (served by the recorder; Foxglove: open "
                  "connection, Foxglove WebSocket)", flush=True)
        launcher.run()
        has_recorder = has_recorder and (only is None or any(n.kind == "recorder" and n.name in only for n in scenario.nodes))
    if has_recorder or args.in_process:
        from skijump.tools.analysis import analyze, analyze_runs, summary_preview

        if args.in_process:  # the run's own histories: what the bag holds, without reading it back
            try:  # the figures are drawn while the bag is written; written once the bag is complete
                rows = analyze_runs([(scenario, result.histories, result.events, True, result.lso_final)], out,
                                    before_writing=pending.wait if pending is not None else None)
            finally:
                if pending is not None:
                    pending.wait()  # (returns at once when already waited for)
        else:
            rows = analyze([out / "bag"], out)
        print(f"[launch] figures in {out / 'figures'}, summary in {out / 'summary.md'}", flush=True)
        for row in rows:
            print("[launch] " + summary_preview(row), flush=True)
        print(f"[launch] outputs in {out}", flush=True)
        return _takeoff_code(rows, scenario)
    print(f"[launch] outputs in {out}", flush=True)
    return 0


NO_TAKEOFF_EXIT = 3  # `./skijump run` exit code of a run that ended without a takeoff (no launch, no takeoff)


def _takeoff_code(rows: list[dict], scenario) -> int:
    """0, or NO_TAKEOFF_EXIT with one line saying why when a run ended with the aircraft not flying."""
    from skijump.models.states import NO_TAKEOFF

    for row in rows:
        if row["end_reason"] in NO_TAKEOFF:
            why = ("it was never released (no LAUNCH)" if row["end_reason"] == "no launch"
                   else "it was released but had not left the ramp")
            print(f"skijump: {row['run']}: no takeoff by the end of the run at {scenario.sim.end_time_s:g} s: {why} "
                  f"(end_reason={row['end_reason']!r}; exit code {NO_TAKEOFF_EXIT})", file=sys.stderr, flush=True)
            return NO_TAKEOFF_EXIT
    return 0


def cmd_bag(args: argparse.Namespace) -> int:
    from skijump.record.bag import check_chunks, open_bag, recover_bag

    if args.action == "recover":
        dest, n = recover_bag(args.bag, "bag recovered after the recorder died", args.out)
        print(f"{args.bag}: recovered {n} message(s) into {dest}, marked incomplete; {args.bag} is unchanged")
        return 0
    bag = open_bag(args.bag, damaged_ok=True)
    state = "complete" if bag.complete and not bag.damaged else "INCOMPLETE" if not bag.damaged else "DAMAGED"
    print(f"{bag.path}: {state} ({bag.end_reason or 'no end reason'})")
    for key, value in sorted(bag.extra.items()):
        if key not in ("skijump.complete", "skijump.end_reason"):
            print(f"  {key}: {value}")
    for topic, count in bag.counts.items():
        print(f"  {topic:24s} {bag.topics[topic]:40s} {count}")
    checks = [check_chunks(f) for f in sorted(bag.path.glob("*.mcap"))]
    chunks, verified, unchecked = (sum(getattr(c, k) for c in checks) for k in ("chunks", "verified", "unchecked"))
    print(f"  chunks: {chunks}, CRC verified: {verified}, without CRC: {unchecked}, problems: {len(bag.damaged)}")
    for problem in bag.damaged:
        print(f"  DAMAGED {problem}")
    if bag.damaged:
        raise BagError(f"bag {bag.path} is damaged: {len(bag.damaged)} problem(s), listed above")
    return 0


def cmd_key(args: argparse.Namespace) -> int:
    from skijump.nodes.auth import write_key

    try:
        write_key(args.file)
    except FileExistsError:
        raise ConfigError("FILE", f"{args.file} exists; a run key is never overwritten") from None
    print(f"{args.file}: new run key (mode 0600); give it to every host with --key {args.file}, and to consoles as SKIJUMP_KEY_FILE")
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
    if args.what in ("replay", "clock"):
        module = importlib.import_module(f"skijump.tools.bench_{args.what}")
        return module.main(args, args.domain_id if args.domain_id is not None else default_domain())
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
    if not 0.0 < args.timeout <= 600.0:
        raise ConfigError("--timeout", f"{args.timeout:g} is out of range; allowed (0, 600] s")
    return clockctl.main(args)


TOOL_COMMANDS = (  # name, module, argument adder, command function, help
    ("analyze", "skijump.tools.analysis", "add_analyze_arguments", "cmd_analyze",
     "the paper's figures and a summary table from one or more bags"),
    ("export", "skijump.tools.export", "add_export_arguments", "cmd_export",
     "a bag's time series as CSV or Parquet, units in the column names"),
    ("replay", "skijump.tools.replay", "add_replay_arguments", "cmd_replay", "republish a bag's topics on ROS 2 with /clock"),
    ("console", "skijump.consoles.cli", "add_console_arguments", "cmd_console",
     "human-in-the-loop consoles: pilot (stick, throttle) or lso (LAUNCH/HOLD/ABORT)"),
    ("modes", "skijump.tools.modes", "add_modes_arguments", "cmd_modes",
     "run and compare Table 1's control modes B-, B+, C-, C+ (in-process)"),
    ("sweep", "skijump.tools.sweep", "add_sweep_arguments", "cmd_sweep",
     "launch-window Monte Carlo: seeds x grid values, in-process runs on local cores or Dask"),
    ("sensitivity", "skijump.tools.sensitivity", "add_sensitivity_arguments", "cmd_sensitivity",
     "one-at-a-time sensitivity (mass, thrust, ramp, wind, sea, pilot) as a table in docs/sensitivity.md"),
)


def build_parser(chosen: str | None = None) -> argparse.ArgumentParser:
    """The parser; only the ``chosen`` command's module is imported for its arguments (none without
    a command: the top-level help lists the commands alone, and stays well under a second)."""
    from skijump.record.live import add_live_arguments

    p = argparse.ArgumentParser(prog="skijump", description="Carrier-based aircraft ski-jump takeoff simulation (ROS 2 Jazzy).")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario: every node in its own process, in lockstep")
    run.add_argument("scenario", type=Path, help="scenario YAML file (e.g. scenarios/paper_sea_state_4.yaml)")
    run.add_argument("--out", type=Path, help="output directory (default runs/<name>-<time>)")
    run.add_argument("--domain-id", type=domain_id, help="ROS_DOMAIN_ID for every node (default: $ROS_DOMAIN_ID or 0)")
    run.add_argument("--only", metavar="NAMES", help="comma-separated subset of nodes to start here (e.g. clock,carrier)")
    run.add_argument("--network", action="store_true", help="discover peers on the network, not only on this host")
    run.add_argument("--peers", metavar="HOSTS", help="static DDS peers, ';'-separated (ROS_STATIC_PEERS)")
    run.add_argument("--key", type=Path, metavar="FILE",
                     help="run key shared by every host of a multi-host run (mode 0600; default: a new key per run)")
    run.add_argument("--in-process", action="store_true", help="run every model in this one process (no ROS graph); same bag")
    add_set_argument(run)
    add_live_arguments(run)
    run.set_defaults(func=cmd_run)

    # commands whose arguments live in their (heavier) modules: imported only when that command is
    # parsed, so that e.g. `./skijump clock status` does not load numpy and the analysis first
    for name, module, add, func, text in TOOL_COMMANDS:
        sp = sub.add_parser(name, help=text)
        if name == chosen:
            mod = importlib.import_module(module)
            getattr(mod, add)(sp)
            sp.set_defaults(func=getattr(mod, func))

    bag = sub.add_parser("bag", help="inspect and verify a bag (info), or recover one its recorder left open into a new bag (recover)")
    bag.add_argument("action", choices=["info", "recover"])
    bag.add_argument("bag", type=Path, help="bag folder")
    bag.add_argument("--out", type=Path, help="recover: folder of the new bag (default BAG-recovered beside it)")
    bag.set_defaults(func=cmd_bag)

    key = sub.add_parser("key", help="create a run key file (mode 0600) to share with --key FILE between hosts and consoles")
    key.add_argument("file", type=Path)
    key.set_defaults(func=cmd_key)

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
    clock.add_argument("--timeout", type=float, default=3.0,
                       help="seconds to wait for the clock, (0, 600] (default 3: a run's clock answers well within it)")
    clock.set_defaults(func=cmd_clock)

    bench = sub.add_parser("bench", help="benchmarks that print figures")
    bench.add_argument("what", choices=["lockstep", "run", "physics", "replay", "clock"],
                       help="lockstep: steps/s with 1, 2, 4 participants vs an rclpy ping-pong; "
                       "run: the default scenario's real-time factor distributed and in-process; "
                       "physics: the models alone in one process against JSBSim's F-16; "
                       "replay: the replay's achieved rate at 1x, 4x, 10x, asap with a subscriber; "
                       "clock: wall time of ./skijump clock commands during a paced run")
    bench.add_argument("scenario", nargs="?", type=Path, default=ROOT / "scenarios" / "paper_sea_state_4.yaml",
                       help="for run, physics and replay: the scenario (default scenarios/paper_sea_state_4.yaml)")
    bench.add_argument("--steps", type=int, default=3000, help="lockstep steps per measurement (default 3000)")
    bench.add_argument("--seconds", type=float, default=3.0, help="ping-pong measurement time (default 3 s)")
    bench.add_argument("--pairs", type=bounded_int(1, 20), default=5,
                       help="for run: distributed runs and floors, alternating, in [1, 20] (default 5: one pair's "
                       "ratio varies by 0.1 or more on a shared machine); with more than one, each pair's figures "
                       "and their medians")
    bench.add_argument("--domain-id", type=domain_id, default=None, help="ROS_DOMAIN_ID to use (default: $ROS_DOMAIN_ID or 0)")
    bench.set_defaults(func=cmd_bench)
    return p


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    chosen = next((a for a in argv if not a.startswith("-")), None)
    args = build_parser(chosen).parse_args(argv)
    try:
        return int(args.func(args))
    except ConfigError as exc:
        print(f"skijump: error: {exc}", file=sys.stderr)
        return 2
    except SkijumpError as exc:
        print(f"skijump: error: {exc}", file=sys.stderr)
        return int(getattr(exc, "code", 1))
    except OSError as exc:  # a full disk or another I/O fault while writing outputs
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"skijump: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("skijump: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
