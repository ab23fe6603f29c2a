"""Carrier-motion node: the ``carrier`` stage of the step table (the deck state of every step,
t_0..t_N). Thin adapter over :class:`skijump.sim.steppers.CarrierStepper` (no inputs: the carrier's
motion is independent of the aircraft, as in the paper). Because nothing it computes depends on the
others, it works one step ahead: deck state 0 right after registering, deck state k+1 on tick k,
so the other nodes never wait for it (the data, and the bag, are the same as computing it on
tick k+1).
"""

from __future__ import annotations

from typing import Any

from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import CarrierStepper


class CarrierNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = CarrierStepper(scenario)
        self.use_stage("carrier")

    def on_registered(self) -> None:
        self._publish(0)

    def _publish(self, step: int) -> None:
        self.publish_outputs(step, self.stepper.step(self.step_time(step)), {})

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if not final:
            self._publish(step + 1)


def main() -> None:
    run_node(lambda a, s: CarrierNode(a.name, s), "skijump carrier-motion node")


if __name__ == "__main__":
    main()
