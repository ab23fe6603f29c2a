"""Time histories of a run (one sample per macro step), the arrays the paper's figures plot.

One recorder of samples from the model records (``skijump.models.states``), used by the in-process
runner and, through the message conversions, by the bag analysis, so both give the same arrays.
Units: s, m, m/s, rad, N; frames as in the record fields. The gear columns are ``<quantity>_<leg>`` for
each leg of the aircraft by name (``stroke_nose``, ``tyre_right_main``, ...; :data:`LEG_QUANTITIES`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from skijump.models.states import PHASES, AircraftState, CarrierState, GearState, PilotInput, WindSample

NAMES = (
    "t", "phase", "carrier_pitch", "carrier_roll", "carrier_heave", "carrier_pitch_rate", "x_S", "x_I", "height",
    "height_above_deck", "speed_deck", "speed_I", "airspeed", "alpha", "pitch", "pitch_deck", "flight_path",
    "load_factor", "stick_pitch", "throttle", "wind_u_I", "wind_w_I",
)
"""The histories of every run, before the gear columns."""
LEG_QUANTITIES = {"stroke": "m", "tyre": "m", "normal": "N", "strut": "N"}
"""Gear column prefix -> unit: strut stroke, tyre deflection, deck normal force, strut force of a leg."""
# the unit of each history ("-": dimensionless; phase: index into skijump.models.states.PHASES; load
# factor n_z, 1 in level flight; stick in [-1, 1], aft +; throttle in [0, 1]; wind_w_I down +, frame I)
UNITS = {
    "t": "s", "phase": "-", "carrier_pitch": "rad", "carrier_roll": "rad", "carrier_heave": "m",
    "carrier_pitch_rate": "rad/s", "x_S": "m", "x_I": "m", "height": "m", "height_above_deck": "m",
    "speed_deck": "m/s", "speed_I": "m/s", "airspeed": "m/s", "alpha": "rad", "pitch": "rad", "pitch_deck": "rad",
    "flight_path": "rad", "load_factor": "-", "stick_pitch": "-", "throttle": "-", "wind_u_I": "m/s",
    "wind_w_I": "m/s",
}


def _norm(v: Any) -> float:
    """|v| of a float vector (an array or a tuple), as ``numpy.linalg.norm`` computes it (sqrt of
    v.v: the same bits)."""
    a = np.asarray(v, dtype=float)
    return math.sqrt(a.dot(a))


def leg_columns(legs: tuple[str, ...] | list[str]) -> list[str]:
    """The gear columns of legs ``legs`` (names, in the aircraft's order), leg by leg."""
    return [f"{q}_{g}" for g in legs for q in LEG_QUANTITIES]


def leg_names(H: dict[str, np.ndarray]) -> list[str]:
    """The leg names of histories H, in the aircraft's order (from its ``stroke_<leg>`` columns)."""
    return [k.removeprefix("stroke_") for k in H if k.startswith("stroke_")]


def unit(name: str) -> str | None:
    """The unit of history ``name`` (a gear column's from its prefix), None when unknown."""
    if name in UNITS:
        return UNITS[name]
    q, sep, leg = name.partition("_")
    return LEG_QUANTITIES.get(q) if sep and leg else None


class Histories:
    """Arrays of ``n`` samples, NaN until recorded, for an aircraft with legs ``legs`` (names)."""

    def __init__(self, n: int, legs: tuple[str, ...] | list[str]) -> None:
        self.H = {k: np.full(n, np.nan) for k in (*NAMES, *leg_columns(legs))}
        self._legs = {g: tuple(self.H[f"{q}_{g}"] for q in LEG_QUANTITIES) for g in legs}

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
        for leg in gear.legs:
            stroke, tyre, normal, strut = self._legs[leg.name]
            stroke[k] = leg.stroke
            tyre[k] = leg.tyre_deflection
            normal[k] = leg.normal_force
            strut[k] = leg.strut_force

    def first(self, n: int) -> dict[str, np.ndarray]:
        return {k: v[:n] for k, v in self.H.items()}
