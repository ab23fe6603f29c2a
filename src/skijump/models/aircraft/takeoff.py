"""The takeoff: phases, events and the state records, one macro step at a time.

Phases (``states.PHASES``): holdback -> deck_run (release, on the LSO's launch command) -> ramp
(the main axles past the ramp entry) -> airborne (the main axles past the lip: deck exit). Entry and
exit are timed on the same point, the main axles (the gear that carries ~90 % of the weight), so
that the paper's 1.5 s between ramp entry (6.7 s) and deck exit (8.2 s) is the main gear's run over
the 55 m ramp.

Events (``states.Event``): release, ramp_entry, ramp_exit (crossing times interpolated within the
inner step, value: speed relative to the deck, m/s), lowest_point (first minimum of the c.m. height
above the sea after the exit, m), max_aoa (first maximum of the angle of attack after the exit,
rad), touchdown (a wheel reaches the mean sea surface), end (the run's last step). Extremes close
with a hysteresis (1 deg of AoA, 0.1 m of height); those still open at the end of the run are given
by :meth:`TakeoffDynamics.end_events`.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel, specialization
from skijump.models.aircraft import dynamics as dyn
from skijump.models.aircraft import integration as integ
from skijump.models.aircraft.dynamics import U_DA, U_DS, U_HOLDBACK, U_THROTTLE
from skijump.models.aircraft.model import Aircraft, Controls, stage_at
from skijump.models.aircraft.records import V_WIDTH, aircraft_state, gear_state, values
from skijump.models.carrier_extrapolation import MOTION_WIDTH, STAGE_WIDTH, carrier_row, motion_row
from skijump.models.states import PHASES, AircraftState, CarrierState, Event, GearState

READY_THROTTLE = 0.99  # throttle at or above which the aircraft on the holdback reports ready (full AB)


@kernel
def macro_step(K, y, t, dt, n, carrier, wind_x, wind_y, wind_z, throttle, stick_pitch, stick_roll, holdback, travel,
               wind, u, anchors, phase, diag, crossings, stage, weight, out):
    """One macro step t -> t + dt in n RK4 steps (:func:`~.integration.advance`) from the carrier's
    input row (or its vectors, ``MOTION_WIDTH`` floats: the row then made by
    :func:`~skijump.models.carrier_extrapolation.motion_row`), the wind in I (m/s), the normalized
    controls (stick through the ``travel``: :func:`~.dynamics.control_surfaces`) and the holdback
    engaged or not, then the record's numbers at t + dt into ``out`` (:func:`~.records.values`). ``wind`` and ``u`` are the held inputs'
    arrays (written here). Returns (new phase code, lowest wheel above the sea at t + dt)."""
    wind[0], wind[1], wind[2] = wind_x, wind_y, wind_z
    u[U_THROTTLE] = throttle
    u[U_DS], u[U_DA] = dyn.control_surfaces(travel, stick_pitch, stick_roll)
    u[U_HOLDBACK] = 1.0 if holdback else 0.0
    row = motion_row(carrier) if carrier.shape[0] == MOTION_WIDTH else carrier
    phase, low = integ.advance(K, y, t, dt, n, row, wind, u, anchors, phase, diag, crossings, stage)
    values(y, stage, diag, K.legs.shape[0], weight, out)
    return phase, low


class TakeoffDynamics:
    """Time stepping of :class:`Aircraft` from an initial state ``y0`` (normally the trimmed
    holdback, :func:`skijump.models.trim.trim_holdback`) with holdback ``anchors`` (x_S per leg)."""

    def __init__(self, model: Aircraft, y0, anchors, t0: float = 0.0,
                 aoa_hysteresis: float = math.radians(1.0), height_hysteresis: float = 0.1) -> None:
        self.model = model
        self.y = np.array(y0, dtype=float)
        self.t = float(t0)
        self.anchors = np.array(anchors, dtype=float)
        self.phase_code = integ.HOLDBACK
        self.ended = False
        self.aoa_hyst = aoa_hysteresis
        self.h_hyst = height_hysteresis
        self.diag = np.empty(dyn.diagnostics_size(model.n_legs))
        self._crossings = np.empty((2, 2))
        self._stage = np.empty(STAGE_WIDTH)
        self._u = np.empty(dyn.U_WIDTH)
        self._wind = np.empty(3)
        self._out = np.empty(V_WIDTH)
        self._inner, self._inner_airborne = model.cfg.inner_step_s, model.cfg.inner_step_airborne_s
        self._weight = model.M * model.g
        # the macro step's compiled code for these arrays (no type resolution at every step)
        self._step = specialization(macro_step, model.kernel, self.y, self.t, 0.01, 1, np.empty(STAGE_WIDTH), 0.0, 0.0,
                                    0.0, 1.0, 0.0, 0.0, True, model.travel, self._wind, self._u, self.anchors,
                                    self.phase_code, self.diag, self._crossings, self._stage, self._weight, self._out)
        self._throttle = 1.0
        self._h_max = -math.inf
        self._h_min = (math.inf, math.nan)
        self._a_max = (-math.inf, math.nan)
        self._sinking = False
        self._low_done = False
        self._aoa_done = False

    @property
    def phase(self) -> str:
        return PHASES[self.phase_code]

    @phase.setter
    def phase(self, name: str) -> None:
        self.phase_code = PHASES.index(name)

    def records(self) -> tuple[AircraftState, GearState]:
        """The state records at the current time from the record's numbers and the diagnostics."""
        ready = self.phase_code == integ.HOLDBACK and self._throttle >= READY_THROTTLE
        return (aircraft_state(self.t, PHASES[self.phase_code], self._out.tolist(), ready),
                gear_state(self.t, self.diag, self.model.gear.names))

    def evaluate(self, carrier: CarrierState, wind_I, controls: Controls) -> tuple[AircraftState, GearState]:
        """Records at the current state without stepping (the initial step)."""
        stage = stage_at(carrier)
        self._throttle = controls.throttle
        self.model.rhs_into(self.y, stage, wind_I, controls, self.anchors, self.diag)
        values(self.y, stage, self.diag, self.model.n_legs, self._weight, self._out)
        return self.records()

    def advance(self, dt: float, carrier: CarrierState | np.ndarray, wind_I, throttle: float, stick_pitch: float,
                stick_roll: float, launch: bool) -> tuple[AircraftState, GearState, list[Event]]:
        """Integrate t -> t + dt from the carrier state at t (or its input row:
        :func:`~skijump.models.carrier_extrapolation.carrier_row`); returns the records at t + dt
        and the events found."""
        model = self.model
        step = self._inner_airborne if self.phase_code == integ.AIRBORNE else self._inner
        n = max(1, math.ceil(dt / step - 1e-9))
        events: list[Event] = []
        if launch and self.phase_code == integ.HOLDBACK:
            self.phase_code = integ.DECK_RUN
            events.append(Event(self.t, "release"))
        self._throttle = throttle
        wx, wy, wz = wind_I
        phase = self.phase_code
        self.phase_code, low = self._step(model.kernel, self.y, self.t, float(dt), n, carrier_row(carrier), float(wx),
                                          float(wy), float(wz), float(throttle), float(stick_pitch), float(stick_roll),
                                          phase == integ.HOLDBACK, model.travel, self._wind, self._u, self.anchors,
                                          phase, self.diag, self._crossings, self._stage, self._weight, self._out)
        if self.phase_code != phase:
            for k, kind, detail in ((integ.CROSS_ENTRY, "ramp_entry", "main axles at the ramp entry"),
                                    (integ.CROSS_EXIT, "ramp_exit", "main axles past the lip (deck exit)")):
                te, speed = self._crossings[k]
                if math.isfinite(te):
                    events.append(Event(float(te), kind, float(speed), detail))
        self.t += dt
        state, gear = self.records()
        self._track(state, events)
        if low <= 0.0 and not self.ended:
            self.ended = True
            events.append(Event(self.t, "touchdown", float(low), "a wheel reached the mean sea surface"))
        return state, gear, events

    def _track(self, state: AircraftState, events: list[Event]) -> None:
        """Lowest point and maximum angle of attack after the deck exit (first extremum, hysteresis)."""
        if self.phase_code != integ.AIRBORNE:
            return
        h, a = state.height_above_sea, state.alpha
        if not self._aoa_done:
            if a > self._a_max[0]:
                self._a_max = (a, self.t)
            elif a < self._a_max[0] - self.aoa_hyst:
                self._aoa_done = True
                events.append(Event(self._a_max[1], "max_aoa", self._a_max[0], "first maximum after exit"))
        if not self._low_done:
            if not self._sinking:
                self._h_max = max(self._h_max, h)
                if h < self._h_max - self.h_hyst:
                    self._sinking = True
            if self._sinking:
                if h < self._h_min[0]:
                    self._h_min = (h, self.t)
                elif h > self._h_min[0] + self.h_hyst:
                    self._low_done = True
                    events.append(Event(self._h_min[1], "lowest_point", self._h_min[0], "first minimum after exit"))

    def end_events(self, t_end: float) -> list[Event]:
        """The events that close a run ending at ``t_end``: extremes still open, then ``end``."""
        ev = []
        if self.phase_code == integ.AIRBORNE:
            if not self._aoa_done and math.isfinite(self._a_max[0]):
                ev.append(Event(self._a_max[1], "max_aoa", self._a_max[0], "maximum after exit (run ended)"))
            if not self._low_done and self._sinking:
                ev.append(Event(self._h_min[1], "lowest_point", self._h_min[0], "minimum after exit (run ended)"))
        ev.append(Event(t_end, "end", detail="sea" if self.ended else "end time"))
        return ev
