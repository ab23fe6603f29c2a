"""The standard topics a distributed run publishes on the ROS graph (/tf, the odometries): a
subscriber that joins mid-run gets every step from its match to the end, the bytes the bag holds,
and none from before it joined (they are published only while someone subscribes)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from netns import bag_messages, launcher_cmd, paper_doc
from rosrun import env_for, write_scenario

from skijump.nodes.recorder import ON_DEMAND
from skijump.record.bag import RECORDED_QOS
from skijump.record.steptable import DERIVED

# once the file GO exists, a subscriber for each topic (raw bytes), until the file STOP exists;
# then its receipts, in order, into OUT
SINK = r"""
import importlib, json, sys, time
from pathlib import Path
import rclpy
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
topics, out, go, stop = json.loads(sys.argv[1]), sys.argv[2], Path(sys.argv[3]), Path(sys.argv[4])
rclpy.init()
node = rclpy.create_node("standard_topics_sink")
got = []
deadline = time.monotonic() + 120.0
while not go.exists() and time.monotonic() < deadline:
    time.sleep(0.01)
for topic, (msgtype, durability) in topics.items():
    pkg, kind, name = msgtype.split("/")
    cls = getattr(importlib.import_module(f"{pkg}.{kind}"), name)
    # keep-all reliable, the durability offered: a transient-local reader gets the samples
    # published before it joined (the odometries keep the last 256), if there were any
    qos = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                     durability=getattr(DurabilityPolicy, durability.upper()))
    node.create_subscription(cls, topic, lambda data, topic=topic: got.append((topic, bytes(data))), qos, raw=True)
while not stop.exists() and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
linger = time.monotonic() + 1.0
while time.monotonic() < linger:
    rclpy.spin_once(node, timeout_sec=0.05)
Path(out).write_text("\n".join(json.dumps([t, d.hex()]) for t, d in got))
node.destroy_node()
rclpy.shutdown()
"""


def test_a_subscriber_that_joins_mid_run_gets_every_later_step_as_the_bag_holds_it(tmp_path: Path, domain_id: int) -> None:
    # paced at 1x for 5 s; the subscriber (started with the run, rclpy loaded) joins once step 100 is ticked
    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(5.0, mode="paced", rate=1.0, progress_period_s=0.2))
    out, got, go, stop = tmp_path / "out", tmp_path / "got.jsonl", tmp_path / "go", tmp_path / "stop"
    topics = {t: (DERIVED[t], RECORDED_QOS[t].durability) for t in sorted(ON_DEMAND)}
    sink = subprocess.Popen([sys.executable, "-c", SINK, json.dumps(topics), str(got), str(go), str(stop)],
                            env=env_for(domain_id), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    run = subprocess.Popen(launcher_cmd(scenario, out, domain_id), env=env_for(domain_id), text=True,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)
    lines: list[str] = []
    try:
        assert run.stdout is not None
        for line in run.stdout:
            lines.append(line)
            if not go.exists() and "progress:" in line and int(line.split(" step ")[1].split("/")[0]) >= 100:
                go.write_text("")
        assert run.wait(timeout=60) == 0, "".join(lines)[-3000:]
        assert go.exists(), "".join(lines)[-3000:]
        stop.write_text("")
        _, err = sink.communicate(timeout=60)
        assert sink.returncode == 0, err
    finally:
        for p in (run, sink):
            if p.poll() is None:
                p.kill()
    received = [json.loads(line) for line in got.read_text().splitlines()]
    bag = bag_messages(out / "bag")
    for topic in sorted(ON_DEMAND):
        theirs = [bytes.fromhex(d) for t, d in received if t == topic]
        ours = [data for t, _, data in bag if t == topic]
        assert theirs, f"nothing received on {topic}"
        start = ours.index(theirs[0])  # the first step published after the subscriber matched
        # from there every step to the run's last, in order, byte for byte the bag's
        assert theirs == ours[start:], topic
        # and none from before: it joined once step 100 was ticked (the recorder, which may lag,
        # a step or more later), and a transient-local reader (the odometries) would have been
        # given the last 256 samples, step 0 among them, had they been published
        assert start > 0, topic
