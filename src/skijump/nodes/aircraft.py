"""Aircraft and landing-gear node: integrates the multi-body dynamics over each macro step.

Publishes the aircraft state and gear state of steps 0..N (step 0, the trimmed holdback, right
after registering; step k+1 on tick k) and the events found in each step (``/aircraft/events``,
``event_count`` of them announced in the state message). Inputs of step k: deck state, wind, pilot
input and launch command of step k. Thin adapter over :class:`skijump.sim.steppers.AircraftStepper`.
"""

from __future__ import annotations

from typing import Any

from skijump_interfaces.msg import AircraftState, DeckState, Event, GearState, LaunchCommand, PilotInput, Wind

from skijump.nodes import topics
from skijump.nodes.convert import (
    aircraft_to_msg,
    carrier_from_msg,
    command_from_msg,
    event_to_msg,
    gear_to_msg,
    pilot_from_msg,
    wind_from_msg,
)
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.lockstep import dt_to_ns, step_count
from skijump.sim.steppers import AircraftStepper


class AircraftNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = AircraftStepper(scenario)
        self.final_step = step_count(scenario.sim.end_time_s, dt_to_ns(scenario.sim.dt_s))
        self.add_input("deck", DeckState, topics.DECK_STATE)
        self.add_input("wind", Wind, topics.WIND)
        self.add_input("pilot", PilotInput, topics.PILOT_INPUT)
        self.add_input("command", LaunchCommand, topics.LAUNCH_COMMAND)
        self.state_pub = self.create_publisher(AircraftState, topics.AIRCRAFT_STATE, topics.DATA_QOS)
        self.gear_pub = self.create_publisher(GearState, topics.GEAR_STATE, topics.DATA_QOS)
        self.event_pub = self.create_publisher(Event, topics.EVENTS, topics.DATA_QOS)

    def start(self) -> None:
        super().start()
        self._publish(0, [])

    def _publish(self, step: int, events: list) -> None:
        for e in events:
            self.event_pub.publish(event_to_msg(e, step))
        self.gear_pub.publish(gear_to_msg(self.stepper.gear, step))
        self.state_pub.publish(aircraft_to_msg(self.stepper.state, step, len(events)))

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        _, _, events = self.stepper.step(
            t, self.scenario.sim.dt_s, carrier_from_msg(inputs["deck"], t), wind_from_msg(inputs["wind"], t),
            pilot_from_msg(inputs["pilot"], t), command_from_msg(inputs["command"], t),
        )
        if self.stepper.ended:  # a wheel reached the sea: the next step is the last (as in the schedule)
            self.end_requested = True
        if self.stepper.ended or step + 1 == self.final_step:
            events = [*events, *self.stepper.end_events(self.step_time(step + 1))]
        self._publish(step + 1, events)


def main() -> None:
    run_node(lambda a, s: AircraftNode(a.name, s), "skijump aircraft and gear node")


if __name__ == "__main__":
    main()
