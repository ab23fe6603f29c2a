"""Floor participant: the exchange graph of a run with no model compute (the lockstep floor).

For a node of a given kind it subscribes to the same inputs, with the same step lags, and publishes
messages of the same types on the same topics, at the same steps, as the real node, but computes
nothing: every output is the message type's default flat tuple (:mod:`skijump.record.codec`) with
its ``step`` (and header stamp) set, and signed like any other. Its sequences have the run's
lengths (:func:`shaped`: the gear state one leg per leg of the scenario's aircraft), so that the
floor moves as many bytes and nested messages as the run: only the numbers are zero (the strings
that vary, a command's reason, are empty). ``./skijump bench run`` runs the floor beside the real
run (``python -m skijump.tools.launcher SCENARIO --floor``): the real run's wall time over the
floor's is the share the models add to the messaging.

The graph, kind by kind, is :data:`GRAPH`, the one place it is written down for the floor.

Run: ``python -m skijump.nodes.floor --scenario FILE --name NAME`` (the kind is the named node's).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from typing import Any

from skijump.models.gear import leg_names
from skijump.nodes.participant import LockstepNode
from skijump.nodes.recorder import DERIVED_QOS, DerivedPublisher
from skijump.nodes.runtime import node_spec, run_node
from skijump.params import Config
from skijump.record.codec import default, encode
from skijump.record.steptable import AT_FINAL, DERIVED, STAGES, STREAM, STREAM_OF_TOPIC, STREAMS, in_bundles
from skijump.units import NS_PER_S


@dataclass(frozen=True)
class FloorStage:
    """One node kind's place in the exchange graph.

    ``inputs``: (stream name, topic, message type, awaited at the final tick, taken from bundles:
    :func:`~skijump.record.steptable.in_bundles`); ``outputs``: (topic,
    message type) published each step, with the real node's QoS. ``ahead``: outputs of step k+1 on tick k (and step 0
    right after registering, none on the final tick) instead of step k on tick k (none on the
    final tick either, except with ``at_final``: the recorder's). Outputs that are streams go out in
    bundles too (the recorder's derived messages do not)."""

    inputs: tuple[tuple[str, str, str, bool, bool], ...] = ()
    outputs: tuple[tuple[str, str], ...] = ()
    ahead: bool = False
    at_final: bool = False


# node kind -> its stage, from the step table (skijump.record.steptable): a stage's inputs and its
# outputs; a lead stage, or one without inputs (the carrier node), publishes one step ahead. The
# recorder awaits every stream (the final tick's as the table says) and publishes the derived
# standard messages. The aircraft's events are left out: a run has a handful, announced by the
# state (event_count 0 here).
GRAPH: dict[str, FloorStage] = {
    "probe": FloorStage(),
    **{st.node: FloorStage(inputs=tuple((n, STREAM[n].topic, STREAM[n].msgtype, False, in_bundles(n, False)) for n in st.inputs),
                      outputs=tuple((s.topic, s.msgtype) for s in st.outputs if not s.many),
                      ahead=bool(st.lead) or not st.inputs) for st in STAGES},
    "recorder": FloorStage(inputs=tuple((s.name, s.topic, s.msgtype, s.name in AT_FINAL, in_bundles(s.name, True))
                                        for s in STREAMS if not s.many),
                      outputs=tuple((t, DERIVED[t]) for t in DERIVED_QOS), at_final=True),
}


_GEAR_STATE, _GEAR_LEG = "skijump_interfaces/msg/GearState", "skijump_interfaces/msg/GearLeg"


def shaped(msgtype: str, scenario: Config) -> Any:
    """The default message of ``msgtype`` with the run's sequence lengths: a GearState has a leg
    (zeros, the leg's name) per leg of the scenario's aircraft, as the aircraft node's have."""
    msg = default(msgtype)
    if msgtype == _GEAR_STATE:
        msg = msg._replace(legs=tuple(default(_GEAR_LEG)._replace(name=n) for n in leg_names(scenario.aircraft.gear)))
    return msg


class FloorNode(LockstepNode):
    def __init__(self, name: str, scenario: Config, kind: str) -> None:
        super().__init__(name, scenario)
        self.floor = GRAPH[kind]
        for input_name, topic, msgtype, on_final, bundled in self.floor.inputs:
            self.add_input(input_name, msgtype, topic, 0, on_final, bundled)
        self.outputs = [(self.create_output(t, m) if t in STREAM_OF_TOPIC else DerivedPublisher(self, t), shaped(m, scenario), t)
                        for t, m in self.floor.outputs]

    def on_registered(self) -> None:
        if self.floor.ahead:
            self._publish(0)

    def _publish(self, step: int) -> None:
        sec, nanosec = divmod(step * self._dt_ns, NS_PER_S)
        for pub, msg, topic in self.outputs:  # flat tuples, as the nodes' streams and the recorder's per-step messages
            fields = msg._fields
            if "step" in fields:
                msg = msg._replace(step=step)
            if "header_stamp_sec" in fields:
                msg = msg._replace(header_stamp_sec=sec, header_stamp_nanosec=nanosec)
            if topic in STREAM_OF_TOPIC:
                pub.publish(msg)  # signed and encoded, as a node's output stream
            else:
                pub.publish(encode(msg))

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if not final or self.floor.at_final:
            self._publish(step + 1 if self.floor.ahead else step)


def _factory(args: argparse.Namespace, scenario: Config) -> FloorNode:
    return FloorNode(args.name, scenario, node_spec(scenario, args.name).kind)


def main() -> None:
    run_node(_factory, "skijump floor participant (the exchange graph without model compute)")


if __name__ == "__main__":
    main()
