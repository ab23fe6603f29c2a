"""The standard interfaces: tf2_msgs built with Jazzy's type hash, REP 103 frames, odometry,
markers from the deck model, the bag's types, hashes and QoS, and the Foxglove live view."""

from __future__ import annotations

import asyncio
import json
import math
import threading
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from foxglove_client import receive_tf
from skijump.models.deck import Deck
from skijump.models.frames import euler_to_matrix, matrix_to_quat
from skijump.models.states import AircraftState, CarrierState
from skijump.nodes import standard_msgs as S
from skijump.nodes.convert import aircraft_to_msg, carrier_to_msg
from skijump.record.live import LiveView
from skijump.record.messages import from_cdr, to_cdr
from skijump.sim.scenario import validate_scenario
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]

# RIHS01 hash of tf2_msgs/msg/TFMessage in ROS 2 Jazzy. Where it comes from: the hash rosbags computes
# for its ROS2_JAZZY type store (rosbags 0.11.9 in setup/requirements.lock, whose store is generated
# from the Jazzy release's interface packages; recomputed below), and the value a Jazzy graph
# announces for /tf in its rmw_zenoh liveliness tokens
# ("tf2_msgs::msg::dds_::TFMessage_/RIHS01_e369d0f0...", as published in rmw_zenoh examples).
JAZZY_TFMESSAGE_HASH = "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087"


def test_the_built_tf2_msgs_has_jazzys_type_hash() -> None:
    from rosbags.typesys import Stores, get_typestore

    built = json.loads((ROOT / "ros2_ws" / "install" / "share" / "tf2_msgs" / "msg" / "TFMessage.json").read_text())
    hashes = {h["type_name"]: h["hash_string"] for h in built["type_hashes"]}
    assert hashes["tf2_msgs/msg/TFMessage"] == JAZZY_TFMESSAGE_HASH
    assert get_typestore(Stores.ROS2_JAZZY).hash_rihs01("tf2_msgs/msg/TFMessage") == JAZZY_TFMESSAGE_HASH
    from tf2_msgs.msg import TFMessage  # the generated Python package imports (rclpy can publish it)

    assert TFMessage().transforms == []


def rotate(q, v) -> np.ndarray:
    """v rotated by the unit quaternion q (a geometry_msgs Quaternion): v + 2w (u x v) + 2 u x (u x v)."""
    u, w, v = np.array([q.x, q.y, q.z]), q.w, np.asarray(v, dtype=float)
    return v + 2.0 * w * np.cross(u, v) + 2.0 * np.cross(u, np.cross(u, v))


def carrier_state(position, euler, velocity=(0.0, 0.0, 0.0), omega=(0.0, 0.0, 0.0)) -> Any:
    """The DeckState message of a carrier at ``position`` with ``euler`` (rad), moving."""
    z, e = np.zeros(3), np.array(euler, float)
    return carrier_to_msg(CarrierState(0.0, np.array(position, float), np.array(velocity, float), z, e, z,
                                       np.array(omega, float), z, euler_to_matrix(*e)), 0)


def nested(msg):
    """A flat tuple as rosbags' message (attribute access like the ROS message's), through its bytes."""
    return from_cdr(to_cdr(msg), msg.__msgtype__)


def aircraft_state(position, euler, velocity=(0.0, 0.0, 0.0)) -> Any:
    """The AircraftState message of an airborne aircraft at ``position`` with ``euler`` (rad)."""
    z = np.zeros(3)
    return aircraft_to_msg(AircraftState(0.0, "airborne", z, z, z, np.array(position, float), np.array(velocity, float),
                                         np.array(euler, float), z, 0.0, 0.0, 0.0, 0.0, 1.0, math.nan, 20.0, False), 0)


def test_a_known_pose_maps_to_the_published_transform_rep103() -> None:
    """The carrier 10 deg bow up, 3 deg starboard down, at (100, 5, -2) m in I: the transform's bow
    axis points up in the ENU ``world`` (z > 0), its starboard axis down, its origin at the state's."""
    th, ph = math.radians(10.0), math.radians(3.0)
    c = carrier_state((100.0, 5.0, -2.0), (ph, th, 0.0))
    a = aircraft_state((50.0, 0.0, -30.0), (0.0, 0.0, 0.0))
    poses = from_cdr(S.poses(0, S.carrier_pose(c), S.aircraft_pose(a)), "tf2_msgs/msg/TFMessage")  # the bytes a bag records
    both = poses.transforms + nested(S.static_transforms(0)).transforms
    tf = {t.child_frame_id: t for t in both}
    assert {k: t.header.frame_id for k, t in tf.items()} == S.PARENT
    deck = tf[S.CARRIER].transform
    assert (deck.translation.x, deck.translation.y, deck.translation.z) == (100.0, 5.0, -2.0)
    # bow (x_S) in I (north-east-down): pitch up means a negative z component (tolerance: float64 rounding)
    np.testing.assert_allclose(rotate(deck.rotation, (1, 0, 0)), (math.cos(th), 0.0, -math.sin(th)), atol=1e-12)
    # starboard (y_S) rolled down by phi, then pitched: Ry(theta) (0, cos phi, sin phi), its z (down) > 0
    np.testing.assert_allclose(rotate(deck.rotation, (0, 1, 0)),
                               (math.sin(ph) * math.sin(th), math.cos(ph), math.sin(ph) * math.cos(th)), atol=1e-12)
    # world_ned -> world (ENU): north is ENU y, east ENU x, down -z; so the bow points up in world
    enu = tf[S.WORLD_NED].transform.rotation
    np.testing.assert_allclose(rotate(enu, rotate(deck.rotation, (1, 0, 0))), (0.0, math.cos(th), math.sin(th)), atol=1e-12)
    # base_link (FLU) of a level aircraft: x forward = north, y left = west (-x ENU), z up
    body, flu = tf[S.BODY].transform.rotation, tf[S.BASE_LINK].transform.rotation
    to_world = [rotate(enu, rotate(body, rotate(flu, e))) for e in np.eye(3)]
    np.testing.assert_allclose(to_world, [(0, 1, 0), (-1, 0, 0), (0, 0, 1)], atol=1e-12)


def test_odometry_twist_is_in_the_child_frame() -> None:
    """Yawed 90 deg (bow east) and moving north at 10 m/s: in S that is 10 m/s to port (-y_S)."""
    c = carrier_state((0.0, 0.0, 0.0), (0.0, 0.0, math.pi / 2), velocity=(10.0, 0.0, 0.0), omega=(0.0, 0.01, 0.0))
    m = from_cdr(S.odometry(5, S.CARRIER, S.carrier_pose(c)), "nav_msgs/msg/Odometry")  # the bytes a bag records
    assert (m.header.frame_id, m.child_frame_id) == (S.WORLD_NED, S.CARRIER)
    lin = m.twist.twist.linear
    np.testing.assert_allclose((lin.x, lin.y, lin.z), (0.0, -10.0, 0.0), atol=1e-12)
    assert m.twist.twist.angular.y == 0.01
    np.testing.assert_allclose(rotate(m.pose.pose.orientation, (1, 0, 0)), (0, 1, 0), atol=1e-12)


def test_the_quaternion_of_the_euler_angles_is_the_models_rotation() -> None:
    """``euler_quaternion`` against the models' own rotation (``euler_to_matrix``, then Shepperd's
    ``matrix_to_quat``, both independent of it), and ``to_frame`` against ``R^T v``, over random
    attitudes, gimbal lock's neighbourhood included. Tolerance: a few float64 roundings."""
    rng = np.random.default_rng(7)
    angles = np.vstack([rng.uniform(-np.pi, np.pi, (400, 3)), [[0.3, np.pi / 2 - 1e-9, -2.0], [0.0, 0.0, np.pi]]])
    for phi, theta, psi in angles:
        x, y, z, w = S.euler_quaternion(phi, theta, psi)
        R = euler_to_matrix(phi, theta, psi)
        assert w >= 0.0 and abs(x * x + y * y + z * z + w * w - 1.0) < 1e-15
        np.testing.assert_allclose((w, x, y, z), matrix_to_quat(R), atol=1e-15)
        v = rng.normal(size=3) * 30.0
        np.testing.assert_allclose(S.to_frame((x, y, z, w), v), R.T @ v, atol=1e-13)


def test_the_ramp_markers_follow_the_deck_model(calm) -> None:
    """The ramp surface's lip stands L tan(theta_e / 2) above the flat deck (circular arc of
    horizontal length L tangent to the deck: R (1 - cos theta) with R = L / sin theta)."""
    deck = Deck.from_config(calm.deck)
    markers = {m.ns: m for m in nested(S.scene_markers(0, deck, *S.scene_sizes(calm))).markers}
    ramp = markers["ramp"]
    assert ramp.header.frame_id == S.CARRIER and len(ramp.points) % 3 == 0
    heights = [deck.flat_z - p.z for p in ramp.points]
    L, th = calm.deck.ramp_length_m, math.radians(calm.deck.exit_angle_deg)
    assert max(heights) == pytest.approx(L * math.tan(th / 2), rel=1e-12)  # float rounding only
    xs = [p.x for p in markers["deck"].points + ramp.points]
    assert (min(xs), max(xs)) == pytest.approx((calm.deck.lip_x_m - calm.deck.deck_length_m, calm.deck.lip_x_m))
    assert markers["aircraft"].header.frame_id == S.BODY


@pytest.fixture(scope="module")
def calm():
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text(encoding="utf-8"))
    doc["sim"]["end_time_s"] = 1.0
    return validate_scenario(doc)


@pytest.fixture(scope="module")
def bag(tmp_path_factory, calm) -> Path:
    path = tmp_path_factory.mktemp("std") / "bag"
    run_in_process(calm, path)
    return path


def test_the_bag_holds_the_standard_topics_with_types_hashes_and_qos(bag: Path) -> None:
    from rosbags.typesys import Stores, get_typestore

    jazzy = get_typestore(Stores.ROS2_JAZZY)
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["ros_distro"] == "jazzy"
    topics = {t["topic_metadata"]["name"]: t for t in info["topics_with_message_count"]}
    want = {"/tf": "tf2_msgs/msg/TFMessage", "/tf_static": "tf2_msgs/msg/TFMessage", "/carrier/odom": "nav_msgs/msg/Odometry",
            "/aircraft/odom": "nav_msgs/msg/Odometry", "/scene/markers": "visualization_msgs/msg/MarkerArray"}
    for name, msgtype in want.items():
        meta = topics[name]["topic_metadata"]
        assert meta["type"] == msgtype
        assert meta["type_description_hash"] == jazzy.hash_rihs01(msgtype)
    assert topics["/tf"]["topic_metadata"]["type_description_hash"] == JAZZY_TFMESSAGE_HASH
    assert (topics["/tf_static"]["message_count"], topics["/scene/markers"]["message_count"]) == (1, 1)
    assert topics["/tf"]["message_count"] == topics["/aircraft/state"]["message_count"]
    # offered QoS as rosbag2 (Jazzy, metadata version 9) writes them: a list of profiles
    static = topics["/tf_static"]["topic_metadata"]["offered_qos_profiles"]
    assert [(q["reliability"], q["durability"], q["history"], q["depth"]) for q in static] == [
        ("reliable", "transient_local", "keep_last", 1)]
    assert static[0]["deadline"] == {"sec": 9223372036, "nsec": 854775807}  # rmw's "infinite"
    clock = topics["/clock"]["topic_metadata"]["offered_qos_profiles"]
    assert [(q["reliability"], q["durability"]) for q in clock] == [("reliable", "volatile")]
    assert all(t["topic_metadata"]["offered_qos_profiles"] for t in topics.values())


def test_an_independent_mcap_reader_finds_the_frame_tree(bag: Path) -> None:
    """The mcap library's own ROS 2 decoder (not rosbags, not rclpy) reads /tf and /tf_static."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    parents: dict[str, str] = {}
    with next(bag.glob("*.mcap")).open("rb") as f:
        for _, channel, _, msg in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages(topics=["/tf", "/tf_static"]):
            for t in msg.transforms:
                parents[t.child_frame_id] = t.header.frame_id
            assert channel.metadata.get("offered_qos_profiles")
    assert parents == {"world_ned": "world", "carrier_frd": "world_ned", "base_link_frd": "world_ned", "base_link": "base_link_frd"}


def test_a_websocket_client_receives_tf_during_a_run(tmp_path: Path, calm) -> None:
    from rosbags.typesys import Stores, get_typestore

    live = LiveView("127.0.0.1", 0)
    try:
        started = threading.Event()
        box: list = []
        client = threading.Thread(target=lambda: box.append(asyncio.run(receive_tf(live.url, started, 5))))
        client.start()
        assert started.wait(30)
        run_in_process(calm, tmp_path / "bag", live=live)
        client.join(60)
    finally:
        live.close()
    got = box[0]
    dt_ns = round(calm.sim.dt_s * 1e9)
    assert [t for t, _ in got] == [k * dt_ns for k in range(5)]  # /tf of steps 0..4, in order
    msg = get_typestore(Stores.ROS2_JAZZY).deserialize_cdr(got[0][1], "tf2_msgs/msg/TFMessage")
    assert [t.child_frame_id for t in msg.transforms] == [S.CARRIER, S.BODY]
