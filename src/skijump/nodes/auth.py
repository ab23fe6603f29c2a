"""Run identity and message authentication at the application layer (docs/security.md).

A run has an id (random, chosen by the clock) and a scenario hash (SHA-256 of the validated
scenario, defaults filled in). With a run key (32 random bytes in a file of mode 0600: generated
per run by the launcher, or shared with ``--key FILE``; its path reaches the nodes as
``SKIJUMP_KEY_FILE``, never the key itself), every lockstep and data message carries
``auth`` = HMAC-SHA256(key, topic + canonical encoding of every other field, run id and step
included); registration requests and replies carry proofs of the key. A message whose tag does not
verify is dropped and counted. Without a key, tags are empty and nothing is verified (the run id
still keeps runs apart).

The canonical encoding walks the message's fields in definition order (rclpy messages and rosbags
messages alike), so a tag does not depend on CDR padding or on the library that decoded it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import hmac
import os
import secrets
import stat
import struct
from collections.abc import Callable
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError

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


_FIELDS: dict[type, tuple[str, ...]] = {}  # message class -> its field names in definition order


def _field_names(cls: type, msg: Any) -> tuple[str, ...]:
    names = _FIELDS.get(cls)
    if names is None:
        if hasattr(msg, "get_fields_and_field_types"):  # rclpy
            names = tuple(msg.get_fields_and_field_types())
        else:  # rosbags: constants (upper case in ROS) and __msgtype__ are dataclass fields too; ROS field names are lower case
            names = tuple(f.name for f in dataclasses.fields(msg) if f.name == f.name.lower() and not f.name.startswith("__"))
        _FIELDS[cls] = names
    return names


_PACK_D = struct.Struct("<d").pack
Encoder = Callable[[Any, list[bytes]], None]
_ENCODERS: dict[type, Encoder] = {}  # value class -> how it is encoded (chosen once per class, below)


def _encode(value: Any, out: list[bytes]) -> None:
    cls = type(value)
    enc = _ENCODERS.get(cls)
    if enc is None:
        enc = _ENCODERS[cls] = _encoder(cls, value)
    enc(value, out)


def _encoder(cls: type, value: Any) -> Encoder:
    """The encoding of every value of ``value``'s class: booleans T/F, integers ``i<decimal>;``,
    floats ``d<float64 LE>``, strings ``s<bytes>:<UTF-8>``, sequences ``[<n>:`` and their items,
    messages ``{`` their fields in definition order ``}``, numpy scalars as the Python value."""
    if isinstance(value, bool):
        return lambda v, out: out.append(b"T" if v else b"F")
    if isinstance(value, int):
        return lambda v, out: out.append(b"i" + str(v).encode() + b";")
    if isinstance(value, float):
        return lambda v, out: out.append(b"d" + _PACK_D(v))
    if isinstance(value, str):

        def text(v: str, out: list[bytes]) -> None:
            data = v.encode("utf-8")
            out.append(b"s" + str(len(data)).encode() + b":" + data)

        return text
    if isinstance(value, list | tuple) or cls.__name__ in ("ndarray", "array"):
        as_list = (lambda v: v.tolist()) if cls.__name__ == "ndarray" else list  # numpy items as Python values

        def sequence(v: Any, out: list[bytes]) -> None:
            items = as_list(v)
            out.append(b"[" + str(len(items)).encode() + b":")
            for item in items:
                _encode(item, out)

        return sequence
    if _is_msg(value):
        names = _field_names(cls, value)

        def message(v: Any, out: list[bytes]) -> None:
            out.append(b"{")
            for name in names:
                _encode(getattr(v, name), out)
            out.append(b"}")

        return message
    return lambda v, out: _encode(v.item(), out)  # numpy scalars of a rosbags message


def _is_msg(value: Any) -> bool:
    return hasattr(value, "get_fields_and_field_types") or dataclasses.is_dataclass(value)


def walk(msg: Any, skip: str = "auth") -> bytes:
    """The canonical encoding by walking the value (its definition; :func:`canonical` is the same
    bytes, faster): the message's fields but ``skip`` in definition order, unambiguously encoded."""
    out: list[bytes] = [b"{"]
    for name in _field_names(type(msg), msg):
        if name != skip:
            _encode(getattr(msg, name), out)
    out.append(b"}")
    return b"".join(out)


def _text(v: str) -> bytes:
    data = v.encode("utf-8")
    return b"s%d:%s" % (len(data), data)


def _walked(v: Any) -> bytes:
    out: list[bytes] = []
    _encode(v, out)
    return b"".join(out)


def _plan(value: Any, path: str, parts: list[tuple[bool, str]]) -> None:
    """Append to ``parts`` how to encode ``value`` (reached as ``path`` from the message ``m``) as
    :func:`_encode` does: (True, a float's path) or (False, an expression giving bytes)."""
    cls = type(value)
    if cls is float:
        parts.append((True, path))
    elif cls is bool:
        parts.append((False, f'(b"T" if {path} else b"F")'))
    elif cls is int:
        parts.append((False, f'b"i%d;" % {path}'))
    elif cls is str:
        parts.append((False, f"_text({path})"))
    elif _is_msg(value):
        parts.append((False, 'b"{"'))
        for name in _field_names(cls, value):
            _plan(getattr(value, name), f"{path}.{name}", parts)
        parts.append((False, 'b"}"'))
    else:  # sequences, numpy values: walked, whatever they hold
        parts.append((False, f"_walked({path})"))


_CANONICAL: dict[type, Callable[[Any], bytes]] = {}  # message class -> its encoder (tag field skipped)


def _compiled(cls: type, msg: Any) -> Callable[[Any], bytes]:
    """The canonical encoding of ``cls`` messages as one generated function (the fields, and the
    class of each scalar, taken from the first message: a message class's scalar fields hold one
    class of value, rclpy and rosbags alike). Each run of floats is packed at once."""
    parts: list[tuple[bool, str]] = [(False, 'b"{"')]
    for name in _field_names(cls, msg):
        if name != "auth":
            _plan(getattr(msg, name), f"m.{name}", parts)
    parts.append((False, 'b"}"'))
    env: dict[str, Any] = {"_text": _text, "_walked": _walked, "_D": b"d"}
    exprs: list[str] = []
    run: list[str] = []
    for is_float, code in [*parts, (False, "")]:
        if is_float:
            run.append(code)
            continue
        if run:
            env[f"_F{len(run)}"] = struct.Struct("<" + "cd" * len(run)).pack
            exprs.append(f"_F{len(run)}({', '.join(f'_D, {f}' for f in run)})")
            run = []
        if code:
            exprs.append(code)
    source = "def encode(m):\n    return b''.join((" + ", ".join(exprs) + ",))\n"
    exec(compile(source, f"<canonical {cls.__name__}>", "exec"), env)
    return env["encode"]


def canonical(msg: Any, skip: str = "auth") -> bytes:
    """The message's fields (but ``skip``) in definition order, unambiguously encoded (:func:`walk`)."""
    if skip != "auth":
        return walk(msg, skip)
    cls = type(msg)
    enc = _CANONICAL.get(cls)
    if enc is None:
        enc = _CANONICAL[cls] = _compiled(cls, msg)
    return enc(msg)


def tag(key: bytes, topic: str, msg: Any) -> str:
    return hmac.new(key, topic.encode() + b"\0" + canonical(msg), hashlib.sha256).hexdigest()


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

    def sign(self, topic: str, msg: Any) -> Any:
        msg.run_id = self.run_id
        msg.auth = tag(self.key, topic, msg) if self.key is not None else ""
        return msg

    def problem(self, topic: str, msg: Any) -> str | None:
        """Why ``msg`` is not this run's (None if it is)."""
        if msg.run_id != self.run_id:
            return f"it belongs to another run (id {msg.run_id[:32]!r}, this run {self.run_id!r})"
        if self.key is not None and not verify(tag(self.key, topic, msg), str(msg.auth)):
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
