"""Run keys and message tags (skijump.nodes.auth), and the enumeration checks of convert."""

from __future__ import annotations

import os
import random
import stat
from pathlib import Path
from typing import Any

import pytest
from rclpy.serialization import serialize_message
from skijump_interfaces.msg import AircraftState, GearLeg, GearState, LaunchCommand

from skijump.errors import ConfigError, LockstepError
from skijump.nodes.auth import Signer, canonical, read_key, tag, walk, write_key
from skijump.nodes.convert import command_from_msg, enum_problem
from skijump.record.bag import typestore
from skijump.record.steptable import STREAMS, message_class

KEY = bytes(range(32))


def _state() -> AircraftState:
    m = AircraftState(step=672, phase=1, airspeed=71.25, alpha=0.1, ready=True, event_count=1)
    m.header.frame_id = "carrier"
    m.header.stamp.sec, m.header.stamp.nanosec = 6, 720_000_000
    return m


def _as_rosbags(msg, msgtype: str):
    return typestore().deserialize_cdr(serialize_message(msg), msgtype)


def test_the_canonical_encoding_is_the_same_for_rclpy_and_rosbags_messages() -> None:
    # the recorder verifies rosbags-decoded messages that participants signed as rclpy messages
    gear = GearState(step=3, legs=[GearLeg(name=n, stroke=0.1 * i, contact=i == 1) for i, n in enumerate(("nose", "right", "left"))])
    for msg, msgtype in ((_state(), "skijump_interfaces/msg/AircraftState"), (gear, "skijump_interfaces/msg/GearState")):
        assert canonical(msg) == canonical(_as_rosbags(msg, msgtype))


def _random_fill(msg: Any, rng: random.Random) -> Any:
    """Every scalar field of an rclpy message (nested ones included) set to a random value of its type."""
    for name, kind in msg.get_fields_and_field_types().items():
        value = getattr(msg, name)
        if kind == "boolean":
            setattr(msg, name, rng.random() < 0.5)
        elif kind in ("double", "float"):
            setattr(msg, name, rng.uniform(-1e6, 1e6))
        elif kind.startswith(("uint", "int", "octet")):
            setattr(msg, name, rng.randrange(0, 200))
        elif kind == "string":
            setattr(msg, name, "".join(rng.choice("abcé ;:{") for _ in range(rng.randrange(0, 9))))
        elif hasattr(value, "get_fields_and_field_types"):
            _random_fill(value, rng)
    return msg


def test_the_compiled_canonical_encoding_gives_the_bytes_of_the_walk() -> None:
    # the generated per-class encoder (canonical) against the definition (walk), on random messages
    # of every signed type, rclpy and rosbags alike, so no tag changes
    rng = random.Random(7)
    types = sorted({s.msgtype for s in STREAMS} | {"skijump_interfaces/msg/Tick", "skijump_interfaces/msg/StepAck",
                                                   "skijump_interfaces/msg/ClockStatus"})  # fmt: skip
    for msgtype in types:
        for _ in range(20):
            msg = _random_fill(message_class(msgtype)(), rng)
            if msgtype.endswith("GearState"):
                msg.legs = [_random_fill(GearLeg(), rng) for _ in range(3)]  # nose, right, left
            assert canonical(msg) == walk(msg), msgtype
            assert canonical(_as_rosbags(msg, msgtype)) == walk(msg), msgtype


def test_a_signed_message_verifies_and_any_change_or_another_run_does_not() -> None:
    signer = Signer(KEY, "run-a")
    msg = signer.sign("/aircraft/state", _state())
    assert len(msg.auth) == 64 and signer.problem("/aircraft/state", msg) is None
    assert signer.problem("/aircraft/state", _as_rosbags(msg, "skijump_interfaces/msg/AircraftState")) is None
    assert "does not verify" in signer.problem("/aircraft/gear", msg)  # the topic is part of the tag
    for field, value in (("step", 500), ("airspeed", 71.250000001), ("phase", 2)):
        forged = _state()
        forged.run_id, forged.auth = msg.run_id, msg.auth
        setattr(forged, field, value)
        assert "does not verify" in signer.problem("/aircraft/state", forged), field
    assert "another run" in Signer(KEY, "run-b").problem("/aircraft/state", msg)  # a replay into another run
    assert "does not verify" in Signer(bytes(32), "run-a").problem("/aircraft/state", msg)  # another key
    assert tag(KEY, "/t", msg) == tag(KEY, "/t", msg)  # deterministic (no padding bytes in it)


def test_without_a_key_only_the_run_id_is_checked() -> None:
    signer = Signer(None, "run-a")
    msg = signer.sign("/aircraft/state", _state())
    assert msg.auth == "" and signer.problem("/aircraft/state", msg) is None
    assert "another run" in Signer(None, "run-b").problem("/aircraft/state", msg)


def test_key_files_are_created_0600_and_refused_when_others_can_read_them(tmp_path: Path) -> None:
    path = write_key(tmp_path / "run.key")
    assert stat.S_IMODE(path.stat().st_mode) == 0o600 and len(read_key(path)) == 32
    with pytest.raises(FileExistsError):
        write_key(path)  # never overwritten
    os.chmod(path, 0o644)
    with pytest.raises(ConfigError, match="is accessible by others \\(mode 644\\); chmod 600 it"):
        read_key(path)
    bad = tmp_path / "bad.key"
    bad.write_text("not hex\n")
    bad.chmod(0o600)
    with pytest.raises(ConfigError, match="does not hold a key"):
        read_key(bad)


def test_out_of_range_enumerations_are_named_never_an_index_error() -> None:
    cmd = LaunchCommand(step=1, action=200)
    assert enum_problem(cmd) == "LaunchCommand.action 200 is out of range (allowed: 0 none, 1 launch, 2 hold, 3 abort)"
    assert enum_problem(_as_rosbags(cmd, "skijump_interfaces/msg/LaunchCommand")) == enum_problem(cmd)
    assert enum_problem(LaunchCommand(step=1, action=1, source=7)).startswith("LaunchCommand.source 7 is out of range")
    assert enum_problem(AircraftState(phase=4)).startswith("AircraftState.phase 4 is out of range")
    assert enum_problem(LaunchCommand(step=1, action=3, source=1)) is None
    with pytest.raises(LockstepError, match="LaunchCommand.action 200 is out of range"):
        command_from_msg(cmd, 0.0)
