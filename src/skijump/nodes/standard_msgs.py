"""The run's state as standard ROS 2 messages: /tf, /tf_static, nav_msgs/Odometry, visualization markers.

Pure functions of the step's DeckState and AircraftState messages (the carrier's and the aircraft's
inertial position, Euler angles, velocity and angular velocity), so the recorder of a distributed run
and the in-process runner derive the same messages from the same data (:class:`SceneStream`).

Frames (REP 103 / REP 105 names; ``docs/frames.md``)::

    world            ENU (x east, y north, z up): REP 103's default for a fixed frame (RViz, Foxglove)
    └ world_ned      frame I: x along the carrier's mean course (north), y starboard (east), z down
      ├ carrier_frd  frame S: the carrier's centre of motion; x bow, y starboard, z down
      └ base_link_frd  frame B: the aircraft's c.m.; x forward, y right, z down
        └ base_link  B in REP 103's body convention (x forward, y left, z up)

``world -> world_ned`` and ``base_link_frd -> base_link`` are fixed (/tf_static, once); the other two
are the inertial poses of S and B (/tf, every step). A transform ``parent -> child`` carries the
child's origin in the parent frame and the rotation taking child components to parent components
(``R_IS`` for ``world_ned -> carrier_frd``), as tf2 defines it.

Every message is a flat tuple (:mod:`skijump.record.codec`), encoded by the codec; those of every
step (/tf and the odometries) are built by position and computed in plain floats (the orientation
as the quaternion of the Euler angles), the bytes of /tf's transforms, of the odometries and of
the clock packed in one call each (:class:`~skijump.record.codec.Template`: their strings and
covariances never change).

Odometry (``/carrier/odom``, ``/aircraft/odom``): pose of the child frame in ``world_ned``, twist in
the child frame (nav_msgs' convention): linear velocity ``R_SI v_I`` (``R_BI v_I``), angular velocity
``omega_S`` (``omega_B``); covariances zero (the simulation's exact state). Markers: the deck and
ramp surface from the deck model (in ``carrier_frd``) and the aircraft (in ``base_link_frd``) once on
``/scene/markers``; the c.m.'s trajectory (in ``world_ned``) on ``/scene/trace`` every
:data:`TRACE_PERIOD_S` of sim time. Drawing sizes come from ``data/*/<type>/scene.yaml``.
"""

from __future__ import annotations

import math
from typing import Any

from skijump.models.deck import Deck
from skijump.models.frames import euler_quaternion
from skijump.params import Config, Number, Section, load_data_file
from skijump.record import topics
from skijump.record.codec import Template, default, element_templates, encode, field_span, flat_type
from skijump.record.messages import message_type
from skijump.record.steptable import CLOCK_TYPE, TICK_TYPE
from skijump.units import NS_PER_S

TransformStamped, TFMessage = flat_type("geometry_msgs/msg/TransformStamped"), flat_type("tf2_msgs/msg/TFMessage")
Odometry = flat_type("nav_msgs/msg/Odometry")
NO_COVARIANCE = (0.0,) * 36  # an odometry's covariances: the simulation's state is exact
Point, MarkerArray = flat_type("geometry_msgs/msg/Point"), flat_type("visualization_msgs/msg/MarkerArray")
MARKER = message_type("visualization_msgs/msg/Marker")  # its constants (ADD, LINE_STRIP, ...)
_MARKER = default(MARKER.__msgtype__)  # a Marker's flat tuple, every field zero

WORLD, WORLD_NED, CARRIER, BODY, BASE_LINK = "world", "world_ned", "carrier_frd", "base_link_frd", "base_link"
PARENT = {WORLD_NED: WORLD, CARRIER: WORLD_NED, BODY: WORLD_NED, BASE_LINK: BODY}
"""The frame tree: child -> parent."""

# x, y, z, w of the fixed rotations: NED -> ENU (x <-> y, z -> -z: 180 deg about (1, 1, 0)/sqrt 2)
# and FRD -> FLU (180 deg about x)
_HALF = math.sqrt(0.5)
NED_TO_ENU = (_HALF, _HALF, 0.0, 0.0)
FRD_TO_FLU = (1.0, 0.0, 0.0, 0.0)

TRACE_PERIOD_S = 0.1  # sim time between trace messages and between trace points (display resolution)
RAMP_SEGMENTS = 24  # ramp surface strips drawn between the entry and the lip (display resolution)

CARRIER_SCENE = Section("the carrier as drawn", {
    "deck_width_m": Number("m", 5.0, 150.0, doc="width of the band the deck and ramp are drawn as"),
}, data_file="carriers/{carrier}/scene.yaml")  # fmt: skip
AIRCRAFT_SCENE = Section("the aircraft as drawn", {
    "length_m": Number("m", 3.0, 80.0, doc="length overall of the drawn planform"),
}, data_file="aircraft/{aircraft}/scene.yaml")  # fmt: skip


def scene_sizes(scenario: Config) -> tuple[float, float, float]:
    """(deck width, aircraft length, span) in m, from the scenario's carrier and aircraft types."""
    carrier = load_data_file(f"carriers/{scenario.carrier.type}/scene.yaml", CARRIER_SCENE.fields)
    aircraft = load_data_file(f"aircraft/{scenario.aircraft.type}/scene.yaml", AIRCRAFT_SCENE.fields)
    return float(carrier["deck_width_m"]), float(aircraft["length_m"]), float(scenario.aircraft.span_m)


_CLOCK, _TICK = Template(CLOCK_TYPE), Template(TICK_TYPE, run_id="", auth="")


def clock_records(step: int, time_ns: int, dt_s: float, final: bool) -> list[tuple[str, bytes]]:
    """The first records of step ``step`` in every bag, as (topic, CDR bytes): /clock (the step's
    time) and its tick as one step (the clock's grants cover several steps and carry the run id
    and tag; the bag's has neither)."""
    sec, nanosec = divmod(time_ns, NS_PER_S)
    return [(topics.CLOCK, _CLOCK.encode(sec, nanosec)), (topics.TICK, _TICK.encode(step, sec, nanosec, dt_s, final))]


def static_transforms(t_ns: int) -> Any:
    """/tf_static: ``world -> world_ned`` (NED to ENU) and ``base_link_frd -> base_link`` (FRD to FLU)."""
    return TFMessage((transform(t_ns, WORLD, WORLD_NED, (0.0, 0.0, 0.0), NED_TO_ENU),
                      transform(t_ns, BODY, BASE_LINK, (0.0, 0.0, 0.0), FRD_TO_FLU)))


# the inertial motion of S and of B in the step's DeckState and AircraftState messages (flat tuples),
# by position: position in I (m), z-y-x Euler angles relative to I (rad), velocity in I (m/s),
# angular velocity in the frame itself (rad/s), and the orientation (x, y, z, w) where the message
# has one (the DeckState's: the quaternion of its Euler angles, by the same euler_quaternion)
def _motion_fields(msgtype: str, position: str, euler: str, velocity: str, omega: str,
                   orientation: str | None = None) -> tuple[slice | None, ...]:
    spans = tuple(field_span(msgtype, f + "_x", f + "_z") for f in (position, euler, velocity, omega))
    return (*spans, field_span(msgtype, orientation + "_x", orientation + "_w") if orientation else None)


_DECK = _motion_fields("skijump_interfaces/msg/DeckState", "position", "euler", "velocity", "angular_velocity",
                       "orientation")
_BODY = _motion_fields("skijump_interfaces/msg/AircraftState", "position_inertial", "euler_inertial",
                       "velocity_inertial", "angular_velocity")


def to_frame(q: tuple[float, float, float, float], v: Any) -> tuple[float, float, float]:
    """``R^T v``: the components in the rotated frame of a vector ``v`` given in the reference frame,
    for the rotation ``R`` of the unit quaternion ``q`` (x, y, z, w) (``v - 2w (u x v) + 2 u x (u x v)``)."""
    x, y, z, w = q
    vx, vy, vz = v
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx  # u x v
    dx, dy, dz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx  # u x (u x v)
    return vx - 2.0 * w * cx + 2.0 * dx, vy - 2.0 * w * cy + 2.0 * dy, vz - 2.0 * w * cz + 2.0 * dz


class Pose:
    """A frame's inertial pose and velocities, read from a step's message (``fields``: :data:`_DECK`
    or :data:`_BODY`)."""

    __slots__ = ("omega", "position", "q", "velocity")

    def __init__(self, msg: Any, fields: tuple[slice | None, ...]) -> None:
        pos, euler, vel, omega, orientation = fields
        self.position, self.velocity, self.omega = msg[pos], msg[vel], msg[omega]
        self.q = msg[orientation] if orientation is not None else euler_quaternion(*msg[euler])


def transform(t_ns: int, parent: str, child: str, origin: Any, q_xyzw: Any) -> Any:
    """``parent -> child``: the child's origin in the parent (m), the rotation (x, y, z, w) taking
    child components to parent components."""
    return TransformStamped(*divmod(t_ns, NS_PER_S), parent, child, *origin, *q_xyzw)


# /tf of every step: its two transforms' frame ids never change (a template each, after the count)
_TF_HEAD, _TF_POSES = element_templates(TFMessage.__msgtype__, *({"header_frame_id": WORLD_NED, "child_frame_id": child}
                                                                 for child in (CARRIER, BODY)))


def poses(t_ns: int, carrier: Pose, aircraft: Pose) -> bytes:
    """/tf: the inertial poses of S (``world_ned -> carrier_frd``) and B (``world_ned -> base_link_frd``),
    as CDR bytes (each transform: stamp, the child's origin, the rotation x, y, z, w)."""
    sec, nanosec = divmod(t_ns, NS_PER_S)
    to_carrier, to_body = _TF_POSES
    return (_TF_HEAD + to_carrier.encode(sec, nanosec, *carrier.position, *carrier.q)
            + to_body.encode(sec, nanosec, *aircraft.position, *aircraft.q))


# the odometry of each child frame: its frame ids and (zero) covariances are those of every step
ODOMETRY = {child: Template(Odometry.__msgtype__, header_frame_id=WORLD_NED, child_frame_id=child,
                            pose_covariance=NO_COVARIANCE, twist_covariance=NO_COVARIANCE) for child in (CARRIER, BODY)}


def odometry_values(t_ns: int, pose: Pose) -> tuple[Any, ...]:
    """An odometry's stamp, pose in ``world_ned`` and twist in the child frame (linear ``R^T v_I``,
    angular the frame's own), in the order of :data:`ODOMETRY`'s values."""
    return (*divmod(t_ns, NS_PER_S), *pose.position, *pose.q, *to_frame(pose.q, pose.velocity), *pose.omega)


def odometry(t_ns: int, child: str, pose: Pose) -> bytes:
    """Pose of ``child`` in ``world_ned``; twist in ``child`` (:func:`odometry_values`), as CDR bytes."""
    return ODOMETRY[child].encode(*odometry_values(t_ns, pose))


def carrier_pose(deck_state: Any) -> Pose:
    """The pose of S (``carrier_frd``) in a DeckState message."""
    return Pose(deck_state, _DECK)


def aircraft_pose(aircraft_state: Any) -> Pose:
    """The pose of B (``base_link_frd``) in an AircraftState message."""
    return Pose(aircraft_state, _BODY)


# -- markers -----------------------------------------------------------------------------------------
def _marker(t_ns: int, frame: str, ns: str, kind: int, points: Any, rgba: tuple[float, float, float, float],
            width: float = 1.0) -> Any:
    """A Marker (flat tuple) of ``points`` (``Point`` tuples, or any (x, y, z) sequences)."""
    r, g, b, a = rgba
    return _MARKER._replace(header_stamp_sec=t_ns // NS_PER_S, header_stamp_nanosec=t_ns % NS_PER_S,
                            header_frame_id=frame, ns=ns, type=kind, action=MARKER.ADD, pose_orientation_w=1.0,
                            scale_x=width, scale_y=width, scale_z=width, color_r=r, color_g=g, color_b=b, color_a=a,
                            frame_locked=True, points=tuple(p if type(p) is Point else Point._make(p) for p in points))


def deck_profile(deck: Deck) -> list[tuple[float, float]]:
    """(x_S, z_S) of the deck surface's outline from the stern edge to the lip: the flat deck, then
    :data:`RAMP_SEGMENTS` strips of the ramp (the deck model's own surface)."""
    xs = [deck.stern_x] + [deck.ramp_entry_x + (deck.lip_x - deck.ramp_entry_x) * i / RAMP_SEGMENTS
                           for i in range(RAMP_SEGMENTS + 1)]
    return [(x, deck.surface_z(x)) for x in xs]


def _band(profile: list[tuple[float, float]], half: float) -> list[tuple[float, float, float]]:
    """Triangles (3 points each) of a band of half-width ``half`` across y over an x-z profile."""
    tri: list[tuple[float, float, float]] = []
    for (x0, z0), (x1, z1) in zip(profile, profile[1:], strict=False):
        a, b, c, d = (x0, -half, z0), (x0, half, z0), (x1, half, z1), (x1, -half, z1)
        tri += [a, b, c, a, c, d]
    return tri


def aircraft_outline(length: float, span: float) -> list[tuple[float, float, float]]:
    """Triangles of a flat planform in B (c.m. at the origin): fuselage, wing and fin, m."""
    nose, tail = 0.55 * length, -0.45 * length  # proportions of a drawing, not of the airframe model
    half = 0.5 * span
    fus = 0.06 * length
    root_le, root_te, tip_x = 0.15 * length, -0.25 * length, -0.25 * length
    fin = (-0.30 * length, 0.0, 0.0), (tail, 0.0, 0.0), (tail, 0.0, -0.25 * length)
    return [(nose, 0.0, 0.0), (tail, -fus, 0.0), (tail, fus, 0.0),
            (root_le, 0.0, 0.0), (tip_x, half, 0.0), (root_te, 0.0, 0.0),
            (root_le, 0.0, 0.0), (root_te, 0.0, 0.0), (tip_x, -half, 0.0), *fin]


def scene_markers(t_ns: int, deck: Deck, deck_width: float, length: float, span: float) -> Any:
    """/scene/markers: deck surface (flat deck and ramp) and its outline in ``carrier_frd``, the
    aircraft in ``base_link_frd``."""
    prof = deck_profile(deck)
    half = 0.5 * deck_width
    outline = [(x, -half, z) for x, z in prof] + [(x, half, z) for x, z in reversed(prof)] + [(prof[0][0], -half, prof[0][1])]
    return MarkerArray((
        _marker(t_ns, CARRIER, "deck", MARKER.TRIANGLE_LIST, _band(prof[:2], half), (0.45, 0.47, 0.5, 1.0)),
        _marker(t_ns, CARRIER, "ramp", MARKER.TRIANGLE_LIST, _band(prof[1:], half), (0.75, 0.6, 0.3, 1.0)),
        _marker(t_ns, CARRIER, "deck_outline", MARKER.LINE_STRIP, outline, (1.0, 1.0, 1.0, 1.0), width=0.3),
        _marker(t_ns, BODY, "aircraft", MARKER.TRIANGLE_LIST, aircraft_outline(length, span), (0.2, 0.5, 0.9, 1.0)),
    ))  # fmt: skip


def trace_marker(t_ns: int, points_I: Any) -> Any:
    """/scene/trace: the c.m.'s positions so far (x, y, z each), in ``world_ned``."""
    return MarkerArray((_marker(t_ns, WORLD_NED, "trace", MARKER.LINE_STRIP, points_I, (1.0, 0.3, 0.2, 1.0), width=0.2),))


class SceneStream:
    """The standard messages of each step, in order: (topic, CDR bytes) pairs (:meth:`records`).

    Step 0 adds /tf_static and /scene/markers; every step /tf and the two odometries; every
    :data:`TRACE_PERIOD_S` (and the final step) /scene/trace with a point every such period.
    """

    TOPICS = (topics.TF_STATIC, topics.SCENE, topics.TF, topics.CARRIER_ODOM, topics.AIRCRAFT_ODOM, topics.TRACE)

    def __init__(self, scenario: Config, dt_ns: int) -> None:
        self.deck = Deck.from_config(scenario.deck)
        self.sizes = scene_sizes(scenario)
        self.trace_steps = max(1, round(TRACE_PERIOD_S * NS_PER_S / dt_ns))
        self.dt_ns = dt_ns
        self.trace: list[Any] = []  # built once each: a run's trace messages repeat every earlier point
        # step 0's markers, built here: the deck's surface comes from its compiled functions, whose
        # first call in a process loads numba (~0.4 s), which would otherwise fall in the run
        self.markers = scene_markers(0, self.deck, *self.sizes)

    def records(self, step: int, deck_state: Any, aircraft_state: Any, final: bool) -> list[tuple[str, bytes]]:
        """The standard messages of step ``step`` from its DeckState and AircraftState messages
        (flat tuples: :mod:`skijump.record.codec`), as (topic, CDR bytes)."""
        t_ns = step * self.dt_ns
        out: list[tuple[str, bytes]] = []
        if step == 0:
            out += [(topics.TF_STATIC, encode(static_transforms(t_ns))), (topics.SCENE, encode(self.markers))]
        carrier, aircraft = carrier_pose(deck_state), aircraft_pose(aircraft_state)
        out += [(topics.TF, poses(t_ns, carrier, aircraft)),
                (topics.CARRIER_ODOM, odometry(t_ns, CARRIER, carrier)), (topics.AIRCRAFT_ODOM, odometry(t_ns, BODY, aircraft))]
        if step % self.trace_steps == 0 or final:
            self.trace.append(Point._make(aircraft.position))
            out.append((topics.TRACE, encode(trace_marker(t_ns, self.trace))))
        return out
