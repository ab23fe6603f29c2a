"""In-process runner: the whole scenario in one process, no ROS, with the steppers' schedule.

``run(scenario)`` builds the five steppers (``skijump.sim.steppers``), loops the macro-step schedule
from t = 0 to ``sim.end_time_s`` (or ``sim.after_exit_s`` after the ramp exit, or until a wheel
reaches the sea), and returns a :class:`RunResult`
with the time histories the paper plots (its Figs. 5-13; Figs. 14-18 compare several runs) and the
events. ``scenario_from_sections`` builds a scenario object from plain dicts of the model sections
(validated with each module's SPEC) for tests and batch runs; the scenario loader (skijump.sim.scenario) gives the
same attributes.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from skijump.models.gear import leg_names
from skijump.models.states import Event, LsoStatus
from skijump.sim.histories import Histories
from skijump.sim.lockstep import dt_to_ns, step_count
from skijump.sim.scenario import SIM, model_spec
from skijump.sim.schedule import StepOutputs, schedule
from skijump.sim.steppers import STEPPERS, World

HISTORY_DOC = {
    "t": "sim time, s",
    "phase": "phase index into states.PHASES",
    "carrier_pitch": "deck pitch, rad (bow up +) [Fig. 5]",
    "carrier_roll": "deck roll, rad [Fig. 6]",
    "carrier_heave": "heave of S, m (up +)",
    "x_S": "c.m. x relative to the carrier's centre S, m",
    "x_I": "c.m. x in I, m [Fig. 7 abscissa]",
    "height": "c.m. height above the mean sea surface, m [Fig. 7]",
    "height_above_deck": "lowest wheel above the deck, m (nan past the bow)",
    "speed_deck": "speed relative to the deck |ds_BS/dt|, m/s [Fig. 8]",
    "speed_I": "inertial speed, m/s [Fig. 8]",
    "airspeed": "airspeed, m/s [Fig. 8, 15]",
    "alpha": "angle of attack, rad [Fig. 9, 16]",
    "pitch": "pitch attitude relative to I, rad [Fig. 10, 17]",
    "pitch_deck": "pitch relative to the deck (S), rad",
    "flight_path": "inertial flight-path angle, rad [Fig. 11, 18]",
    "load_factor": "normal load factor n_z, -",
    "stroke_*": "strut strokes, one column per leg by name (Su-33: nose, right_main, left_main), m [Fig. 12]",
    "tyre_*": "tyre deflections, m [Fig. 13]",
    "normal_*": "tyre normal forces, N",
    "strut_*": "strut forces, N",
    "stick_pitch": "pilot stick (+ aft), -",
    "throttle": "throttle, -",
    "wind_u_I": "wind x_I, m/s",
    "wind_w_I": "wind z_I (down +), m/s",
}


def scenario_from_sections(sections: dict | None = None, seed: int = 1, dt: float = 0.01,
                           end_time: float = 15.0):
    """A scenario object (attributes seed, sim, carrier, deck, airwake, aircraft, pilot, lso) from
    plain dicts of the model sections, validated as a scenario file's (missing: defaults)."""
    vals = model_spec().validate(sections or {}, "")
    return SimpleNamespace(seed=int(seed), sim=SIM.validate({"dt_s": float(dt), "end_time_s": float(end_time)}, "sim"), **vals)


@dataclass
class RunResult:
    """Time histories (numpy arrays, one sample per macro step, t_0 .. t_N) and events of one run."""

    histories: dict[str, np.ndarray]
    events: list[Event]
    lso_final: LsoStatus | None
    wall_time_s: float
    dt: float
    notes: dict = field(default_factory=dict)

    @property
    def t(self) -> np.ndarray:
        return self.histories["t"]

    def event(self, kind: str) -> Event | None:
        """The first event of ``kind`` (or None)."""
        return next((e for e in self.events if e.kind == kind), None)

    def since_release(self, kind: str) -> float:
        """Time of the first ``kind`` event after the release, s (nan if either is missing)."""
        r, e = self.event("release"), self.event(kind)
        return e.t - r.t if (r and e) else math.nan


def run(scenario, observer: Callable[[int, StepOutputs], None] | None = None) -> RunResult:
    """Run ``scenario`` in-process (see module docstring); its ``sim.dt_s`` is the macro step."""
    dt = float(scenario.sim.dt_s)
    wall0 = time.perf_counter()
    world = World(scenario)
    steppers = {kind: make(scenario, world) for kind, make in STEPPERS.items()}
    hist = Histories(step_count(scenario.sim.end_time_s, dt_to_ns(dt)) + 1, leg_names(scenario.aircraft.gear))
    events: list[Event] = []
    last_inputs: list = [None, None]  # pilot input and wind last used (recorded at the final step)

    status: list = [None]

    def observe(k: int, out: StepOutputs) -> None:
        if out.wind is not None:  # a computing step (the final one has no inputs: keep the last)
            last_inputs[:] = [out.pilot, out.wind]
            status[0] = out.lso_status
        hist.record(k, out.aircraft.t, out.aircraft, out.gear, out.carrier, *last_inputs)
        events.extend(out.events)
        if observer is not None:
            observer(k, out)

    last = schedule(dt, observe, steppers)
    events.sort(key=lambda e: e.t)
    return RunResult(hist.first(last + 1), events, status[0], time.perf_counter() - wall0, dt)


def warm_up() -> None:
    """Compile (or load from the cache) every kernel a run uses: a few steps of the default models."""
    run(scenario_from_sections(end_time=0.05))
