"""``./skijump replay BAG [--rate K | --asap] [--topics T ...] [--domain-id N]``: republish a bag on ROS 2.

Every recorded topic (or the ``--topics`` subset) gets an rclpy publisher of the topic's type with the
QoS the run used (:mod:`skijump.nodes.topics`: clock for ``/clock``, protocol for ``/lockstep/tick``,
data for the rest), and the bag's messages go out in bag order as the recorded CDR bytes (no
decoding), ``/clock`` included, so ``use_sim_time`` consumers follow the replayed sim time.

Pace: ``rate=1`` the recorded pace (a message with log time t goes out at wall time
start + (t - t_first) / rate), ``rate=k`` k times faster, ``rate=None`` as fast as possible.

Start: the replay first waits up to ``wait_s`` (default 10 s) until at least one subscriber is matched
on a requested topic (``wait_all``: on every requested topic), then ``delay_s`` more (default 0.5 s)
so that the consumer's other subscriptions match too (DDS discovery is per endpoint); with no
subscriber by the deadline it starts anyway and says so. ``wait_s=0`` gives a plain start delay.

Delivery: the publishers are reliable; before the writer's history (keep-last) could overwrite a
sample not yet acknowledged, the replay waits for the acknowledgements (``wait_for_all_acked``), so a
reliable reader receives every message, in order per topic (DDS orders samples per writer, not across
topics). A keep-last reader slower than the replay can still drop samples from its own queue at
``--asap``: record with a keep-all reader or replay at a rate.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError
from skijump.tools.bag import open_bag


def message_class(msgtype: str) -> Any:
    """The generated Python class of a ROS type name such as ``skijump_interfaces/msg/Tick``."""
    import importlib

    pkg, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def _qos(topic: str) -> Any:
    from skijump.nodes import topics as T

    return {T.CLOCK: T.CLOCK_QOS, T.TICK: T.PROTOCOL_QOS}.get(topic, T.DATA_QOS)


def replay(
    bag: Path,
    rate: float | None = 1.0,
    topics: list[str] | None = None,
    domain_id: int = 0,
    wait_s: float = 10.0,
    delay_s: float = 0.5,
    wait_all: bool = False,
    log: Any = None,
) -> dict[str, Any]:
    """Republish ``bag`` (see module docstring). Returns statistics: ``counts`` per topic, ``matched``
    (whether a subscriber was matched before the start), ``publish_wall_s`` (first to last publish),
    ``span_s`` (the bag's log-time span of the replayed messages)."""
    import rclpy
    from rclpy.duration import Duration

    say = log or (lambda text: print(f"replay: {text}", file=sys.stderr, flush=True))
    if rate is not None and not rate > 0.0:
        raise ConfigError(
            "--rate",
            f"{rate} is not a positive rate (1 = the recorded pace; --asap: as fast as possible)",
        )
    b = open_bag(Path(bag))
    selected = list(b.topics) if topics is None else list(dict.fromkeys(topics))
    unknown = [t for t in selected if t not in b.topics]
    if unknown:
        raise ConfigError(
            "--topics",
            f"{', '.join(unknown)} not in the bag; it holds {', '.join(sorted(b.topics))}",
        )
    total = sum(b.counts.get(t, 0) for t in selected)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = None
    try:
        node = rclpy.create_node("skijump_replay", context=ctx, start_parameter_services=False)
        pubs = {t: node.create_publisher(message_class(b.topics[t]), t, _qos(t)) for t in selected}
        depth = {t: max(1, _qos(t).depth) for t in selected}
        matched = _wait_for_subscribers(pubs, wait_s, wait_all)
        if matched:
            time.sleep(max(0.0, delay_s))
        elif wait_s > 0.0:
            say(f"no subscriber matched within {wait_s:g} s; starting anyway")
        else:
            time.sleep(max(0.0, delay_s))
        pace = "as fast as possible" if rate is None else f"at {rate:g}x the recorded pace"
        say(f"{total} messages on {len(selected)} topic(s) from {b.path}, {pace}, domain {domain_id}")
        counts = dict.fromkeys(selected, 0)
        unacked = dict.fromkeys(selected, 0)
        ack_timeout = Duration(seconds=10)
        t_first: int | None = None
        wall_first = wall_last = 0.0
        for m in b.messages(selected):
            if t_first is None:
                t_first, wall_first = m.time_ns, time.monotonic()
            elif rate is not None:
                due = wall_first + (m.time_ns - t_first) / 1e9 / rate
                pause = due - time.monotonic()
                if pause > 0.0:
                    time.sleep(pause)
            pub = pubs[m.topic]
            if unacked[m.topic] >= depth[m.topic]:  # the next sample would overwrite an unacknowledged one
                pub.wait_for_all_acked(ack_timeout)
                unacked[m.topic] = 0
            pub.publish(m.data)
            unacked[m.topic] += 1
            counts[m.topic] += 1
            wall_last = time.monotonic()
            t_last = m.time_ns
        for pub in pubs.values():  # let the readers acknowledge the tail before the writers go away
            pub.wait_for_all_acked(ack_timeout)
        span = (t_last - t_first) / 1e9 if t_first is not None else 0.0
        say(f"published {sum(counts.values())} messages in {wall_last - wall_first:.2f} s (bag span {span:.2f} s)")
        return {
            "counts": counts,
            "matched": matched,
            "publish_wall_s": wall_last - wall_first,
            "span_s": span,
        }
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.shutdown(context=ctx)


def _wait_for_subscribers(pubs: dict[str, Any], wait_s: float, wait_all: bool) -> bool:
    deadline = time.monotonic() + max(0.0, wait_s)
    while True:
        n = [p.get_subscription_count() for p in pubs.values()]
        if n and (all(n) if wait_all else any(n)):
            return True
        if time.monotonic() >= deadline:
            return False
        time.sleep(0.01)


# -- CLI ----------------------------------------------------------------------------------------------------
def _positive(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not v > 0.0:
        raise argparse.ArgumentTypeError(f"{v} must be > 0")
    return v


def _seconds(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not v >= 0.0:
        raise argparse.ArgumentTypeError(f"{v} must be >= 0 s")
    return v


def add_replay_arguments(p: argparse.ArgumentParser) -> None:
    from skijump.tools.cliargs import domain_id

    p.add_argument("bag", type=Path, help="bag folder (e.g. runs/<run>/bag)")
    pace = p.add_mutually_exclusive_group()
    pace.add_argument("--rate", type=_positive, default=1.0, help="K x the recorded pace (default 1)")
    pace.add_argument(
        "--asap",
        action="store_true",
        help="as fast as possible (lossless for reliable keep-all readers)",
    )
    p.add_argument(
        "--topics",
        nargs="+",
        metavar="TOPIC",
        help="replay only these topics (default: all in the bag)",
    )
    p.add_argument(
        "--domain-id",
        type=domain_id,
        help="ROS_DOMAIN_ID to publish on (default: $ROS_DOMAIN_ID or 0)",
    )
    p.add_argument(
        "--wait",
        type=_seconds,
        default=10.0,
        metavar="S",
        help="wait up to S s for a subscriber on a requested topic before starting (default 10; 0: don't wait)",
    )
    p.add_argument(
        "--delay",
        type=_seconds,
        default=0.5,
        metavar="S",
        help="then wait S s more so the consumer's other subscriptions match (default 0.5)",
    )
    p.add_argument(
        "--wait-all",
        action="store_true",
        help="wait for a subscriber on every requested topic",
    )
    p.add_argument("--json", action="store_true", help="print the statistics as one JSON line")


def cmd_replay(args: argparse.Namespace) -> int:
    from skijump.tools.cliargs import default_domain

    domain = args.domain_id if args.domain_id is not None else default_domain()
    stats = replay(
        args.bag,
        None if args.asap else args.rate,
        args.topics,
        domain,
        args.wait,
        args.delay,
        args.wait_all,
    )
    if args.json:
        print(json.dumps(stats), flush=True)
    return 0


def main(argv: list[str] | None = None) -> int:
    """``python -m skijump.tools.replay``: the same as ``./skijump replay``."""
    from skijump.cli import main as cli_main

    return cli_main(["replay", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
