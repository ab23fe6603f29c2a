"""The step table: the one statement of who computes what, from which data, in which order.

For each macro step k (t_k = k dt) the stages run in table order; a stage's inputs are streams of
step k, handed to its stepper in the order listed; its outputs are streams it publishes, each on
its own topic with its message type:

    stage     inputs (of step k)                 outputs
    carrier   -                                  carrier_k            /carrier/deck_state
    airwake   aircraft_k, carrier_k              wind_k               /airwake/wind
    pilot     aircraft_k                         pilot_k              /pilot/input
    lso       carrier_k, aircraft_k              command_k, lso_status_k
    aircraft  carrier_k, wind_k, pilot_k,        aircraft_k+1, gear_k+1, events_k+1  (``lead`` 1:
              command_k                          its integration t_k -> t_k+1 gives step k+1's data)

A lead stage's step-0 outputs come from its construction (the trimmed holdback). The final step N
(the end time, or one step after the lead stage asks to end: a wheel reached the sea) runs only
the stages marked ``on_final`` (the carrier); the streams present at step N are theirs and the
lead stage's (which it computed at step N-1), and the aircraft adds its end-of-run events there.

From this table follow: the in-process schedule (:mod:`skijump.sim.schedule`), each node's
subscriptions and publications (:mod:`skijump.nodes.participant`), the recorder's per-step order
(clock, tick, then the streams in table order), the in-process bag's messages
(:mod:`skijump.tools.inprocess`) and the recorded topics (:data:`RECORDED_TOPICS`). Plain data, no
rclpy: analysing a bag needs only rosbags.
"""

from __future__ import annotations

import importlib
from typing import Any, NamedTuple

from skijump.record import topics


class Stream(NamedTuple):
    """One kind of data of a step: ``name`` is its key in a step's data (and its input name)."""

    name: str
    topic: str
    msgtype: str  # ROS 2 message type, "package/msg/Name"
    many: bool = False  # any number per step, announced in the ``event_count`` of its stage's first stream


class Stage(NamedTuple):
    """One stepper: its node kind, its inputs (stream names, in the stepper's argument order) and outputs."""

    node: str
    inputs: tuple[str, ...]
    outputs: tuple[Stream, ...]
    lead: int = 0  # 1: outputs computed at step k belong to step k+1
    on_final: bool = False  # runs at the final step too


_IF = "skijump_interfaces/msg/"
STAGES: tuple[Stage, ...] = (
    Stage("carrier", (), (Stream("carrier", topics.DECK_STATE, _IF + "DeckState"),), on_final=True),
    Stage("airwake", ("aircraft", "carrier"), (Stream("wind", topics.WIND, _IF + "Wind"),)),
    Stage("pilot", ("aircraft",), (Stream("pilot", topics.PILOT_INPUT, _IF + "PilotInput"),)),
    Stage("lso", ("carrier", "aircraft"), (Stream("command", topics.LAUNCH_COMMAND, _IF + "LaunchCommand"),
                                           Stream("lso_status", topics.LSO_STATUS, _IF + "LsoStatus"))),
    Stage("aircraft", ("carrier", "wind", "pilot", "command"),
          (Stream("aircraft", topics.AIRCRAFT_STATE, _IF + "AircraftState"),
           Stream("gear", topics.GEAR_STATE, _IF + "GearState"),
           Stream("events", topics.EVENTS, _IF + "Event", many=True)), lead=1),
)

# every stream, in the order a step's messages are recorded
STREAMS: tuple[Stream, ...] = tuple(s for stage in STAGES for s in stage.outputs)
STREAM_NAMES: tuple[str, ...] = tuple(s.name for s in STREAMS)
STREAM: dict[str, Stream] = {s.name: s for s in STREAMS}
STREAM_OF_TOPIC: dict[str, str] = {s.topic: s.name for s in STREAMS}
PRODUCER: dict[str, Stage] = {s.name: stage for stage in STAGES for s in stage.outputs}
# the streams present at the final step: the on_final stages' and the lead stages' (computed at N-1)
AT_FINAL: frozenset[str] = frozenset(s.name for s in STREAMS if PRODUCER[s.name].on_final or PRODUCER[s.name].lead)


def bundle_of(topic: str) -> str:
    """The topic of the bundles that carry a stream's messages (on ``topic``): its producing
    stage's, ``/bundle/<node kind>``."""
    return topics.BUNDLE_PREFIX + PRODUCER[STREAM_OF_TOPIC[topic]].node


def in_bundles(stream: str, recorder: bool) -> bool:
    """Whether a reader takes ``stream`` from its producer's bundles (one per acknowledgement, every
    64th step when free-running, every step when paced) rather than from its topic: the recorder
    every stream (it is on no one's path); the others the streams of a stage without inputs (the
    carrier's: it runs ahead to its grant, so its bundles come before they are needed)."""
    return recorder or not PRODUCER[stream].inputs


CLOCK_TYPE = "rosgraph_msgs/msg/Clock"
BUNDLE_TYPE = _IF + "Bundle"
TICK_TYPE = _IF + "Tick"
# the standard messages derived from each step's deck and aircraft states (topic -> type, in the
# order recorded after the streams; skijump.nodes.standard_msgs.SceneStream computes them)
DERIVED: dict[str, str] = {
    topics.TF_STATIC: "tf2_msgs/msg/TFMessage",
    topics.SCENE: "visualization_msgs/msg/MarkerArray",
    topics.TF: "tf2_msgs/msg/TFMessage",
    topics.CARRIER_ODOM: "nav_msgs/msg/Odometry",
    topics.AIRCRAFT_ODOM: "nav_msgs/msg/Odometry",
    topics.TRACE: "visualization_msgs/msg/MarkerArray",
}
# topic -> message type of everything a run records: /clock and the tick first, then the streams,
# then the derived standard messages
RECORDED_TOPICS: dict[str, str] = {topics.CLOCK: CLOCK_TYPE, topics.TICK: TICK_TYPE,
                                   **{s.topic: s.msgtype for s in STREAMS}, **DERIVED}


def stage(node: str) -> Stage:
    """The stage a node kind runs (KeyError names the kinds there are)."""
    for st in STAGES:
        if st.node == node:
            return st
    raise KeyError(f"no stage {node!r} in the step table (stages: {', '.join(s.node for s in STAGES)})")


def message_class(msgtype: str) -> Any:
    """The generated (rclpy) message class of a type name such as ``skijump_interfaces/msg/Tick``
    (imported on first use: this module itself needs no ROS)."""
    package, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{package}.{kind}"), name)
