"""Recorder node: every topic of the run into a rosbag2 bag (``<out>/bag``), step by step.

A lockstep participant like the others, which takes every stream from its producers' bundles (one
per acknowledgement, :class:`~skijump.nodes.participant.LockstepNode`) rather than from its topic:
it acknowledges step k only once it holds the tick and every stream of the step table present at
step k (:mod:`skijump.record.steptable`; the events in the number the aircraft state announces),
then writes /clock, the tick and the streams in the table's order with their sim times as log times,
so the bag is complete and the same run after run. The bag is closed at the normal end (metadata
``skijump.complete: "true"``; the final step's records go to the file before its acknowledgement,
the summary and ``metadata.yaml`` after it, so that the clock does not wait for them), and on
Ctrl-C, SIGTERM or a failed run (``"false"``, with the reason and ``skijump.failure``), holding
every step completed until then. Every message is verified (run id, tag: :mod:`skijump.nodes.auth`)
and recorded with ``run_id`` and ``auth`` emptied; foreign messages are dropped and counted
(``skijump.foreign_messages``). A write error (a full disk) ends the run naming it. Every
``FLUSH_STEPS`` steps the pending MCAP chunk goes to the file, so a SIGKILLed recorder (which cannot
close its bag) loses only the steps since; the launcher recovers such a bag into a new one
(:func:`skijump.record.bag.recover_bag`). See :mod:`skijump.record.bag` for the format.

After a step's messages it derives the standard ones (/tf, /tf_static, the odometries, the scene
markers: :class:`~skijump.nodes.standard_msgs.SceneStream`) from the step's deck and aircraft
states, records them and publishes them on the ROS graph (RViz, tf2 listeners); with
``SKIJUMP_FOXGLOVE=HOST:PORT`` (``./skijump run --foxglove``) it also serves everything it records
to Foxglove viewers (:class:`~skijump.record.live.LiveView`, which never waits for a viewer).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import Any

from rclpy.event_handler import PublisherEventCallbacks

from skijump.errors import ConfigError
from skijump.models.states import EVENT_KINDS
from skijump.nodes import topics
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import node_spec, run_node
from skijump.nodes.standard_msgs import SceneStream, clock_records
from skijump.params import Config
from skijump.record.bag import BagWriter
from skijump.record.live import LIVE_ENV, LiveView
from skijump.record.messages import stamp_ns, to_cdr
from skijump.record.steptable import AT_FINAL, DERIVED, PRODUCER, STREAMS, message_class
from skijump.sim.scenario import scenario_text

# the kind of the aircraft's last event of a run: the step that carries it is the run's final one
# (the recorder knows it from the data, before the clock's final grant can tell it)
END_EVENT = "end"
assert END_EVENT in EVENT_KINDS

# steps between chunk flushes: at 10 ms steps 0.1 s of sim time (~20 kB), per-chunk overhead ~2 %
FLUSH_STEPS = 10

# the QoS of each standard message the recorder derives, records and publishes (types: DERIVED)
DERIVED_QOS = {
    topics.TF_STATIC: topics.TF_STATIC_QOS,
    topics.SCENE: topics.STATUS_QOS,
    topics.TF: topics.TF_QOS,
    topics.CARRIER_ODOM: topics.DATA_QOS,
    topics.AIRCRAFT_ODOM: topics.DATA_QOS,
    topics.TRACE: topics.STATUS_QOS,
}


# the derived topics of every step, published on the graph only while someone subscribes (as the
# clock's /clock): a viewer that joins gets the steps from its match on; the others (the scene, the
# static transforms, the trace, a few a run) always, for a viewer that joins late
ON_DEMAND = frozenset({topics.TF, topics.CARRIER_ODOM, topics.AIRCRAFT_ODOM})


class DerivedPublisher:
    """The publisher of a derived standard topic (:data:`DERIVED_QOS`), which publishes CDR bytes;
    one of :data:`ON_DEMAND` only while it has a subscriber, counted from the publisher's matched
    events (no count asked of the middleware at every step)."""

    def __init__(self, node: Any, topic: str) -> None:
        self.always = topic not in ON_DEMAND
        self.readers = 0
        events = None if self.always else PublisherEventCallbacks(matched=self._matched)
        self.pub = node.create_publisher(message_class(DERIVED[topic]), topic, DERIVED_QOS[topic], event_callbacks=events)

    def _matched(self, info: Any) -> None:
        self.readers = info.current_count

    def publish(self, cdr: bytes) -> None:
        if self.always or self.readers:
            self.pub.publish(cdr)


class RecorderNode(LockstepNode):
    def __init__(self, name: str, scenario: Config, out: Path | None, storage: str) -> None:
        super().__init__(name, scenario)
        if out is None:
            raise ConfigError("--out", "the recorder needs an output directory")
        self.bag = BagWriter(out / "bag", scenario_text(scenario), storage)
        # a stream of any number of messages per step ("many": the events) is held apart, by step,
        # until the first stream of its stage (the aircraft state) announces how many there are
        self.many: dict[str, dict[int, list[tuple[Any, bytes | None]]]] = {s.name: {} for s in STREAMS if s.many}
        for s in STREAMS:
            if not s.many:
                self.gate.declare(s.name, 0, s.name in AT_FINAL)
            self.subscribe_bundled(s.topic, s.msgtype, self._receiver(s.name, s.topic))
        self.gate.extra = self._many_held
        # (stream, step) of a held stream message -> its bytes for the bag, cut from the bytes received
        # (run id and tag emptied) when they are a node's, so that they need not be encoded again (a
        # many-stream's messages are held with theirs)
        self._cdr: dict[tuple[str, int], bytes | None] = {}
        self.scene = SceneStream(scenario, self._dt_ns)
        self.derived_pubs = {topic: DerivedPublisher(self, topic) for topic in DERIVED_QOS}
        self.live = _live_from_env()

    def _receiver(self, name: str, topic: str) -> Any:
        """What to do with a message of stream ``name`` (a flat tuple, with the bytes it was decoded from)."""
        held = self.many.get(name)

        def on_msg(msg: Any, data: bytes) -> None:
            why = self.signer.problem(topic, msg, data)
            if why is not None:
                self.drop_foreign(topic, why)
                return
            cdr = self.signer.unsigned_cdr(data, msg.auth)  # bags do not depend on the run: no run id, no tag
            if held is None:
                if self.accept_input(name, topic, msg, verified=True):
                    self._cdr[name, int(msg.step)] = cdr
                    self._run_ready()
            elif self.gate.last_step < int(msg.step) <= self._final_step:
                held.setdefault(int(msg.step), []).append((msg, cdr))
                if getattr(msg, "kind", None) == END_EVENT:  # the aircraft's last step: the run's final
                    self.gate.end_at(int(msg.step))
                self._run_ready()
            else:
                self.drop_foreign(topic, f"a message for step {msg.step}, which is past or beyond the run")

        return on_msg

    def _announced(self, name: str, step: int) -> Any:
        """The message announcing how many messages of the many-stream ``name`` step ``step`` has."""
        return self.gate.held[PRODUCER[name].outputs[0].name].get(step)

    def _many_held(self, step: int) -> bool:
        for name, held in self.many.items():
            head = self._announced(name, step)
            if head is None or len(held.get(step, ())) < head.event_count:
                return False
        return True

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        try:
            self._record(step, time_ns, inputs, final)
        except OSError as exc:  # a full disk or an I/O error: the run cannot be recorded
            self.fail(f"cannot write the bag {self.bag.path}: {exc.strerror or exc} (at step {step})")

    def _record(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        """Write step ``step``'s records in one batch (and serve them live): /clock, the tick, the
        streams in the table's order (without run id and tag), the derived standard messages."""
        records = [(topic, time_ns, cdr) for topic, cdr in clock_records(step, time_ns, self.dt_s, final)]
        for s in STREAMS:
            if not s.many:
                msg = inputs[s.name]
                cdr = self._cdr.pop((s.name, step), None)
                if msg is not None:
                    records.append((s.topic, stamp_ns(msg), _bag_cdr(msg, cdr)))
                continue
            got = self.many[s.name].pop(step, [])
            head = inputs[PRODUCER[s.name].outputs[0].name]
            announced = head.event_count if head is not None else 0
            if len(got) > announced:  # more than announced: the surplus is someone else's
                self.drop_foreign(s.topic, f"{len(got)} messages for step {step}, {announced} announced; "
                                           f"recorded the first {announced}")  # fmt: skip
            records += [(s.topic, stamp_ns(m), _bag_cdr(m, cdr)) for m, cdr in got[:announced]]
        for topic, cdr in self.scene.records(step, inputs["carrier"], inputs["aircraft"], final):
            self.derived_pubs[topic].publish(cdr)
            records.append((topic, time_ns, cdr))
        self.bag.write_many(records)
        if self.live is not None:
            self.live.log_many(records)
        if final or step % FLUSH_STEPS == FLUSH_STEPS - 1:
            self.bag.flush()  # the final step's too: the bag is closed (its summary written) after the final acknowledgement

    def on_close(self, reason: str) -> None:
        self.bag.close(reason == "done", reason, self.failure, {"skijump.foreign_messages": str(self.foreign.count)})
        if self.live is not None:
            self.live.close()
            self.live = None


def _bag_cdr(msg: Any, cdr: bytes | None) -> bytes:
    """A stream message's bytes for the bag: ``cdr`` (cut from the bytes received, run id and tag
    emptied), or the message encoded here without them (one in another encoder's bytes)."""
    if cdr is not None:
        return cdr
    return to_cdr(msg._replace(run_id="", auth="") if getattr(msg, "run_id", "") else msg)


def _live_from_env() -> LiveView | None:
    """The live view ``SKIJUMP_FOXGLOVE=HOST:PORT`` asks for (None without it)."""
    where = os.environ.get(LIVE_ENV, "")
    if not where:
        return None
    host, _, port = where.rpartition(":")
    if not port.isdigit():
        raise ConfigError(LIVE_ENV, f"{where!r} is not HOST:PORT")
    return LiveView(host, int(port))


def _factory(args: argparse.Namespace, scenario: Config) -> RecorderNode:
    return RecorderNode(args.name, scenario, args.out, node_spec(scenario, args.name).storage)


def main() -> None:
    run_node(_factory, "skijump recorder node")


if __name__ == "__main__":
    main()
