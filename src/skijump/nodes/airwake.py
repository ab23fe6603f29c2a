"""Airwake node: the wind at the aircraft's centre of mass (``/airwake/wind``), steps 0..N-1.

Inputs of step k: the deck state and the aircraft state of step k. Thin adapter over
:class:`skijump.sim.steppers.AirwakeStepper`.
"""

from __future__ import annotations

from typing import Any

from skijump_interfaces.msg import AircraftState, DeckState, Wind

from skijump.nodes import topics
from skijump.nodes.convert import aircraft_from_msg, carrier_from_msg, wind_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import AirwakeStepper


class AirwakeNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = AirwakeStepper(scenario)
        self.add_input("deck", DeckState, topics.DECK_STATE)
        self.add_input("aircraft", AircraftState, topics.AIRCRAFT_STATE)
        self.pub = self.create_publisher(Wind, topics.WIND, topics.DATA_QOS)

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        carrier = carrier_from_msg(inputs["deck"], t)
        aircraft = aircraft_from_msg(inputs["aircraft"], t)
        wind = self.stepper.step(t, aircraft, carrier)
        self.pub.publish(wind_to_msg(wind, step, aircraft.position_I, carrier))


def main() -> None:
    run_node(lambda a, s: AirwakeNode(a.name, s), "skijump airwake node")


if __name__ == "__main__":
    main()
