"""The macro-step schedule: the step table (:mod:`skijump.record.steptable`) run in one process.

For each step k the stages run in table order, each stepper called as ``step(t_k, *inputs)`` with
its inputs of step k, returning its outputs (one value, or a tuple when a stage has several); a
lead stage's outputs are step k+1's. The lead stage decides the end: when the step it reached is
the last (``final``: the scenario's end time, or the end it asked for), it has added the end-of-run
events to that step's outputs, and at that final step N only the ``on_final`` stages run. The in-process runner
calls :func:`schedule`; the distributed nodes execute the same calls, each step once every input
of that step has arrived, so both produce the same data. :class:`StepOutputs` is exactly what the
nodes publish for step k (one message per stream).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, NamedTuple

from skijump.models.states import (
    AircraftState,
    CarrierState,
    Event,
    GearState,
    LaunchCommand,
    LsoStatus,
    PilotInput,
    WindSample,
)
from skijump.record.steptable import STAGES, STREAM_NAMES, Stage


class StepOutputs(NamedTuple):
    """The data of step k, one field per stream of the step table (in its order); a stream its
    stage does not produce at the final step is None there."""

    step: int
    t: float
    carrier: CarrierState
    wind: WindSample | None
    pilot: PilotInput | None
    command: LaunchCommand | None
    lso_status: LsoStatus | None
    aircraft: AircraftState  # state at t_k (reached by step k-1's integration)
    gear: GearState
    events: list[Event]  # found integrating into t_k (and, at the final step, the end-of-run events)



def schedule(dt: float, observe: Callable[[int, StepOutputs], None], steppers: Mapping[str, Any]) -> int:
    """Run steps 0..N in order, calling ``observe`` with each step's data; returns N.

    ``steppers`` maps each stage's node kind to its stepper (:mod:`skijump.sim.steppers`):
    ``step(t, *inputs)`` returns the stage's outputs (one value, or a tuple); a lead stage's
    stepper also gives its step-0 outputs (``initial()``) and whether the step it reached is the
    last (``final``).
    """
    lead = steppers[next(st.node for st in STAGES if st.lead)]
    plans = [_Plan(st, steppers[st.node]) for st in STAGES]
    stages, leads = [p for p in plans if not p.lead], [p for p in plans if p.lead]
    nxt: list[Any] = [None] * len(STREAM_NAMES)
    for st, p in zip(STAGES, plans, strict=True):
        if st.lead:
            p.put(nxt, steppers[st.node].initial())
    k = 0
    while True:
        t = k * dt
        final = lead.final
        data = nxt  # the lead stages' outputs of step k, the other streams None until computed
        for p in stages:
            if final and not p.on_final:
                continue
            p.put(data, p.step(t, *[data[i] for i in p.inputs]))
        observe(k, StepOutputs(k, t, *data))
        if final:
            return k
        nxt = [None] * len(STREAM_NAMES)
        for p in leads:
            p.put(nxt, p.step(t, *[data[i] for i in p.inputs]))
        k += 1


class _Plan:
    """One stage of the table bound to its stepper: its inputs and outputs as indices into a
    step's data (a list in STREAM_NAMES order)."""

    def __init__(self, st: Stage, stepper: Any) -> None:
        self.step = stepper.step
        self.lead, self.on_final = st.lead, st.on_final
        self.inputs = tuple(STREAM_NAMES.index(i) for i in st.inputs)
        self.outputs = tuple(STREAM_NAMES.index(s.name) for s in st.outputs)

    def put(self, data: list[Any], out: Any) -> None:
        """Store a stepper's result under its stage's outputs."""
        if len(self.outputs) == 1:
            data[self.outputs[0]] = out
            return
        for i, v in zip(self.outputs, out, strict=True):
            data[i] = v
