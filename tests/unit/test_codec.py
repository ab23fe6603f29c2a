"""Flat tuples and their CDR bytes (skijump.record.codec) against rosbags' encoder and decoder, and
the record conversions (skijump.nodes.convert) through them, on a real run's records."""

from __future__ import annotations

import math
import random
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from skijump.errors import SkijumpError
from skijump.nodes.convert import FROM_MSG, stream_messages
from skijump.record import codec
from skijump.record.bag import typestore
from skijump.record.messages import message_type, to_cdr
from skijump.record.steptable import BUNDLE_TYPE, CLOCK_TYPE, DERIVED, STREAMS, TICK_TYPE
from skijump.sim.runner import run
from skijump.sim.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
_IF = "skijump_interfaces/msg/"
# every type the nodes exchange or a bag records, and standard ones with fixed arrays and nesting
TYPES = sorted({s.msgtype for s in STREAMS} | {TICK_TYPE, CLOCK_TYPE, BUNDLE_TYPE, _IF + "StepAck", _IF + "ClockStatus"}
               | set(DERIVED.values()) | {"sensor_msgs/msg/Imu", "sensor_msgs/msg/Joy"})  # fmt: skip
_NUMPY = {"float64": np.float64, "float32": np.float32, "uint32": np.uint32, "int32": np.int32, "uint8": np.uint8,
          "char": np.uint8, "byte": np.uint8, "int8": np.int8, "uint16": np.uint16, "int16": np.int16,
          "uint64": np.uint64, "int64": np.int64, "bool": np.bool_}  # fmt: skip


def _base(kind: str, rng: random.Random) -> Any:
    if kind == "bool":
        return rng.random() < 0.5
    if kind == "string":
        return "".join(rng.choice("abé🙂 ;\\{") for _ in range(rng.randrange(0, 9)))
    if kind.startswith("float"):
        v = rng.choice([0.0, -0.0, math.inf, -math.inf, math.nan, 5e-324, rng.uniform(-1e6, 1e6)])
        return float(np.float32(v)) if kind == "float32" else v
    bits = int(re.sub(r"\D", "", kind) or 8)
    lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if kind.startswith("int") else (0, (1 << bits) - 1)
    return rng.choice([lo, hi, rng.randint(lo, hi)])


def _field(node: int, desc: Any, rng: random.Random) -> Any:
    if node == codec.NAME:
        return _nested(desc, rng)
    if node == codec.BASE:
        return _base(desc[0], rng)
    (sub, subdesc), length = desc
    n = length if node == codec.ARRAY else rng.randrange(0, 4)
    if sub == codec.BASE and subdesc[0] != "string":
        return np.array([_base(subdesc[0], rng) for _ in range(n)], dtype=_NUMPY[subdesc[0]])
    return [_field(sub, subdesc, rng) for _ in range(n)]


def _nested(msgtype: str, rng: random.Random) -> Any:
    """A rosbags message of ``msgtype`` with every field random (extremes included)."""
    return message_type(msgtype)(*(_field(node, desc, rng) for _, (node, desc) in typestore().fielddefs[msgtype][1]))


def _default_message(msgtype: str) -> Any:
    """A rosbags message of ``msgtype`` with every field zero, false, "", an empty sequence or an
    array of such (the default values a .msg file may give, such as a Quaternion's w = 1, are not
    applied: rosbags' type store does not keep them)."""
    return message_type(msgtype)(*(_default_field(node, desc) for _, (node, desc) in typestore().fielddefs[msgtype][1]))


def _default_field(node: int, desc: Any) -> Any:
    if node == codec.NAME:
        return _default_message(desc)
    if node == codec.BASE:
        kind = desc[0]
        return "" if kind == "string" else False if kind == "bool" else 0.0 if kind.startswith("float") else 0
    (sub, subdesc), length = desc
    n = length if node == codec.ARRAY else 0
    if sub == codec.BASE and subdesc[0] != "string":
        return np.zeros(n, dtype=_NUMPY[subdesc[0]])
    return [_default_field(sub, subdesc) for _ in range(n)]


def _flatten(msg: Any, msgtype: str) -> list[Any]:
    """A rosbags message's values in the flat layout, written from the module docstring."""
    out: list[Any] = []
    for name, (node, desc) in typestore().fielddefs[msgtype][1]:
        value = getattr(msg, name)
        if node == codec.NAME:
            out += _flatten(value, desc)
        elif node == codec.BASE:
            out.append(value)
        else:
            (sub, subdesc), _ = desc
            if sub == codec.NAME:
                out.append(tuple(codec.flat_type(subdesc)._make(_flatten(e, subdesc)) for e in value))
            elif sub == codec.BASE and subdesc[0] in ("uint8", "char", "byte") and node == codec.SEQUENCE:
                out.append(bytes(value))
            elif sub == codec.BASE and subdesc[0] != "string":
                out.append(tuple(value.tolist()))
            else:
                out.append(tuple(value))
    return out


def _same(a: Any, b: Any) -> bool:
    """Equal, NaN equal to NaN (repr of floats is exact)."""
    return repr(a) == repr(b)


@pytest.mark.parametrize("msgtype", TYPES)
def test_encoding_is_rosbags_and_decoding_reads_rosbags_in_both_byte_orders(msgtype: str) -> None:
    # the nodes' bytes must be what rosbags (and so the bags, and every other reader) encodes, and
    # their decoder must read whatever rosbags writes, big endian too (rclpy's messages come later)
    rng = random.Random(msgtype)
    cls = codec.flat_type(msgtype)
    for _ in range(100):
        msg = _nested(msgtype, rng)
        flat = cls._make(_flatten(msg, msgtype))
        data = to_cdr(msg)
        assert codec.encode(flat) == data
        assert _same(codec.decode(data, msgtype), flat)
        big = bytes(typestore().serialize_cdr(msg, msgtype, little_endian=False))
        assert _same(codec.decode(big, msgtype), flat)
        for pad in range(1, 4):  # Fast DDS pads a payload between processes to a multiple of 4 bytes
            assert _same(codec.decode(data + bytes(pad), msgtype), flat)


@pytest.mark.parametrize("msgtype", TYPES)
def test_the_default_tuple_is_rosbags_default_message(msgtype: str) -> None:
    assert codec.encode(codec.default(msgtype)) == to_cdr(_default_message(msgtype))
    assert codec.flat_type(msgtype).__msgtype__ == msgtype


def _sequences_of_strings_or_messages(msgtype: str) -> bool:
    return any(step[0] in (codec._SEQ_MSG, codec._SEQ_STR) for step in codec.layout(msgtype).steps)


@pytest.mark.parametrize("msgtype", TYPES)
def test_a_template_gives_rosbags_bytes_for_any_numbers_and_fixed_strings(msgtype: str) -> None:
    # a Template's one-call bytes must be the encoder's (rosbags') for every value of its numbers,
    # whatever its fixed strings and sequences hold (each message here fixes its own, random ones)
    rng = random.Random(msgtype)
    lay = codec.layout(msgtype)
    runs = {f for step, at in _steps_at(lay) if step[0] == codec._RUN for f in lay.fields[at:at + step[3]]}
    for _ in range(30):
        msg = _nested(msgtype, rng)
        flat = lay.cls._make(_flatten(msg, msgtype))
        fixed = {f: getattr(flat, f) for f in lay.fields if f not in runs}
        if _sequences_of_strings_or_messages(msgtype):
            with pytest.raises(SkijumpError, match="cannot hold a sequence"):
                codec.Template(msgtype, **fixed)
            return
        template = codec.Template(msgtype, **fixed)
        values = [getattr(flat, f) for f in template.fields]
        assert template.encode(*values) == to_cdr(msg)
        assert _same(template.message(*values), flat)


def test_element_templates_give_rosbags_bytes_of_a_sequence_of_messages() -> None:
    # /tf's bytes from a template per transform: for random transforms (random frame ids, so the
    # numbers' alignment varies with the strings' lengths before them) and counts, rosbags' bytes
    rng = random.Random(5)
    tf = "tf2_msgs/msg/TFMessage"
    for _ in range(40):
        msg = _nested(tf, rng)
        elements = codec.layout(tf).cls._make(_flatten(msg, tf)).transforms
        strings = [{"header_frame_id": e.header_frame_id, "child_frame_id": e.child_frame_id} for e in elements]
        head, templates = codec.element_templates(tf, *strings)
        parts = [t.encode(*(getattr(e, f) for f in t.fields)) for t, e in zip(templates, elements, strict=True)]
        assert head + b"".join(parts) == to_cdr(msg)
    with pytest.raises(SkijumpError, match="one field is a sequence of messages"):
        codec.element_templates("nav_msgs/msg/Odometry")


def _steps_at(lay: Any) -> list[tuple[Any, int]]:
    """Each step of a layout with the position of its first field."""
    out, at = [], 0
    for step in lay.steps:
        out.append((step, at))
        at += step[3] if step[0] == codec._RUN else 1
    return out


def test_a_template_names_what_it_cannot_fix() -> None:
    odom = "nav_msgs/msg/Odometry"
    strings = {"header_frame_id": "a", "child_frame_id": "b", "pose_covariance": (0.0,) * 36}
    with pytest.raises(SkijumpError, match="has no field.* no_such"):
        codec.Template(odom, **strings, twist_covariance=(0.0,) * 36, no_such=1)
    with pytest.raises(SkijumpError, match=r"Odometry.twist_covariance: a Template's strings and sequences are fixed"):
        codec.Template(odom, **strings)
    with pytest.raises(SkijumpError, match="fixes all or none of the numbers header_stamp_sec, header_stamp_nanosec"):
        codec.Template(odom, **strings, twist_covariance=(0.0,) * 36, header_stamp_sec=0)


def test_bytes_that_are_not_the_type_raise_malformed_message_never_another_error() -> None:
    # a reader drops what does not decode as foreign: truncations, flipped bytes and garbage must
    # raise MalformedMessage (or decode to some message), never IndexError, struct.error, ...
    rng = random.Random(3)
    for msgtype in (_IF + "GearState", _IF + "LaunchCommand", BUNDLE_TYPE, _IF + "AircraftState"):
        data = to_cdr(_nested(msgtype, rng))
        cases = [data[:n] for n in range(len(data))] + [b"", b"\x01\x00\x00\x00", bytes(range(256))]
        for _ in range(300):
            forged = bytearray(data)
            for _ in range(rng.randrange(1, 4)):
                forged[rng.randrange(len(forged))] = rng.randrange(256)
            cases.append(bytes(forged))
        for case in cases:
            try:
                assert isinstance(codec.decode(case, msgtype), codec.flat_type(msgtype))
            except codec.MalformedMessage as exc:
                assert msgtype in str(exc)
    with pytest.raises(codec.MalformedMessage, match="no CDR encapsulation header"):
        codec.decode(b"\x07\x09\x00\x00" + data[4:], msgtype)


@pytest.fixture(scope="module")
def outputs() -> list[Any]:
    scenario = load_scenario(ROOT / "scenarios" / "paper_sea_state_4.yaml")
    held: list[Any] = []
    run(scenario, observer=lambda k, out: held.append(out) if k % 7 == 0 or out.events else None)
    return held


def _equal_records(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray):
        return a.dtype == np.asarray(b).dtype and a.tobytes() == np.asarray(b).tobytes()  # bit for bit
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_equal_records(a[k], b[k]) for k in a)
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_equal_records(x, y) for x, y in zip(a, b, strict=True))
    return type(a) is type(b) and _same(a, b)


def test_records_survive_the_messages_bit_for_bit(outputs: list[Any]) -> None:
    # a node computes from the records it decodes what the in-process runner computes from the
    # originals: every field of every stream's record of a run (every 7th step, and the steps with
    # events) comes back equal, bit for bit, type for type; and every message rosbags reads back
    seen = set()
    for out in outputs:
        data = out._asdict()
        t = out.step * 0.01
        for stream in STREAMS:
            for msg in stream_messages(stream, data[stream.name], out.step, data):
                raw = codec.encode(msg)
                assert to_cdr(typestore().deserialize_cdr(raw, stream.msgtype)) == raw
                if stream.name in FROM_MSG:
                    back = FROM_MSG[stream.name](codec.decode(raw, stream.msgtype), data[stream.name].t)
                    original = data[stream.name]
                    if stream.name == "carrier":
                        assert np.array_equal(back.R_IS, original.R_IS)
                    assert _equal_records(back._replace(t=t), original._replace(t=t)), stream.name
                seen.add(stream.name)
    assert seen == {s.name for s in STREAMS}  # the events too: the run has some
