"""Airwake node: the ``airwake`` stage of the step table, the wind at the aircraft's centre of mass
(``/airwake/wind``), steps 0..N-1, from the deck state and the aircraft state of the step. Thin
adapter over :class:`skijump.sim.steppers.AirwakeStepper`.
"""

from __future__ import annotations

from typing import Any

from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import run_node
from skijump.params import Config
from skijump.sim.steppers import AirwakeStepper


class AirwakeNode(LockstepNode):
    def __init__(self, name: str, scenario: Config) -> None:
        super().__init__(name, scenario)
        self.stepper = AirwakeStepper(scenario)
        self.use_stage("airwake")

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if final:
            return
        t = self.step_time(step)
        data = self.stage_inputs(step)
        self.publish_outputs(step, self.stepper.step(t, *data.values()), data)


def main() -> None:
    run_node(lambda a, s: AirwakeNode(a.name, s), "skijump airwake node")


if __name__ == "__main__":
    main()
