"""The run's QoS profiles as plain data (no rclpy), one place for both their uses.

:mod:`skijump.nodes.topics` builds the rclpy profiles the nodes use from these, and the bag writes
them as each topic's ``offered_qos_profiles`` (:mod:`skijump.record.bag`), in the form rosbag2 of
ROS 2 Jazzy writes (metadata version 9: lower-case policy names, the rmw's "infinite" durations for
the deadline, lifespan and liveliness lease a profile leaves at their defaults), so ``ros2 bag play``
and ``./skijump replay`` offer what the run offered.
"""

from __future__ import annotations

from typing import NamedTuple

# RMW_DURATION_INFINITE (INT64_MAX ns) as rosbag2 writes it: what the rmw reports for a default
# deadline, lifespan and liveliness lease
INFINITE = (9223372036, 854775807)


class QosSpec(NamedTuple):
    """One QoS profile: reliability ``reliable`` or ``best_effort``, durability ``transient_local``
    or ``volatile``, history ``keep_last`` (with ``depth``) or ``keep_all``."""

    reliability: str
    durability: str
    depth: int
    history: str = "keep_last"

    def rosbag2(self) -> dict[str, object]:
        """This profile as one entry of rosbag2's ``offered_qos_profiles`` (metadata version 9)."""
        inf = {"sec": INFINITE[0], "nsec": INFINITE[1]}
        return {"history": self.history, "depth": self.depth, "reliability": self.reliability,
                "durability": self.durability, "deadline": dict(inf), "lifespan": dict(inf),
                "liveliness": "automatic", "liveliness_lease_duration": dict(inf),
                "avoid_ros_namespace_conventions": False}  # fmt: skip


# the lockstep handshake (see docs/topics.md for why each is what it is)
PROTOCOL = QosSpec("reliable", "transient_local", 16)
# simulation data between participants: twice the grant window (skijump.sim.lockstep.GRANT_WINDOW),
# so a writer never overwrites a sample a reader has not taken (at most the window + 1 steps)
DATA = QosSpec("reliable", "transient_local", 256)
# /clock as rclpy's time source expects it
CLOCK = QosSpec("reliable", "volatile", 1)
# human inputs and status for displays: latest value wins
STATUS = QosSpec("reliable", "transient_local", 1)
# a person's command: volatile, never replayed into the next run
COMMAND = QosSpec("reliable", "volatile", 1)
# /tf and /tf_static as tf2's TransformBroadcaster and StaticTransformBroadcaster offer them
# (tf2_ros DynamicBroadcasterQoS: depth 100, volatile; StaticBroadcasterQoS: depth 1, transient local)
TF = QosSpec("reliable", "volatile", 100)
TF_STATIC = QosSpec("reliable", "transient_local", 1)
