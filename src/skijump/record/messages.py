"""A run's messages as plain data, and their CDR bytes.

The messages a run writes (the streams the nodes exchange, /clock, the ticks and the standard
messages the recorder derives) are flat tuples (:mod:`skijump.record.codec`), encoded and decoded
without message objects. The messages the analysis, the figures and the tests read from a bag are
instances of rosbags' classes of the type store (:func:`skijump.record.bag.typestore`: Jazzy's
types and this project's ``msgs/``; :meth:`skijump.record.bag.Bag.decode`).
:func:`to_cdr` encodes either kind as rosbags' encoder does (little endian, alignment padding
zeroed): equal messages give equal bytes, whichever process encodes them. A node publishes those
bytes as they are (rclpy takes serialized messages), and the recorder and the in-process runner
write the same bytes to their bags. Building these costs a tenth of rclpy's message objects (whose
fields are checked properties), and encoding them a third of rclpy's serializer
(``docs/performance.md``). Plain data, no rclpy.

Numeric arrays and sequences of rosbags' classes are numpy arrays, as rosbags decodes them; strings
are ``str``. Importing this module builds the type store (~0.3 s, once per process).
"""

from __future__ import annotations

from typing import Any

from skijump.record.bag import typestore
from skijump.record.codec import encode
from skijump.units import NS_PER_S


def message_type(msgtype: str) -> Any:
    """The class of ``msgtype`` ("package/msg/Name"); KeyError for a type the store does not hold."""
    return typestore().types[msgtype]


def msgtype_of(msg: Any) -> str:
    """The type ("package/msg/Name") of a rosbags message or an rclpy one."""
    msgtype = getattr(msg, "__msgtype__", None)
    if msgtype is None:  # rclpy: package.msg._module.Name
        cls = type(msg)
        msgtype = f"{cls.__module__.split('.', 1)[0]}/msg/{cls.__name__}"
    return str(msgtype)


def to_cdr(msg: Any) -> bytes:
    """The CDR bytes (little endian, padding zeroed) of a flat tuple or a message of the type store
    (rosbags' encoder reads an rclpy message too, slower)."""
    if isinstance(msg, tuple):
        return encode(msg)
    return bytes(typestore().serialize_cdr(msg, msgtype_of(msg)))


def stamp_ns(msg: Any) -> int:
    """The header stamp of a flat tuple, ns."""
    return int(msg.header_stamp_sec) * NS_PER_S + int(msg.header_stamp_nanosec)


def from_cdr(data: bytes, msgtype: str) -> Any:
    """The message of type ``msgtype`` that CDR bytes hold (rosbags raises on bytes that are not one)."""
    return typestore().deserialize_cdr(data, msgtype)
