"""Rosbag2 bags of a run, written and read with the ``rosbags`` library (no rosbag2 needed).

Format: a rosbag2 folder, metadata version 9 (Jazzy), MCAP storage by default (sqlite3 as an
option), CDR-serialized messages with their definitions embedded (MCAP schemas / the sqlite3
``message_definition`` column), so any ROS 2 tool can decode the bag without this project.

Self-describing: the bag's metadata ``custom_data`` holds ``skijump.scenario`` (the validated
scenario, YAML), ``skijump.complete`` ("true" only when the run ended normally) and
``skijump.end_reason``; ``scenario.yaml`` is also written beside the storage file.

Log times are sim times (ns): the same scenario and seed give the same bag contents run after run.

A bag whose writer never closed it (its recorder was SIGKILLed) has no ``metadata.yaml`` and an MCAP
file without its summary; :func:`open_bag` refuses it with a :class:`~skijump.errors.BagError` that
says so, and :func:`recover_bag` (called by the launcher when its recorder dies, or
``python -m skijump.tools.bag recover BAG``) rewrites it from every complete record, marked
incomplete. The writer fills MCAP chunks of up to 1 MiB before writing them out; the recorder
ends a chunk every few steps (:meth:`BagWriter.flush`), so a killed recorder loses only the
last few steps it wrote.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from skijump.errors import BagError

ROOT = Path(__file__).resolve().parents[3]
MSG_DIR = ROOT / "msgs" / "skijump_interfaces" / "msg"
STORAGES = ("mcap", "sqlite3")

# topic -> message type recorded by every run (names as in skijump.nodes.topics)
RECORDED_TOPICS: dict[str, str] = {
    "/clock": "rosgraph_msgs/msg/Clock",
    "/lockstep/tick": "skijump_interfaces/msg/Tick",
    "/carrier/deck_state": "skijump_interfaces/msg/DeckState",
    "/airwake/wind": "skijump_interfaces/msg/Wind",
    "/aircraft/state": "skijump_interfaces/msg/AircraftState",
    "/aircraft/gear": "skijump_interfaces/msg/GearState",
    "/aircraft/events": "skijump_interfaces/msg/Event",
    "/pilot/input": "skijump_interfaces/msg/PilotInput",
    "/lso/launch_command": "skijump_interfaces/msg/LaunchCommand",
    "/lso/status": "skijump_interfaces/msg/LsoStatus",
}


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
        self._writer.set_custom_data("skijump.scenario", scenario_yaml)
        self._writer.set_custom_data("skijump.complete", "false")
        (path / "scenario.yaml").write_text(scenario_yaml, encoding="utf-8")
        store = typestore()
        self._conns = {
            topic: self._writer.add_connection(topic, msgtype, typestore=store)
            for topic, msgtype in (topics or RECORDED_TOPICS).items()
        }
        self.counts = dict.fromkeys(self._conns, 0)
        self._closed = False

    def write(self, topic: str, time_ns: int, cdr: bytes) -> None:
        """Write CDR bytes from any serializer: they are decoded and encoded again with rosbags,
        whose encoder zeroes the alignment padding that Fast CDR leaves uninitialized, so equal
        messages give equal bytes (deterministic bags)."""
        msgtype = self._conns[topic].msgtype
        self.write_message(topic, time_ns, typestore().deserialize_cdr(cdr, msgtype))

    def write_message(self, topic: str, time_ns: int, msg: Any) -> None:
        """Write a rosbags message object."""
        conn = self._conns[topic]
        self._writer.write(conn, time_ns, typestore().serialize_cdr(msg, conn.msgtype))
        self.counts[topic] += 1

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

    def close(self, complete: bool, reason: str) -> None:
        if self._closed:
            return
        self._closed = True
        self._writer.set_custom_data("skijump.complete", "true" if complete else "false")
        self._writer.set_custom_data("skijump.end_reason", reason)
        self._writer.close()

    def __enter__(self) -> BagWriter:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        self.close(exc_type is None, "done" if exc_type is None else f"error: {exc}")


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
            raise BagError(f"bag {self.path} is corrupt or truncated: {exc}") from None

    def decode(self, msg: BagMessage) -> Any:
        """The message as a rosbags object (attribute access like the ROS message)."""
        try:
            return typestore().deserialize_cdr(msg.data, msg.msgtype)
        except Exception as exc:
            raise BagError(f"bag {self.path}: message on {msg.topic} at {msg.time_ns} ns does not decode: {exc}") from None


def open_bag(path: Path) -> Bag:
    """Open a bag folder for reading, with a clear error when it is missing or damaged."""
    from rosbags.rosbag2 import Reader

    if not path.exists():
        raise BagError(f"no bag at {path}")
    if path.is_file():
        path = path.parent
    if not (path / "metadata.yaml").exists():
        if any(path.glob("*.mcap")) or any(path.glob("*.db3")):
            raise BagError(
                f"bag {path} was never closed (no metadata.yaml: its recorder was killed?); "
                f"recover what it holds with: python -m skijump.tools.bag recover {path}"
            )
        raise BagError(f"{path} is not a rosbag2 bag (no metadata.yaml)")
    try:
        with Reader(path) as reader:
            topics = {c.topic: c.msgtype for c in reader.connections}
            counts = {c.topic: c.msgcount for c in reader.connections}
        meta = yaml.safe_load((path / "metadata.yaml").read_text(encoding="utf-8"))
        custom = dict(meta["rosbag2_bagfile_information"].get("custom_data") or {})
    except Exception as exc:  # rosbags and the storage libraries raise many types
        raise BagError(f"{path} is not a readable rosbag2 bag: {exc}") from None
    scenario = custom.get("skijump.scenario")
    if scenario is None:
        side = path / "scenario.yaml"
        scenario = side.read_text(encoding="utf-8") if side.exists() else ""
    return Bag(path, scenario, custom.get("skijump.complete") == "true", custom.get("skijump.end_reason", ""), topics, counts)


def recover_bag(path: Path, reason: str) -> int:
    """Rewrite an MCAP bag its writer never closed (no ``metadata.yaml``) from every complete record
    of its file, as a regular bag marked incomplete (``skijump.complete`` "false", ``end_reason``
    ``reason``); returns the number of messages recovered. Raises BagError if there is nothing to
    recover from (not an MCAP bag, no readable header, or the bag is closed already)."""
    import shutil

    from mcap.records import Channel, Message
    from mcap.stream_reader import StreamReader

    path = Path(path)
    if (path / "metadata.yaml").exists():
        raise BagError(f"bag {path} was closed normally; nothing to recover")
    files = sorted(path.glob("*.mcap"))
    if len(files) != 1:
        raise BagError(f"{path} holds {len(files)} MCAP files; can recover exactly one (sqlite3 bags are not recovered)")
    side = path / "scenario.yaml"
    scenario = side.read_text(encoding="utf-8") if side.exists() else ""
    topics: dict[int, str] = {}
    messages: list[tuple[str, int, bytes]] = []
    try:
        with files[0].open("rb") as f:
            for rec in StreamReader(f, skip_magic=False).records:
                if isinstance(rec, Channel):
                    topics[rec.id] = rec.topic
                elif isinstance(rec, Message) and topics.get(rec.channel_id) in RECORDED_TOPICS:
                    messages.append((topics[rec.channel_id], rec.log_time, bytes(rec.data)))
    except Exception as exc:  # the truncated tail (any parse error ends the usable part)
        if not topics and not messages:
            raise BagError(f"{files[0]} holds no readable MCAP records: {exc}") from None
    # written beside, under the same folder name (metadata.yaml names the storage file after it)
    work = path.parent / f".{path.name}.recovering"
    if work.exists():
        shutil.rmtree(work)
    with_topics = {t: RECORDED_TOPICS[t] for t in topics.values() if t in RECORDED_TOPICS} or RECORDED_TOPICS
    writer = BagWriter(work / path.name, scenario, "mcap", with_topics)
    try:
        for topic, t, data in messages:
            writer.write(topic, t, data)
    finally:
        last = f" (last log time {messages[-1][1] / 1e9:.3f} s)" if messages else ""
        writer.close(False, f"{reason}: {len(messages)} message(s) recovered{last}")
    files[0].unlink()
    for item in (work / path.name).iterdir():
        item.replace(path / item.name)
    shutil.rmtree(work)
    return len(messages)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m skijump.tools.bag recover BAG``: recover a bag its recorder left open."""
    import argparse
    import sys

    p = argparse.ArgumentParser(prog="python -m skijump.tools.bag", description=main.__doc__)
    p.add_argument("action", choices=["recover"])
    p.add_argument("bag", type=Path)
    args = p.parse_args(argv)
    try:
        n = recover_bag(args.bag, "bag recovered after the recorder died")
    except BagError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(f"{args.bag}: recovered {n} message(s); marked incomplete")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
