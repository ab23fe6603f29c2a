"""Carrier-motion node: the ``carrier`` stage of the step table (the deck state of every step,
t_0..t_N). Thin adapter over :class:`skijump.sim.steppers.CarrierStepper` (no inputs: the carrier's
motion is independent of the aircraft, as in the paper). Because nothing it computes depends on the
others, it works one step ahead: deck state 0 right after registering, deck state k+1 on tick k,
so the other nodes never wait for it (the data, and the bag, are the same as computing it on
tick k+1). It computes the motion :data:`BLOCK_STEPS` steps at a time, in one compiled call
(:meth:`~skijump.sim.steppers.CarrierStepper.rows`: the same values as step by step), and builds
each step's message from its row.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from skijump.nodes.convert import kinematics_to_msg
from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import CarrierStepper

# steps whose motion is computed in one call: 0.64 s of sim time at 10 ms, ~0.5 ms of compute
# (a step's alone cost ~60 us in a run, most of it the Python around the compiled call)
BLOCK_STEPS = 64


class CarrierNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = CarrierStepper(scenario)
        self.use_stage("carrier")
        self._deck = self.publisher("carrier")
        self._first = 0  # the step of the first of the rows held
        self._rows: list[list[float]] = []

    def on_registered(self) -> None:
        self._publish(0)

    def _publish(self, step: int) -> None:
        i = step - self._first
        if not 0 <= i < len(self._rows):  # the next block: from this step, up to the final one
            steps = np.arange(step, min(step + BLOCK_STEPS, self._final_step + 1))
            self._first, self._rows, i = step, self.stepper.rows(steps * self.dt_s).tolist(), 0
        self._deck.publish(kinematics_to_msg(self.step_time(step), self._rows[i], step))

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if not final:
            self._publish(step + 1)


def main() -> None:
    run_node(lambda a, s: CarrierNode(a.name, s), "skijump carrier-motion node")


if __name__ == "__main__":
    main()
