"""Pilot node: the ``pilot`` stage of the step table, the stick and throttle of step k
(``/pilot/input``), steps 0..N-1, from the aircraft state of step k. With ``source: automatic`` (the default) a thin
adapter over :class:`skijump.sim.steppers.PilotStepper` (the paper's Table 1 pilot). With
``source: human`` it publishes, at every step, the latest input from the pilot console
(``/pilot/console``, see ``./skijump console pilot``) held by :class:`skijump.sim.human.HeldPilotInput`
(the scenario's initial controls before any arrives), with source HUMAN and ``received`` = the wall
time that input reached this node. It never waits for the console.
"""

from __future__ import annotations

import time
from typing import Any

from skijump_interfaces.msg import PilotInput

from skijump.nodes import topics
from skijump.nodes.convert import pilot_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.human import HeldPilotInput, node_source
from skijump.sim.steppers import PilotStepper


class PilotNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.human = node_source(scenario, name) == "human"
        if self.human:
            self.held = HeldPilotInput.from_config(scenario.pilot)
            self.create_subscription(PilotInput, topics.PILOT_CONSOLE, self._on_console, topics.STATUS_QOS)
        else:
            self.stepper = PilotStepper(scenario)
        self.use_stage("pilot")

    def _on_console(self, msg: PilotInput) -> None:
        if not self.console_ok(topics.PILOT_CONSOLE, msg):
            return
        if not self.held.offer(msg.stick_pitch, msg.stick_roll, msg.throttle, time.time_ns()):
            self.get_logger().warning("pilot console input with a non-finite value ignored")

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        if self.human:
            self.publisher("pilot").publish(pilot_to_msg(self.held.at(t), step, self.held.received_ns))
        else:
            data = self.stage_inputs(step)
            self.publish_outputs(step, self.stepper.step(t, *data.values()), data)


def main() -> None:
    run_node(lambda a, s: PilotNode(a.name, s), "skijump pilot node (automatic or human console)")


if __name__ == "__main__":
    main()
