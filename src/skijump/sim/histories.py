"""Time histories of a run (one sample per macro step), the arrays the paper's figures plot.

One recorder of samples from the model records (``skijump.models.states``), used by the in-process
runner and, through the message conversions, by the bag analysis, so both give the same arrays.
Units: s, m, m/s, rad, N; frames as in the record fields.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.models.states import GEAR_NAMES, PHASES, AircraftState, CarrierState, GearState, PilotInput, WindSample

NAMES = (
    "t", "phase", "carrier_pitch", "carrier_roll", "carrier_heave", "carrier_pitch_rate", "x_S", "x_I", "height",
    "height_above_deck", "speed_deck", "speed_I", "airspeed", "alpha", "pitch", "pitch_deck", "flight_path",
    "load_factor", "stick_pitch", "throttle", "wind_u_I", "wind_w_I",
    *(f"{q}_{g}" for g in GEAR_NAMES for q in ("stroke", "tyre", "normal", "strut")),
)
# the unit of each history ("-": dimensionless; phase: index into skijump.models.states.PHASES; load
# factor n_z, 1 in level flight; stick in [-1, 1], aft +; throttle in [0, 1]; wind_w_I down +, frame I)
UNITS = {
    "t": "s", "phase": "-", "carrier_pitch": "rad", "carrier_roll": "rad", "carrier_heave": "m",
    "carrier_pitch_rate": "rad/s", "x_S": "m", "x_I": "m", "height": "m", "height_above_deck": "m",
    "speed_deck": "m/s", "speed_I": "m/s", "airspeed": "m/s", "alpha": "rad", "pitch": "rad", "pitch_deck": "rad",
    "flight_path": "rad", "load_factor": "-", "stick_pitch": "-", "throttle": "-", "wind_u_I": "m/s",
    "wind_w_I": "m/s",
    **{f"{q}_{g}": u for g in GEAR_NAMES for q, u in (("stroke", "m"), ("tyre", "m"), ("normal", "N"), ("strut", "N"))},
}


def _norm(v: np.ndarray) -> float:
    """|v| of a float vector, as ``numpy.linalg.norm`` computes it (sqrt of v.v: the same bits)."""
    return math.sqrt(v.dot(v))


class Histories:
    """Arrays of ``n`` samples, NaN until recorded."""

    def __init__(self, n: int) -> None:
        self.H = {k: np.full(n, np.nan) for k in NAMES}

    def record(self, k: int, t: float, ac: AircraftState, gear: GearState, carrier: CarrierState,
               pilot: PilotInput | None, wind: WindSample | None) -> None:
        """Sample k at time t: the aircraft state, gear and carrier of step k, with the pilot input
        and wind used from it (the last ones used, at the final step)."""
        H = self.H
        H["t"][k] = t
        H["phase"][k] = PHASES.index(ac.phase)
        H["carrier_pitch"][k] = carrier.euler[1]
        H["carrier_roll"][k] = carrier.euler[0]
        H["carrier_heave"][k] = -carrier.position_I[2]
        H["carrier_pitch_rate"][k] = carrier.euler_rate[1]
        H["x_S"][k] = ac.position_S[0]
        H["x_I"][k] = ac.position_I[0]
        H["height"][k] = ac.height_above_sea
        H["height_above_deck"][k] = ac.height_above_deck
        H["speed_deck"][k] = _norm(ac.velocity_S)
        H["speed_I"][k] = _norm(ac.velocity_I)
        H["airspeed"][k] = ac.airspeed
        H["alpha"][k] = ac.alpha
        H["pitch"][k] = ac.euler_I[1]
        H["pitch_deck"][k] = ac.euler_S[1]
        H["flight_path"][k] = ac.flight_path
        H["load_factor"][k] = ac.load_factor
        if pilot is not None:
            H["stick_pitch"][k] = pilot.stick_pitch
            H["throttle"][k] = pilot.throttle
        if wind is not None:
            H["wind_u_I"][k] = wind.total_I[0]
            H["wind_w_I"][k] = wind.total_I[2]
        for g, leg in zip(GEAR_NAMES, gear.legs, strict=True):
            H[f"stroke_{g}"][k] = leg.stroke
            H[f"tyre_{g}"][k] = leg.tyre_deflection
            H[f"normal_{g}"][k] = leg.normal_force
            H[f"strut_{g}"][k] = leg.strut_force

    def first(self, n: int) -> dict[str, np.ndarray]:
        return {k: v[:n] for k, v in self.H.items()}
