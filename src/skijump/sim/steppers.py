"""One stepper per subsystem: built from the scenario, own state, one macro step from explicit inputs
to explicit outputs (the records of ``skijump.models.states``).

Schedule per macro step k (t_k = k dt, dt = scenario ``sim.dt_s``), used by the in-process runner
and, with the same calls in the same order, by the distributed (ROS) nodes:

    carrier_k          = CarrierStepper.step(t_k)
    wind_k             = AirwakeStepper.step(t_k, aircraft_k, carrier_k)     (wind at the aircraft's c.m.)
    pilot_k            = PilotStepper.step(t_k, aircraft_k)
    command_k, lso_k   = LsoStepper.step(t_k, carrier_k, aircraft_k)
    aircraft_k+1, gear_k+1, events = AircraftStepper.step(t_k, dt, carrier_k, wind_k, pilot_k, command_k)

aircraft_0 is ``AircraftStepper.state`` after construction (the trimmed holdback). The aircraft
integrates t_k -> t_k+1 in fixed RK4 inner steps with the carrier extrapolated from carrier_k at
constant linear and angular acceleration, and the wind, pilot input and command held (see
``skijump.models.aircraft``). Each output depends only on the construction (scenario, seed) and the
sequence of inputs: no wall clock, no global random state.

The scenario is any object with attributes ``seed``, ``sim`` (``dt_s``, ``end_time_s``) and the
validated model sections ``carrier``, ``deck``, ``airwake``, ``aircraft``, ``pilot``, ``lso``
(e.g. ``skijump.sim.scenario.load_scenario`` or ``skijump.sim.runner.scenario_from_sections``).
"""

from __future__ import annotations

import math

import numpy as np

from skijump.errors import SkijumpError
from skijump.models.aircraft import Aircraft, TakeoffDynamics, gear_state
from skijump.models.airwake import Airwake
from skijump.models.carrier_motion import CarrierMotion
from skijump.models.deck import Deck
from skijump.models.frames import matrix_to_euler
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


def build_deck(scenario) -> Deck:
    return Deck.from_config(scenario.deck)


def build_carrier_motion(scenario) -> CarrierMotion:
    return CarrierMotion.from_config(scenario.carrier, int(scenario.seed), cm_height_wl=scenario.deck.cm_height_wl_m)


def build_airwake(scenario, deck: Deck, motion: CarrierMotion) -> Airwake:
    pitch = motion.pitch_amplitude_frequency()
    return Airwake.from_config(scenario.airwake, deck, scenario.carrier.speed_mps, int(scenario.seed), pitch)


class CarrierStepper:
    """Carrier motion: ``step(t) -> CarrierState`` (a pure function of t)."""

    def __init__(self, scenario) -> None:
        self.motion = build_carrier_motion(scenario)

    def step(self, t: float) -> CarrierState:
        return self.motion.state(t)


class AirwakeStepper:
    """Wind at the aircraft's c.m.: ``step(t, aircraft, carrier) -> WindSample``."""

    def __init__(self, scenario) -> None:
        deck = build_deck(scenario)
        self.airwake = build_airwake(scenario, deck, build_carrier_motion(scenario))

    def step(self, t: float, aircraft: AircraftState, carrier: CarrierState) -> WindSample:
        return self.airwake.wind(t, aircraft.position_I, carrier)


class PilotStepper:
    """Automatic pilot: ``step(t, aircraft) -> PilotInput``."""

    def __init__(self, scenario) -> None:
        self.pilot = Pilot.from_config(scenario.pilot)

    def step(self, t: float, aircraft: AircraftState) -> PilotInput:
        return self.pilot.step(t, aircraft)


class LsoStepper:
    """Launch decision: ``step(t, carrier, aircraft) -> (LaunchCommand, LsoStatus)``."""

    def __init__(self, scenario) -> None:
        self.lso = Lso.from_config(scenario.lso, build_deck(scenario), build_carrier_motion(scenario))

    def step(self, t: float, carrier: CarrierState, aircraft: AircraftState):
        return self.lso.step(t, carrier, aircraft)


class AircraftStepper:
    """Aircraft and gear: ``step(t, dt, carrier, wind, pilot, command) -> (AircraftState, GearState, events)``.

    Construction trims the holdback at the scenario's takeoff position for the carrier at t0 = 0 and
    the wind there (the airwake's wind is a pure function of time and place, so the trim evaluates it
    at the trimmed c.m. and trims again: two passes) at the pilot's throttle setting.
    """

    def __init__(self, scenario, t0: float = 0.0) -> None:
        self.deck = build_deck(scenario)
        motion = build_carrier_motion(scenario)
        airwake = build_airwake(scenario, self.deck, motion)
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
        self.ready_throttle = 0.99
        self.t = t0
        self._throttle = throttle
        out: dict = {}
        from skijump.models.aircraft import carrier_stages

        st = carrier_stages(c0, 0.0, 1)[0]
        d_s, d_a = self.model.surfaces(stick, 0.0)
        self.model.rhs(self.sim.y, st, tuple(float(v) for v in wind), (throttle, d_s, d_a, True, *anchors), out)
        out["stage"] = st
        self.state, self.gear = self._records(t0, out)

    def step(self, t: float, dt: float, carrier: CarrierState, wind: WindSample, pilot: PilotInput,
             command: LaunchCommand) -> tuple[AircraftState, GearState, list[Event]]:
        if abs(t - self.t) > 1e-9:
            raise SkijumpError(f"aircraft stepper is at t = {self.t:.6f} s, asked to step from {t:.6f} s")
        self._throttle = pilot.throttle
        launch = command.action == "launch"
        out, raw = self.sim.advance(dt, carrier, wind.total_I, pilot.throttle, pilot.stick_pitch,
                                    pilot.stick_roll, launch)
        self.t = t + dt
        self.state, self.gear = self._records(self.t, out)
        events = [Event(t=float(et), kind=k, value=float(v), detail=d) for et, k, v, d in raw]
        return self.state, self.gear, events

    def finish(self) -> list[Event]:
        """Extremes still open at the end of the run (lowest point, maximum AoA)."""
        return [Event(t=float(et), kind=k, value=float(v), detail=d) for et, k, v, d in self.sim.pending_extremes()]

    def end_events(self, t_end: float) -> list[Event]:
        """The events that close a run ending at ``t_end``: open extremes, then ``end``."""
        return [*self.finish(), Event(t=t_end, kind="end", detail="sea" if self.ended else "end time")]

    @property
    def ended(self) -> bool:
        return self.sim.ended

    def _records(self, t: float, out: dict) -> tuple[AircraftState, GearState]:
        y = self.sim.y
        R, w, _, _, vI, pI = out["stage"]
        R_SI = np.array(R)
        R_IS = R_SI.T
        r = np.array(y[0:3])
        v = np.array(y[3:6])
        wS = np.array(w)
        pos_I = np.array(pI) + R_IS @ r
        vel_I = np.array(vI) + R_IS @ (v + np.cross(wS, r))
        R_SB = np.array(out["R_SB"])
        R_IB = np.array(out["R_IB"])
        legs = out["legs"]
        gaps = [-L[7].penetration for L in legs if L[7].on_deck]  # lowest wheel: largest penetration
        h_deck = float(min(gaps)) if gaps else math.nan
        h_sea = float(-pos_I[2])
        g = self.model.g
        FB = out["F_B"]
        speed = float(np.linalg.norm(vel_I))
        gamma = math.atan2(-vel_I[2], math.hypot(vel_I[0], vel_I[1])) if speed > 1e-9 else 0.0
        state = AircraftState(
            t=t, phase=self.sim.phase, position_S=r, velocity_S=v, euler_S=matrix_to_euler(R_SB),
            position_I=pos_I, velocity_I=vel_I, euler_I=matrix_to_euler(R_IB), omega_B=np.array(y[10:13]),
            airspeed=float(out["V"]), alpha=float(out["alpha"]), beta=float(out["beta"]), flight_path=gamma,
            load_factor=float(-FB[2] / (self.model.M * g)), height_above_deck=h_deck, height_above_sea=h_sea,
            ready=self.sim.phase == "holdback" and self._throttle >= self.ready_throttle,
        )
        return state, gear_state(t, legs)
