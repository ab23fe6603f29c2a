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
from skijump.nodes.auth import Signer, canonical, read_key, tag, write_key
from skijump.nodes.convert import command_from_msg, enum_problem
from skijump.record import codec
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


def _as_flat(msg, msgtype: str):
    """An rclpy message as the flat tuple a node signs (run id and tag empty)."""
    return codec.decode(serialize_message(msg), msgtype)._replace(run_id="", auth="")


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


def _signed_types() -> list[str]:
    return sorted({s.msgtype for s in STREAMS} | {"skijump_interfaces/msg/Tick", "skijump_interfaces/msg/StepAck",
                                                  "skijump_interfaces/msg/ClockStatus"})  # fmt: skip


def _random_messages(rng: random.Random, count: int = 20):
    for msgtype in _signed_types():
        for _ in range(count):
            msg = _random_fill(message_class(msgtype)(), rng)
            if msgtype.endswith("GearState"):
                msg.legs = [_random_fill(GearLeg(), rng) for _ in range(3)]  # nose, right, left
            yield msgtype, msg


def test_signed_bytes_are_rosbags_encoding_of_the_signed_message_and_verify_as_bytes_and_decoded() -> None:
    # a node publishes signed_cdr's bytes; they must be exactly what rosbags encodes for the message
    # with its tag (readers of any library decode them), and the tag must verify on the bytes as
    # they came (the fast path) and on the message decoded from them (the path for other encoders)
    rng = random.Random(7)
    signer = Signer(KEY, "run-a")
    for msgtype, msg in _random_messages(rng):
        data = signer.signed_cdr("/t", _as_flat(msg, msgtype))
        signed = signer.sign("/t", _as_rosbags(msg, msgtype))
        assert data == bytes(typestore().serialize_cdr(signed, msgtype)), msgtype
        decoded = typestore().deserialize_cdr(data, msgtype)
        assert decoded.auth == signed.auth and signer.problem("/t", decoded, data) is None, msgtype
        assert signer.problem("/t", decoded) is None, msgtype
        flat = codec.decode(data, msgtype)  # as a node reads it
        assert signer.problem("/t", flat, data) is None and signer.problem("/t", flat) is None, msgtype
        assert signer.problem("/t", signer.sign("/t", msg)) is None, msgtype  # an rclpy message signed alike


def test_a_nodes_bytes_verify_as_they_are_even_padded_by_the_transport(monkeypatch: pytest.MonkeyPatch) -> None:
    # the reader of a node's bytes must not encode anything (the point of the fast path): with the
    # canonical encoding disabled, the bytes as published verify, and so do they with the 1-3 zeros
    # Fast DDS appends between processes to make a payload a multiple of 4 bytes (353 -> 356 seen)
    from skijump.nodes import auth

    signer = Signer(KEY, "run-a")
    msgtype = "skijump_interfaces/msg/AircraftState"
    data = signer.signed_cdr("/aircraft/state", _as_flat(_state(), msgtype))
    msg = codec.decode(data, msgtype)

    def encode_nothing(_msg: Any) -> bytes:
        raise AssertionError("the tag was checked by encoding the message")

    monkeypatch.setattr(auth, "canonical", encode_nothing)
    for pad in range(4):
        assert signer.problem("/aircraft/state", msg, data + bytes(pad)) is None, pad


@pytest.mark.parametrize("key", [KEY, None])
def test_bytes_cut_for_the_bag_are_rosbags_encoding_of_the_message_without_run_id_and_tag(key: bytes | None) -> None:
    # the recorder writes these instead of encoding the message again: they must be exactly the
    # bytes the in-process run writes (rosbags' encoding with run_id and auth empty), for every
    # signed type and with the transport's padding; bytes of another run, or with another tag, are not cut
    rng = random.Random(11)
    signer = Signer(key, "0123456789abcdef")  # a run id as the clock makes them (16 hex digits)
    for msgtype, msg in _random_messages(rng, 5):
        data = signer.signed_cdr("/t", _as_flat(msg, msgtype))
        auth = typestore().deserialize_cdr(data, msgtype).auth
        plain = _as_rosbags(msg, msgtype)
        plain.run_id = plain.auth = ""
        expected = bytes(typestore().serialize_cdr(plain, msgtype))
        for pad in range(4):
            assert signer.unsigned_cdr(data + bytes(pad), auth) == expected, (msgtype, pad)
        assert Signer(key, "fedcba9876543210").unsigned_cdr(data, auth) is None
        if key is not None:
            assert signer.unsigned_cdr(data, "0" * 64) is None


def test_a_changed_byte_verifies_only_when_the_message_is_the_same() -> None:
    # the tag covers the field values: a change of any byte before it that changes the decoded
    # message is refused; one that does not (a padding byte, the encapsulation header's options)
    # is the same message, and verifies
    signer = Signer(KEY, "run-a")
    msgtype = "skijump_interfaces/msg/AircraftState"
    data = signer.signed_cdr("/aircraft/state", _as_flat(_state(), msgtype))
    original = codec.decode(data, msgtype)
    same = 0
    for i in range(len(data) - 69):
        forged = bytearray(data)
        forged[i] ^= 0x01
        try:
            msg = codec.decode(bytes(forged), msgtype)
        except codec.MalformedMessage:  # not a message any more (a length or the header): a reader drops it as such
            continue
        why = signer.problem("/aircraft/state", msg, bytes(forged))
        if msg == original:
            same += 1
            assert why is None, i
        else:
            assert why is not None, i
    assert same >= 2  # the options bytes at least: both branches ran


def test_rclpy_serialized_bytes_verify_through_the_decoded_message() -> None:
    # a console signs an rclpy message and rclpy serializes it (padding as it finds it): the tag is
    # over the canonical encoding, so it verifies whatever the padding bytes are
    signer = Signer(KEY, "run-a")
    msg = signer.sign("/aircraft/state", _state())
    data = bytearray(serialize_message(msg))
    # a padding byte: after the 4-byte header, stamp 8, frame_id's length 4 and "carrier" with its
    # NUL 8 come to 20; the step (uint64) is aligned to 24
    data[4 + 20] ^= 0xFF
    decoded = typestore().deserialize_cdr(bytes(data), "skijump_interfaces/msg/AircraftState")
    assert decoded == _as_rosbags(msg, "skijump_interfaces/msg/AircraftState")
    assert signer.problem("/aircraft/state", decoded, bytes(data)) is None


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


def test_tags_are_hmac_sha256_of_the_topic_and_the_encoding() -> None:
    # the keyed hash states are computed once per key and topic: the tags must stay those of the
    # standard HMAC (docs/security.md), for keys shorter and longer than SHA-256's 64-byte block
    import hashlib
    import hmac

    from skijump.nodes.auth import _Mac

    rng = random.Random(5)
    for key_len in (1, 32, 64, 65, 200):
        key = rng.randbytes(key_len)
        mac = _Mac(key)
        for _ in range(20):
            topic, encoded = rng.choice(("/a", "/aircraft/state", "/t")), rng.randbytes(rng.randrange(0, 500))
            assert mac(topic, encoded) == hmac.new(key, topic.encode() + b"\0" + encoded, hashlib.sha256).hexdigest()


def test_signing_refuses_a_message_that_has_a_run_id_or_a_tag_already() -> None:
    # signed_cdr puts the run id in place of an empty one: a message with ids is a caller's mistake
    signer = Signer(KEY, "run-a")
    flat = _as_flat(_state(), "skijump_interfaces/msg/AircraftState")
    for ids in ({"run_id": "run-a"}, {"auth": "0" * 64}):
        with pytest.raises(ValueError, match="has a run id or a tag already"):
            signer.signed_cdr("/aircraft/state", flat._replace(**ids))


def test_prepare_builds_the_protocol_encoders_before_their_first_use() -> None:
    """A node prepares the protocol's types before the run (their encoders are generated on the
    first encoding, which would otherwise fall in the run's first steps): after prepare, signing
    one generates nothing more."""
    from skijump_interfaces.msg import ClockStatus, StepAck, Tick

    from skijump.nodes.auth import prepare

    cache = typestore().cache
    names = {f"skijump_interfaces/msg/{c.__name__}" for c in (Tick, StepAck, ClockStatus)}
    for name in names:  # as in a new process (another test may have encoded them)
        cache.pop(name, None)
    prepare(Tick, StepAck, ClockStatus)
    assert names <= set(cache)
    before = dict(cache)
    Signer(KEY, "0123456789abcdef").sign("/lockstep/ack", StepAck(participant="aircraft", step=3))
    assert cache == before
