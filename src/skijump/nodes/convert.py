"""Conversions between the model records (``skijump.models.states``) and the messages of a run.

Lossless both ways for every field a model reads (float64 to float64), so that a node fed the
messages computes bit for bit what the in-process runner computes from the records. Rotation
matrices are rebuilt from the Euler angles with the same function the models use. The messages
are flat tuples (:mod:`skijump.record.codec`), built and read by position: the nodes encode and
decode them without message objects, and the analysis reads a bag's messages the same way.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from skijump.errors import LockstepError
from skijump.models.airwake import COMPONENTS, ROW_COMPONENTS, ROW_TOTAL, ROW_WIDTH
from skijump.models.carrier_motion import K_ACC, K_DOMEGA, K_EULER, K_POS, K_R
from skijump.models.frames import euler_quaternion, euler_to_matrix
from skijump.models.pilot import AircraftReads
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
from skijump.record.codec import field_index, field_span, flat_type
from skijump.record.messages import msgtype_of
from skijump.record.steptable import Stream
from skijump.units import NS_PER_S

_IF = "skijump_interfaces/msg/"
DeckState, Wind, AircraftStateMsg, GearLegMsg, GearStateMsg, EventMsg, PilotInputMsg, LaunchCommandMsg, LsoStatusMsg = (
    flat_type(_IF + n) for n in ("DeckState", "Wind", "AircraftState", "GearLeg", "GearState", "Event", "PilotInput",
                                 "LaunchCommand", "LsoStatus"))

SOURCES = ("automatic", "human")
# a WindSample's components, in the Wind message's order of their fields
WIND_FIELDS = {"natural": "natural", "free_air": "free_air", "steady": "steady", "periodic": "periodic",
               "random": "random_wake", "bow_gust": "bow_gust"}
assert GearLegMsg._fields == GearLeg._fields  # a leg's record and its message: the same fields in order


# message type -> (field, names) of its enumerations (the .msg constants are the names' indices)
ENUMS = {
    "AircraftState": (("phase", PHASES),),
    "PilotInput": (("source", SOURCES),),
    "LaunchCommand": (("action", LAUNCH_ACTIONS), ("source", SOURCES)),
}


def _type_name(msg) -> str:
    """``LaunchCommand`` for a flat tuple, an rclpy message or a rosbags one."""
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


def stamp(t: float) -> tuple[int, int]:
    """(sec, nanosec) of sim time ``t`` (s), to the nearest nanosecond: a header's stamp."""
    return divmod(round(t * NS_PER_S), NS_PER_S)


def _span(cls: Any, first: str, last: str) -> slice:
    """The positions of a message's fields ``first`` to ``last``, both included."""
    return field_span(cls.__msgtype__, first, last)


# -- carrier ----------------------------------------------------------------------------------------
_DECK = _span(DeckState, "position_x", "angular_acceleration_z")  # the 25 floats of the motion


def _deck(t: float, step: int, linear: Any, angular: Any) -> Any:
    """The DeckState of ``linear`` (position, velocity, acceleration of S in I: 9 floats) and
    ``angular`` (Euler angles, their rates, omega_S, its derivative: 12). The orientation is the
    quaternion of the Euler angles (x, y, z, w; as /tf's): for display tools, the models use the angles."""
    return DeckState._make((*stamp(t), "world", step, *linear, *euler_quaternion(*angular[0:3]), *angular, "", ""))


def carrier_to_msg(c: CarrierState, step: int) -> Any:
    return _deck(c.t, step, (*c.position_I.tolist(), *c.velocity_I.tolist(), *c.acceleration_I.tolist()),
                 (*c.euler.tolist(), *c.euler_rate.tolist(), *c.omega_S.tolist(), *c.omega_dot_S.tolist()))


def kinematics_to_msg(t: float, k: list[float], step: int) -> Any:
    """The DeckState of a row of :meth:`~skijump.models.carrier_motion.CarrierMotion.kinematics` at
    ``t`` (a list of floats): the message :func:`carrier_to_msg` gives of the state at ``t``."""
    return _deck(t, step, k[K_POS:K_EULER], k[K_EULER:K_R])


_DECK_EULER = _span(DeckState, "euler_x", "euler_z")
# within the 25 floats (position, velocity, acceleration, orientation x y z w, euler, rate, omega,
# omega dot): the CarrierState's vectors, in its order
_DECK_PARTS = tuple(slice(i, i + 3) for i in (0, 3, 6, 13, 16, 19, 22))


def carrier_from_msg(m: Any, t: float) -> CarrierState:
    a, b, c, d, e, f, g = _DECK_PARTS
    v = np.array(m[_DECK])
    return CarrierState(t, v[a], v[b], v[c], v[d], v[e], v[f], v[g], euler_to_matrix(*m[_DECK_EULER]))


# -- wind -------------------------------------------------------------------------------------------
_WIND_TOTAL = _span(Wind, "total_x", "total_z")
_WIND_PARTS = _span(Wind, "natural_x", "bow_gust_z")
assert [f[:-2] for f in Wind._fields[_WIND_PARTS]][::3] == list(WIND_FIELDS.values())
assert tuple(WIND_FIELDS) == COMPONENTS  # the row's components: the message's order


_WIND_ROW = _span(Wind, "point_x", "wind_over_deck")  # the numbers of a sample's row, in its order
assert len(range(*_WIND_ROW.indices(len(Wind._fields)))) == ROW_WIDTH
assert (_WIND_TOTAL.start - _WIND_ROW.start, _WIND_PARTS.start - _WIND_ROW.start) == (ROW_TOTAL, ROW_COMPONENTS)


def wind_to_msg(w: WindSample, step: int) -> Any:
    """The wind message of a sample with its row (the airwake stage's:
    :meth:`~skijump.models.airwake.Airwake.sample`)."""
    assert w.row is not None, "a wind message is made of a sample with its row (Airwake.sample)"
    return Wind._make((*stamp(w.t), "world", step, *w.row.tolist(), "", ""))


def wind_from_msg(m: Any, t: float) -> WindSample:
    """The sample of a Wind message, as the airwake stage made it: its row, the total a view of it."""
    v = np.array(m[_WIND_ROW])
    return WindSample(t, v[ROW_TOTAL:ROW_TOTAL + 3], {}, v)


# -- aircraft and gear --------------------------------------------------------------------------------
_AIRCRAFT = _span(AircraftStateMsg, "position_carrier_x", "angular_velocity_z")  # the 7 vectors
_AIRCRAFT_PARTS = tuple(slice(i, i + 3) for i in range(0, 21, 3))  # within them, the AircraftState's vectors in its order
_AIRCRAFT_PHASE = field_index(AircraftStateMsg.__msgtype__, "phase")


def aircraft_to_msg(a: AircraftState, step: int, event_count: int = 0) -> Any:
    """The record's vectors are tuples of floats (the stepper's records: ``records.aircraft_state``)."""
    return AircraftStateMsg._make((*stamp(a.t), "carrier", step, PHASES.index(a.phase), *a.position_S, *a.velocity_S,
                                   *a.euler_S, *a.position_I, *a.velocity_I, *a.euler_I, *a.omega_B, *a[9:16],
                                   bool(a.ready), event_count, "", ""))


_AIRCRAFT_SCALARS = _span(AircraftStateMsg, "airspeed", "ready")  # airspeed .. ready, the record's order
assert AircraftStateMsg._fields[_AIRCRAFT_SCALARS] == AircraftState._fields[9:]


def aircraft_from_msg(m: Any, t: float) -> AircraftState:
    a, b, c, d, e, f, g = _AIRCRAFT_PARTS
    v = np.array(m[_AIRCRAFT])
    return AircraftState(t, _name(PHASES, m[_AIRCRAFT_PHASE], "AircraftState.phase"), v[a], v[b], v[c], v[d], v[e],
                         v[f], v[g], *m[_AIRCRAFT_SCALARS])


def gear_to_msg(g: GearState, step: int) -> Any:
    """The legs go as the record's (a GearLeg has the message's fields in order: asserted above)."""
    return GearStateMsg._make((*stamp(g.t), "body", step, g.legs, "", ""))


def gear_from_msg(m: Any, t: float) -> GearState:
    return GearState(t=t, legs=tuple(GearLeg._make(L) for L in m.legs))


def event_to_msg(e: Event, step: int) -> Any:
    return EventMsg._make((*stamp(e.t), "carrier", step, e.kind, float(e.value), e.detail, "", ""))


# -- pilot, LSO -------------------------------------------------------------------------------------
def pilot_to_msg(p: PilotInput, step: int, received_ns: int = 0) -> Any:
    """``received_ns``: the wall time a human input reached the pilot node (0: automatic)."""
    return PilotInputMsg._make((*stamp(p.t), "body", step, float(p.stick_pitch), float(p.stick_roll), float(p.throttle),
                                SOURCES.index(p.source), *divmod(received_ns, NS_PER_S), "", ""))


def pilot_from_msg(m: Any, t: float) -> PilotInput:
    return PilotInput(t=t, stick_pitch=m.stick_pitch, stick_roll=m.stick_roll, throttle=m.throttle,
                      source=_name(SOURCES, m.source, "PilotInput.source"))


def command_to_msg(c: LaunchCommand, step: int, received_ns: int = 0) -> Any:
    """``received_ns``: the wall time a human command reached the LSO node (0: automatic)."""
    return LaunchCommandMsg._make((*stamp(c.t), "carrier", step, LAUNCH_ACTIONS.index(c.action),
                                   SOURCES.index(c.source), c.reason, *divmod(received_ns, NS_PER_S), "", ""))


def command_from_msg(m: Any, t: float) -> LaunchCommand:
    return LaunchCommand(t=t, action=_name(LAUNCH_ACTIONS, m.action, "LaunchCommand.action"),
                         source=_name(SOURCES, m.source, "LaunchCommand.source"), reason=m.reason)


LSO_FIELDS = ("predicted_exit_time", "predicted_deck_pitch", "predicted_deck_pitch_rate", "predicted_heave_rate",
              "deck_pitch", "deck_roll", "wind_over_deck", "realized_exit_time", "realized_deck_pitch",
              "realized_deck_pitch_rate", "realized_heave_rate", "deck_pitch_mean", "deck_pitch_significant",
              "window_opens_in_s", "window_open_for_s")
_LSO = _span(LsoStatusMsg, LSO_FIELDS[0], LSO_FIELDS[-1])
assert LsoStatusMsg._fields[_LSO] == LSO_FIELDS == LsoStatus._fields[3:]  # the message's order, the record's


def lso_status_to_msg(s: LsoStatus, step: int) -> Any:
    return LsoStatusMsg._make((*stamp(s.t), "carrier", step, bool(s.go), s.reason, *map(float, s[3:]), "", ""))


def lso_status_from_msg(m: Any, t: float) -> LsoStatus:
    return LsoStatus(t, bool(m.go), m.reason, *m[_LSO])


# -- what a node's stepper is given -------------------------------------------------------------------
# A stage whose models read an input's vectors only component by component (``float(v[i])``) or copy
# them into arrays of their own is given that input as a view: the record with tuples of the
# message's floats in place of arrays, without the parts no model of the stage reads. The same
# values (float64 to float64) with fewer objects built a step: numpy's per-call cost is most of such
# a small conversion's (docs/performance.md). tests/unit/test_convert.py runs each stepper on the
# views and on the records side by side and compares the outputs bit for bit.
def _in_message(span: slice, parts: tuple[slice, ...]) -> tuple[slice, ...]:
    """The positions in the message of the parts of one of its spans."""
    return tuple(slice(span.start + s.start, span.start + s.stop) for s in parts)


_AIRCRAFT_VECTORS, _DECK_VECTORS = _in_message(_AIRCRAFT, _AIRCRAFT_PARTS), _in_message(_DECK, _DECK_PARTS)


def aircraft_view(m: Any, t: float) -> AircraftState:
    """The aircraft state of an AircraftState message, its vectors tuples."""
    a, b, c, d, e, f, g = _AIRCRAFT_VECTORS
    return AircraftState._make((t, _name(PHASES, m[_AIRCRAFT_PHASE], "AircraftState.phase"), m[a], m[b], m[c], m[d],
                                m[e], m[f], m[g], *m[_AIRCRAFT_SCALARS]))


_PILOT_READS = tuple(field_index(AircraftStateMsg.__msgtype__, f) for f in (
    "euler_inertial_y", "alpha", "angular_velocity_y", "euler_inertial_x", "angular_velocity_x"))
_AIRBORNE = PHASES.index("airborne")


def pilot_reads(m: Any, t: float) -> AircraftReads:
    """What the pilot reads of an AircraftState message (:data:`~skijump.models.pilot.READS`)."""
    a, b, c, d, e = _PILOT_READS
    return m[_AIRCRAFT_PHASE] == _AIRBORNE, m[a], m[b], m[c], m[d], m[e]


def carrier_samples(m: Any, t: float) -> CarrierState:
    """The carrier state of a DeckState message as the LSO and the airwake read it: vectors tuples,
    no ``R_IS`` (None; the airwake's compiled call computes it from the Euler angles)."""
    a, b, c, d, e, f, g = _DECK_VECTORS
    return CarrierState._make((t, m[a], m[b], m[c], m[d], m[e], m[f], m[g], None))


_DECK_LINEAR = _span(DeckState, "position_x", "acceleration_z")
_DECK_ANGULAR = _span(DeckState, "euler_x", "angular_acceleration_z")
assert [f[:-2] for f in DeckState._fields[_DECK_LINEAR] + DeckState._fields[_DECK_ANGULAR]][::3] == [
    "position", "velocity", "acceleration", "euler", "euler_rate", "angular_velocity", "angular_acceleration"]  # motion_row's M_* order
assert (K_POS, K_ACC + 3, K_EULER, K_DOMEGA + 3) == (0, K_EULER, 9, K_R)  # the kinematics' rows: the same order, R_IS after


def deck_motion(m: Any, t: float) -> np.ndarray:
    """The carrier state of a DeckState message as the aircraft's compiled macro step takes it: its
    vectors in one array (``M_*`` offsets), whose input row the macro step makes
    (:func:`~skijump.models.carrier_extrapolation.motion_row`, ``R_IS`` from the Euler angles)."""
    return np.array(m[_DECK_LINEAR] + m[_DECK_ANGULAR])


def as_message(m: Any, t: float) -> Any:
    """The message itself, for a stage that reads only fields it has under the record's names (the
    aircraft reads a pilot input's stick and throttle)."""
    return m


def wind_total(m: Any, t: float) -> WindSample:
    """The wind of a Wind message without its components (only the total is read), a tuple."""
    return WindSample(t, m[_WIND_TOTAL])


# (stage, stream) -> the view that stage's stepper is given of the stream (the others: FROM_MSG):
# the aircraft state is read by component (LSO, airwake; the pilot reads six numbers of it, its
# compiled law's arguments), as is the carrier state by the LSO and the airwake (not its rotation
# matrix: the airwake's compiled call computes it); the aircraft reads only the total wind and the
# pilot's stick and throttle, and hands the carrier state's vectors to its compiled macro step
VIEWS: dict[tuple[str, str], Callable[[Any, float], Any]] = {
    ("airwake", "aircraft"): aircraft_view, ("pilot", "aircraft"): pilot_reads, ("lso", "aircraft"): aircraft_view,
    ("airwake", "carrier"): carrier_samples, ("lso", "carrier"): carrier_samples,
    ("aircraft", "wind"): wind_total, ("aircraft", "pilot"): as_message, ("aircraft", "carrier"): deck_motion,
}


def stage_input(stage: str, stream: str) -> Callable[[Any, float], Any]:
    """The conversion of ``stream``'s messages into what ``stage``'s stepper is given."""
    return VIEWS.get((stage, stream), FROM_MSG[stream])


# -- by stream (skijump.record.steptable) ---------------------------------------------------------------
# stream name -> message of one record of step k; ``data`` is the step's other records by stream name
# (the wind message carries the point and deck it was sampled for; the aircraft state announces its events)
TO_MSG: dict[str, Callable[[Any, int, Mapping[str, Any]], Any]] = {
    "carrier": lambda v, k, d: carrier_to_msg(v, k),
    "wind": lambda v, k, d: wind_to_msg(v, k),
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


def step_data(outputs: tuple[Stream, ...], values: Any, inputs: Mapping[str, Any]) -> dict[str, Any]:
    """A stage's records of a step by stream name, for :func:`stream_messages`: its inputs (as its
    stepper was given them) and its outputs (the stepper's result: one value, or a tuple)."""
    return {**inputs, **dict(zip((s.name for s in outputs), values if len(outputs) > 1 else (values,), strict=True))}


def stream_messages(stream: Stream, value: Any, step: int, data: Mapping[str, Any]) -> list[Any]:
    """The messages of one stream's value of step ``step`` (none for an absent value)."""
    if value is None:
        return []
    to_msg = TO_MSG[stream.name]
    return [to_msg(v, step, data) for v in value] if stream.many else [to_msg(value, step, data)]
