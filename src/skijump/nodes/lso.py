"""LSO node: the launch officer model's launch command (``/lso/launch_command``) and its status
with the deck prediction (``/lso/status``), steps 0..N-1.

Inputs of step k: the deck state and the aircraft state (its ready status) of step k. Thin adapter
over :class:`skijump.sim.steppers.LsoStepper`.
"""

from __future__ import annotations

from typing import Any

from skijump_interfaces.msg import AircraftState, DeckState, LaunchCommand, LsoStatus

from skijump.nodes import topics
from skijump.nodes.convert import aircraft_from_msg, carrier_from_msg, command_to_msg, lso_status_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import LsoStepper


class LsoNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = LsoStepper(scenario)
        self.add_input("deck", DeckState, topics.DECK_STATE)
        self.add_input("aircraft", AircraftState, topics.AIRCRAFT_STATE)
        self.command_pub = self.create_publisher(LaunchCommand, topics.LAUNCH_COMMAND, topics.DATA_QOS)
        self.status_pub = self.create_publisher(LsoStatus, topics.LSO_STATUS, topics.DATA_QOS)

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        command, status = self.stepper.step(t, carrier_from_msg(inputs["deck"], t), aircraft_from_msg(inputs["aircraft"], t))
        self.command_pub.publish(command_to_msg(command, step))
        self.status_pub.publish(lso_status_to_msg(status, step))


def main() -> None:
    run_node(lambda a, s: LsoNode(a.name, s), "skijump LSO node")


if __name__ == "__main__":
    main()
