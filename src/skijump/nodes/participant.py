"""Base class of every lockstep participant node.

A subclass runs one stage of the step table (:mod:`skijump.record.steptable`): :meth:`LockstepNode.use_stage`
subscribes to the stage's inputs and creates the publishers of its outputs, as the table gives
them; it implements :meth:`LockstepNode.on_step`, which publishes the step's outputs
(:meth:`LockstepNode.publish_outputs`). The base class
registers with the clock, runs each step the clock has granted as soon as every declared input
for that step has arrived (messages carry their step index in a ``step`` field), calling
``on_step`` exactly once per step in order, and acknowledges every few steps
(:func:`skijump.sim.lockstep.ack_due`). With each acknowledgement it also sends what it published
since the last one as one ``Bundle`` on its stage's bundle topic
(:func:`skijump.record.steptable.bundle_of`), for the readers that take its streams in bundles
(:func:`skijump.record.steptable.in_bundles`: the recorder, and the readers of the carrier, which
runs ahead): they take a participant's messages once per acknowledgement instead of once per
output and step (docs/performance.md), and every step a participant acknowledged is on its way.
It exits when the final step is done (or passed, when a final grant lowered an earlier one), or
with an error when the clock reports a failure or falls silent for longer than the scenario's
clock timeout.
"""

from __future__ import annotations

import secrets
import time
from collections.abc import Callable
from typing import Any

from rclpy.clock import Clock, ClockType, ROSClock
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.time import Time
from skijump_interfaces.msg import Bundle, ClockStatus, StepAck, Tick
from skijump_interfaces.srv import Register

from skijump.errors import LockstepError
from skijump.nodes import topics
from skijump.nodes.auth import SignedPublisher, Signer, key_from_env, prepare, proof, scenario_hash, verify
from skijump.nodes.convert import TO_MSG, enum_problem, stage_input, step_data, stream_messages
from skijump.nodes.priority import realtime_participant, scheduling, use_normal, use_realtime
from skijump.nodes.runtime import Completion, cpu_line, freeze_heap, node_spec, peak_rss_mb, process_cpu_s
from skijump.params import Config
from skijump.record.bundle import MalformedBundle, pack, unpack
from skijump.record.codec import MalformedMessage, decode, default, encode, flat_type
from skijump.record.steptable import BUNDLE_TYPE, STREAM, Stage, bundle_of, in_bundles, message_class, stage
from skijump.sim.lockstep import Foreign, StepGate, ack_due, dt_to_ns, step_count
from skijump.sim.scenario import scenario_text
from skijump.units import NS_PER_S

REGISTER_RETRY_S = 1.0  # wall time before a registration request is sent again
_BUNDLE = flat_type(BUNDLE_TYPE)


class RecordedPublisher(SignedPublisher):
    """The publisher of one of a stage's output streams: it signs each message (a flat tuple:
    :mod:`skijump.record.codec`), publishes its CDR bytes and keeps them for the node's next bundle."""

    def __init__(self, publisher: Any, topic: str, signer: Signer, pending: list[tuple[str, bytes]]) -> None:
        super().__init__(publisher, topic, signer)
        self._pending = pending

    def publish(self, msg: Any) -> None:
        data = self._signer.signed_cdr(self._topic, msg)
        self._pub.publish(data)
        self._pending.append((self._topic, data))


class LockstepNode(Completion, Node):
    """A ROS 2 node that takes part in the lockstep run under ``name``."""

    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, parameter_overrides=[Parameter("use_sim_time", value=True)])
        # Sim time comes from the lockstep ticks: each step sets the node's ROS clock exactly
        # (lossless, in order), so rclpy's own best-effort /clock subscription (depth 1) is
        # dropped; /clock is still published for every other node with use_sim_time.
        sim_time = self._time_source
        if sim_time._clock_sub is not None:
            self.destroy_subscription(sim_time._clock_sub)
            sim_time._clock_sub = None
        ros_clock = self.get_clock()
        assert isinstance(ros_clock, ROSClock)  # a node's clock is ROS time
        self._ros_clock = ros_clock
        self.scenario = scenario
        self.participant = name
        self.done = False
        self.exit_code = 0
        self.failure: str | None = None  # why the run failed, as this node learned it (see fail)
        self.end_requested = False  # set in on_step to make the next tick the final one
        self.compute_s = 0.0  # wall time spent in on_step (the model's share of the run)
        self.compute_cpu_s = 0.0  # this thread's CPU time in on_step (wall less the time other processes had the core)
        self.foreign = Foreign()
        self._dt_ns = dt_to_ns(scenario.sim.dt_s)
        self.dt_s = float(scenario.sim.dt_s)  # the step, s (read at every step and input: a plain attribute)
        self._final_step = step_count(scenario.sim.end_time_s, self._dt_ns)
        self.gate = StepGate(self._final_step)
        self._acked = -1  # the last step acknowledged
        self._acked_at = time.monotonic()  # when (wall, monotonic s)
        self._timeout_s = scenario.clock.timeout_s
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._silence_limit = 3.0 * scenario.clock.timeout_s + scenario.clock.discovery_timeout_s
        self._last_heard = time.monotonic()
        self._registered = False
        self._cpu_registered = 0.0  # process CPU at registration, s (start-up before it)
        self.signer = Signer(key_from_env())  # the run id comes with the registration reply
        self.instance = secrets.token_hex(8)
        self._early: list[Callable[[], None]] = []  # messages received before the registration reply
        self._data_inputs: list[tuple[str, str]] = []  # (topic, message type) of every data input
        self._pending: list[tuple[str, bytes]] = []  # (topic, CDR) published since the last bundle
        self._records: dict[str, dict[int, Any]] = {}  # input name -> step -> its record (add_input, convert)
        self._converters: list[tuple[str, Callable[[Any, float], Any]]] = []  # (message type, its input's conversion)
        self._output_types: list[str] = []  # message type of every output stream
        self._bundle_pub: Any = None  # created with the first output stream
        self._data_pubs: list[Any] = []  # the (rclpy) publisher of every output stream's topic
        self._single: tuple[Callable[[Any, int, Any], Any], RecordedPublisher] | None = None  # use_stage
        self._bundled: dict[str, dict[str, tuple[str, Callable[[Any, bytes], object]]]] = {}  # bundle topic -> topic -> (type, handler)
        self._ack = self.create_publisher(StepAck, topics.ACK, topics.PROTOCOL_QOS)
        self.create_subscription(Tick, topics.TICK, self._on_tick, topics.PROTOCOL_QOS)
        self.create_subscription(ClockStatus, topics.STATUS, self._on_status, topics.STATUS_QOS)
        self._register = self.create_client(Register, topics.REGISTER)
        self._watchdog = self.create_timer(0.2, self._check, clock=self._steady)

    def create_publisher(self, msg_type: Any, topic: str, *args: Any, **kwargs: Any) -> Any:
        """Every publisher of a run's message type signs what it publishes (run id and tag)."""
        pub = super().create_publisher(msg_type, topic, *args, **kwargs)
        return SignedPublisher(pub, topic, self.signer) if "auth" in msg_type.get_fields_and_field_types() else pub

    def until_registered(self, handle: Callable[[], None]) -> bool:
        """True once registered; before, ``handle`` is kept to run when the reply arrives (the run
        id is not known yet, and a transient-local sample is delivered only once)."""
        if self._registered:
            return True
        self._early.append(handle)
        return False

    def console_ok(self, topic: str, msg: Any) -> bool:
        """Whether a console's message is this run's and, with a run key, signed with it."""
        why = self.signer.problem(topic, msg) if self._registered else "it came before this node registered"
        if why is not None:
            self.drop_foreign(topic, f"a console message ignored: {why} (a console needs SKIJUMP_KEY_FILE=<run>/run.key)")
        return why is None

    def publishers_of(self, topic: str) -> str:
        """Who publishes on ``topic``, as the ROS graph says (node names are self-declared)."""
        try:
            infos = self.get_publishers_info_by_topic(topic)
        except Exception:  # the graph is not available (shutting down)
            return "unknown"
        return ", ".join(f"{i.node_name} (gid {bytes(i.endpoint_gid[:12]).hex()})" for i in infos) or "none"

    # -- for subclasses -------------------------------------------------------------------------
    def use_stage(self, kind: str) -> Stage:
        """Take the inputs and create the publishers of the step table's stage ``kind``."""
        self.stage = stage(kind)
        for name in self.stage.inputs:
            self.add_input(name, STREAM[name].msgtype, STREAM[name].topic, bundled=in_bundles(name, recorder=False),
                           convert=stage_input(kind, name))
        self._outputs = {s.name: self.create_output(s.topic, s.msgtype) for s in self.stage.outputs}
        self._publish_order = [(s, self._outputs[s.name]) for s in sorted(self.stage.outputs, key=lambda s: not s.many)]
        (first, pub), *others = self._publish_order
        self._single = None if others or first.many else (TO_MSG[first.name], pub)
        return self.stage

    def create_output(self, topic: str, msgtype: str) -> RecordedPublisher:
        """The publisher of an output stream on ``topic`` (its messages also go out in this node's bundles)."""
        if self._bundle_pub is None:
            self._bundle_pub = super().create_publisher(Bundle, bundle_of(topic), topics.DATA_QOS)
        pub = super().create_publisher(message_class(msgtype), topic, topics.DATA_QOS)
        self._output_types.append(msgtype)
        self._data_pubs.append(pub)
        return RecordedPublisher(pub, topic, self.signer, self._pending)

    def publisher(self, stream: str) -> Any:
        """The publisher of one of the stage's output streams."""
        return self._outputs[stream]

    def stage_inputs(self, step: int) -> dict[str, Any]:
        """The stage's inputs of step ``step`` as model records, by stream name (each converted when
        it arrived: :meth:`add_input`)."""
        return {name: self._records[name].pop(step) for name in self.stage.inputs}

    def publish_outputs(self, step: int, values: Any, data: dict[str, Any]) -> None:
        """Publish the stage's outputs (the stepper's result: one value, or a tuple) as the
        messages of step ``step``; ``data`` holds the step's other records (the inputs). The
        many-streams go out first, so that a reader holds them when the message announcing their
        number arrives. A stage of one stream of one message a step (the airwake, the pilot) has
        its message made from the value at once (:data:`~skijump.nodes.convert.TO_MSG`
        given the inputs as the step's other records)."""
        if self._single is not None:  # one stream of one message a step: its message at once
            if values is not None:
                to_msg, pub = self._single
                pub.publish(to_msg(values, step, data))
            return
        data = step_data(self.stage.outputs, values, data)
        for s, pub in self._publish_order:
            for m in stream_messages(s, data[s.name], step, data):
                pub.publish(m)

    def add_input(self, name: str, msgtype: str, topic: str, lag: int = 0, on_final: bool = False,
                  bundled: bool = False, convert: Callable[[Any, float], Any] | None = None) -> None:
        """Require, for step k, the message (of type ``msgtype``, "package/msg/Name") on ``topic``
        whose ``step`` field is k - lag (at the final step only if ``on_final``); ``bundled``: take
        it from its producer's bundles instead of the topic; ``convert``: also convert it with this
        function (message, its step's sim time -> the stepper's input:
        :func:`~skijump.nodes.convert.stage_input`) as it arrives, for :meth:`stage_inputs`: the
        inputs that come first are converted while the step still waits for the others, not after
        the last (docs/performance.md)."""
        self.gate.declare(name, lag, on_final)
        records = self._records.setdefault(name, {}) if convert is not None else None
        if convert is not None:
            self._converters.append((msgtype, convert))

        def on_msg(msg: Any, data: bytes) -> None:
            if self.accept_input(name, topic, msg, data):
                if records is not None and convert is not None:
                    step = int(msg.step)
                    records[step] = convert(msg, self.step_time(step))
                self._run_ready()

        (self.subscribe_bundled if bundled else self.subscribe_raw)(topic, msgtype, on_msg)

    def subscribe_raw(self, topic: str, msgtype: str, handle: Callable[[Any, bytes], object]) -> None:
        """Subscribe to ``topic``, taking the serialized message, decoding it as a flat tuple
        (:mod:`skijump.record.codec`: no message objects) and handing it and its bytes (whose tag
        is checked as they are) to ``handle``, once registered; bytes that are not a ``msgtype``
        are dropped as foreign."""
        cls = message_class(msgtype)

        def on_raw(data: bytes) -> None:
            if self.until_registered(lambda: on_raw(data)):
                try:
                    msg = decode(data, msgtype)
                except MalformedMessage as exc:
                    self.drop_foreign(topic, str(exc))
                    return
                handle(msg, data)

        self.create_subscription(cls, topic, on_raw, topics.DATA_QOS, raw=True)
        self._data_inputs.append((topic, msgtype))

    def subscribe_bundled(self, topic: str, msgtype: str, handle: Callable[[Any, bytes], object]) -> None:
        """Take the messages of a stream on ``topic`` from its producer's bundles, each decoded as a
        flat tuple and handed to ``handle`` with its bytes in publication order, once registered."""
        where = bundle_of(topic)
        if where not in self._bundled:
            self._bundled[where] = {}
            self.subscribe_raw(where, BUNDLE_TYPE, self._unbundler(where, self._bundled[where]))
        self._bundled[where][topic] = (msgtype, handle)
        self._data_inputs.append((topic, msgtype))

    def _unbundler(self, where: str, handlers: dict[str, tuple[str, Callable[[Any, bytes], object]]]) -> Callable[[Any, bytes], None]:
        def on_bundle(bundle: Any, _data: bytes) -> None:
            try:
                parts = unpack(bundle.topics, bundle.sizes, bundle.data)
            except MalformedBundle as exc:
                self.drop_foreign(where, f"a malformed bundle: {exc}")
                return
            for topic, part in parts:
                if topic not in handlers:
                    self.drop_foreign(where, f"a message for {topic}, which {where} does not carry")
                    continue
                msgtype, handle = handlers[topic]
                try:
                    msg = decode(part, msgtype)
                except MalformedMessage as exc:
                    self.drop_foreign(where, f"a message for {topic}: {exc}")
                    continue
                handle(msg, part)

        return on_bundle

    def send_bundle(self) -> None:
        """Send what this node published since its last bundle (if anything)."""
        if self._pending:
            self._bundle_pub.publish(encode(_BUNDLE(**pack(self._pending))))
            self._pending.clear()

    def accept_input(self, name: str, topic: str, msg: Any, data: bytes | None = None, verified: bool = False) -> bool:
        """Hold ``msg`` (decoded from ``data``) as input ``name`` of its step, or drop it as
        foreign: not this run's, an out-of-range enumeration, a step already past or beyond the
        run, or a second, different message for a step (the first is kept: without a run key the
        two cannot be told apart). A message of the final step that the step does not await (an
        early end) is left, not counted. ``verified``: run id and tag were checked by the caller."""
        step = int(msg.step)
        why = (None if verified else self.signer.problem(topic, msg, data)) or enum_problem(msg)
        if why is None and self.gate.unawaited(name, step):
            return False  # the final step's, made before its producer knew the run ends there: not foreign
        if why is None and not self.gate.last_step - self.gate.inputs[name][0] < step <= self._final_step:
            why = f"step {step} is impossible now (last step done {self.gate.last_step}, final {self._final_step})"
        held = self.gate.held[name].get(step)
        if why is None and held is not None:
            if held == msg:
                return False  # the same message again (a transport duplicate)
            why = f"a second, different message for step {step} (the first is kept)"
        if why is not None:
            self.drop_foreign(topic, why)
            return False
        self.gate.on_input(name, step, msg)
        return True

    def drop_foreign(self, topic: str, why: str) -> None:
        line = self.foreign.note(topic, why)
        if line:
            self.get_logger().warning(f"{line}; publishers on {topic}: {self.publishers_of(topic)}")

    def step_time(self, step: int) -> float:
        """Sim time of a step, s, computed as the in-process runner does (k * dt)."""
        return step * self.dt_s

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        """Compute step ``step`` (sim time ``time_ns``) and publish its outputs."""
        raise NotImplementedError

    def on_registered(self) -> None:
        """Publish what comes before any tick (a lead or input-less stage's step-0 outputs): called
        once registered, before the messages received meanwhile (a tick among them) are handled, so
        that those outputs go out, and into the bundle, before anything of step 0 or later."""

    def on_close(self, reason: str) -> None:
        """Flush and release resources (the run ended, failed or was interrupted)."""

    # -- machinery --------------------------------------------------------------------------------
    def start(self) -> None:
        """Register with the clock (waits for its service up to the discovery timeout)."""
        limit = self.scenario.clock.discovery_timeout_s
        if not self._register.wait_for_service(timeout_sec=limit):
            raise LockstepError(f"{self.participant}: no lockstep clock answered within {limit:g} s")
        self.warm_up()
        freeze_heap()
        # A service reply can be lost while the client's reply reader is still being discovered
        # (rmw: "failed to send response"), or on a lossy link: ask again until the clock answers
        # (a repeated request of this process, same instance, is answered again).
        deadline = time.monotonic() + limit
        digest = scenario_hash(scenario_text(self.scenario))
        key = self.signer.key
        request = Register.Request(participant=self.participant, scenario_hash=digest, instance=self.instance,
                                   proof=proof(key, self.participant, digest, self.instance) if key else "")  # fmt: skip
        reply = None
        while reply is None:
            future = self._register.call_async(request)
            retry_at = time.monotonic() + REGISTER_RETRY_S
            while not future.done() and time.monotonic() < retry_at:
                if time.monotonic() > deadline:
                    raise LockstepError(f"{self.participant}: registration with the clock timed out after {limit:g} s")
                self.executor.spin_once(timeout_sec=0.05)  # type: ignore[union-attr]
            if future.done():
                reply = future.result()
            else:
                self._register.remove_pending_request(future)
        if not reply.accepted:
            raise LockstepError(f"{self.participant}: the clock refused registration: {reply.message}")
        if key is not None and not verify(proof(key, "accepted", reply.run_id, self.instance), reply.proof):
            raise LockstepError(f"{self.participant}: the registration reply does not prove the run key: "
                                "it is not this run's clock (another run on the domain, or another --key)")  # fmt: skip
        self.signer.run_id = reply.run_id
        self._registered = True
        self._cpu_registered = process_cpu_s()
        self._last_heard = time.monotonic()
        kind, paced = node_spec(self.scenario, self.participant).kind, self.scenario.clock.mode == "paced"
        priority = self.scenario.clock.realtime_priority if realtime_participant(kind, paced) else 0
        self.get_logger().info(f"registered with the lockstep clock; {use_realtime(priority) if priority else 'normal scheduling'}")
        self.on_registered()
        early, self._early = self._early, []
        for handle in early:
            handle()

    def warm_up(self) -> None:
        """Decode and convert a default message of every data input, encode one of every
        output and one of every protocol message, once before the run: numba loads a converter's
        compiled code on its first call (the carrier's rotation matrix; ~0.4 s, the first compiled
        call of a process), and rosbags generates a protocol type's encoder on its first use,
        which would otherwise delay the run's first steps."""
        prepare(Tick, StepAck, ClockStatus)
        for _topic, msgtype in self._data_inputs:
            decode(encode(default(msgtype)), msgtype)
        for msgtype, convert in self._converters:
            convert(default(msgtype), 0.0)
        for msgtype in self._output_types:
            encode(default(msgtype))

    def fail(self, message: str) -> None:
        """End this node's part in a failed run: exit code 1, and ``message`` is the reason every
        later :meth:`close` gives (so a bag is never closed as "done" after a failure)."""
        self.get_logger().error(message)
        if self.failure is None:
            self.failure = message
        self.exit_code = 1
        self.done = True

    def close(self, reason: str) -> None:
        if self.failure is not None:
            reason = f"failed: {self.failure}"
        self.send_bundle()  # what was published since the last acknowledgement (a failed or interrupted run)
        sched = scheduling()  # what the run had (priority), before the teardown gives it up
        use_normal()
        self.on_close(reason)
        steps = self.gate.last_step + 1
        rss_mb = peak_rss_mb()
        self.get_logger().info(f"compute {self.compute_s:.3f} s (on-step CPU {self.compute_cpu_s:.2f} s) in {steps} steps, "
                               f"{cpu_line(self._cpu_registered)}, peak RSS {rss_mb:.0f} MB, {sched} ({reason})")  # fmt: skip

    def tick_problem(self, msg: Tick) -> str | None:
        """Why a tick (a grant) cannot be this run's (None if it can be)."""
        problem = self.signer.problem(topics.TICK, msg)
        if problem is not None:
            return problem
        step, time_ns = int(msg.step), msg.time.sec * NS_PER_S + msg.time.nanosec
        if time_ns != step * self._dt_ns:
            return f"tick {step} at {time_ns} ns is not this run's (t = k * {self._dt_ns} ns)"
        return self.gate.grant_problem(step, bool(msg.final))

    def _on_tick(self, msg: Tick) -> None:
        if not self.until_registered(lambda: self._on_tick(msg)):
            return
        why = self.tick_problem(msg)
        if why is not None:
            self.drop_foreign(topics.TICK, why)
            return
        self._last_heard = time.monotonic()
        if self.gate.on_grant(int(msg.step), bool(msg.final)):
            self._run_ready()

    def _run_ready(self) -> None:
        gate = self.gate
        while not self.done and gate.ready():
            (step, final), inputs = gate.take()
            time_ns = step * self._dt_ns
            self._ros_clock.set_ros_time_override(Time(nanoseconds=time_ns, clock_type=ClockType.ROS_TIME))
            t0, c0 = time.perf_counter(), time.thread_time()
            self.on_step(step, time_ns, inputs, final)
            self.compute_s += time.perf_counter() - t0
            self.compute_cpu_s += time.thread_time() - c0
            for records in self._records.values():
                records.pop(step, None)  # the step's that on_step did not take (a final step's, a human's)
            if self.failure is not None:
                return  # the step failed (fail was called): it is not acknowledged
            end_run = self.end_requested and not final and not gate.final_known
            if end_run:
                gate.end_at(step + 1)  # this node knows at once; the clock tells the others
            if ack_due(step, gate.granted, final, end_run, time.monotonic() - self._acked_at, self._timeout_s):
                self._acknowledge(step, end_run)
        if gate.finished and not self.done:
            # the final step is done, or was passed before the final grant lowered it (an early
            # end: a node that works ahead, or one whose step was not final until it was told)
            if self._acked < gate.final_step:
                self._acknowledge(gate.final_step, False)
            # the process exits next: make sure the clock has the last acknowledgement, the bundled
            # readers the last bundle and the direct readers the last outputs first (on a lossy link
            # a sample lost just before its writer is gone is never sent again: the reader waits
            # for it in vain), within one clock timeout in all (a dead reader never acknowledges)
            deadline = time.monotonic() + self.scenario.clock.timeout_s
            for pub in (self._ack, self._bundle_pub, *self._data_pubs):
                if pub is not None:
                    pub.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic())))
            self.done = True

    def _acknowledge(self, step: int, end_run: bool) -> None:
        self.send_bundle()  # before the acknowledgement: what the clock is told is done is on its way
        self._ack.publish(StepAck(participant=self.participant, step=step, end_run=end_run))
        self._acked, self._acked_at = step, time.monotonic()

    def _on_status(self, msg: ClockStatus) -> None:
        if not self._registered:
            return  # not yet this run's clock (the latest status is sent again on change)
        why = self.signer.problem(topics.STATUS, msg)
        if why is not None:
            self.drop_foreign(topics.STATUS, why)
            return
        self._last_heard = time.monotonic()
        if msg.state == ClockStatus.STATE_FAILED:
            self.fail(f"the clock reports a failed run: {msg.message}")

    def _check(self) -> None:
        if self._registered and time.monotonic() - self._last_heard > self._silence_limit:
            self.fail(f"no word from the lockstep clock for {self._silence_limit:g} s; giving up")
