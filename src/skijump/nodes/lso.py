"""LSO node: the ``lso`` stage of the step table, the launch command (``/lso/launch_command``) and
the LSO model's status with the deck prediction (``/lso/status``), steps 0..N-1, from the deck
state and the aircraft state (its ready status) of step k. With
``source: automatic`` (the default) a thin adapter over :class:`skijump.sim.steppers.LsoStepper`.
With ``source: human`` the model still runs, as an adviser (:class:`skijump.sim.human.AdvisoryLso`),
for ``/lso/status``; the command of every step is the latest one from the LSO console
(``/lso/console``, see ``./skijump console lso``) held by :class:`skijump.sim.human.HeldLaunchCommand`
(HOLD until the person says LAUNCH), with source HUMAN and ``received`` = the wall time that
command reached this node. It never waits for the console.
"""

from __future__ import annotations

import time
from typing import Any

from skijump_interfaces.msg import LaunchCommand

from skijump.models.states import LAUNCH_ACTIONS
from skijump.nodes import topics
from skijump.nodes.convert import command_to_msg, lso_status_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.human import AdvisoryLso, HeldLaunchCommand, node_source
from skijump.sim.steppers import LsoStepper


class LsoNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = LsoStepper(scenario)
        self.human = node_source(scenario, name) == "human"
        if self.human:
            self.held = HeldLaunchCommand()
            self.advisor = AdvisoryLso(self.stepper.lso)
            self.create_subscription(LaunchCommand, topics.LSO_CONSOLE, self._on_console, topics.COMMAND_QOS)
        self.use_stage("lso")

    def _on_console(self, msg: LaunchCommand) -> None:
        if not self.console_ok(topics.LSO_CONSOLE, msg):
            return
        action = LAUNCH_ACTIONS[msg.action] if msg.action < len(LAUNCH_ACTIONS) else f"code {msg.action}"
        ok, why = self.held.offer(action, time.time_ns())
        log = self.get_logger()
        (log.info if ok else log.warning)(f"LSO console: {action.upper()} {'accepted' if ok else 'refused'} ({why})")

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        data = self.stage_inputs(step)
        if not self.human:
            self.publish_outputs(step, self.stepper.step(t, *data.values()), data)
            return
        status = self.advisor.step(t, data["carrier"], data["aircraft"], launched=self.held.launched)
        self.publisher("command").publish(command_to_msg(self.held.at(t), step, self.held.received_ns))
        self.publisher("lso_status").publish(lso_status_to_msg(status, step))


def main() -> None:
    run_node(lambda a, s: LsoNode(a.name, s), "skijump LSO node (automatic or human console)")


if __name__ == "__main__":
    main()
