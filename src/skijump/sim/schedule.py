"""The macro-step schedule: who computes what from which step's data (the coupling).

For each macro step k, t_k = k * dt (see also ``docs/coupling.md``):

    carrier_k                   = carrier.step(t_k)
    wind_k                      = airwake.step(t_k, aircraft_k, carrier_k)
    pilot_k                     = pilot.step(t_k, aircraft_k)
    command_k, lso_k            = lso.step(t_k, carrier_k, aircraft_k)
    aircraft_k+1, gear_k+1, ev  = aircraft.step(t_k, dt, carrier_k, wind_k, pilot_k, command_k)

The final step N (t_N = the end time, or one step after a wheel reaches the sea) only evaluates
the carrier; the aircraft's end-of-run events (open extremes, ``end``) belong to it.

The in-process runner calls :func:`schedule`; the distributed run executes the same calls in the
nodes, each step once every input of that step has arrived, so both produce the same data.
:class:`StepOutputs` is exactly what the nodes publish for step k (one message per field).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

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


class StepOutputs(NamedTuple):
    """The data of step k; the last five are None at the final step."""

    step: int
    t: float
    carrier: CarrierState
    aircraft: AircraftState  # state at t_k (reached by step k-1's integration)
    gear: GearState
    events: list[Event]  # found integrating into t_k (and, at the final step, the end-of-run events)
    wind: WindSample | None
    pilot: PilotInput | None
    command: LaunchCommand | None
    lso_status: LsoStatus | None


def schedule(dt: float, n_steps: int, observe: Callable[[int, StepOutputs], None], steppers: tuple) -> int:
    """Run steps 0..N in order, calling ``observe`` with each step's data; returns N.

    ``steppers`` = (carrier, airwake, pilot, lso, aircraft), as in :mod:`skijump.sim.steppers`.
    """
    carrier_s, airwake_s, pilot_s, lso_s, aircraft_s = steppers
    ac, gear = aircraft_s.state, aircraft_s.gear
    pending: list[Event] = []
    k = 0
    while True:
        t = k * dt
        carrier = carrier_s.step(t)
        if k == n_steps:
            observe(k, StepOutputs(k, t, carrier, ac, gear, pending + aircraft_s.end_events(t), None, None, None, None))
            return k
        wind = airwake_s.step(t, ac, carrier)
        pil = pilot_s.step(t, ac)
        command, status = lso_s.step(t, carrier, ac)
        observe(k, StepOutputs(k, t, carrier, ac, gear, pending, wind, pil, command, status))
        ac, gear, pending = aircraft_s.step(t, dt, carrier, wind, pil, command)
        if aircraft_s.ended:
            n_steps = k + 1  # a wheel reached the sea: the next step is the last
        k += 1
