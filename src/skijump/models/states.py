"""State records exchanged between models (and, one to one, carried by the ROS messages).

Named tuples (immutable, and cheap to build once per step) of floats and numpy arrays; SI units;
frames as named in each field.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from skijump.models.frames import Vec


class CarrierState(NamedTuple):
    """Motion of the carrier frame S relative to the inertial frame I at time ``t`` (s).

    Everything the paper's eq. (1) needs: [T]_SI, omega_SI, its derivative, and the acceleration of
    the centre of motion S.
    """

    t: float
    position_I: Vec  # s_SI: position of S in I, m
    velocity_I: Vec  # d(s_SI)/dt in I, m/s
    acceleration_I: Vec  # d2(s_SI)/dt2 in I, m/s^2
    euler: Vec  # roll, pitch, yaw of S relative to I (z-y-x), rad; pitch positive bow up
    euler_rate: Vec  # their time derivatives, rad/s
    omega_S: Vec  # omega_SI expressed in S, rad/s
    omega_dot_S: Vec  # d(omega_SI)/dt expressed in S, rad/s^2
    R_IS: Vec  # 3x3, takes S components to I components ([T]_IS)

    @property
    def R_SI(self) -> Vec:
        return self.R_IS.T


class WindSample(NamedTuple):
    """Air velocity at a point (the wind, not the relative wind), m/s.

    ``total_I`` is the velocity of the air relative to the Earth in frame I; the aircraft's air-
    relative velocity is ``v_aircraft_I - total_I``. ``components_I`` holds each contribution
    (names: "natural", "free_air", "steady", "periodic", "random", "bow_gust"), summing to total;
    a sample with a ``row`` (the airwake stage's: :meth:`skijump.models.airwake.Airwake.sample`)
    holds them there instead, with the point, the total in S and the speed over the deck.
    """

    t: float
    total_I: Vec
    components_I: dict[str, Vec] = {}  # noqa: RUF012  (never mutated)
    row: Vec | None = None  # the sample as a Wind message's numbers (skijump.models.airwake.ROW_*), if sampled so

    def in_frame(self, R_XI: Vec) -> Vec:
        """The total wind in another frame X given ``R_XI``."""
        return np.asarray(R_XI @ self.total_I)


PHASES = ("holdback", "deck_run", "ramp", "airborne")
"""Takeoff phases, in order; the index is the ``phase`` code carried by the ROS message."""

class AircraftState(NamedTuple):
    """The aircraft's state at time ``t`` (s), relative to the carrier and to the inertial frame."""

    t: float
    phase: str  # one of PHASES
    position_S: Vec  # c.m. relative to the carrier's centre S, in S, m
    velocity_S: Vec  # d(s_BS)/dt seen from S, in S, m/s
    euler_S: Vec  # roll, pitch, yaw of B relative to S (z-y-x), rad
    position_I: Vec  # c.m. in I, m
    velocity_I: Vec  # c.m. velocity relative to I, in I, m/s
    euler_I: Vec  # roll, pitch, yaw of B relative to I (z-y-x), rad
    omega_B: Vec  # omega_BI in B, rad/s
    airspeed: float  # |v - wind|, m/s
    alpha: float  # angle of attack, rad
    beta: float  # sideslip, rad
    flight_path: float  # inertial flight-path angle (climb positive), rad
    load_factor: float  # normal load factor n_z (lift-direction, 1 in level flight), -
    height_above_deck: float  # lowest wheel above the deck surface below it (nan past the bow), m
    height_above_sea: float  # c.m. height above the mean sea surface, m
    ready: bool  # at holdback, trimmed and at full power: ready for launch


class GearLeg(NamedTuple):
    """One gear leg at time t, named as in the aircraft's ``gear.yaml`` (the Su-33's: nose, right_main,
    left_main)."""

    name: str
    stroke: float  # strut compression from fully extended, m
    stroke_rate: float  # m/s, positive compressing
    tyre_deflection: float  # m, >= 0
    normal_force: float  # deck normal reaction N_i on the tyre, N
    friction_force: float  # along-deck friction f_i (positive opposing forward rolling), N
    strut_force: float  # total strut force (air + oil + friction + limits), N
    contact: bool


class GearState(NamedTuple):
    t: float
    legs: tuple[GearLeg, ...]  # in the aircraft's leg order (``models.gear.GearSpec``)


class PilotInput(NamedTuple):
    """Normalized controls, as JSBSim/FlightGear: stick -1..1 (pitch: +1 full aft = nose up), throttle 0..1."""

    t: float
    stick_pitch: float
    stick_roll: float
    throttle: float  # 1.0 = full afterburner
    source: str = "automatic"  # "automatic" or "human"


LAUNCH_ACTIONS = ("none", "launch", "hold", "abort")


class LaunchCommand(NamedTuple):
    t: float
    action: str  # one of LAUNCH_ACTIONS
    source: str  # "automatic" or "human"
    reason: str


class LsoStatus(NamedTuple):
    """The LSO model's view: prediction of the deck at the predicted ramp exit and go/no-go."""

    t: float
    go: bool
    reason: str
    predicted_exit_time: float  # sim time of the predicted ramp exit, s (nan if none)
    predicted_deck_pitch: float  # rad, at predicted exit
    predicted_deck_pitch_rate: float  # rad/s
    predicted_heave_rate: float  # m/s (up positive)
    deck_pitch: float  # measured now, rad
    deck_roll: float  # measured now, rad
    wind_over_deck: float  # m/s
    realized_exit_time: float = float("nan")  # sim time of the actual ramp exit seen by the LSO, s
    realized_deck_pitch: float = float("nan")  # rad, deck pitch at the actual exit
    realized_deck_pitch_rate: float = float("nan")  # rad/s
    realized_heave_rate: float = float("nan")  # m/s (up positive)
    deck_pitch_mean: float = float("nan")  # mean deck pitch over the LSO's window, rad
    deck_pitch_significant: float = float("nan")  # significant pitch amplitude 2 sigma over the window, rad
    window_opens_in_s: float = float("nan")  # advising a person: next launch window opens in, s (0: open now)
    window_open_for_s: float = float("nan")  # ... and stays open for, s (nan: none forecast)


EVENT_KINDS = ("release", "ramp_entry", "ramp_exit", "lowest_point", "max_aoa", "touchdown", "end")
# why a run ended (the ``end`` event's detail, the summary's end_reason): at its maximum time, the
# set time after the ramp exit, a wheel in the sea; or with no takeoff: never released, or released
# but still on the deck or ramp at the end
END_REASONS = ("end time", "after exit", "sea", "no launch", "no takeoff")
NO_TAKEOFF = ("no launch", "no takeoff")


class Event(NamedTuple):
    t: float
    kind: str  # one of EVENT_KINDS
    value: float = float("nan")  # the event's figure (e.g. lowest height in m, max AoA in rad)
    detail: str = ""
