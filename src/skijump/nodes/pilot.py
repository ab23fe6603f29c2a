"""Automatic pilot node: the pilot model's stick and throttle (``/pilot/input``), steps 0..N-1.

Input of step k: the aircraft state of step k. Thin adapter over
:class:`skijump.sim.steppers.PilotStepper` (the paper's Table 1 pilot).
"""

from __future__ import annotations

from typing import Any

from skijump_interfaces.msg import AircraftState, PilotInput

from skijump.nodes import topics
from skijump.nodes.convert import aircraft_from_msg, pilot_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import PilotStepper


class PilotNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = PilotStepper(scenario)
        self.add_input("aircraft", AircraftState, topics.AIRCRAFT_STATE)
        self.pub = self.create_publisher(PilotInput, topics.PILOT_INPUT, topics.DATA_QOS)

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        self.pub.publish(pilot_to_msg(self.stepper.step(t, aircraft_from_msg(inputs["aircraft"], t)), step))


def main() -> None:
    run_node(lambda a, s: PilotNode(a.name, s), "skijump automatic pilot node")


if __name__ == "__main__":
    main()
