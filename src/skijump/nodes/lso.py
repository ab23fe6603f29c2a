"""LSO node: the launch command (``/lso/launch_command``) and the LSO model's status with the deck
prediction (``/lso/status``), steps 0..N-1.

Inputs of step k: the deck state and the aircraft state (its ready status) of step k. With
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

from skijump_interfaces.msg import AircraftState, DeckState, LaunchCommand, LsoStatus

from skijump.models.states import LAUNCH_ACTIONS
from skijump.nodes import topics
from skijump.nodes.convert import aircraft_from_msg, carrier_from_msg, command_to_msg, lso_status_to_msg, time_msg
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
        self.add_input("deck", DeckState, topics.DECK_STATE)
        self.add_input("aircraft", AircraftState, topics.AIRCRAFT_STATE)
        self.command_pub = self.create_publisher(LaunchCommand, topics.LAUNCH_COMMAND, topics.DATA_QOS)
        self.status_pub = self.create_publisher(LsoStatus, topics.LSO_STATUS, topics.DATA_QOS)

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
        carrier, aircraft = carrier_from_msg(inputs["deck"], t), aircraft_from_msg(inputs["aircraft"], t)
        if self.human:
            status = self.advisor.step(t, carrier, aircraft, launched=self.held.launched)
            command = command_to_msg(self.held.at(t), step)
            command.received = time_msg(self.held.received_ns)
        else:
            cmd, status = self.stepper.step(t, carrier, aircraft)
            command = command_to_msg(cmd, step)
        self.command_pub.publish(command)
        self.status_pub.publish(lso_status_to_msg(status, step))


def main() -> None:
    run_node(lambda a, s: LsoNode(a.name, s), "skijump LSO node (automatic or human console)")


if __name__ == "__main__":
    main()
