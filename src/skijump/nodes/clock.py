"""The lockstep clock node: publishes the grants (ticks) and ``/clock``, and follows every participant.

Protocol and guarantees: see :mod:`skijump.sim.lockstep`. Modes (scenario ``clock`` section):
``asap`` (grants up to ``GRANT_WINDOW`` steps beyond the step every participant has done) or
``paced`` at ``rate`` x real time: tick k is granted when it is due, at t_k / rate after the start
(:class:`skijump.sim.lockstep.Pacer`; no drift, a run that fell behind catches up: every overdue
tick at once), the schedule starting at tick 1 once every participant has done step 0; progress
lines say how far a paced run is behind schedule when it is. Services:
``/lockstep/pause`` and ``/lockstep/resume`` (std_srvs/Trigger), ``/lockstep/step``
(skijump_interfaces/StepN: n more steps, then paused). Progress (sim time, real-time factor) is
printed every ``progress_period_s`` and published on ``/lockstep/status``.

Run: ``python -m skijump.nodes.clock --scenario FILE --name clock``.
Exit codes: 0 run complete; 1 a participant did not register or acknowledge in time (named).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.time import Time
from rosgraph_msgs.msg import Clock as ClockMsg
from skijump_interfaces.msg import ClockStatus, StepAck, Tick
from skijump_interfaces.srv import Register, StepN
from std_srvs.srv import Trigger

from skijump.nodes import topics
from skijump.nodes.auth import SignedPublisher, Signer, key_from_env, new_run_id, prepare, proof, scenario_hash, verify
from skijump.nodes.priority import use_normal, use_realtime
from skijump.nodes.runtime import Completion, cpu_line, freeze_heap, process_cpu_s, run_node
from skijump.params import Config
from skijump.sim.lockstep import ClockCore, Foreign, Pacer, dt_to_ns, step_count
from skijump.sim.scenario import scenario_text
from skijump.units import NS_PER_S
from skijump.yamlsafe import short

PROBE_S = 1.0  # wall time the clock listens at least for another run on its domain before the first tick


STATUS_LINGER_S = 1.0  # wall time the clock waits at its end for its last status to be acknowledged


class ClockNode(Completion, Node):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name)
        cfg = scenario.clock
        self.cfg = cfg
        dt_ns = dt_to_ns(scenario.sim.dt_s)
        self.core = ClockCore(tuple(n.name for n in scenario.nodes), dt_ns, step_count(scenario.sim.end_time_s, dt_ns))
        self.core.paused = cfg.start_paused
        self.pacer = Pacer(dt_ns, cfg.rate) if cfg.mode == "paced" else None
        self.done = False
        self.exit_code = 0
        self.state = ClockStatus.STATE_WAITING
        self.message = ""
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._t_created = time.monotonic()
        self._t_start: float | None = None  # wall time of tick 0 (paced: where tick 0 was due on the schedule)
        self._cpu_at_tick0 = 0.0  # process CPU when tick 0 went out, s
        self._pace_timer: Any = None
        self._counts = [0, 0]  # grants sent, acknowledgements received
        self._last_progress = 0.0
        self.signer = Signer(key_from_env(), new_run_id())
        self.scenario_hash = scenario_hash(scenario_text(scenario))
        self.instances: dict[str, str] = {}  # participant -> the instance (process) registered under it
        self.foreign = Foreign()
        self._probing = True  # no tick during the first PROBE_S: is another run on the domain?
        self._tick_pub = SignedPublisher(self.create_publisher(Tick, topics.TICK, topics.PROTOCOL_QOS), topics.TICK, self.signer)
        self._clock_pub = self.create_publisher(ClockMsg, topics.CLOCK, topics.CLOCK_QOS)
        self._status_pub = SignedPublisher(self.create_publisher(ClockStatus, topics.STATUS, topics.STATUS_QOS), topics.STATUS,
                                           self.signer)  # fmt: skip
        self.create_subscription(StepAck, topics.ACK, self._on_ack, topics.PROTOCOL_QOS)
        self.create_subscription(ClockStatus, topics.STATUS, self._on_other_status, topics.STATUS_QOS)
        self._probe_timer = self.create_timer(PROBE_S, self._end_probe, clock=self._steady)
        self.create_service(Register, topics.REGISTER, self._on_register)
        self.create_service(Trigger, topics.PAUSE, self._on_pause)
        self.create_service(Trigger, topics.RESUME, self._on_resume)
        self.create_service(StepN, topics.STEP, self._on_step_n)
        self.create_timer(0.05, self._watchdog, clock=self._steady)
        self._tick = Tick(dt=scenario.sim.dt_s)

    def start(self) -> None:
        expected = ", ".join(self.core.expected)
        keyed = "authenticated with the run key" if self.signer.key is not None else "without a run key (not authenticated)"
        prepare(Tick, StepAck, ClockStatus)  # their encoders, before the run (signing and verifying)
        freeze_heap()
        sched = use_realtime(self.cfg.realtime_priority)
        self.get_logger().info(f"run {self.signer.run_id}, {keyed}; {sched}; "
                               f"waiting for {len(self.core.expected)} participant(s): {expected}")
        self._publish_status()

    def _on_other_status(self, msg: ClockStatus) -> None:
        if msg.run_id == self.signer.run_id or self.done:
            return  # our own
        active = msg.state in (ClockStatus.STATE_WAITING, ClockStatus.STATE_RUNNING, ClockStatus.STATE_PAUSED)
        if active and self.core.step < 0:  # until the first tick: this run has not started yet
            self._fail(f"domain {self.domain_id} already has a run in progress (id {msg.run_id[:32]}); "
                       "use another --domain-id or wait for it to end")  # fmt: skip
        else:
            self._foreign(topics.STATUS, f"the status of another clock (run {msg.run_id[:32]!r})")

    def _end_probe(self) -> None:
        self.destroy_timer(self._probe_timer)
        self._probing = False
        self._advance()

    def _foreign(self, topic: str, why: str) -> None:
        line = self.foreign.note(topic, why)
        if line:
            self.get_logger().warning(line)

    @property
    def domain_id(self) -> int:
        return self.context.get_domain_id()

    def close(self, reason: str) -> None:
        use_normal()
        if not self.done:
            self.state = ClockStatus.STATE_FAILED
            self.message = reason
            self._publish_status()
        # the last status (finished or failed) must reach the participants before this process
        # takes its writer away; bounded, as a dead participant's reader never acknowledges
        self._status_pub.wait_for_all_acked(Duration(seconds=STATUS_LINGER_S))

    # -- services ---------------------------------------------------------------------------------
    def _on_register(self, req: Register.Request, resp: Register.Response) -> Register.Response:
        again = req.participant in self.core.registered
        resp.accepted, resp.message = self._admit(req)
        resp.dt = self.core.dt_ns / NS_PER_S
        if resp.accepted:
            resp.run_id = self.signer.run_id
            key = self.signer.key
            resp.proof = proof(key, "accepted", resp.run_id, req.instance) if key is not None else ""
            if again:  # the same process asked again: its reply was lost, or late (a busy machine)
                self.get_logger().info(f"answered {req.participant}'s repeated registration request")
                return resp
            self.get_logger().info(f"registered {req.participant} ({len(self.core.registered)}/{len(self.core.expected)})")
            self._advance()
        else:
            self.get_logger().warning(f"refused {short(req.participant)}: {resp.message}")
        return resp

    def _admit(self, req: Register.Request) -> tuple[bool, str]:
        """Whether a registration request is this run's (the key, the scenario, one process per name)."""
        name, key = req.participant, self.signer.key
        if self.core.step >= 0 and self.instances.get(name) != req.instance:  # a node of another run
            return False, (f"domain {self.domain_id} already has a run in progress (id {self.signer.run_id}, at step "
                           f"{self.core.step}); {short(name)!r} cannot join it")  # fmt: skip
        if key is not None and not verify(proof(key, name, req.scenario_hash, req.instance), req.proof):
            return False, f"{short(name)!r} did not prove knowledge of the run key (start it with the run's --key FILE)"
        if req.scenario_hash != self.scenario_hash:
            return False, (f"{short(name)!r} runs another scenario (hash {short(req.scenario_hash, 12)}, this run "
                           f"{self.scenario_hash[:12]}): start every node with the same scenario file")  # fmt: skip
        held = self.instances.get(name)
        if held is not None and held != req.instance:
            return False, f"duplicate participant: {name!r} is already registered by another process"
        accepted, message = self.core.register(name)
        if accepted:
            self.instances[name] = req.instance
        return accepted, message

    def _on_pause(self, _req: Trigger.Request, resp: Trigger.Response) -> Trigger.Response:
        self.core.pause()
        resp.success, resp.message = True, f"paused after step {self.core.step}"
        self.get_logger().info(resp.message)
        self._publish_status()
        return resp

    def _on_resume(self, _req: Trigger.Request, resp: Trigger.Response) -> Trigger.Response:
        self.core.resume()
        resp.success, resp.message = True, f"resumed at step {self.core.step}"
        self.get_logger().info(resp.message)
        if self.pacer is not None and self.pacer.start is not None:
            # pacing restarts from now: sim time paused is not owed back as a burst
            self.pacer.begin(self.core.step + 1, time.monotonic())
            self._t_start = self.pacer.due(0)
        self._advance()
        return resp

    def _on_step_n(self, req: StepN.Request, resp: StepN.Response) -> StepN.Response:
        if req.n == 0:
            resp.success, resp.message = False, "n must be at least 1"
            return resp
        self.core.step_n(int(req.n))
        resp.success, resp.message = True, f"stepping {req.n} step(s) from step {self.core.step}"
        self.get_logger().info(resp.message)
        self._advance()
        return resp

    # -- lockstep ---------------------------------------------------------------------------------
    def _sim_s(self, step: int) -> float:
        return self.core.time_ns(step) / NS_PER_S

    def _on_ack(self, msg: StepAck) -> None:
        if self.done:
            return
        why = self.signer.problem(topics.ACK, msg)
        if why is None and msg.participant not in self.core.registered:
            why = f"an acknowledgement from {short(msg.participant)!r}, which is not a registered participant"
        if why is None and int(msg.step) > self.core.step:
            why = f"{msg.participant!r} acknowledged step {msg.step} before its tick was sent (now {self.core.step})"
        if why is not None:
            self._foreign(topics.ACK, why)
            return
        self.core.ack(msg.participant, int(msg.step), time.monotonic(), bool(msg.end_run))
        self._counts[1] += 1
        self._advance()

    def _advance(self) -> None:
        """Publish the next grant if the protocol, pause state and pacing allow one now."""
        core = self.core
        if self.done or self._probing or not core.all_registered:
            return
        if core.finished:
            self._finish()
            return
        if core.needs_final_grant():  # the run ends early, below a grant already sent
            self._publish_grant(core.final_step)
            return
        upto = core.grantable()
        if upto <= core.step:
            if core.paused and self.state != ClockStatus.STATE_PAUSED:
                self.state = ClockStatus.STATE_PAUSED
                self._publish_status()
            return
        now = time.monotonic()
        if self.pacer is not None and core.step >= 0:
            if self.pacer.start is None:
                # the schedule starts once every participant has done step 0, whose first
                # computation loads its compiled kernels and first messages complete the matching
                # of its readers (up to a second on a loaded machine): a paced run does not start behind
                self.pacer.begin(core.step + 1, now)
                self._t_start = self.pacer.due(0)
            due = self.pacer.due_through(now)
            if due <= core.step:  # the next tick is not due yet
                if self._pace_timer is None:
                    wait = max(self.pacer.due(core.step + 1) - now, 0.0)
                    self._pace_timer = self.create_timer(wait, self._on_pace, clock=self._steady)
                return
            upto = min(upto, due)
        self._publish_grant(upto)

    def _on_pace(self) -> None:
        if self._pace_timer is not None:
            self.destroy_timer(self._pace_timer)
            self._pace_timer = None
        self._advance()

    def _publish_grant(self, upto: int) -> None:
        now = time.monotonic()
        step, final = self.core.grant(upto, now)
        self._counts[0] += 1
        if step == 0:
            self._t_start = now
            self._cpu_at_tick0 = process_cpu_s()
            self.get_logger().info("all participants registered; starting")
        self.state = ClockStatus.STATE_RUNNING
        stamp = Time(nanoseconds=self.core.time_ns(step)).to_msg()
        if self._clock_pub.get_subscription_count():  # the participants take sim time from their steps
            self._clock_pub.publish(ClockMsg(clock=stamp))
        tick = self._tick
        tick.step, tick.time, tick.final = step, stamp, final
        self._tick_pub.publish(tick)

    def _finish(self) -> None:
        self.state = ClockStatus.STATE_FINISHED
        wall = time.monotonic() - (self._t_start or time.monotonic())
        self.message = f"run complete: {self.core.final_step} steps, sim {self._sim_s(self.core.final_step):.3f} s, wall {wall:.3f} s"
        if self.foreign.count:
            self.message += f", {self.foreign.count} foreign message(s) dropped"
        self._publish_status()
        grants, acks = self._counts
        self.get_logger().info(f"{self.message}, real-time factor {self._rtf():.2f}, {grants} grants and {acks} "
                               f"acknowledgements, {cpu_line(self._cpu_at_tick0)}")  # fmt: skip
        self.done = True

    def _behind(self, now: float) -> str:
        """``", behind schedule by ..."`` when a paced run's next tick is overdue, else ``""``."""
        if self.pacer is None or self.pacer.start is None or self.core.paused:
            return ""
        step = self.core.done_step + 1  # the next step every participant is to do
        late = self.pacer.steps_behind(step, now)  # 1: the next step is due (timer and step latency)
        return f", behind schedule by {self.pacer.lag(step, now):.3f} s ({late} steps)" if late > 1 else ""

    def _rtf(self) -> float:
        """Sim time every participant has done over the wall time since the start."""
        if self._t_start is None or self.core.done_step < 0:
            return 0.0
        wall = time.monotonic() - self._t_start
        return self._sim_s(self.core.done_step) / wall if wall > 0 else 0.0

    def _fail(self, message: str) -> None:
        self.state = ClockStatus.STATE_FAILED
        self.message = message
        self.get_logger().error(message)
        self._publish_status()
        self.exit_code = 1
        self.done = True

    def _publish_status(self) -> None:
        wall = time.monotonic() - self._t_start if self._t_start is not None else 0.0
        self._status_pub.publish(
            ClockStatus(
                state=self.state,
                step=max(self.core.step, 0),
                sim_time=self._sim_s(max(self.core.step, 0)),
                wall_time=wall,
                real_time_factor=self._rtf(),
                message=self.message,
            )
        )

    def _watchdog(self) -> None:
        if self.done:
            return
        now = time.monotonic()
        if not self.core.all_registered:
            if now - self._t_created > self.cfg.discovery_timeout_s:
                missing = ", ".join(self.core.missing())
                self._fail(f"participant(s) {missing} did not register within {self.cfg.discovery_timeout_s:g} s")
            return
        # step 0 is part of the start-up (each node loads its compiled code first): it has the
        # discovery timeout; every later step the participant timeout
        core = self.core
        limit = self.cfg.discovery_timeout_s if core.done_step < 0 else self.cfg.timeout_s
        late = core.overdue(now, limit) if core.step >= 0 else []
        if late:
            target = core.awaited_step
            self._fail(f"participant(s) {', '.join(late)} did not acknowledge step {target} "
                       f"(t = {self._sim_s(target):.3f} s) within {limit:g} s")  # fmt: skip
            return
        if now - self._last_progress >= self.cfg.progress_period_s and self._t_start is not None:
            self._last_progress = now
            total = self._sim_s(core.final_step)
            done = max(core.done_step, 0)
            if core.done_step < 0:  # no rate to speak of yet
                state = f"starting: the first step (loading compiled code) of {', '.join(core.pending())}"
            else:
                state = f"real-time factor {self._rtf():.2f}{self._behind(now)}"
            print(f"progress: t = {self._sim_s(done):.2f} / {total:.2f} s, step {done}/{core.final_step}, "
                  f"{state}", flush=True)  # fmt: skip
            self._publish_status()


def _factory(args: argparse.Namespace, scenario: Config) -> ClockNode:
    return ClockNode(args.name, scenario)


def main() -> None:
    run_node(_factory, "skijump lockstep clock node")


if __name__ == "__main__":
    main()
