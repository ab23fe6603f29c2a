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

from skijump.sim.scenario import validate_scenario
from skijump.tools.bag import open_bag
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]

SINK = r"""
import importlib, json, sys, time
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
node.destroy_node()
rclpy.shutdown()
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
            "skijump.tools.replay",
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
    stats = json.loads(r.stdout.strip().splitlines()[-1])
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
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    got = received(sink, out)
    have = by_topic(got)
    assert set(have) == set(topics)  # nothing from the other topics, within a 1 s linger
    assert all(same_lists(have[t], want[t]) for t in topics)
    # the last message (log time t_first + span) is due span / rate after the first; it may be late by
    # scheduling and acknowledgement waits: 1.5 s of slack for a loaded test machine
    due = stats["span_s"] / rate
    assert stats["span_s"] == pytest.approx(3.0, abs=0.011)  # steps 0..300 of 10 ms
    assert due <= stats["publish_wall_s"] < due + 1.5
    clock = [row["t"] for row in got if row["topic"] == "/clock"]
    assert clock[-1] - clock[0] >= 0.9 * due  # the subscriber saw the pace too (10 % for delivery jitter)


def test_replay_starts_after_the_wait_timeout_without_subscribers(bag, domain_id):
    t0 = time.monotonic()
    r = replay(bag, domain_id, "--asap", "--wait", "0.5", "--topics", "/aircraft/events")
    assert r.returncode == 0, r.stderr
    assert "no subscriber matched within 0.5 s; starting anyway" in r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1])["counts"] == {"/aircraft/events": 2}
    assert time.monotonic() - t0 >= 0.5


def test_unknown_topic_is_refused_by_name(bag, domain_id):
    r = replay(bag, domain_id, "--topics", "/no/such/topic")
    assert r.returncode == 2
    assert "--topics: /no/such/topic not in the bag" in r.stderr and "Traceback" not in r.stderr
