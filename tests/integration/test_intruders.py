"""Intruders: real rclpy processes on the test's own domain try to change, end or join a run.

Every run is the launcher with the default scenario's six nodes (cut short); the launcher generates
a run key, so every lockstep and data message carries an HMAC tag (skijump.nodes.auth).
"""

from __future__ import annotations

import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import yaml
from netns import bag_messages, launcher_cmd, paper_doc
from rosrun import env_for, write_scenario
from test_faults import Run

from skijump.record.bag import open_bag
from skijump.sim.scenario import scenario_document, validate_scenario
from skijump.tools.inprocess import run_in_process

# An intruder that hears the run's ticks (so it knows the run id and the current step) and, for
# every tick, forges what the probes forged: a release event at 5 s (on its topic and in a
# bundle of the aircraft's, as the recorder takes it), an acknowledgement in the carrier's name
# asking to end the run, a tick of a second clock, and a launch command with an out-of-range action
# for the next step. It cannot sign them: it has no run key.
FORGER = r"""
import sys, time, rclpy
from rclpy.serialization import serialize_message
from skijump_interfaces.msg import Bundle, Event, LaunchCommand, StepAck, Tick
from skijump.nodes import topics as T
from skijump.record.steptable import bundle_of
rclpy.init()
node = rclpy.create_node("intruder")
ev = node.create_publisher(Event, T.EVENTS, T.DATA_QOS)
bundle = node.create_publisher(Bundle, bundle_of(T.EVENTS), T.DATA_QOS)
ack = node.create_publisher(StepAck, T.ACK, T.PROTOCOL_QOS)
tick = node.create_publisher(Tick, T.TICK, T.PROTOCOL_QOS)
cmd = node.create_publisher(LaunchCommand, T.LAUNCH_COMMAND, T.DATA_QOS)
sent = [0]
ended = [False]
def on_tick(t):
    ended[0] = ended[0] or t.final  # the run's last grant: nothing more to forge
    if t.run_id == "" or t.step < 5 or t.step % 5:
        return
    bogus = "0" * 64
    e = Event(step=500, kind="release", value=5.0, detail="forged", run_id=t.run_id, auth=bogus)
    e.header.stamp.sec = 5
    ev.publish(e)
    data = serialize_message(e)
    bundle.publish(Bundle(topics=[T.EVENTS], sizes=[len(data)], data=data))
    ack.publish(StepAck(participant="carrier", step=t.step, end_run=True, run_id=t.run_id, auth=bogus))
    tick.publish(Tick(step=t.step + 3, time=t.time, dt=t.dt, run_id=t.run_id, auth=bogus))
    cmd.publish(LaunchCommand(step=t.step + 1, action=200, run_id=t.run_id, auth=bogus))
    sent[0] += 1
node.create_subscription(Tick, T.TICK, on_tick, T.PROTOCOL_QOS)
deadline = time.monotonic() + 60.0  # a run that never starts: say so, rather than outwait the test
while rclpy.ok() and sent[0] < 60 and not ended[0] and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.1)
print(f"intruder: forged {4 * sent[0]} messages", flush=True)
"""

# A fake participant: registers under a real participant's name (the scenario hash is no secret).
REGISTRAR = r"""
import sys, rclpy
from skijump_interfaces.srv import Register
from skijump.nodes import topics as T
from skijump.nodes.auth import scenario_hash
from skijump.sim.scenario import load_scenario, scenario_text
rclpy.init()
node = rclpy.create_node("fake_" + sys.argv[1])
client = node.create_client(Register, T.REGISTER)
assert client.wait_for_service(timeout_sec=30)
req = Register.Request(participant=sys.argv[1], scenario_hash=scenario_hash(scenario_text(load_scenario(sys.argv[2]))),
                       instance="intruder", proof="f" * 64)
for _ in range(30):  # a reply can be lost while the client's reply reader is discovered: ask again
    future = client.call_async(req)
    rclpy.spin_until_future_complete(node, future, timeout_sec=1.0)
    if future.done():
        break
    client.remove_pending_request(future)
print(f"intruder: accepted={future.result().accepted} message={future.result().message}", flush=True)
"""


def intruder(script: str, domain_id: int, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-c", script, *args], env=env_for(domain_id), text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)  # fmt: skip


def reference_of(doc: dict, path: Path) -> list:
    run_in_process(validate_scenario(yaml.safe_load(yaml.safe_dump(doc))), path)
    return bag_messages(path)


def test_forged_messages_without_the_key_change_nothing_and_are_counted(tmp_path: Path, domain_id: int) -> None:
    # paced at real time: the run lasts 8 s of wall time, long enough for the forger's publishers to be
    # discovered and its 60 forgeries (one every 5 ticks) to be sent, however fast the models compute
    doc = paper_doc(8.0, mode="paced", rate=1.0)
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    forger = intruder(FORGER, domain_id)
    try:
        res = subprocess.run(launcher_cmd(scenario, tmp_path / "out", domain_id), env=env_for(domain_id),
                             capture_output=True, text=True, timeout=300)  # fmt: skip
        said = forger.communicate(timeout=60)[0]
    finally:
        forger.kill()
    text = res.stdout + res.stderr
    assert res.returncode == 0, text[-3000:]
    assert re.search(r"intruder: forged [1-9]\d* messages", said), said
    bag = open_bag(tmp_path / "out" / "bag")
    # the run ran to its end (the forged end_run was refused) and recorded exactly what the
    # in-process run records: no forged event (release stays at its own time), no action 200
    assert bag.complete and bag_messages(bag.path) == reference_of(doc, tmp_path / "ref")
    assert int(bag.extra["skijump.foreign_messages"]) > 0
    assert "tag does not verify under the run key; publishers on /aircraft/events: " in text
    assert "intruder (gid " in text  # the log names the publisher as the graph knows it
    assert "foreign message(s) dropped" in text  # the clock: acknowledgements and a second clock's ticks
    assert "Traceback" not in text


def test_a_fake_participant_without_the_key_is_refused_and_the_run_goes_on(tmp_path: Path, domain_id: int) -> None:
    """While the clock waits for the LSO, a fake LSO (the right name and scenario hash, no key)
    registers first: refused; then the real LSO joins and the run completes."""
    from skijump.nodes.auth import KEY_ENV, write_key

    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(2.0, discovery_timeout_s=60.0))
    key = write_key(tmp_path / "run.key")
    only = ["clock", "carrier", "airwake", "aircraft", "pilot", "recorder"]
    launcher = Lines(subprocess.Popen([*launcher_cmd(scenario, tmp_path / "out", domain_id, only=only), "--key", str(key)],
                                      env=env_for(domain_id), text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT))  # fmt: skip
    lso = None
    try:
        launcher.wait_for("[clock] [INFO] registered recorder")
        said = subprocess.run([sys.executable, "-c", REGISTRAR, "lso", str(scenario)], env=env_for(domain_id),
                              capture_output=True, text=True, timeout=90).stdout  # fmt: skip
        assert "intruder: accepted=False message='lso' did not prove knowledge of the run key" in said, said
        lso = subprocess.Popen([sys.executable, "-m", "skijump.nodes.lso", "--scenario", str(scenario), "--name", "lso"],
                               env={**env_for(domain_id), KEY_ENV: str(key)}, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)  # fmt: skip
        assert launcher.proc.wait(timeout=200) == 0, launcher.text[-3000:]
        assert lso.wait(timeout=60) == 0
    finally:
        for proc in (launcher.proc, lso):
            if proc is not None:
                proc.kill()
    assert "refused lso: 'lso' did not prove knowledge of the run key" in launcher.text
    assert open_bag(tmp_path / "out" / "bag").complete


def test_a_node_with_another_scenario_or_a_second_process_of_a_name_is_refused(tmp_path: Path, domain_id: int) -> None:
    """A multi-host style run (``--key FILE``, the LSO started by hand): while the clock waits for
    the LSO, an LSO with another scenario file and a second process named aircraft are refused."""
    from skijump.nodes.auth import KEY_ENV, write_key

    doc = paper_doc(2.0, discovery_timeout_s=60.0)
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    key = write_key(tmp_path / "run.key")
    env = {**env_for(domain_id), KEY_ENV: str(key)}
    only = ["clock", "carrier", "airwake", "aircraft", "pilot", "recorder"]  # the LSO is started by hand below
    launcher = Lines(subprocess.Popen([*launcher_cmd(scenario, tmp_path / "out", domain_id, only=only), "--key", str(key)],
                                      env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT))  # fmt: skip
    lso = None
    try:
        launcher.wait_for("[clock] [INFO] registered aircraft")
        other_file = write_scenario(tmp_path / "other.yaml", {**doc, "lso": {**doc["lso"], "policy": "bow_up"}})
        res = subprocess.run([sys.executable, "-m", "skijump.nodes.lso", "--scenario", str(other_file), "--name", "lso"],
                             env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
        assert res.returncode == 1, res
        assert "the clock refused registration: 'lso' runs another scenario (hash " in res.stderr, res.stderr
        assert "start every node with the same scenario file" in res.stderr
        dup = subprocess.run([sys.executable, "-m", "skijump.nodes.aircraft", "--scenario", str(scenario), "--name", "aircraft"],
                             env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
        assert dup.returncode == 1, dup
        assert "duplicate participant: 'aircraft' is already registered by another process" in dup.stderr, dup.stderr
        lso = subprocess.Popen([sys.executable, "-m", "skijump.nodes.lso", "--scenario", str(scenario), "--name", "lso"],
                               env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)  # fmt: skip
        assert launcher.proc.wait(timeout=200) == 0, launcher.text[-3000:]
        assert lso.wait(timeout=60) == 0
    finally:
        for proc in (launcher.proc, lso):
            if proc is not None:
                proc.kill()
    assert open_bag(tmp_path / "out" / "bag").complete


class Lines:
    """A process's output lines, collected by a thread."""

    def __init__(self, proc: subprocess.Popen[str]) -> None:
        self.proc = proc
        self.lines: list[str] = []
        threading.Thread(target=lambda: self.lines.extend(iter(proc.stdout.readline, "")), daemon=True).start()

    @property
    def text(self) -> str:
        return "".join(self.lines)

    def wait_for(self, text: str, limit_s: float = 120.0) -> None:
        deadline = time.monotonic() + limit_s
        while not any(text in line for line in self.lines):
            assert time.monotonic() < deadline and self.proc.poll() is None, self.text[-3000:]
            time.sleep(0.05)


def test_a_second_launcher_on_the_domain_is_refused_and_the_first_run_is_untouched(tmp_path: Path, domain_id: int) -> None:
    # 20 s of wall time: the second launcher (whose node processes take up to ~6 s to start on a loaded
    # machine, loading their compiled kernels) comes well within
    doc = paper_doc(8.0, mode="paced", rate=0.4, progress_period_s=0.1)
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    first = Run(scenario, tmp_path / "a", domain_id)
    try:
        first.wait_for_step(20)
        run_id = next(line.split("run ")[1].split(",")[0] for line in first.lines if "[clock]" in line and "] run " in line)
        second = subprocess.run(launcher_cmd(scenario, tmp_path / "b", domain_id), env=env_for(domain_id),
                                capture_output=True, text=True, timeout=120)  # fmt: skip
        code = first.finish(timeout=300)
    finally:
        first.kill()
    assert second.returncode == 1, second.stdout[-3000:]
    # said by its own clock, or by the first run's clock refusing its nodes, whichever comes first
    assert f"domain {domain_id} already has a run in progress (id {run_id}" in second.stderr, second.stderr
    assert code == 0, first.text[-3000:]
    bag = open_bag(tmp_path / "a" / "bag")
    assert bag.complete and bag_messages(bag.path) == reference_of(doc, tmp_path / "ref")


# A console without the run key: it knows the run id (from the clock's status) and sends LAUNCH.
KEYLESS_CONSOLE = r"""
import rclpy
from skijump_interfaces.msg import ClockStatus, LaunchCommand
from skijump.nodes import topics as T
from skijump.nodes.auth import sign_console
rclpy.init()
node = rclpy.create_node("keyless_console")
pub = node.create_publisher(LaunchCommand, T.LSO_CONSOLE, T.COMMAND_QOS)
status = []
node.create_subscription(ClockStatus, T.STATUS, status.append, T.STATUS_QOS)
sent = 0
while rclpy.ok() and sent < 20:
    rclpy.spin_once(node, timeout_sec=0.1)
    # as the LSO console does, send once the LSO's subscription is matched (a volatile topic: what
    # is sent before it is not delivered)
    if status and status[-1].state == ClockStatus.STATE_RUNNING and pub.get_subscription_count():
        msg = LaunchCommand(step=0, action=LaunchCommand.ACTION_LAUNCH, source=LaunchCommand.SOURCE_HUMAN, reason="LSO console")
        pub.publish(sign_console(T.LSO_CONSOLE, msg, status[-1]))
        sent += 1
print(f"intruder: sent {sent} LAUNCH", flush=True)
"""


def test_a_console_without_the_run_key_cannot_launch(tmp_path: Path, domain_id: int) -> None:
    doc = scenario_document(Path(__file__).resolve().parents[2] / "scenarios" / "human_lso.yaml")
    # 5 s paced: the console sends its 20 messages over 2 s once it has joined the running run
    doc["sim"]["end_time_s"] = 5.0
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    run = Run(scenario, tmp_path / "out", domain_id)
    console = intruder(KEYLESS_CONSOLE, domain_id)  # no SKIJUMP_KEY_FILE in its environment
    try:
        said = console.communicate(timeout=60)[0]
        code = run.finish(timeout=120)
    finally:
        console.kill()
    assert "intruder: sent 20 LAUNCH" in said, said
    assert code == 0, run.text[-3000:]
    assert "a console message ignored: its authentication tag does not verify under the run key" in run.text
    bag = open_bag(tmp_path / "out" / "bag")
    kinds = [bag.decode(m).kind for m in bag.messages(["/aircraft/events"])]
    actions = {bag.decode(m).action for m in bag.messages(["/lso/launch_command"])}
    assert "release" not in kinds and actions == {2}, (kinds, actions)  # HOLD throughout: the aircraft stays restrained
