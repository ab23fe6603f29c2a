"""Conversions between the model records (``skijump.models.states``) and the ROS messages.

Lossless both ways for every field a model reads (float64 to float64), so that a node fed the
messages computes bit for bit what the in-process runner computes from the records. Rotation
matrices are rebuilt from the Euler angles with the same function the models use. The messages
built are rosbags' dataclasses (:mod:`skijump.record.messages`); the readers take rosbags' and
rclpy's messages alike.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from skijump.errors import LockstepError
from skijump.models.frames import euler_to_matrix, matrix_to_quat
from skijump.models.states import (
    LAUNCH_ACTIONS,
    PHASES,
    AircraftState,
    CarrierState,
    Event,
    GearLeg,
    GearState,
    LaunchCommand,
    LsoStatus,
    PilotInput,
    WindSample,
)
from skijump.record.messages import message_type, msgtype_of, point, time_msg, vector3
from skijump.record.steptable import Stream
from skijump.units import NS_PER_S

Header, Quaternion = message_type("std_msgs/msg/Header"), message_type("geometry_msgs/msg/Quaternion")
_IF = "skijump_interfaces/msg/"
DeckState, Wind, AircraftStateMsg, GearLegMsg, GearStateMsg, EventMsg, PilotInputMsg, LaunchCommandMsg, LsoStatusMsg = (
    message_type(_IF + n) for n in ("DeckState", "Wind", "AircraftState", "GearLeg", "GearState", "Event", "PilotInput",
                                    "LaunchCommand", "LsoStatus"))

SOURCES = ("automatic", "human")
WIND_FIELDS = {"natural": "natural", "free_air": "free_air", "steady": "steady", "periodic": "periodic",
               "random": "random_wake", "bow_gust": "bow_gust"}


# message type -> (field, names) of its enumerations (the .msg constants are the names' indices)
ENUMS = {
    "AircraftState": (("phase", PHASES),),
    "PilotInput": (("source", SOURCES),),
    "LaunchCommand": (("action", LAUNCH_ACTIONS), ("source", SOURCES)),
}


def _type_name(msg) -> str:
    """``LaunchCommand`` for an rclpy message or a rosbags one (``skijump_interfaces/msg/LaunchCommand``)."""
    return msgtype_of(msg).rsplit("/", 1)[-1]


def enum_problem(msg) -> str | None:
    """Why a message's enumeration field is out of range (None if every one is in range)."""
    for field, names in ENUMS.get(_type_name(msg), ()):
        value = int(getattr(msg, field))
        if not 0 <= value < len(names):
            allowed = ", ".join(f"{i} {n}" for i, n in enumerate(names))
            return f"{_type_name(msg)}.{field} {value} is out of range (allowed: {allowed})"
    return None


def _name(names: tuple[str, ...], value: int, what: str) -> str:
    if not 0 <= value < len(names):
        raise LockstepError(f"{what} {value} is out of range (allowed 0..{len(names) - 1}: {', '.join(names)})")
    return names[value]


def stamp(t: float) -> Any:
    """builtin_interfaces/Time of sim time ``t`` (s), to the nearest nanosecond."""
    return time_msg(round(t * NS_PER_S))


def _a(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z])


def _quat(R: np.ndarray) -> Any:
    """Unit quaternion of a rotation matrix (for display tools; models use the Euler angles)."""
    w, x, y, z = matrix_to_quat(R)
    return Quaternion(x=float(x), y=float(y), z=float(z), w=float(w))


def _header(t: float, frame: str) -> Any:
    return Header(stamp=stamp(t), frame_id=frame)


# -- carrier ----------------------------------------------------------------------------------------
def carrier_to_msg(c: CarrierState, step: int) -> Any:
    return DeckState(header=_header(c.t, "world"), step=step, position=point(c.position_I), velocity=vector3(c.velocity_I),
                     acceleration=vector3(c.acceleration_I), orientation=_quat(c.R_IS), euler=vector3(c.euler),
                     euler_rate=vector3(c.euler_rate), angular_velocity=vector3(c.omega_S),
                     angular_acceleration=vector3(c.omega_dot_S), run_id="", auth="")


def carrier_from_msg(m: Any, t: float) -> CarrierState:
    e = _a(m.euler)
    return CarrierState(t=t, position_I=_a(m.position), velocity_I=_a(m.velocity), acceleration_I=_a(m.acceleration),
                        euler=e, euler_rate=_a(m.euler_rate), omega_S=_a(m.angular_velocity),
                        omega_dot_S=_a(m.angular_acceleration), R_IS=euler_to_matrix(e[0], e[1], e[2]))


# -- wind -------------------------------------------------------------------------------------------
def wind_to_msg(w: WindSample, step: int, point_I: np.ndarray, carrier: CarrierState) -> Any:
    rel = carrier.velocity_I - w.total_I  # deck motion through the air
    parts = {field: vector3(w.components_I.get(name, (0.0, 0.0, 0.0))) for name, field in WIND_FIELDS.items()}
    return Wind(header=_header(w.t, "world"), step=step, point=point(point_I), total=vector3(w.total_I),
                total_carrier=vector3(carrier.R_SI @ w.total_I), **parts, wind_over_deck=float(np.linalg.norm(rel)),
                run_id="", auth="")


def wind_from_msg(m: Any, t: float) -> WindSample:
    return WindSample(t=t, total_I=_a(m.total), components_I={n: _a(getattr(m, f)) for n, f in WIND_FIELDS.items()})


# -- aircraft and gear --------------------------------------------------------------------------------
def aircraft_to_msg(a: AircraftState, step: int, event_count: int = 0) -> Any:
    return AircraftStateMsg(header=_header(a.t, "carrier"), step=step, phase=PHASES.index(a.phase),
                            position_carrier=point(a.position_S), velocity_carrier=vector3(a.velocity_S),
                            euler_carrier=vector3(a.euler_S), position_inertial=point(a.position_I),
                            velocity_inertial=vector3(a.velocity_I), euler_inertial=vector3(a.euler_I),
                            angular_velocity=vector3(a.omega_B), airspeed=float(a.airspeed), alpha=float(a.alpha),
                            beta=float(a.beta), flight_path=float(a.flight_path), load_factor=float(a.load_factor),
                            height_above_deck=float(a.height_above_deck), height_above_sea=float(a.height_above_sea),
                            ready=bool(a.ready), event_count=event_count, run_id="", auth="")


def aircraft_from_msg(m: Any, t: float) -> AircraftState:
    return AircraftState(t=t, phase=_name(PHASES, m.phase, "AircraftState.phase"), position_S=_a(m.position_carrier),
                         velocity_S=_a(m.velocity_carrier), euler_S=_a(m.euler_carrier), position_I=_a(m.position_inertial),
                         velocity_I=_a(m.velocity_inertial), euler_I=_a(m.euler_inertial), omega_B=_a(m.angular_velocity),
                         airspeed=m.airspeed, alpha=m.alpha, beta=m.beta, flight_path=m.flight_path,
                         load_factor=m.load_factor, height_above_deck=m.height_above_deck,
                         height_above_sea=m.height_above_sea, ready=m.ready)


def gear_to_msg(g: GearState, step: int) -> Any:
    legs = [GearLegMsg(name=L.name, stroke=float(L.stroke), stroke_rate=float(L.stroke_rate),
                       tyre_deflection=float(L.tyre_deflection), normal_force=float(L.normal_force),
                       friction_force=float(L.friction_force), strut_force=float(L.strut_force), contact=bool(L.contact))
            for L in g.legs]
    return GearStateMsg(header=_header(g.t, "body"), step=step, legs=legs, run_id="", auth="")


def gear_from_msg(m: Any, t: float) -> GearState:
    legs = tuple(GearLeg(L.name, L.stroke, L.stroke_rate, L.tyre_deflection, L.normal_force, L.friction_force,
                         L.strut_force, L.contact) for L in m.legs)
    return GearState(t=t, legs=legs)


def event_to_msg(e: Event, step: int) -> Any:
    return EventMsg(header=_header(e.t, "carrier"), step=step, kind=e.kind, value=float(e.value), detail=e.detail,
                    run_id="", auth="")


# -- pilot, LSO -------------------------------------------------------------------------------------
def pilot_to_msg(p: PilotInput, step: int, received_ns: int = 0) -> Any:
    """``received_ns``: the wall time a human input reached the pilot node (0: automatic)."""
    return PilotInputMsg(header=_header(p.t, "body"), step=step, stick_pitch=float(p.stick_pitch),
                         stick_roll=float(p.stick_roll), throttle=float(p.throttle), source=SOURCES.index(p.source),
                         received=time_msg(received_ns), run_id="", auth="")


def pilot_from_msg(m: Any, t: float) -> PilotInput:
    return PilotInput(t=t, stick_pitch=m.stick_pitch, stick_roll=m.stick_roll, throttle=m.throttle,
                      source=_name(SOURCES, m.source, "PilotInput.source"))


def command_to_msg(c: LaunchCommand, step: int, received_ns: int = 0) -> Any:
    """``received_ns``: the wall time a human command reached the LSO node (0: automatic)."""
    return LaunchCommandMsg(header=_header(c.t, "carrier"), step=step, action=LAUNCH_ACTIONS.index(c.action),
                            source=SOURCES.index(c.source), reason=c.reason, received=time_msg(received_ns),
                            run_id="", auth="")


def command_from_msg(m: Any, t: float) -> LaunchCommand:
    return LaunchCommand(t=t, action=_name(LAUNCH_ACTIONS, m.action, "LaunchCommand.action"),
                         source=_name(SOURCES, m.source, "LaunchCommand.source"), reason=m.reason)


LSO_FIELDS = ("predicted_exit_time", "predicted_deck_pitch", "predicted_deck_pitch_rate", "predicted_heave_rate",
              "deck_pitch", "deck_roll", "wind_over_deck", "realized_exit_time", "realized_deck_pitch",
              "realized_deck_pitch_rate", "realized_heave_rate", "deck_pitch_mean", "deck_pitch_significant",
              "window_opens_in_s", "window_open_for_s")


def lso_status_to_msg(s: LsoStatus, step: int) -> Any:
    return LsoStatusMsg(header=_header(s.t, "carrier"), step=step, go=bool(s.go), reason=s.reason,
                        **{f: float(getattr(s, f)) for f in LSO_FIELDS}, run_id="", auth="")


def lso_status_from_msg(m: Any, t: float) -> LsoStatus:
    return LsoStatus(t=t, go=bool(m.go), reason=m.reason, **{f: float(getattr(m, f)) for f in LSO_FIELDS})


# -- by stream (skijump.record.steptable) ---------------------------------------------------------------
# stream name -> message of one record of step k; ``data`` is the step's other records by stream name
# (the wind message carries the point and deck it was sampled for; the aircraft state announces its events)
TO_MSG: dict[str, Callable[[Any, int, Mapping[str, Any]], Any]] = {
    "carrier": lambda v, k, d: carrier_to_msg(v, k),
    "wind": lambda v, k, d: wind_to_msg(v, k, d["aircraft"].position_I, d["carrier"]),
    "pilot": lambda v, k, d: pilot_to_msg(v, k),
    "command": lambda v, k, d: command_to_msg(v, k),
    "lso_status": lambda v, k, d: lso_status_to_msg(v, k),
    "aircraft": lambda v, k, d: aircraft_to_msg(v, k, len(d["events"])),
    "gear": lambda v, k, d: gear_to_msg(v, k),
    "events": lambda v, k, d: event_to_msg(v, k),  # one message per event
}
# stream name -> record from its message at sim time t (the streams some stage takes as input)
FROM_MSG: dict[str, Callable[[Any, float], Any]] = {
    "carrier": carrier_from_msg,
    "wind": wind_from_msg,
    "pilot": pilot_from_msg,
    "command": command_from_msg,
    "aircraft": aircraft_from_msg,
    "gear": gear_from_msg,
    "lso_status": lso_status_from_msg,
}


def stream_messages(stream: Stream, value: Any, step: int, data: Mapping[str, Any]) -> list[Any]:
    """The messages of one stream's value of step ``step`` (none for an absent value)."""
    if value is None:
        return []
    to_msg = TO_MSG[stream.name]
    return [to_msg(v, step, data) for v in value] if stream.many else [to_msg(value, step, data)]
