"""``./skijump clock pause|resume|step N|status``: control a running lockstep clock.

Talks to the clock's services (``/lockstep/pause``, ``/lockstep/resume``, ``/lockstep/step``) or
reads its ``/lockstep/status`` (transient local: the latest status arrives as soon as the reader
matches), in the ROS domain given by ``--domain-id`` or ``$ROS_DOMAIN_ID``. Waits up to ``--timeout``
(default 3 s) for the clock; during a run a command answers in well under a second, most of it
process start-up and discovery (every node announces itself every 250 ms: ``setup/fastdds_local.xml``);
``./skijump bench clock`` prints the figures.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from skijump.errors import SkijumpError

STATES = {0: "waiting", 1: "running", 2: "paused", 3: "finished", 4: "failed"}
POLL_S = 0.01  # graph and callback poll period: discovery is noticed within 10 ms (rclpy's own waits poll at 0.25 s)


def _until(node, ready, timeout: float) -> bool:
    """Spin ``node`` until ``ready()`` or ``timeout`` s have passed; returns ``ready()``."""
    import rclpy

    deadline = time.monotonic() + timeout
    while not ready() and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=POLL_S)
    return bool(ready())


def main(args: argparse.Namespace) -> int:
    """Run the command and end the process at once with its exit code: the interpreter's own
    teardown of the ROS libraries (their participant is already closed) would add ~0.2 s."""
    try:
        code = _command(args)
    except SkijumpError as exc:
        print(f"skijump: error: {exc}", file=sys.stderr)
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _command(args: argparse.Namespace) -> int:
    import rclpy
    from skijump_interfaces.msg import ClockStatus
    from skijump_interfaces.srv import StepN
    from std_srvs.srv import Trigger

    from skijump.nodes import topics

    rclpy.init(domain_id=args.domain_id)
    # no parameter services nor /rosout: fewer endpoints for every process of the run to match
    node = rclpy.create_node("skijump_clockctl", start_parameter_services=False, enable_rosout=False)
    try:
        if args.action == "status":
            got: list[ClockStatus] = []
            node.create_subscription(ClockStatus, topics.STATUS, got.append, topics.STATUS_QOS)
            if not _until(node, lambda: got, args.timeout):
                raise SkijumpError(f"no lockstep clock status within {args.timeout:g} s in ROS domain {args.domain_id} "
                                   "(is a run going, with the same --domain-id?)")
            s = got[-1]
            print(f"state={STATES.get(s.state, s.state)} step={s.step} sim_time={s.sim_time:.3f} "
                  f"real_time_factor={s.real_time_factor:.2f} {s.message}".rstrip())
            return 0
        if args.action == "step":
            client = node.create_client(StepN, topics.STEP)
            request = StepN.Request(n=args.n)
        else:
            client = node.create_client(Trigger, topics.PAUSE if args.action == "pause" else topics.RESUME)
            request = Trigger.Request()
        if not _until(node, client.service_is_ready, args.timeout):
            raise SkijumpError(f"no lockstep clock answered within {args.timeout:g} s in ROS domain {args.domain_id} "
                               "(is a run going, with the same --domain-id?)")
        future = client.call_async(request)
        _until(node, future.done, args.timeout)
        reply = future.result()
        if reply is None:
            raise SkijumpError("the clock did not reply")
        print(reply.message)
        return 0 if reply.success else 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
