"""``./skijump clock pause|resume|step N|status``: control a running lockstep clock.

Talks to the clock's services (``/lockstep/pause``, ``/lockstep/resume``, ``/lockstep/step``) or
reads its ``/lockstep/status``, in the ROS domain given by ``--domain-id`` or ``$ROS_DOMAIN_ID``.
"""

from __future__ import annotations

import argparse
import time

from skijump.errors import SkijumpError

STATES = {0: "waiting", 1: "running", 2: "paused", 3: "finished", 4: "failed"}


def main(args: argparse.Namespace) -> int:
    import rclpy
    from skijump_interfaces.msg import ClockStatus
    from skijump_interfaces.srv import StepN
    from std_srvs.srv import Trigger

    from skijump.nodes import topics

    rclpy.init(domain_id=args.domain_id)
    node = rclpy.create_node("skijump_clockctl")
    try:
        if args.action == "status":
            got: list[ClockStatus] = []
            node.create_subscription(ClockStatus, topics.STATUS, got.append, topics.STATUS_QOS)
            deadline = time.monotonic() + args.timeout
            while not got and time.monotonic() < deadline:
                rclpy.spin_once(node, timeout_sec=0.1)
            if not got:
                raise SkijumpError(f"no lockstep clock status within {args.timeout:g} s (domain {args.domain_id})")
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
        if not client.wait_for_service(timeout_sec=args.timeout):
            raise SkijumpError(f"no lockstep clock answered within {args.timeout:g} s (domain {args.domain_id})")
        future = client.call_async(request)
        rclpy.spin_until_future_complete(node, future, timeout_sec=args.timeout)
        reply = future.result()
        if reply is None:
            raise SkijumpError("the clock did not reply")
        print(reply.message)
        return 0 if reply.success else 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
