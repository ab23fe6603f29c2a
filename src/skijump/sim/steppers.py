"""One stepper per subsystem: built from the scenario, own state, one macro step from explicit inputs
to explicit outputs (the records of ``skijump.models.states``).

Each stepper is one stage of the step table (:mod:`skijump.record.steptable`), called as
``step(t_k, *inputs)`` with the stage's inputs of step k, in the table's order, by the in-process
schedule (:mod:`skijump.sim.schedule`) and, with the same calls, by the distributed (ROS) nodes.

aircraft_0 is ``AircraftStepper.state`` after construction (the trimmed holdback). The aircraft
integrates t_k -> t_k+1 in fixed RK4 inner steps with the carrier extrapolated from carrier_k at
constant linear and angular acceleration, and the wind, pilot input and command held (see
``skijump.models.aircraft``, compiled with :mod:`skijump.compiled`). Each output depends only on the construction (scenario, seed) and the
sequence of inputs: no wall clock, no global random state.

The scenario is any object with attributes ``seed``, ``sim`` (``dt_s``, ``end_time_s``) and the
validated model sections ``carrier``, ``deck``, ``airwake``, ``aircraft``, ``pilot``, ``lso``
(e.g. ``skijump.sim.scenario.load_scenario`` or ``skijump.sim.runner.scenario_from_sections``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cached_property
from typing import Any

import numpy as np

from skijump.errors import SkijumpError
from skijump.models.aircraft import Aircraft, TakeoffDynamics
from skijump.models.airwake import AIRWAKE_MODELS, Airwake
from skijump.models.carrier_motion import CarrierMotion
from skijump.models.deck import Deck
from skijump.models.lso import Lso
from skijump.models.pilot import Pilot
from skijump.models.states import (
    AircraftState,
    CarrierState,
    Event,
    GearState,
    LaunchCommand,
    PilotInput,
    WindSample,
)
from skijump.models.trim import trim_holdback
from skijump.sim.lockstep import dt_to_ns, step_count


class World:
    """The scenario's shared models, each built once on first use: the deck, the carrier's motion
    and the airwake (the in-process runner hands one World to every stepper; a node builds its own)."""

    def __init__(self, scenario) -> None:
        self.scenario = scenario

    @cached_property
    def deck(self) -> Deck:
        return Deck.from_config(self.scenario.deck)

    @cached_property
    def motion(self) -> CarrierMotion:
        sc = self.scenario
        return CarrierMotion.from_config(sc.carrier, int(sc.seed), cm_height_wl=sc.deck.cm_height_wl_m)

    @cached_property
    def airwake(self) -> Airwake:
        sc = self.scenario
        pitch = self.motion.pitch_amplitude_frequency()
        model = AIRWAKE_MODELS[sc.airwake.model]
        return model.from_config(sc.airwake, self.deck, sc.carrier.speed_mps, int(sc.seed), pitch)


def build_deck(scenario) -> Deck:
    return World(scenario).deck


def build_carrier_motion(scenario) -> CarrierMotion:
    return World(scenario).motion


class CarrierStepper:
    """Carrier motion: ``step(t) -> CarrierState`` (a pure function of t).

    Construction evaluates the motion at t = 0 once, which loads its compiled code (0.17 s), so
    that a node's first step after registering does not wait for it."""

    def __init__(self, scenario, world: World | None = None) -> None:
        self.motion = (world or World(scenario)).motion
        self.motion.state(0.0)

    def step(self, t: float) -> CarrierState:
        return self.motion.state(t)

    def rows(self, times: np.ndarray) -> np.ndarray:
        """What :meth:`step` gives at each of ``times``, as rows of floats in one call
        (:meth:`~skijump.models.carrier_motion.CarrierMotion.kinematics`)."""
        return self.motion.kinematics(times)


class AirwakeStepper:
    """Wind at the aircraft's c.m.: ``step(t, aircraft, carrier) -> WindSample`` with its row (the
    Wind message's numbers: :meth:`~skijump.models.airwake.Airwake.sample`)."""

    def __init__(self, scenario, world: World | None = None) -> None:
        self.airwake = (world or World(scenario)).airwake

    def step(self, t: float, aircraft: AircraftState, carrier: CarrierState) -> WindSample:
        return self.airwake.sample(t, aircraft.position_I, carrier)


class PilotStepper:
    """Automatic pilot: ``step(t, aircraft) -> PilotInput``."""

    def __init__(self, scenario, world: World | None = None) -> None:
        self.pilot = Pilot.from_config(scenario.pilot)

    def step(self, t: float, aircraft: AircraftState) -> PilotInput:
        return self.pilot.step(t, aircraft)


class LsoStepper:
    """Launch decision: ``step(t, carrier, aircraft) -> (LaunchCommand, LsoStatus)``."""

    def __init__(self, scenario, world: World | None = None) -> None:
        w = world or World(scenario)
        self.lso = Lso.from_config(scenario.lso, w.deck, w.motion)

    def step(self, t: float, carrier: CarrierState, aircraft: AircraftState):
        return self.lso.step(t, carrier, aircraft)


class AircraftStepper:
    """Aircraft and gear: ``step(t, carrier, wind, pilot, command) -> (AircraftState, GearState, events)``
    of step k+1 (the integration t -> t + dt, dt = the scenario's ``sim.dt_s``); :meth:`initial` is step 0's.
    The carrier state may come as its vectors in one array (a node's view of the DeckState:
    :func:`skijump.nodes.convert.deck_motion`).

    It decides the end of the run: the step it reaches is the last (:attr:`final`) at the scenario's
    end time, or when it ends the run early (:attr:`ended`: a wheel reached the sea, or the first
    step ``sim.after_exit_s`` or more after the ramp exit); the outputs of that step carry the
    end-of-run events (open extremes, then ``end`` saying why: :data:`skijump.models.states.END_REASONS`).

    Construction trims the holdback at the scenario's takeoff position for the carrier at t0 = 0 and
    the wind there (the airwake's wind is a pure function of time and place, so the trim evaluates it
    at the trimmed c.m. and trims again: two passes) at the pilot's throttle setting.
    """

    def __init__(self, scenario, world: World | None = None, t0: float = 0.0) -> None:
        w = world or World(scenario)
        self.deck, motion, airwake = w.deck, w.motion, w.airwake
        self.model = Aircraft(scenario.aircraft, self.deck)
        c0 = motion.state(t0)
        x0 = self.deck.start_x(scenario.aircraft.position)
        throttle = scenario.pilot.throttle
        stick = scenario.pilot.pre_pull_stick
        wind = airwake.natural_I
        for _ in range(2):
            y0, anchors = trim_holdback(self.model, x0, c0, wind, throttle, stick)
            pos_I = c0.position_I + c0.R_IS @ np.asarray(y0[0:3])
            wind = airwake.wind(t0, pos_I, c0).total_I
        self.sim = TakeoffDynamics(self.model, y0, anchors, t0)
        self.dt = float(scenario.sim.dt_s)
        self.last_step = step_count(scenario.sim.end_time_s, dt_to_ns(self.dt))
        self.k = 0  # the step whose outputs the stepper holds
        self.after_exit = float(scenario.sim.after_exit_s)
        self.t_exit = math.nan
        self.t = t0
        self.state, self.gear = self.sim.evaluate(c0, wind, self.model.controls(throttle, stick, 0.0, True))

    def initial(self) -> tuple[AircraftState, GearState, list[Event]]:
        """The outputs of step 0: the trimmed holdback, no events."""
        return self.state, self.gear, []

    def step(self, t: float, carrier: CarrierState | np.ndarray, wind: WindSample, pilot: PilotInput,
             command: LaunchCommand) -> tuple[AircraftState, GearState, list[Event]]:
        if abs(t - self.t) > 1e-9:
            raise SkijumpError(f"aircraft stepper is at t = {self.t:.6f} s, asked to step from {t:.6f} s")
        launch = command.action == "launch"
        dt = self.dt
        self.state, self.gear, events = self.sim.advance(dt, carrier, wind.total_I, pilot.throttle, pilot.stick_pitch,
                                                         pilot.stick_roll, launch)
        self.t = t + dt
        self.k += 1
        if events:
            self.t_exit = next((e.t for e in events if e.kind == "ramp_exit"), self.t_exit)
        if self.final:  # the run ends at this step: close it
            *extremes, end = self.sim.end_events(self.t)
            events = [*events, *extremes, end._replace(detail=self.end_reason())]
        return self.state, self.gear, events

    def end_reason(self) -> str:
        """Why the run ends now (one of END_REASONS)."""
        if self.sim.ended:
            return "sea"
        if self.state.phase == "holdback":
            return "no launch"
        if self.state.phase != "airborne":
            return "no takeoff"
        return "after exit" if self._after_exit_reached() else "end time"

    def _after_exit_reached(self) -> bool:
        return self.t >= self.t_exit + self.after_exit - 1e-9  # NaN (no exit yet): False

    @property
    def ended(self) -> bool:
        """Whether the run ends early, at the step reached (a wheel in the sea, or after the exit)."""
        return self.sim.ended or self._after_exit_reached()

    @property
    def final(self) -> bool:
        """Whether the step reached is the run's last."""
        return self.ended or self.k >= self.last_step


# the stepper of each stage of the step table (skijump.record.steptable), by node kind
STEPPERS: dict[str, Callable[..., Any]] = {
    "carrier": CarrierStepper, "airwake": AirwakeStepper, "pilot": PilotStepper, "lso": LsoStepper,
    "aircraft": AircraftStepper,
}
