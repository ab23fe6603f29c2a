"""QoS profiles of the run's topics (rclpy), with the topic names of :mod:`skijump.record.topics`
re-exported, so a node reads both from one module.

The table in ``docs/topics.md`` lists every topic with its type, publisher, subscribers and QoS.
"""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from skijump.record import qos
from skijump.record.topics import *  # noqa: F403  (the names are defined there, once)


def _profile(spec: qos.QosSpec) -> QoSProfile:
    """The rclpy profile of a :class:`~skijump.record.qos.QosSpec`."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST if spec.history == "keep_last" else HistoryPolicy.KEEP_ALL,
        depth=spec.depth,
        reliability=ReliabilityPolicy.RELIABLE if spec.reliability == "reliable" else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if spec.durability == "transient_local" else DurabilityPolicy.VOLATILE,
    )


# Profiles (values and reasons: skijump.record.qos, docs/topics.md). Lockstep control and simulation
# data are reliable and transient-local, so that a reader matched a little after a writer's first
# sample still gets it (discovery is per endpoint); the clock grants at most
# skijump.sim.lockstep.GRANT_WINDOW (128) steps beyond the slowest participant, so a data topic holds
# at most 129 steps a reader has not taken (depth 256), and grants and acknowledgements are cumulative.
PROTOCOL_QOS = _profile(qos.PROTOCOL)
DATA_QOS = _profile(qos.DATA)
CLOCK_QOS = _profile(qos.CLOCK)  # /clock as rclpy's time source expects it (it reads best effort, depth 1)
STATUS_QOS = _profile(qos.STATUS)  # human inputs and status for displays: latest value wins
COMMAND_QOS = _profile(qos.COMMAND)  # a person's command: volatile, never replayed into the next run
TF_QOS = _profile(qos.TF)
TF_STATIC_QOS = _profile(qos.TF_STATIC)
