"""Aircraft and landing-gear node: the ``aircraft`` stage of the step table (its lead stage),
integrating the multi-body dynamics over each macro step.

Publishes the aircraft state and gear state of steps 0..N (step 0, the trimmed holdback, right
after registering; step k+1 on tick k) and the events found in each step (``/aircraft/events``,
``event_count`` of them announced in the state message), from the deck state, wind, pilot input
and launch command of step k. Thin adapter over :class:`skijump.sim.steppers.AircraftStepper`.
"""

from __future__ import annotations

from typing import Any

from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import AircraftStepper


class AircraftNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = AircraftStepper(scenario)
        self.use_stage("aircraft")

    def on_registered(self) -> None:
        self.publish_outputs(0, self.stepper.initial(), {})

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        outputs = self.stepper.step(t, *self.stage_inputs(step).values())
        self.end_requested = self.stepper.ended  # the run ends early: the clock makes the next tick final
        self.publish_outputs(step + 1, outputs, {})


def main() -> None:
    run_node(lambda a, s: AircraftNode(a.name, s), "skijump aircraft and gear node")


if __name__ == "__main__":
    main()
