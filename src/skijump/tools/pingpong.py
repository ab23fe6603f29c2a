"""The messaging floor: round trips/s of an rclpy ping-pong between two processes.

``python -m skijump.tools.pingpong pong`` echoes every ``/bench/ping`` on ``/bench/pong``;
``python -m skijump.tools.pingpong ping SECONDS`` sends one ping, waits for its echo, repeats for
SECONDS, and prints ``round_trips_per_s=<rate>``. Both use the EventsExecutor and the lockstep
protocol's QoS, so the figure is the floor the lockstep is measured against.
"""

from __future__ import annotations

import signal
import sys
import time

import rclpy
from rclpy.experimental import EventsExecutor
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import UInt64

from skijump.nodes.topics import PROTOCOL_QOS

PING, PONG = "/bench/ping", "/bench/pong"


def pong() -> None:
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node("bench_pong")
    pub = node.create_publisher(UInt64, PONG, PROTOCOL_QOS)
    node.create_subscription(UInt64, PING, pub.publish, PROTOCOL_QOS)
    ex = EventsExecutor()
    ex.add_node(node)
    stop: list[int] = []
    signal.signal(signal.SIGINT, lambda s, f: stop.append(s))
    signal.signal(signal.SIGTERM, lambda s, f: stop.append(s))
    while not stop:
        ex.spin_once(timeout_sec=0.1)
    rclpy.try_shutdown()


def ping(seconds: float) -> float:
    rclpy.init()
    node = rclpy.create_node("bench_ping")
    pub = node.create_publisher(UInt64, PING, PROTOCOL_QOS)
    state = {"n": 0, "sent": -1}

    def on_pong(msg: UInt64) -> None:
        if msg.data == state["sent"]:
            state["n"] += 1
            state["sent"] += 1
            pub.publish(UInt64(data=state["sent"]))

    node.create_subscription(UInt64, PONG, on_pong, PROTOCOL_QOS)
    ex = EventsExecutor()
    ex.add_node(node)
    deadline = time.monotonic() + 30.0
    while pub.get_subscription_count() < 1 or node.count_publishers(PONG) < 1:
        ex.spin_once(timeout_sec=0.05)
        if time.monotonic() > deadline:
            raise SystemExit("ping: no pong process found within 30 s")
    time.sleep(0.5)  # let both sides finish matching
    state["sent"] = 0
    pub.publish(UInt64(data=0))
    t0 = time.monotonic()
    n0 = state["n"]
    while time.monotonic() - t0 < seconds:
        ex.spin_once(timeout_sec=0.1)
    rate = (state["n"] - n0) / (time.monotonic() - t0)
    rclpy.try_shutdown()
    return rate


if __name__ == "__main__":
    if sys.argv[1:2] == ["pong"]:
        pong()
    else:
        print(f"round_trips_per_s={ping(float(sys.argv[2]) if len(sys.argv) > 2 else 3.0):.1f}")
