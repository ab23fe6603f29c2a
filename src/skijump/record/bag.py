"""Rosbag2 bags of a run, written and read with the ``rosbags`` library (no rosbag2 needed).

Format: a rosbag2 folder, metadata version 9 (Jazzy), MCAP storage by default (sqlite3 as an
option), CDR-serialized messages with their definitions embedded (MCAP schemas / the sqlite3
``message_definition`` column), so any ROS 2 tool can decode the bag without this project.

Self-describing: the bag's metadata ``custom_data`` holds ``skijump.scenario`` (the validated
scenario, YAML), ``skijump.complete`` ("true" only when the run ended normally),
``skijump.end_reason``, for a failed run ``skijump.failure`` (which node, why) and, from the
recorder, ``skijump.foreign_messages`` (messages dropped as not this run's); ``scenario.yaml`` is
also written beside the storage file.

Log times are sim times (ns): the same scenario and seed give the same bag contents run after run.

Never lying: every MCAP chunk carries its CRC-32 (rosbags writes 0; :class:`BagWriter` fills it
in), and :func:`open_bag` verifies every chunk (:func:`check_chunks`), the metadata (read as hostile
input) and every connection's type against this version's definitions before anything is read,
refusing with one line. ``./skijump bag info`` lists damaged chunks by number, offset and time.

A bag whose writer never closed it (its recorder was SIGKILLed, or the disk filled) has no
``metadata.yaml`` and an MCAP file without its summary; :func:`open_bag` refuses it with a
:class:`~skijump.errors.BagError` that says so, and :func:`recover_bag` writes a new bag from
every complete record, marked incomplete, never changing the original (``./skijump bag recover``;
the launcher keeps the original as ``bag-unclosed``). It refuses a bag that is not ours. The
recorder ends a chunk every few steps (:meth:`BagWriter.flush`), so a killed recorder loses only
the last few steps it wrote.
"""

from __future__ import annotations

import shutil
import struct
import zlib
from collections import defaultdict
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cache, partial
from io import BytesIO
from itertools import chain
from pathlib import Path
from typing import Any

from skijump.errors import BagError
from skijump.record import qos, topics
from skijump.record.steptable import RECORDED_TOPICS
from skijump.yamlsafe import YamlRefused, read_yaml, short

ROOT = Path(__file__).resolve().parents[3]
MSG_DIR = ROOT / "msgs" / "skijump_interfaces" / "msg"
STORAGES = ("mcap", "sqlite3")
METADATA_LIMIT = 1024 * 1024  # a run's metadata.yaml is ~12 kB (the scenario included)

# topic -> the QoS its publisher offers in a run (skijump.nodes.topics builds the same profiles),
# written as the topic's offered_qos_profiles
RECORDED_QOS: dict[str, qos.QosSpec] = {
    **dict.fromkeys(RECORDED_TOPICS, qos.DATA),
    topics.CLOCK: qos.CLOCK,
    topics.TICK: qos.PROTOCOL,
    topics.TF: qos.TF,
    topics.TF_STATIC: qos.TF_STATIC,
    topics.SCENE: qos.STATUS,
    topics.TRACE: qos.STATUS,
}
ROS_DISTRO = "jazzy"  # metadata's ros_distro (rosbags writes "rosbags")


@cache
def typestore() -> Any:
    """The Jazzy type store plus this project's message types (from msgs/)."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    types: dict[str, Any] = {}
    for path in sorted(MSG_DIR.glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(encoding="utf-8"), f"skijump_interfaces/msg/{path.stem}"))
    store.register(types)
    return store


class BagWriter:
    """Write one run's bag. Use as a context manager or call :meth:`close` exactly once."""

    def __init__(self, path: Path, scenario_yaml: str, storage: str = "mcap", topics: dict[str, str] | None = None) -> None:
        from rosbags.rosbag2 import StoragePlugin, Writer

        if storage not in STORAGES:
            raise BagError(f"bag storage {storage!r} is not one of {', '.join(STORAGES)}")
        if path.exists():
            raise BagError(f"bag folder {path} already exists; choose another output directory")
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        self._writer = Writer(path, version=9, storage_plugin=plugin)
        self._writer.open()
        _checksum_chunks(self._writer.storage)
        self._writer.set_custom_data("skijump.scenario", scenario_yaml)
        self._writer.set_custom_data("skijump.complete", "false")
        (path / "scenario.yaml").write_text(scenario_yaml, encoding="utf-8")
        _jazzy_metadata(self._writer.storage)
        store = typestore()
        self._conns = {
            topic: self._writer.add_connection(topic, msgtype, typestore=store, offered_qos_profiles=offered_qos(topic))
            for topic, msgtype in (topics or RECORDED_TOPICS).items()
        }
        self.counts = dict.fromkeys(self._conns, 0)
        self._append = _mcap_append(self._writer) or _one_by_one(self._writer)
        self._closed = False

    def write(self, topic: str, time_ns: int, cdr: bytes) -> bytes:
        """Write CDR bytes from any serializer: they are decoded and encoded again with rosbags,
        whose encoder zeroes the alignment padding that Fast CDR leaves uninitialized, so equal
        messages give equal bytes (deterministic bags)."""
        msgtype = self._conns[topic].msgtype
        return self.write_message(topic, time_ns, typestore().deserialize_cdr(cdr, msgtype))

    def write_cdr(self, topic: str, time_ns: int, cdr: bytes) -> bytes:
        """Write bytes already in rosbags' encoding (:func:`skijump.record.messages.to_cdr`, or cut
        from such bytes) as they are; returns them."""
        self.write_many(((topic, time_ns, cdr),))
        return cdr

    def write_many(self, records: Iterable[tuple[str, int, bytes]]) -> None:
        """Write (topic, log time ns, CDR bytes) records in order, as :meth:`write_cdr` one by one
        would (a step's records in one call: the bookkeeping once, not per message)."""
        conns, counts = self._conns, self.counts
        batch = [(conns[topic], time_ns, cdr) for topic, time_ns, cdr in records]
        for conn, _, _ in batch:
            counts[conn.topic] += 1
        self._append(batch)

    def write_message(self, topic: str, time_ns: int, msg: Any) -> bytes:
        """Write a flat tuple or a message of the type store (:func:`skijump.record.messages.to_cdr`;
        rosbags' encoder reads an rclpy one too, slower): its bytes equal those of :meth:`write`, padding zeroed.
        Returns the CDR bytes written (for a live view, or to publish)."""
        from skijump.record.messages import to_cdr  # (messages imports this module)

        return self.write_cdr(topic, time_ns, to_cdr(msg))

    def flush(self) -> None:
        """End the pending MCAP chunk and hand the file's buffer to the OS, so that everything
        written so far survives the writer's process being killed (see :func:`recover_bag`).
        Message contents and order are unaffected; only the chunk layout changes. No-op for sqlite3."""
        storage = getattr(self._writer, "storage", None)
        chunk = getattr(storage, "chunk", None)
        if storage is None or chunk is None or not hasattr(storage, "close_chunk"):
            return
        if chunk.bio.tell():
            storage.close_chunk()
        storage.bio.flush()

    def close(self, complete: bool, reason: str, failure: str | None = None, extra: dict[str, str] | None = None) -> None:
        """Write the summary and metadata: ``skijump.complete``, ``skijump.end_reason`` and, for a
        failed run, ``skijump.failure`` (which node, why). BagError if the file system refuses
        (everything flushed before stays recoverable: :func:`recover_bag`)."""
        if self._closed:
            return
        self._closed = True
        self._writer.set_custom_data("skijump.complete", "true" if complete and failure is None else "false")
        self._writer.set_custom_data("skijump.end_reason", reason)
        if failure is not None:
            self._writer.set_custom_data("skijump.failure", failure)
        for key, value in (extra or {}).items():
            self._writer.set_custom_data(key, value)
        try:
            self._writer.close()
            meta = self.path / "metadata.yaml"
            meta.write_text(meta.read_text(encoding="utf-8").replace(_ROSBAGS_DISTRO, f"ros_distro: {ROS_DISTRO}\n"), encoding="utf-8")
        except OSError as exc:
            _drop_buffer(getattr(self._writer.storage, "bio", None))
            raise BagError(f"cannot close the bag {self.path}: {exc.strerror or exc}; what was flushed before "
                           f"can be recovered: ./skijump bag recover {self.path}") from None  # fmt: skip

    def __enter__(self) -> BagWriter:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        self.close(exc_type is None, "done" if exc_type is None else f"error: {exc}")


def _drop_buffer(bio: Any) -> None:
    """Close a file whose buffered bytes cannot be written (the error is the caller's to report),
    so that the interpreter does not try again at exit and print a second error."""
    if bio is not None:
        try:
            bio.close()
        except OSError:
            pass


def offered_qos(topic: str) -> list[Any]:
    """The rosbags QoS list of a recorded topic (its publisher's profile: :data:`RECORDED_QOS`)."""
    from rosbags.rosbag2.metadata import parse_qos

    spec = RECORDED_QOS.get(topic)
    return [] if spec is None else parse_qos([spec.rosbag2()])  # type: ignore[list-item]


_ROSBAGS_DISTRO = "ros_distro: rosbags\n"


def _jazzy_metadata(storage: Any) -> None:
    """Make the storage's own copy of the metadata (MCAP metadata record, sqlite3 table) name the
    ROS distribution, as metadata.yaml does (:meth:`BagWriter.close`)."""
    original = storage.close

    def close(version: int, metadata: str) -> None:
        original(version, metadata.replace("ros_distro: rosbags", f"ros_distro: {ROS_DISTRO}"))

    storage.close = close


def _checksum_chunks(storage: Any, fast: bool = True) -> None:
    """Make an MCAP storage write each chunk's CRC-32 (rosbags writes 0, "no CRC"), so that a
    damaged chunk is found by :func:`check_chunks` and refused by every reader. An uncompressed
    chunk is closed by :func:`_close_chunk` (``fast``); otherwise by rosbags, the CRC written after."""
    if not hasattr(storage, "close_chunk"):  # sqlite3
        return
    if fast and storage.compression == "":
        storage.close_chunk = partial(_close_chunk, storage)
        return
    original = partial(type(storage).close_chunk, storage)

    def close_chunk() -> None:
        crc = zlib.crc32(storage.chunk.bio.getvalue())
        start = storage.bio.tell()
        original()
        end = storage.bio.tell()
        storage.bio.seek(start + _CRC_AT)
        storage.bio.write(struct.pack("<I", crc))
        storage.bio.seek(end)

    storage.close_chunk = close_chunk


def _close_chunk(storage: Any) -> None:
    """rosbags' ``McapWriter.close_chunk`` for an uncompressed chunk, with its CRC-32: the chunk
    record, its message indexes and its chunk index (kept for the summary) in the same bytes, each
    record packed in one struct (rosbags writes a message index entry by entry: most of a flush)."""
    chunk, bio = storage.chunk, storage.bio
    data = chunk.bio.getvalue()
    size, start, end = len(data), chunk.message_start_time, chunk.message_end_time
    chunk_start = bio.tell()
    bio.write(_CHUNK_HEAD.pack(_CHUNK, _CHUNK_HEAD.size - 9 + size, start, end, size, zlib.crc32(data), 0, size))
    bio.write(data)
    chunk_end = bio.tell()
    offsets = []
    for cid, msgs in chunk.msgs.items():
        offsets.append((cid, bio.tell()))
        n = len(msgs)
        bio.write(struct.pack(f"<BQHI{2 * n}Q", _MESSAGE_INDEX, 2 + 4 + 16 * n, cid, 16 * n, *chain.from_iterable(msgs)))
    index = BytesIO()  # the chunk index record's body: start, end, offset, length, message index offsets, sizes
    index.write(struct.pack(f"<QQQQI{'HQ' * len(offsets)}QIQQ", start, end, chunk_start, chunk_end - chunk_start,
                            10 * len(offsets), *chain.from_iterable(offsets), bio.tell() - chunk_end, 0, size, size))
    storage.chunks.append(index)
    storage.chunk = type(chunk)(2**63 - 1, 0, BytesIO(), defaultdict(list))


def _mcap_append(writer: Any) -> Any:
    """For an MCAP bag, a faster ``writer.write(connection, time_ns, data)`` for a batch of
    (connection, time_ns, data): the same bookkeeping as rosbags' ``Writer.write`` and
    ``McapWriter.write`` (counts, time bounds, the chunk's message index) and the same message
    records, each packed in one struct (rosbags builds one field by field in a BytesIO: 4.5 us a
    message, a third of the recorder's bag), the time bounds kept in locals over the batch.
    None for sqlite3. ``tests/unit/test_bag.py`` holds the bags written both ways byte for byte equal."""
    storage = writer.storage
    if not hasattr(storage, "close_chunk") or writer.compression_mode.name != "NONE":
        return None
    pack = _MESSAGE.pack

    def append(batch: list[tuple[Any, int, bytes]]) -> None:
        if not batch:
            return
        counts, stats = writer.counts, storage.channel_stats
        for conn, time_ns, data in batch:
            if conn.id not in counts:
                writer.write(conn, time_ns, data)  # rosbags' own errors for a connection it does not hold
        times = [time_ns for _, time_ns, _ in batch]
        first, last = min(times), max(times)
        writer.min_timestamp, writer.max_timestamp = min(first, writer.min_timestamp), max(last, writer.max_timestamp)
        storage.message_start_time = min(first, storage.message_start_time)
        storage.message_end_time = max(last, storage.message_end_time)
        chunk = storage.chunk
        bio, index = chunk.bio, chunk.msgs
        lo, hi = chunk.message_start_time, chunk.message_end_time  # the open chunk's bounds, in locals
        for conn, time_ns, data in batch:
            cid = conn.id
            counts[cid] += 1
            stats[cid] += 1
            if time_ns < lo:
                lo = time_ns
            if time_ns > hi:
                hi = time_ns
            index[cid].append((time_ns, bio.tell()))
            bio.write(pack(_MESSAGE_OP, _MESSAGE_FIELDS + len(data), cid, 0, time_ns, time_ns))
            bio.write(data)
            if bio.tell() > _CHUNK_LIMIT:
                chunk.message_start_time, chunk.message_end_time = lo, hi
                storage.close_chunk()
                chunk = storage.chunk
                bio, index = chunk.bio, chunk.msgs
                lo, hi = chunk.message_start_time, chunk.message_end_time
        chunk.message_start_time, chunk.message_end_time = lo, hi

    return append


def _one_by_one(writer: Any) -> Any:
    """A batch written with rosbags' ``writer.write`` (sqlite3, or a compressed MCAP)."""

    def append(batch: list[tuple[Any, int, bytes]]) -> None:
        for conn, time_ns, data in batch:
            writer.write(conn, time_ns, data)

    return append


# MCAP (https://mcap.dev/spec): magic, then records (opcode u8, length u64, body); a chunk's body is
# start u64, end u64, uncompressed size u64, CRC-32 u32, compression (u32 + text), records (u64 + bytes)
_MAGIC = b"\x89MCAP0\r\n"
_CHUNK, _MESSAGE_INDEX, _FOOTER = 0x06, 0x07, 0x02
# a chunk record up to its records: opcode, length, start, end, size, CRC-32, compression "" (u32 0), size again
_CHUNK_HEAD = struct.Struct("<BQQQQIIQ")
_CRC_AT = 1 + 8 + 24  # offset of the CRC from the start of a chunk record
# a message record: opcode, length, then channel id u16, sequence u32, log and publish time u64, data
_MESSAGE, _MESSAGE_OP, _MESSAGE_FIELDS = struct.Struct("<BQHIQQ"), 0x05, 2 + 4 + 8 + 8
_CHUNK_LIMIT = 2**20  # rosbags' McapWriter ends a chunk past this many bytes


@dataclass
class ChunkCheck:
    """Outcome of :func:`check_chunks`: chunks read, chunks without a CRC, what is damaged."""

    chunks: int = 0
    unchecked: int = 0
    verified: int = 0
    damaged: list[str] = field(default_factory=list)


def check_chunks(path: Path) -> ChunkCheck:
    """Walk an MCAP file record by record and verify every chunk's CRC-32 (chunks written with
    CRC 0 cannot be verified and are counted as unchecked). Damage is named by chunk number, file
    offset and log-time span; a broken record structure ends the walk, naming its offset."""
    from rosbags.rosbag2.storage_mcap import DECOMPRESSORS

    out = ChunkCheck()
    data = path.read_bytes()
    if data[:8] != _MAGIC:
        out.damaged.append(f"{path.name}: no MCAP magic at the start")
        return out
    pos = 8
    while pos < len(data):
        if pos + 9 > len(data):
            out.damaged.append(f"{path.name}: cut off at offset {pos} (no footer)")
            break
        op, length = data[pos], int.from_bytes(data[pos + 1 : pos + 9], "little")
        body = pos + 9
        if not 0x01 <= op <= 0x10 or body + length > len(data):
            out.damaged.append(f"{path.name}: record structure broken at offset {pos} (opcode 0x{op:02x}, length {length}); "
                               "the rest of the file is unreadable")  # fmt: skip
            break
        if op == _CHUNK:
            out.chunks += 1
            where = f"chunk {out.chunks} at offset {pos}"
            try:
                t0, t1, size, crc, clen = struct.unpack_from("<QQQII", data, body)
                comp = data[body + 32 : body + 32 + clen].decode()
                rlen = int.from_bytes(data[body + 32 + clen : body + 40 + clen], "little")
                raw = DECOMPRESSORS[comp](data[body + 40 + clen : body + 40 + clen + rlen], size)
                where += f" (log time {t0 / 1e9:.3f}-{t1 / 1e9:.3f} s)"
                if crc == 0:
                    out.unchecked += 1
                elif zlib.crc32(raw) != crc or len(raw) != size:
                    out.damaged.append(f"{where}: CRC mismatch")
                else:
                    out.verified += 1
            except Exception as exc:  # a garbled header: any decoding error
                out.damaged.append(f"{where}: unreadable header ({short(str(exc), 80)})")
        elif op == _FOOTER:
            break
        pos = body + length
    return out


@dataclass(frozen=True)
class BagMessage:
    topic: str
    time_ns: int
    msgtype: str
    data: bytes


@dataclass
class Bag:
    """A bag opened for reading: its metadata and an iterator over its messages."""

    path: Path
    scenario_yaml: str
    complete: bool
    end_reason: str
    topics: dict[str, str]  # topic -> msgtype
    counts: dict[str, int]
    damaged: list[str] = field(default_factory=list)  # chunks failing their CRC (open_bag(damaged_ok=True))
    extra: dict[str, str] = field(default_factory=dict)  # other skijump.* metadata (failure, counts)
    qos: dict[str, list[Any]] = field(default_factory=dict)  # topic -> offered QoS profiles (rosbags Qos)

    def messages(self, topics: Sequence[str] | None = None) -> Iterator[BagMessage]:
        from rosbags.rosbag2 import Reader

        try:
            with Reader(self.path) as reader:
                conns = [c for c in reader.connections if topics is None or c.topic in topics]
                for conn, t, data in reader.messages(connections=conns):
                    yield BagMessage(conn.topic, t, conn.msgtype, bytes(data))
        except BagError:
            raise
        except Exception as exc:  # rosbags and the storage libraries raise many types
            raise BagError(f"bag {self.path} is corrupt or truncated: {short(str(exc), 200)}") from None

    def decode(self, msg: BagMessage) -> Any:
        """The message as a rosbags object (attribute access like the ROS message)."""
        try:
            return typestore().deserialize_cdr(msg.data, msg.msgtype)
        except Exception as exc:
            raise self._undecodable(msg, exc) from None

    def decode_flat(self, msg: BagMessage) -> Any:
        """The message as a flat tuple (:mod:`skijump.record.codec`: what the nodes exchange)."""
        from skijump.record.codec import decode  # (codec imports this module)

        try:
            return decode(msg.data, msg.msgtype)
        except Exception as exc:  # MalformedMessage, or KeyError for a type the store does not hold
            raise self._undecodable(msg, exc) from None

    def _undecodable(self, msg: BagMessage, exc: Exception) -> BagError:
        return BagError(f"bag {self.path}: message on {msg.topic} at {msg.time_ns} ns does not decode: {short(str(exc), 120)}")


def _type_problem(topic: str, msgtype: str, msgdef: str) -> str | None:
    """Why a connection's type cannot be read as this project reads it (None if it can)."""
    from rosbags.typesys import get_types_from_msg

    store = typestore()
    want = RECORDED_TOPICS.get(topic)
    if want is not None and msgtype != want:
        return f"topic {topic} has type {short(msgtype)}; a skijump bag has {want} there"
    if msgtype not in store.fielddefs:
        return f"topic {short(topic)} has type {short(msgtype)}, unknown to this tool (ROS 2 Jazzy and skijump_interfaces types)"
    if msgtype.startswith("skijump_interfaces/") and msgdef:
        try:
            theirs = get_types_from_msg(msgdef, msgtype).get(msgtype)
        except Exception:
            theirs = None
        ours = store.fielddefs[msgtype]
        if theirs != ours:
            if theirs == (ours[0], [f for f in ours[1] if f[0] not in ("run_id", "auth")]):
                return (f"topic {topic}: {msgtype} has no run_id/auth fields: the bag was recorded by an earlier "
                        "version, which this one cannot read")  # fmt: skip
            return f"topic {topic}: the bag's definition of {msgtype} differs from this version's (msgs/)"
    return None


def open_bag(path: Path, damaged_ok: bool = False) -> Bag:
    """Open a bag folder for reading, with a clear one-line BagError when it is missing, never
    closed, not ours, of unknown or mismatched message types, or damaged (a chunk failing its CRC;
    with ``damaged_ok`` the damage is only listed in ``Bag.damaged``)."""
    from rosbags.rosbag2 import Reader

    path = Path(path)
    if not path.exists():
        raise BagError(f"no bag at {path}")
    if path.is_file():
        path = path.parent
    if not (path / "metadata.yaml").exists():
        if any(path.glob("*.mcap")) or any(path.glob("*.db3")):
            raise BagError(
                f"bag {path} was never closed (no metadata.yaml: its recorder was killed?); "
                f"recover what it holds with: ./skijump bag recover {path}"
            )
        raise BagError(f"{path} is not a rosbag2 bag (no metadata.yaml)")
    try:
        meta = read_yaml(path / "metadata.yaml", METADATA_LIMIT)
        info = meta["rosbag2_bagfile_information"]
        custom = dict(info.get("custom_data") or {})
        files = [path / str(f) for f in info.get("relative_file_paths") or ()]
    except (OSError, YamlRefused, TypeError, KeyError, ValueError) as exc:
        raise BagError(f"bag {path}: metadata.yaml is unreadable: {short(str(exc), 200)}") from None
    damaged = [p for f in files if f.suffix == ".mcap" and f.is_file() for p in check_chunks(f).damaged]
    said = f"{path} is not a readable rosbag2 bag: it is damaged: {'; '.join(damaged[:3])}{' ...' if len(damaged) > 3 else ''}"
    if damaged and not damaged_ok:
        raise BagError(said)
    try:
        with Reader(path) as reader:
            conns = list(reader.connections)
    except Exception as exc:  # rosbags and the storage libraries raise many types
        raise BagError((said + "; and" if damaged else f"{path} is not a readable rosbag2 bag:") + f" {short(str(exc), 200)}") from None
    for c in conns:
        problem = _type_problem(c.topic, c.msgtype, getattr(c.msgdef, "data", "") or "")
        if problem:
            raise BagError(f"bag {path}: {problem}")
    scenario = custom.get("skijump.scenario")
    if scenario is None:
        side = path / "scenario.yaml"
        scenario = side.read_text(encoding="utf-8") if side.exists() else ""
    topics = {c.topic: c.msgtype for c in conns}
    counts = {c.topic: c.msgcount for c in conns}
    bag = Bag(path, scenario, custom.get("skijump.complete") == "true", custom.get("skijump.end_reason", ""), topics, counts)
    bag.damaged = damaged
    bag.qos = {c.topic: list(getattr(c.ext, "offered_qos_profiles", None) or []) for c in conns}
    bag.extra = {k: v for k, v in custom.items() if k.startswith("skijump.") and k not in ("skijump.scenario",)}
    return bag


def _read_unclosed(mcap: Path) -> tuple[dict[int, str], list[tuple[str, int, bytes]]]:
    """Channels (id -> topic) and messages of skijump topics of an MCAP file whose writer never
    wrote its summary, up to the first unreadable record."""
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader

    schemas: dict[int, str] = {}
    topics: dict[int, str] = {}
    messages: list[tuple[str, int, bytes]] = []
    try:
        with mcap.open("rb") as f:
            for rec in StreamReader(f, skip_magic=False).records:
                if isinstance(rec, Schema):
                    schemas[rec.id] = rec.name
                elif isinstance(rec, Channel):
                    want = RECORDED_TOPICS.get(rec.topic)
                    if want is not None and schemas.get(rec.schema_id) == want:
                        topics[rec.id] = rec.topic
                elif isinstance(rec, Message) and rec.channel_id in topics:
                    messages.append((topics[rec.channel_id], rec.log_time, bytes(rec.data)))
    except Exception as exc:  # the truncated tail (any parse error ends the usable part)
        if not schemas and not topics:
            raise BagError(f"{mcap} holds no readable MCAP records: {short(str(exc) or type(exc).__name__, 120)}") from None
    return topics, messages


def recover_bag(path: Path, reason: str, dest: Path | None = None) -> tuple[Path, int]:
    """Write a new bag at ``dest`` (default ``<path>-recovered`` beside it) from every complete
    record of an MCAP bag its writer never closed, marked incomplete (``skijump.complete`` "false",
    ``end_reason`` ``reason``); the original is never changed. Returns (dest, messages recovered).
    Raises BagError, writing nothing, if the bag is closed already, is not a skijump bag (no
    scenario.yaml, no skijump topic) or holds nothing readable, or if ``dest`` exists."""
    path = Path(path)
    dest = Path(dest) if dest is not None else path.with_name(path.name + "-recovered")
    if (path / "metadata.yaml").exists():
        raise BagError(f"bag {path} was closed normally; nothing to recover")
    files = sorted(path.glob("*.mcap")) if path.is_dir() else []
    if len(files) != 1:
        raise BagError(f"{path} holds {len(files)} MCAP files; can recover exactly one (sqlite3 bags are not recovered)")
    side = path / "scenario.yaml"
    if not side.is_file():
        raise BagError(f"{path} is not a skijump bag (no scenario.yaml beside {files[0].name}); nothing written")
    if dest.exists():
        raise BagError(f"{dest} already exists; give another destination")
    scenario = side.read_text(encoding="utf-8")
    topics, messages = _read_unclosed(files[0])
    if not topics:
        raise BagError(f"{files[0]} is not a skijump bag (none of its channels is a skijump topic); nothing written")
    work = dest.parent / f".{dest.name}.recovering"  # our own scratch: renamed to dest when complete
    shutil.rmtree(work, ignore_errors=True)
    try:
        writer = BagWriter(work / dest.name, scenario, "mcap", {t: RECORDED_TOPICS[t] for t in topics.values()})
        for topic, t, data in messages:
            writer.write(topic, t, data)
        last = f" (last log time {messages[-1][1] / 1e9:.3f} s)" if messages else ""
        writer.close(False, f"{reason}: {len(messages)} message(s) recovered{last}")
        (work / dest.name).rename(dest)
    except OSError as exc:
        raise BagError(f"could not write the recovered bag {dest}: {exc.strerror or exc}; {path} is unchanged") from None
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return dest, len(messages)
