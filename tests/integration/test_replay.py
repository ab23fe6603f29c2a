"""Replay of a bag on ROS 2: a subscriber process (keep-all, reliable, raw bytes) receives every
message of the bag, per topic in bag order and byte for byte (up to the RTPS payload padding); the
paced replay keeps the recorded pace scaled by the rate; the topic filter replays only the topics
asked for; the replay waits for a subscriber and starts anyway after the timeout.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from rosrun import env_for

from skijump.record.bag import open_bag
from skijump.sim.scenario import validate_scenario
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]

SINK = r"""
import importlib, json, os, sys, time
import rclpy
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

topics, expected, out = json.loads(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
rclpy.init()
node = rclpy.create_node("replay_sink")
# keep-all reliable volatile: compatible with every replay writer, never drops a sample itself
qos = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                 durability=DurabilityPolicy.VOLATILE)
got = []
for topic, msgtype in topics.items():
    pkg, kind, name = msgtype.split("/")
    cls = getattr(importlib.import_module(f"{pkg}.{kind}"), name)
    node.create_subscription(cls, topic, lambda data, topic=topic: got.append((topic, bytes(data), time.monotonic())),
                             qos, raw=True)
deadline = time.monotonic() + 90.0
while len(got) < expected and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
linger = time.monotonic() + 1.0  # anything beyond the expected messages would show up here
while time.monotonic() < linger:
    rclpy.spin_once(node, timeout_sec=0.05)
with open(out, "w") as f:
    for topic, data, t in got:
        f.write(json.dumps({"topic": topic, "data": data.hex(), "t": t}) + "\n")
# what was received is on disk: exit without the middleware's teardown, which a loaded machine has
# seen hang past the test's wait (the nodes' own exits are backstopped the same way: exit_timer)
os._exit(0)
"""


@pytest.fixture(scope="module")
def bag(tmp_path_factory) -> Path:
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text())
    doc["sim"]["end_time_s"] = 3.0
    doc["lso"]["policy"] = "immediate"  # release at 2 s: the events topic carries messages too
    path = tmp_path_factory.mktemp("replay") / "bag"
    run_in_process(validate_scenario(doc), path)
    return path


def same_cdr(received: bytes, recorded: bytes) -> bool:
    """The same serialized message: encapsulation kind and payload equal, up to the trailing alignment
    padding that Fast DDS adds to a payload (to a multiple of 4 bytes; DDS-XTypes 1.3, 7.6.3.1.2; the
    options field, bytes 2-3, may or may not record it): at most 3 extra zero bytes."""
    extra = received[len(recorded) :]
    return (
        len(extra) <= 3
        and not any(extra)
        and received[:2] == recorded[:2]
        and received[4 : len(recorded)] == recorded[4:]
    )


def same_lists(received: list[bytes] | None, recorded: list[bytes]) -> bool:
    return received is not None and len(received) == len(recorded) and all(map(same_cdr, received, recorded))


def bag_messages(path: Path, topics: list[str] | None = None) -> dict[str, list[bytes]]:
    out: dict[str, list[bytes]] = {}
    for m in open_bag(path).messages(topics):
        out.setdefault(m.topic, []).append(m.data)
    return out


def start_sink(tmp: Path, bag: Path, expected: int, domain_id: int) -> tuple[subprocess.Popen, Path]:
    script, out = tmp / "sink.py", tmp / "received.jsonl"
    script.write_text(SINK)
    topics = open_bag(bag).topics
    proc = subprocess.Popen(
        [sys.executable, str(script), json.dumps(topics), str(expected), str(out)],
        env=env_for(domain_id),
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    return proc, out


def replay(bag: Path, domain_id: int, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "skijump.cli",
            "replay",
            str(bag),
            "--domain-id",
            str(domain_id),
            "--json",
            *args,
        ],
        env=env_for(domain_id),
        check=False,
        capture_output=True,
        text=True,
        timeout=120,
    )


def stats_of(r: subprocess.CompletedProcess[str]) -> dict:
    """The --json statistics line; the last line is achieved_rate=<x>, the same figure."""
    lines = r.stdout.strip().splitlines()
    stats = json.loads(lines[-2])
    assert lines[-1] == f"achieved_rate={stats['achieved_rate']:.3f}"
    return stats


def received(sink: subprocess.Popen, out: Path) -> list[dict]:
    sink.wait(timeout=120)
    assert sink.returncode == 0, sink.stdout.read() if sink.stdout else ""
    return [json.loads(line) for line in out.read_text().splitlines()]


def by_topic(rows: list[dict]) -> dict[str, list[bytes]]:
    out: dict[str, list[bytes]] = {}
    for r in rows:
        out.setdefault(r["topic"], []).append(bytes.fromhex(r["data"]))
    return out


def test_asap_replay_delivers_every_message_in_order(bag, tmp_path, domain_id):
    want = bag_messages(bag)
    total = sum(len(v) for v in want.values())
    assert set(want) == set(open_bag(bag).topics) and len(want["/aircraft/events"]) == 2
    sink, out = start_sink(tmp_path, bag, total, domain_id)
    r = replay(bag, domain_id, "--asap", "--wait-all", "--wait", "30")
    assert r.returncode == 0, r.stderr
    stats = stats_of(r)
    assert stats["matched"] is True
    assert stats["counts"] == {t: len(v) for t, v in want.items()}
    got = received(sink, out)
    assert len(got) == total
    have = by_topic(got)
    for topic, msgs in want.items():
        assert same_lists(have.get(topic), msgs), topic  # every message, in bag order, same bytes


def test_paced_replay_keeps_the_pace_and_the_topic_filter(bag, tmp_path, domain_id):
    topics = ["/clock", "/aircraft/state"]
    want = bag_messages(bag, topics)
    total = sum(len(v) for v in want.values())
    rate = 2.0
    sink, out = start_sink(tmp_path, bag, total, domain_id)
    r = replay(
        bag,
        domain_id,
        "--rate",
        str(rate),
        "--topics",
        *topics,
        "--wait-all",
        "--wait",
        "30",
    )
    assert r.returncode == 0, r.stderr
    stats = stats_of(r)
    got = received(sink, out)
    have = by_topic(got)
    assert set(have) == set(topics)  # nothing from the other topics, within a 1 s linger
    assert all(same_lists(have[t], want[t]) for t in topics)
    # the last message (log time t_first + span) is due span / rate after the first; it may be late by
    # scheduling and acknowledgement waits: 1.5 s of slack for a loaded test machine
    due = stats["span_s"] / rate
    assert stats["span_s"] == pytest.approx(3.0, abs=0.011)  # steps 0..300 of 10 ms
    assert due <= stats["publish_wall_s"] < due + 1.5
    assert stats["achieved_rate"] == pytest.approx(stats["span_s"] / stats["publish_wall_s"], rel=1e-12)
    clock = [row["t"] for row in got if row["topic"] == "/clock"]
    assert clock[-1] - clock[0] >= 0.9 * due  # the subscriber saw the pace too (10 % for delivery jitter)


def test_replay_starts_after_the_wait_timeout_without_subscribers(bag, domain_id):
    t0 = time.monotonic()
    r = replay(bag, domain_id, "--asap", "--wait", "0.5", "--topics", "/aircraft/events")
    assert r.returncode == 0, r.stderr
    assert "no subscriber matched within 0.5 s; starting anyway" in r.stderr
    assert stats_of(r)["counts"] == {"/aircraft/events": 2}
    assert time.monotonic() - t0 >= 0.5


def test_unknown_topic_is_refused_by_name(bag, domain_id):
    r = replay(bag, domain_id, "--topics", "/no/such/topic")
    assert r.returncode == 2
    assert "--topics: /no/such/topic not in the bag" in r.stderr and "Traceback" not in r.stderr


def test_start_and_end_replay_only_that_range_of_the_bag(bag, tmp_path, domain_id):
    b = open_bag(bag)
    t0 = next(b.messages()).time_ns
    # messages whose log time lies in [1.0 s, 2.0 s] after the bag's first message
    want = [m.data for m in b.messages(["/aircraft/state"]) if 1.0 <= (m.time_ns - t0) / 1e9 <= 2.0]
    assert len(want) == 101  # steps 100..200 of 10 ms
    sink, out = start_sink(tmp_path, bag, len(want), domain_id)
    r = replay(bag, domain_id, "--asap", "--topics", "/aircraft/state", "--start", "1", "--end", "2", "--wait", "30")
    assert r.returncode == 0, r.stderr
    stats = stats_of(r)
    assert stats["counts"] == {"/aircraft/state": 101} and stats["span_s"] == pytest.approx(1.0, abs=1e-9)
    assert same_lists(by_topic(received(sink, out)).get("/aircraft/state"), want)


def test_loop_replays_the_range_until_interrupted(bag, domain_id):
    proc = subprocess.Popen([sys.executable, "-m", "skijump.cli",
            "replay", str(bag), "--domain-id", str(domain_id), "--json",
                             "--rate", "20", "--loop", "--end", "0.5", "--topics", "/clock", "--wait", "0"],
                            env=env_for(domain_id), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(4.0)  # 0.5 s of bag at 20x = 25 ms per pass: many passes (the start takes ~1 s)
    proc.send_signal(2)  # Ctrl-C: the normal end of a loop
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    lines = out.strip().splitlines()
    stats = json.loads(lines[-2])
    assert lines[-1].startswith("achieved_rate=") and stats["interrupted"] is True and stats["passes"] >= 2
    per_pass = 51  # /clock of steps 0..50
    assert stats["passes"] * per_pass <= stats["counts"]["/clock"] < (stats["passes"] + 1) * per_pass


def test_bad_range_is_refused_naming_the_option(bag, domain_id):
    r = replay(bag, domain_id, "--start", "2", "--end", "1")
    assert r.returncode == 2 and "--end: 1.0 is out of range; allowed > --start (2 s)" in r.stderr, r.stderr


def test_wait_for_subscribers_defaults_to_two_seconds(bag, domain_id):
    t0 = time.monotonic()
    r = replay(bag, domain_id, "--asap", "--topics", "/aircraft/events")
    took = time.monotonic() - t0
    assert r.returncode == 0 and "no subscriber matched within 2 s; starting anyway" in r.stderr, r.stderr
    assert 2.0 <= took < 10.0  # 2 s of waiting plus the interpreter, rclpy and bag start-up
