"""The run's state as standard ROS 2 messages: /tf, /tf_static, nav_msgs/Odometry, visualization markers.

Pure functions of the step's records (``skijump.models.states``), so the recorder of a distributed
run and the in-process runner derive the same messages from the same data (:class:`SceneStream`).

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

The messages of every step (/tf and the odometries) are flat tuples (:mod:`skijump.record.codec`,
built by position), the few others rosbags' classes; :func:`skijump.record.messages.to_cdr` encodes both.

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

import numpy as np

from skijump.models.deck import Deck
from skijump.models.frames import euler_to_matrix, matrix_to_quat
from skijump.models.states import AircraftState, CarrierState
from skijump.nodes import topics
from skijump.params import Config, Number, Section, load_data_file
from skijump.record.codec import flat_type
from skijump.record.messages import default_message, message_type, point, time_msg, vector3
from skijump.units import NS_PER_S

Header, Point = message_type("std_msgs/msg/Header"), message_type("geometry_msgs/msg/Point")
TransformStamped, TFMessage = flat_type("geometry_msgs/msg/TransformStamped"), flat_type("tf2_msgs/msg/TFMessage")
Odometry = flat_type("nav_msgs/msg/Odometry")
NO_COVARIANCE = (0.0,) * 36  # an odometry's covariances: the simulation's state is exact
ColorRGBA, Marker = message_type("std_msgs/msg/ColorRGBA"), message_type("visualization_msgs/msg/Marker")
MarkerArray = message_type("visualization_msgs/msg/MarkerArray")

WORLD, WORLD_NED, CARRIER, BODY, BASE_LINK = "world", "world_ned", "carrier_frd", "base_link_frd", "base_link"
PARENT = {WORLD_NED: WORLD, CARRIER: WORLD_NED, BODY: WORLD_NED, BASE_LINK: BODY}
"""The frame tree: child -> parent."""

# w, x, y, z of the fixed rotations: NED -> ENU (x <-> y, z -> -z: 180 deg about (1, 1, 0)/sqrt 2)
# and FRD -> FLU (180 deg about x)
_HALF = math.sqrt(0.5)
NED_TO_ENU = (0.0, _HALF, _HALF, 0.0)
FRD_TO_FLU = (0.0, 1.0, 0.0, 0.0)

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


def _xyzw(q: Any) -> tuple[float, float, float, float]:
    """A quaternion (w, x, y, z) in a message's order of fields (x, y, z, w)."""
    return float(q[1]), float(q[2]), float(q[3]), float(q[0])


def transform(t_ns: int, parent: str, child: str, origin: Any, q_wxyz: Any) -> Any:
    """``parent -> child``: the child's origin in the parent (m), the rotation (w, x, y, z) taking
    child components to parent components."""
    return TransformStamped(*divmod(t_ns, NS_PER_S), parent, child, float(origin[0]), float(origin[1]), float(origin[2]),
                            *_xyzw(q_wxyz))


def static_transforms(t_ns: int) -> Any:
    """/tf_static: ``world -> world_ned`` (NED to ENU) and ``base_link_frd -> base_link`` (FRD to FLU)."""
    return TFMessage((transform(t_ns, WORLD, WORLD_NED, (0.0, 0.0, 0.0), NED_TO_ENU),
                      transform(t_ns, BODY, BASE_LINK, (0.0, 0.0, 0.0), FRD_TO_FLU)))


def _R(euler: Any) -> np.ndarray:
    return euler_to_matrix(float(euler[0]), float(euler[1]), float(euler[2]))


def poses(t_ns: int, carrier: CarrierState, aircraft: AircraftState) -> Any:
    """/tf: the inertial poses of S (``world_ned -> carrier_frd``) and B (``world_ned -> base_link_frd``)."""
    return TFMessage((transform(t_ns, WORLD_NED, CARRIER, carrier.position_I, matrix_to_quat(_R(carrier.euler))),
                      transform(t_ns, WORLD_NED, BODY, aircraft.position_I, matrix_to_quat(_R(aircraft.euler_I)))))


def odometry(t_ns: int, child: str, position_I: Any, euler: Any, velocity_I: Any, omega: Any) -> Any:
    """Pose of ``child`` in ``world_ned``; twist in ``child`` (linear ``R^T v_I``, angular ``omega``)."""
    R = _R(euler)
    linear = R.T @ np.asarray(velocity_I, dtype=float)
    return Odometry(*divmod(t_ns, NS_PER_S), WORLD_NED, child, *np.asarray(position_I, dtype=float)[:3].tolist(),
                    *_xyzw(matrix_to_quat(R)), NO_COVARIANCE, *linear.tolist(),
                    *np.asarray(omega, dtype=float)[:3].tolist(), NO_COVARIANCE)


def carrier_odometry(t_ns: int, c: CarrierState) -> Any:
    return odometry(t_ns, CARRIER, c.position_I, c.euler, c.velocity_I, c.omega_S)


def aircraft_odometry(t_ns: int, a: AircraftState) -> Any:
    return odometry(t_ns, BODY, a.position_I, a.euler_I, a.velocity_I, a.omega_B)


# -- markers -----------------------------------------------------------------------------------------
def _marker(t_ns: int, frame: str, ns: str, kind: int, points: list[Any], rgba: tuple[float, float, float, float],
            width: float = 1.0) -> Any:
    m = default_message(Marker.__msgtype__)
    m.ns, m.id, m.type, m.action, m.frame_locked = ns, 0, kind, Marker.ADD, True
    m.header = Header(stamp=time_msg(t_ns), frame_id=frame)
    m.pose.orientation.w = 1.0
    m.scale = vector3((width, width, width))
    m.color = ColorRGBA(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])
    m.points = [p if isinstance(p, Point) else point(p) for p in points]
    return m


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
    return MarkerArray(markers=[
        _marker(t_ns, CARRIER, "deck", Marker.TRIANGLE_LIST, _band(prof[:2], half), (0.45, 0.47, 0.5, 1.0)),
        _marker(t_ns, CARRIER, "ramp", Marker.TRIANGLE_LIST, _band(prof[1:], half), (0.75, 0.6, 0.3, 1.0)),
        _marker(t_ns, CARRIER, "deck_outline", Marker.LINE_STRIP, outline, (1.0, 1.0, 1.0, 1.0), width=0.3),
        _marker(t_ns, BODY, "aircraft", Marker.TRIANGLE_LIST, aircraft_outline(length, span), (0.2, 0.5, 0.9, 1.0)),
    ])  # fmt: skip


def trace_marker(t_ns: int, points_I: list[Any]) -> Any:
    """/scene/trace: the c.m.'s positions so far, in ``world_ned`` (``Point`` messages are taken as they are)."""
    return MarkerArray(markers=[_marker(t_ns, WORLD_NED, "trace", Marker.LINE_STRIP, points_I, (1.0, 0.3, 0.2, 1.0), width=0.2)])


class SceneStream:
    """The standard messages of each step, in order: (topic, message) pairs.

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

    def messages(self, step: int, carrier: CarrierState, aircraft: AircraftState, final: bool) -> list[tuple[str, Any]]:
        t_ns = step * self.dt_ns
        out: list[tuple[str, Any]] = []
        if step == 0:
            out += [(topics.TF_STATIC, static_transforms(t_ns)), (topics.SCENE, scene_markers(t_ns, self.deck, *self.sizes))]
        out += [(topics.TF, poses(t_ns, carrier, aircraft)), (topics.CARRIER_ODOM, carrier_odometry(t_ns, carrier)),
                (topics.AIRCRAFT_ODOM, aircraft_odometry(t_ns, aircraft))]
        if step % self.trace_steps == 0 or final:
            self.trace.append(point(aircraft.position_I))
            out.append((topics.TRACE, trace_marker(t_ns, self.trace)))
        return out
