"""Bags never lie and are never destroyed: chunk CRCs, recovery beside the original, foreign bags,
unknown and mismatched types, garbled metadata, failed runs.

One in-process bag of the paper scenario (2 s) is shared by the module; a recorder-like bag with a
chunk every 10 steps is written from its messages.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from skijump.errors import BagError
from skijump.record.bag import BagWriter, _checksum_chunks, _one_by_one, check_chunks, open_bag, recover_bag
from skijump.sim.scenario import scenario_text, validate_scenario
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scenario():
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text(encoding="utf-8"))
    doc["sim"]["end_time_s"] = 2.0
    return validate_scenario(doc)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, scenario) -> Path:
    path = tmp_path_factory.mktemp("ref") / "bag"
    run_in_process(scenario, path)
    return path


def messages(path: Path) -> list[tuple[str, int, bytes]]:
    bag = open_bag(path)
    return [(m.topic, m.time_ns, m.data) for m in bag.messages()]


@pytest.fixture(scope="module")
def chunked(tmp_path_factory, scenario, reference) -> Path:
    """The reference's messages written as the recorder writes them: a chunk every 10 steps."""
    path = tmp_path_factory.mktemp("chunked") / "bag"
    with BagWriter(path, scenario_text(scenario)) as w:
        for topic, t, data in messages(reference):
            if topic == "/clock" and t and (t // 10_000_000) % 10 == 0:
                w.flush()  # before step 10, 20, ...: as the recorder, after steps 9, 19, ...
            w.write(topic, t, data)
    return path


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "skijump.cli", *args], capture_output=True, text=True, timeout=120)


def digest(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


def test_the_fast_message_append_writes_the_bag_rosbags_writes(scenario, reference: Path, chunked: Path, tmp_path: Path) -> None:
    # BagWriter packs a step's message records itself (skijump.record.bag._mcap_append) and closes
    # its chunks itself (_close_chunk), with rosbags' bookkeeping: the bag must be the one rosbags'
    # own Writer.write and close_chunk make of the same messages one by one (the CRC written after),
    # file for file and byte for byte (chunks, indexes, statistics, metadata); chunks end by size
    # too, within a step's batch
    def write(path: Path, fast: bool, copies: int) -> Path:
        with BagWriter(path, scenario_text(scenario)) as w:
            if not fast:
                w._append = _one_by_one(w._writer)
                _checksum_chunks(w._writer.storage, fast=False)
            step: list[tuple[str, int, bytes]] = []
            for k in range(copies):
                for topic, t, data in messages(reference):
                    if topic == "/clock":  # a step's records, as the recorder writes them
                        w.write_many(step)
                        step = []
                        if copies == 1 and t and (t // 10_000_000) % 10 == 0:
                            w.flush()
                    if fast:
                        step.append((topic, t + k * 10**10, data))
                    else:
                        w.write_cdr(topic, t + k * 10**10, data)
            w.write_many(step)
        return path

    for copies in (1, 8):  # 8 runs' messages (4.8 MB) unflushed: chunks end past rosbags' 1 MiB, within a step
        fast = write(tmp_path / "fast" / f"bag{copies}", True, copies)  # one name: the files name the bag
        slow = write(tmp_path / "slow" / f"bag{copies}", False, copies)
        names = sorted(p.name for p in fast.iterdir())
        assert names == sorted(p.name for p in slow.iterdir())
        for name in names:
            assert (fast / name).read_bytes() == (slow / name).read_bytes(), name
    assert messages(tmp_path / "fast" / "bag1") == messages(chunked)


def test_every_chunk_carries_a_crc_that_verifies(chunked: Path) -> None:
    check = check_chunks(next(chunked.glob("*.mcap")))
    assert check.chunks == 21 and check.verified == 21 and check.damaged == []  # steps 0-199 in 20 chunks, then 200
    res = cli("bag", "info", str(chunked))
    assert res.returncode == 0 and "chunks: 21, CRC verified: 21, without CRC: 0, problems: 0" in res.stdout, res


def test_a_flipped_byte_is_found_named_by_its_chunk_and_refused_by_readers(chunked: Path, tmp_path: Path) -> None:
    bad = tmp_path / "bag"
    shutil.copytree(chunked, bad)
    f = next(bad.glob("*.mcap"))
    raw = bytearray(f.read_bytes())
    check = check_chunks(f)
    assert check.chunks == 21
    offsets = _chunk_offsets(bytes(raw))  # one byte inside the 5th chunk's records (0.40-0.49 s)
    raw[offsets[4] + 200] ^= 0x01
    f.write_bytes(bytes(raw))
    check = check_chunks(f)
    assert check.verified == 20 and check.damaged == [f"chunk 5 at offset {offsets[4]} (log time 0.400-0.490 s): CRC mismatch"]
    res = cli("bag", "info", str(bad))
    assert res.returncode == 1, res
    assert f"DAMAGED chunk 5 at offset {offsets[4]} (log time 0.400-0.490 s): CRC mismatch" in res.stdout
    assert res.stderr.count("\n") == 1 and "is damaged" in res.stderr
    with pytest.raises(BagError, match=r"it is damaged: chunk 5 at offset \d+ \(log time 0\.400-0\.490 s\): CRC mismatch"):
        open_bag(bad)  # analysis and replay open every bag with open_bag
    res = cli("analyze", str(bad), "--out", str(tmp_path / "an"))
    assert res.returncode == 1 and res.stderr.count("\n") == 1 and "CRC mismatch" in res.stderr, res


def _chunk_offsets(data: bytes) -> list[int]:
    """Offsets of the chunk records of an MCAP file (record: opcode u8, length u64, body)."""
    pos, out = 8, []
    while pos + 9 <= len(data):
        op, length = data[pos], int.from_bytes(data[pos + 1 : pos + 9], "little")
        if op == 0x06:
            out.append(pos)
        if op == 0x02:
            break
        pos += 9 + length
    return out


def _unclose(bag: Path, to: Path, keep: float) -> Path:
    """A copy of ``bag`` as a killed recorder leaves it: no metadata.yaml, the file cut short."""
    to.mkdir()
    shutil.copy(bag / "scenario.yaml", to)
    data = next(bag.glob("*.mcap")).read_bytes()
    (to / f"{to.name}.mcap").write_bytes(data[: int(len(data) * keep)])
    return to


def test_recover_writes_a_new_bag_beside_and_leaves_the_original_unchanged(chunked: Path, reference: Path, tmp_path: Path) -> None:
    unclosed = _unclose(chunked, tmp_path / "bag", 0.5)
    before = digest(unclosed)
    res = cli("bag", "recover", str(unclosed))
    assert res.returncode == 0, res
    dest = tmp_path / "bag-recovered"
    assert f"into {dest}" in res.stdout and "is unchanged" in res.stdout
    assert digest(unclosed) == before  # nothing of the original is deleted or rewritten
    got = messages(dest)
    want = messages(reference)
    assert 0 < len(got) < len(want) and got == want[: len(got)]  # a prefix of the run, whole chunks
    bag = open_bag(dest)
    assert not bag.complete and "message(s) recovered" in bag.end_reason
    recovered = digest(dest)
    res = cli("bag", "recover", str(unclosed))  # again: the destination exists, nothing is overwritten
    assert res.returncode == 1 and "already exists" in res.stderr
    assert digest(dest) == recovered and digest(unclosed) == before


def test_recover_refuses_a_foreign_or_closed_bag_and_writes_nothing(chunked: Path, tmp_path: Path) -> None:
    from mcap.writer import Writer

    foreign = tmp_path / "foreign"
    foreign.mkdir()
    with (foreign / "x.mcap").open("wb") as f:  # an MCAP file of someone else's, no summary written yet
        w = Writer(f, use_chunking=False)
        w.start()
        sid = w.register_schema("other/msg/Thing", "jsonschema", b"{}")
        cid = w.register_channel("/camera", "json", sid)
        for i in range(10):
            w.add_message(cid, log_time=i, data=b"{}", publish_time=i)
        f.flush()
    (foreign / "scenario.yaml").write_text("name: x\n")
    before = digest(foreign)
    with pytest.raises(BagError, match="is not a skijump bag \\(none of its channels is a skijump topic\\); nothing written"):
        recover_bag(foreign, "test")
    (foreign / "scenario.yaml").unlink()
    with pytest.raises(BagError, match="is not a skijump bag \\(no scenario.yaml"):
        recover_bag(foreign, "test")
    with pytest.raises(BagError, match="was closed normally; nothing to recover"):
        recover_bag(chunked, "test")
    assert digest(foreign) == {k: v for k, v in before.items() if k != "scenario.yaml"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["foreign"]  # no new bag, no scratch left


def _rewrite_types(src: Path, dst: Path, topic: str, msgtype: str, msgdef: str) -> None:
    """A closed bag like ``src`` whose ``topic`` has another type (written with rosbags)."""
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(get_types_from_msg(msgdef, msgtype))
    cls = store.types[msgtype]
    msg = cls(value=1.0) if msgdef == "float64 value" else cls(step=1, time=store.types["builtin_interfaces/msg/Time"](0, 0),
                                                               dt=0.01, final=False)  # fmt: skip
    with Writer(dst, version=9) as w:
        conn = w.add_connection(topic, msgtype, typestore=store)
        w.write(conn, 0, store.serialize_cdr(msg, msgtype))
    shutil.copy(src / "scenario.yaml", dst)


@pytest.mark.parametrize(
    ("topic", "msgtype", "msgdef", "message"),
    [
        ("/mystery", "acme_msgs/msg/Gadget", "float64 value", "topic /mystery has type acme_msgs/msg/Gadget, unknown to this tool"),
        ("/aircraft/state", "acme_msgs/msg/Gadget", "float64 value",
         "topic /aircraft/state has type acme_msgs/msg/Gadget; a skijump bag has skijump_interfaces/msg/AircraftState there"),
        ("/lso/status", "skijump_interfaces/msg/LsoStatus", "float64 value",
         "topic /lso/status: the bag's definition of skijump_interfaces/msg/LsoStatus differs from this version's"),
        ("/lockstep/tick", "skijump_interfaces/msg/Tick", "uint64 step\nbuiltin_interfaces/Time time\nfloat64 dt\nbool final",
         "skijump_interfaces/msg/Tick has no run_id/auth fields: the bag was recorded by an earlier version"),
    ],
)  # fmt: skip
def test_unknown_and_mismatched_types_give_one_line(reference: Path, tmp_path: Path, topic, msgtype, msgdef, message) -> None:
    bag = tmp_path / "bag"
    _rewrite_types(reference, bag, topic, msgtype, msgdef)
    with pytest.raises(BagError, match=message):
        open_bag(bag)
    for args in (["replay", str(bag), "--asap"], ["analyze", str(bag), "--out", str(tmp_path / "an")], ["bag", "info", str(bag)]):
        res = cli(*args)
        assert res.returncode == 1 and res.stderr.count("\n") == 1 and message in res.stderr, (args, res)
        assert "Traceback" not in res.stderr


@pytest.mark.parametrize("garble", ["binary", "not a mapping", "no custom data section", "huge"])
def test_garbled_metadata_gives_one_line(reference: Path, tmp_path: Path, garble: str) -> None:
    bag = tmp_path / "bag"
    shutil.copytree(reference, bag)
    meta = bag / "metadata.yaml"
    text = {"binary": b"\xff\xfe\x00garbage", "not a mapping": b"- 1\n- 2\n", "no custom data section": b"a: [1, 2\n",
            "huge": b"x: " + b"9" * 200_000}[garble]  # fmt: skip
    meta.write_bytes(text)
    res = cli("bag", "info", str(bag))
    assert res.returncode == 1 and res.stderr.count("\n") == 1 and "metadata.yaml is unreadable" in res.stderr, res
    assert len(res.stderr) < 500


def test_a_failed_run_closes_its_bag_incomplete_with_the_failure(scenario, tmp_path: Path) -> None:
    w = BagWriter(tmp_path / "bag", scenario_text(scenario))
    failure = "the clock reports a failed run: participant(s) lso did not acknowledge step 30 (t = 0.300 s) within 10 s"
    w.close(True, f"failed: {failure}", failure)  # even asked "complete", a failure is never complete
    bag = open_bag(tmp_path / "bag")
    assert not bag.complete and bag.extra["skijump.failure"] == failure
    res = cli("bag", "info", str(tmp_path / "bag"))
    assert f"INCOMPLETE (failed: {failure})" in res.stdout and f"skijump.failure: {failure}" in res.stdout


def test_a_runs_messages_come_back_the_same_through_rosbags_and_rclpy() -> None:
    # the nodes publish rosbags' encoding of every message (skijump.record.messages); a node reads it
    # with rosbags (the recorder encodes it again for its bag, as the in-process run does once),
    # any other ROS 2 program with rclpy (consoles, RViz): every message of a run must come back
    # the same both ways, to the byte
    from rclpy.serialization import deserialize_message, serialize_message

    from skijump.nodes.standard_msgs import SceneStream
    from skijump.record.messages import from_cdr, to_cdr
    from skijump.record.steptable import RECORDED_TOPICS, message_class
    from skijump.sim.runner import run
    from skijump.sim.scenario import load_scenario
    from skijump.tools.inprocess import step_records

    sc = load_scenario(ROOT / "scenarios" / "paper_sea_state_4.yaml", [("sim.end_time_s", 0.5)])
    msgs: list = []
    scene = SceneStream(sc, 10_000_000)
    run(sc, observer=lambda k, out: msgs.extend(step_records(out, 10_000_000, 0.01, out.wind is None, scene)))
    assert {t for t, _, _ in msgs} == set(RECORDED_TOPICS)  # every type (the final step has the end event)
    for topic, _, data in msgs:
        typ = RECORDED_TOPICS[topic]
        assert to_cdr(from_cdr(data, typ)) == data
        # rclpy's serializer leaves the padding as it finds it: compare what rosbags makes of it
        assert to_cdr(from_cdr(serialize_message(deserialize_message(data, message_class(typ))), typ)) == data
