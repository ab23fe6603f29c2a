"""Run identity and message authentication at the application layer (docs/security.md).

A run has an id (random, chosen by the clock) and a scenario hash (SHA-256 of the validated
scenario, defaults filled in). With a run key (32 random bytes in a file of mode 0600: generated
per run by the launcher, or shared with ``--key FILE``; its path reaches the nodes as
``SKIJUMP_KEY_FILE``, never the key itself), every lockstep and data message carries
``auth`` = HMAC-SHA256(key, topic + NUL + the canonical encoding of every other field, run id and
step included), in hex; registration requests and replies carry proofs of the key. A message whose
tag does not verify is dropped and counted. Without a key, tags are empty and nothing is verified
(the run id still keeps runs apart).

The canonical encoding is the message's CDR as rosbags encodes it (:func:`skijump.record.messages.to_cdr`:
little endian, alignment padding zeroed, so a function of the field values alone, whichever
library built or decoded the message), up to the ``auth`` field, which is the last field of every
signed type. So the bytes a node publishes (:meth:`Signer.signed_cdr`) are the canonical encoding
followed by the tag, and a reader checks a tag on the bytes it received, without encoding
anything (:meth:`Signer.problem` given the bytes); bytes from another encoder (rclpy's serializer
leaves the padding as it finds it) are checked by encoding the decoded message.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import stat
import struct
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError
from skijump.record.messages import msgtype_of, to_cdr

KEY_ENV = "SKIJUMP_KEY_FILE"
KEY_BYTES = 32


def new_run_id() -> str:
    return secrets.token_hex(8)


def scenario_hash(scenario_yaml: str) -> str:
    return hashlib.sha256(scenario_yaml.encode("utf-8")).hexdigest()


def write_key(path: Path) -> Path:
    """Create a new random run key file (mode 0600; refuses to overwrite)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(secrets.token_hex(KEY_BYTES) + "\n")
    return path


def read_key(path: Path) -> bytes:
    """The key of a key file; ConfigError if it is unreadable, malformed or readable by others."""
    try:
        mode = path.stat().st_mode
        text = path.read_text(encoding="ascii").strip()
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError("--key", f"cannot read the run key file {path}: {getattr(exc, 'strerror', None) or exc}") from None
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise ConfigError("--key", f"run key file {path} is accessible by others (mode {stat.S_IMODE(mode):o}); chmod 600 it")
    try:
        key = bytes.fromhex(text)
    except ValueError:
        key = b""
    if len(key) < 16:
        raise ConfigError("--key", f"run key file {path} does not hold a key of at least 16 bytes in hex")
    return key


def key_from_env() -> bytes | None:
    path = os.environ.get(KEY_ENV)
    return read_key(Path(path)) if path else None


def _cdr_string(text: str) -> bytes:
    """A string in CDR: its length with the NUL (uint32, little endian), its bytes, the NUL."""
    data = text.encode("utf-8")
    return struct.pack("<I", len(data) + 1) + data + b"\0"


_EMPTY = _cdr_string("")
_NO_IDS = _EMPTY + bytes(-len(_EMPTY) % 4) + _EMPTY  # run_id and auth empty (the second length aligned to 4)


def _suffix_start(data: bytes, suffix: bytes) -> int:
    """Where ``suffix`` (a message's last fields in CDR, from a string's length, which is aligned
    to 4) starts in ``data``, the message's bytes as the transport delivered them: it pads a
    serialized message to a multiple of 4 bytes with up to 3 zeros. -1 if ``data`` does not end in it."""
    for end in range(len(data), max(len(data) - 4, 0), -1):
        start = end - len(suffix)
        if start % 4 == 0 and data.endswith(suffix, 0, end):
            return start
        if data[end - 1] != 0:
            break
    return -1


def canonical(msg: Any) -> bytes:
    """The canonical encoding of a message (a flat tuple, rosbags' or rclpy's): its CDR bytes as
    rosbags encodes them, up to the ``auth`` field (its last)."""
    if isinstance(msg, tuple):  # a flat tuple (a named tuple: skijump.record.codec)
        return to_cdr(msg._replace(auth=""))[: -len(_EMPTY)]  # type: ignore[attr-defined]
    auth = msg.auth
    msg.auth = ""
    try:
        return to_cdr(msg)[: -len(_EMPTY)]
    finally:
        msg.auth = auth


def prepare(*classes: Any) -> None:
    """Build the encoders of these rclpy message classes (the protocol's: Tick, StepAck,
    ClockStatus) now: rosbags generates a type's on its first canonical encoding, 7-10 ms a type
    and ~0.1 s with the first of a process, which would otherwise fall in a run's first steps."""
    for cls in classes:
        canonical(cls())


class _Mac:
    """HMAC-SHA256 (RFC 2104) under one key, of a topic and a message's canonical encoding: the
    tags of ``hmac.new(key, topic + NUL + encoded, sha256)``, with the hash states of the padded
    key, and of it followed by each topic, computed once (keying the HMAC was most of its cost)."""

    def __init__(self, key: bytes) -> None:
        block = (hashlib.sha256(key).digest() if len(key) > 64 else key).ljust(64, b"\0")
        self._inner = hashlib.sha256(bytes(b ^ 0x36 for b in block))
        self._outer = hashlib.sha256(bytes(b ^ 0x5C for b in block))
        self._topics: dict[str, Any] = {}

    def __call__(self, topic: str, encoded: bytes) -> str:
        start = self._topics.get(topic)
        if start is None:
            start = self._topics[topic] = self._inner.copy()
            start.update(topic.encode() + b"\0")
        inner = start.copy()
        inner.update(encoded)
        outer = self._outer.copy()
        outer.update(inner.digest())
        return outer.hexdigest()


def tag(key: bytes, topic: str, msg: Any) -> str:
    return _Mac(key)(topic, canonical(msg))


def proof(key: bytes, *parts: str) -> str:
    """A proof of the key over a registration's fields."""
    return hmac.new(key, b"\0".join(p.encode() for p in ("skijump-register", *parts)), hashlib.sha256).hexdigest()


def verify(expected: str, got: str) -> bool:
    return hmac.compare_digest(expected, got)


class Signer:
    """The run's key and id as one node knows them: signs what it publishes, checks what it reads."""

    def __init__(self, key: bytes | None, run_id: str = "") -> None:
        self.key = key
        self.run_id = run_id
        self._mac = _Mac(key) if key is not None else None

    @property
    def run_id(self) -> str:
        return self._run_id

    @run_id.setter
    def run_id(self, value: str) -> None:
        self._run_id = value
        ids = _cdr_string(value)
        self._ids = ids + bytes(-len(ids) % 4)  # the run id in CDR, padded so that the tag's length is aligned

    def sign(self, topic: str, msg: Any) -> Any:
        """``msg`` with this run's id and its tag (the message is changed)."""
        msg.run_id = self.run_id
        msg.auth = self._mac(topic, canonical(msg)) if self._mac is not None else ""
        return msg

    def signed_cdr(self, topic: str, msg: Any) -> bytes:
        """The CDR bytes of ``msg`` (a flat tuple whose run id and tag are empty) with this run's
        id and its tag, encoded once: the canonical encoding, then the tag as the last string. The
        two are the last fields, so the run id goes in place of the empty one without encoding
        the message again."""
        data = to_cdr(msg)
        if not data.endswith(_NO_IDS):
            raise ValueError(f"a {msgtype_of(msg)} to sign has a run id or a tag already")
        encoded = data[: -len(_NO_IDS)] + self._ids
        return encoded + (_cdr_string(self._mac(topic, encoded)) if self._mac is not None else _EMPTY)

    def unsigned_cdr(self, data: bytes, auth: str) -> bytes | None:
        """The bytes of a message of this run with its run id and tag emptied, cut from ``data``
        (in rosbags' encoding, as a node publishes them, with ``auth`` as its tag), or None when
        ``data`` does not end in this run's id and that tag. The two are the message's last
        fields, so nothing before them moves: the result is rosbags' encoding of the message with
        both empty, without encoding it."""
        start = _suffix_start(data, self._ids + _cdr_string(auth))
        return data[:start] + _NO_IDS if start >= 0 else None

    def problem(self, topic: str, msg: Any, data: bytes | None = None) -> str | None:
        """Why ``msg`` is not this run's (None if it is); ``data``: the CDR bytes it was decoded
        from, whose tag is checked as they are when they end in one."""
        if msg.run_id != self._run_id:
            return f"it belongs to another run (id {msg.run_id[:32]!r}, this run {self.run_id!r})"
        if self._mac is None:
            return None
        auth = str(msg.auth)
        if data is not None:
            start = _suffix_start(data, _cdr_string(auth))
            if start >= 0 and verify(self._mac(topic, data[:start]), auth):
                return None  # the bytes are the canonical encoding and its tag (a node's, or rosbags')
        if not verify(self._mac(topic, canonical(msg)), auth):
            return "its authentication tag does not verify under the run key"
        return None


def sign_console(topic: str, msg: Any, status: Any) -> Any:
    """Sign a console's message for the run its latest clock status names, with the key of
    ``SKIJUMP_KEY_FILE`` (without it, only the run id: a keyed run's LSO and pilot ignore it)."""
    return Signer(key_from_env(), str(getattr(status, "run_id", ""))).sign(topic, msg)


class SignedPublisher:
    """A publisher that signs every message (:class:`Signer`) before publishing it."""

    def __init__(self, publisher: Any, topic: str, signer: Signer) -> None:
        self._pub = publisher
        self._topic = topic
        self._signer = signer

    def publish(self, msg: Any) -> None:
        self._pub.publish(self._signer.sign(self._topic, msg))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._pub, name)
