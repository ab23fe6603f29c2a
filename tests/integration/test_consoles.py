"""Human-in-the-loop consoles driven as a person would: the console programs run in a terminal
(tmux), keys are typed with ``tmux send-keys``, the screen is read with ``capture-pane``, and a
joystick driver is a separate process publishing ``sensor_msgs/Joy`` on ``/joy``. The simulation
runs with the launcher (every node its own process, clock paced) and is checked in its bag."""

from __future__ import annotations

import math
import re
import shlex
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from rosrun import env_for, write_scenario

from skijump.nodes.convert import command_from_msg, pilot_from_msg
from skijump.record.bag import open_bag
from skijump.sim.human import HeldPilotInput
from skijump.sim.lockstep import dt_to_ns, step_count
from skijump.sim.scenario import scenario_document, validate_scenario
from skijump.sim.schedule import schedule
from skijump.sim.steppers import AircraftStepper, AirwakeStepper, CarrierStepper

ROOT = Path(__file__).resolve().parents[2]
HUMAN = 1  # PilotInput.SOURCE_HUMAN == LaunchCommand.SOURCE_HUMAN
LAUNCH, HOLD = 1, 2  # LaunchCommand.ACTION_*
T_SIM = re.compile(r"t_sim =\s+([0-9.]+) s")
IN_USE_PITCH = re.compile(r"IN USE\s+stick pitch\s+([-+][0-9.]+)")
# A loaded CI machine may run the paced clock below 1x; every wait below is on what the screen or
# the run shows, with wall timeouts far above the runs' length (6 s of sim, < 30 s of wall here).
WAIT_S = 90.0

pytestmark = pytest.mark.skipif(shutil.which("tmux") is None, reason="tmux not installed (apt-get install -y tmux)")


class Terminal:
    """One tmux session on a private server: a terminal a person would type into."""

    def __init__(self, name: str, workdir: Path) -> None:
        self.sock, self.name, self.workdir = name, name, workdir

    def tmux(self, *args: str) -> str:
        return subprocess.run(["tmux", "-L", self.sock, *args], check=True, capture_output=True, text=True).stdout

    def start(self, argv: list[str], env: dict[str, str]) -> None:
        script = self.workdir / f"{self.name}.sh"
        exports = "".join(f"export {k}={shlex.quote(v)}\n" for k, v in env.items() if re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", k))
        script.write_text(f'#!/bin/bash\n{exports}{shlex.join(argv)}\necho "console exited with $?"\nsleep 600\n')
        script.chmod(0o755)
        self.tmux("new-session", "-d", "-s", self.name, "-x", "150", "-y", "40", str(script))

    def screen(self) -> str:
        return self.tmux("capture-pane", "-p", "-t", self.name)

    def keys(self, *keys: str) -> None:
        self.tmux("send-keys", "-t", self.name, *keys)

    def wait(self, what: str, ok: Callable[[str], bool], run: subprocess.Popen | None = None) -> str:
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline:
            text = self.screen()
            if ok(text):
                return text
            if run is not None and run.poll() is not None:
                break
            time.sleep(0.05)
        pytest.fail(f"console never showed {what}; screen:\n{self.screen()}")

    def close(self) -> None:
        subprocess.run(["tmux", "-L", self.sock, "kill-server"], capture_output=True)


def in_use_pitch(screen: str) -> float | None:
    """The stick pitch the console shows the pilot node using (None before it has seen one)."""
    m = IN_USE_PITCH.search(screen)
    return float(m.group(1)) if m else None


def sim_t(screen: str) -> float:
    m = T_SIM.search(screen)
    return float(m.group(1)) if m else -1.0


@pytest.fixture
def terminal(tmp_path: Path, domain_id: int):
    term = Terminal(f"skijump_test_{domain_id}_{time.monotonic_ns() % 10**6}", tmp_path)
    yield term
    term.close()


def scenario_file(tmp_path: Path, name: str, end_time_s: float, sets: list | None = None, **changes) -> Path:
    doc = scenario_document(ROOT / "scenarios" / f"{name}.yaml", sets or [])
    doc["sim"]["end_time_s"] = end_time_s
    for key, value in changes.items():
        doc[key] = value
    return write_scenario(tmp_path / f"{name}.yaml", doc)


def run_key(tmp_path: Path) -> Path:
    """The run key shared by the run and its consoles (a console without it cannot command)."""
    from skijump.nodes.auth import write_key

    path = tmp_path / "run.key"
    return path if path.exists() else write_key(path)


def console_env(domain_id: int, tmp_path: Path) -> dict[str, str]:
    from skijump.nodes.auth import KEY_ENV

    return {**env_for(domain_id), KEY_ENV: str(run_key(tmp_path))}


def start_run(scenario: Path, out: Path, domain_id: int) -> tuple[subprocess.Popen, Path]:
    log = out.parent / f"{out.name}.log"
    # the launcher alone (./skijump run without its analysis step): every node its own process
    proc = subprocess.Popen([sys.executable, "-m", "skijump.tools.launcher", str(scenario), "--out", str(out),
                             "--domain-id", str(domain_id), "--key", str(run_key(out.parent))], env=env_for(domain_id),
                            stdout=log.open("w"), stderr=subprocess.STDOUT)
    return proc, log


def finish_run(proc: subprocess.Popen, log: Path) -> tuple[str, float, float]:
    """Wait for the run; returns (output, sim seconds, wall seconds) as the clock reports them."""
    try:
        proc.wait(timeout=WAIT_S)
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait(timeout=30)
    text = log.read_text()
    assert proc.returncode == 0, text[-3000:]
    m = re.search(r"run complete: \d+ steps, sim ([0-9.]+) s, wall ([0-9.]+) s", text)
    assert m, text[-3000:]
    return text, float(m.group(1)), float(m.group(2))


def console(which: str, domain_id: int, *extra: str) -> list[str]:
    return [sys.executable, "-m", "skijump.cli", "console", which, "--domain-id", str(domain_id), *extra]


def ns(t) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


# -- no console at all: the run does not wait for a person -----------------------------------------------
def test_human_nodes_without_consoles_never_block_and_pace_the_run(tmp_path: Path, domain_id: int) -> None:
    nodes = yaml.safe_load((ROOT / "scenarios" / "human_lso.yaml").read_text())["nodes"]
    for n in nodes:
        if n["kind"] == "pilot":
            n["source"] = "human"
    rate, end = 0.5, 2.0
    path = scenario_file(tmp_path, "human_lso", end, nodes=nodes, clock={"mode": "paced", "rate": rate, "timeout_s": 10.0})
    proc, log = start_run(path, tmp_path / "run", domain_id)
    _, sim_s, wall_s = finish_run(proc, log)
    # paced: the clock never runs ahead of rate x real time (a slow machine may only be slower)
    assert sim_s == pytest.approx(end, abs=1e-9) and wall_s >= sim_s / rate * 0.98  # 2 % for timer granularity

    bag = open_bag(tmp_path / "run" / "bag")
    scenario = validate_scenario(yaml.safe_load(bag.scenario_yaml))
    n = step_count(end, dt_to_ns(scenario.sim.dt_s))
    assert bag.complete and bag.counts["/pilot/input"] == n and bag.counts["/lso/launch_command"] == n
    p0 = HeldPilotInput.from_config(scenario.pilot).at(0.0)  # the scenario's initial controls, held
    for m in bag.messages(["/pilot/input"]):
        p = bag.decode(m)
        assert (p.stick_pitch, p.stick_roll, p.throttle, p.source, ns(p.received)) == (p0.stick_pitch, 0.0, p0.throttle, HUMAN, 0)
    for m in bag.messages(["/lso/launch_command"]):
        c = bag.decode(m)
        assert (c.action, c.source, ns(c.received)) == (HOLD, HUMAN, 0)  # HOLD until a person says LAUNCH
    assert "release" not in [bag.decode(m).kind for m in bag.messages(["/aircraft/events"])]


# -- LSO console: LAUNCH releases the holdback ----------------------------------------------------------
def test_launch_from_the_lso_console_releases_the_holdback(tmp_path: Path, domain_id: int, terminal: Terminal) -> None:
    path = scenario_file(tmp_path, "human_lso", 6.0)
    terminal.start(console("lso", domain_id), console_env(domain_id, tmp_path))
    proc, log = start_run(path, tmp_path / "run", domain_id)
    terminal.wait("the run with the LSO node listening, the aircraft ready, t_sim >= 1 s",
                  lambda s: "LSO node listening" in s and "ready YES" in s and "LSO MODEL advice" in s and sim_t(s) >= 1.0,
                  proc)
    terminal.keys("h")  # a person first confirms HOLD...
    terminal.wait("HOLD sent", lambda s: "SENT      HOLD" in s, proc)
    time.sleep(0.5)
    shown = sim_t(terminal.screen())
    before_ns = time.time_ns()
    terminal.keys("l")  # ...then says LAUNCH
    screen = terminal.wait("LAUNCH in force", lambda s: "IN FORCE  LAUNCH  (human" in s, proc)
    after_ns = time.time_ns()
    assert "NOT delivered" not in screen
    text, _, _ = finish_run(proc, log)
    assert "LSO console: LAUNCH accepted" in text

    bag = open_bag(tmp_path / "run" / "bag")
    assert bag.complete
    dt = validate_scenario(yaml.safe_load(bag.scenario_yaml)).sim.dt_s
    cmds = [bag.decode(m) for m in bag.messages(["/lso/launch_command"])]
    assert all(c.source == HUMAN for c in cmds)
    actions = [c.action for c in cmds]
    k_launch = actions.index(LAUNCH)
    assert set(actions[:k_launch]) == {HOLD} and set(actions[k_launch:]) == {LAUNCH}  # a LAUNCH stays in force
    launch = cmds[k_launch]
    assert launch.reason.startswith("LSO console") and before_ns <= ns(launch.received) <= after_ns
    # not applied before the person acted: the screen shows sim time at most as late as the run's
    assert k_launch * dt >= shown - 1e-9
    # the HOLD was received (and recorded) before the LAUNCH
    holds = {ns(c.received) for c in cmds[:k_launch]} - {0}
    assert len(holds) == 1 and 0 < holds.pop() < ns(launch.received)
    releases = [bag.decode(m) for m in bag.messages(["/aircraft/events"]) if bag.decode(m).kind == "release"]
    assert len(releases) == 1
    # released at the first step carrying the LAUNCH (the aircraft releases at t_k on command k)
    assert abs(ns(releases[0].header.stamp) - round(k_launch * dt * 1e9)) <= 1000  # 1 us: float time sums, << dt
    phases = [bag.decode(m).phase for m in bag.messages(["/aircraft/state"])]
    assert set(phases[: k_launch + 1]) == {0} and phases[-1] != 0  # holdback until then, rolling after
    # the LSO model kept advising (re-armed while the person held), and reports the launch after it
    reasons = [bag.decode(m).reason for m in bag.messages(["/lso/status"])]
    assert "launched" not in reasons[: k_launch + 1] and set(reasons[k_launch + 1 :]) == {"launched"}


# -- pilot console: a key press and a Joy message move the stick, and the aircraft responds ---------------
JOY_DRIVER = """
import sys, time, rclpy
from sensor_msgs.msg import Joy
rclpy.init()
node = rclpy.create_node("test_joy_driver")
pub = node.create_publisher(Joy, "/joy", 10)  # as the ROS joy node: reliable, depth 10
deadline = time.monotonic() + 20.0
while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
    time.sleep(0.05)
print("matched" if pub.get_subscription_count() else "no subscriber", flush=True)
sys.stdin.readline()  # the test says when the person moves the stick
for _ in range(6):  # the joy node repeats the current axes at 20 Hz
    pub.publish(Joy(axes=[float(a) for a in sys.argv[1:]], buttons=[0] * 4))
    time.sleep(0.05)
time.sleep(0.5)
"""


def replay_pitch(scenario, pilots: list, commands: list) -> list[float]:
    """Aircraft pitch (rad, relative to I) at steps 0..N, N = len(pilots), replaying the run in-process
    with the given pilot inputs and launch commands (the recorded ones, or a counterfactual)."""
    dt = scenario.sim.dt_s
    doc = scenario.to_dict()
    doc["sim"]["end_time_s"] = len(pilots) * dt  # the replay ends where its inputs do
    scenario = validate_scenario(doc)

    class Recorded:
        def __init__(self, records: list, with_status: bool) -> None:
            self.records, self.with_status = records, with_status

        def step(self, t: float, *_):
            r = self.records[round(t / dt)]
            return (r, None) if self.with_status else r

    pitch: list[float] = []
    steppers = {"carrier": CarrierStepper(scenario), "airwake": AirwakeStepper(scenario), "pilot": Recorded(pilots, False),
                "lso": Recorded(commands, True), "aircraft": AircraftStepper(scenario)}
    schedule(dt, lambda k, out: pitch.append(float(out.aircraft.euler_I[1])), steppers)  # to the scenario's end
    return pitch


# the stick tests fly from a round pre-pull (trim) stick, -0.6, so that screens and trim steps read exactly
ROUND_TRIM = [("pilot.pre_pull_stick", -0.6)]


def test_key_press_and_joy_message_move_the_stick_and_the_aircraft(tmp_path: Path, domain_id: int, terminal: Terminal) -> None:
    # 7 s paced: the key presses, 1.2 s, then the joystick, with room for a busy machine's delays
    # (at 5 s a busy host once let the run end before 1.2 s of sim had followed the key input)
    path = scenario_file(tmp_path, "human_pilot", 7.0, ROUND_TRIM)
    terminal.start(console("pilot", domain_id, "--dead-zone", "0.1", "--axis-pitch", "1"), console_env(domain_id, tmp_path))
    joy = subprocess.Popen([sys.executable, "-c", JOY_DRIVER, "0.0", "0.73"], env=env_for(domain_id), text=True,
                           stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc, log = start_run(path, tmp_path / "run", domain_id)
    started = "the run with the pilot node listening, the pre-pull stick in use, t_sim >= 1 s"
    terminal.wait(started, lambda s: "pilot node listening" in s and "IN USE    stick pitch -0.60" in s and sim_t(s) >= 1.0, proc)
    t_key_wall = time.time_ns()
    terminal.keys(*["NPage"] * 5, *["]"] * 5)  # ten presses of "trim aft": -0.60 -> +0.40
    screen = terminal.wait("the key input in use", lambda s: "IN USE    stick pitch +0.40" in s and "(human)" in s, proc)
    t_key_sim = sim_t(screen)
    terminal.wait("1.2 s of sim after the key input", lambda s: sim_t(s) >= t_key_sim + 1.2, proc)
    # a joystick driver: stick pushed forward to 0.73 (ROS: forward +); dead zone 0.1 -> (0.73 - 0.1) / 0.9 = 0.7,
    # a value the key presses (-0.6 ... +0.4) never gave
    assert joy.stdout.readline().strip() == "matched"  # the driver sees the console's /joy subscription
    t_joy_wall = time.time_ns()
    _, err = joy.communicate("go\n", timeout=WAIT_S)
    assert joy.returncode == 0, err
    terminal.wait("the joystick input in use", lambda s: "IN USE    stick pitch -0.70" in s and "/joy messages: 0" not in s, proc)
    finish_run(proc, log)

    bag = open_bag(tmp_path / "run" / "bag")
    assert bag.complete
    scenario = validate_scenario(yaml.safe_load(bag.scenario_yaml))
    dt = scenario.sim.dt_s
    msgs = [bag.decode(m) for m in bag.messages(["/pilot/input"])]
    assert all(p.source == HUMAN for p in msgs)
    stick = [p.stick_pitch for p in msgs]
    received = [ns(p.received) for p in msgs]
    # trim key presses arrive one by one: the run may use intermediate stick positions, in 0.1 steps
    k_key = next(k for k, s in enumerate(stick) if s != stick[0])
    k_joy = next(k for k, s in enumerate(stick) if abs(s + 0.7) < 1e-6)  # Joy axes are float32 (6e-8)
    assert stick[0] == scenario.pilot.pre_pull_stick and received[:k_key] == [0] * k_key
    assert abs(stick[k_joy - 1] - 0.4) < 1e-12  # ten trim steps of 0.1 from -0.6 (float sums: 1e-12)
    assert all(s == stick[k_joy] for s in stick[k_joy:])  # held to the end
    assert all(abs(round((s - stick[0]) / 0.1) * 0.1 - (s - stick[0])) < 1e-12 for s in stick[:k_joy])
    assert t_key_wall <= received[k_key] <= received[k_joy - 1] < t_joy_wall <= received[k_joy]
    assert all(p.throttle == scenario.pilot.throttle for p in msgs)  # keys and joystick left the throttle

    # The bag holds exactly the inputs the run used: replaying them in-process reproduces its pitch, bit for bit.
    pilots = [pilot_from_msg(p, k * dt) for k, p in enumerate(msgs)]
    commands = [command_from_msg(bag.decode(m), k * dt) for k, m in enumerate(bag.messages(["/lso/launch_command"]))]
    recorded = [bag.decode(m).euler_inertial.y for m in bag.messages(["/aircraft/state"])]
    assert replay_pitch(scenario, pilots, commands) == recorded
    # Pitch response = the run minus a counterfactual without the input (same deck, wind, everything else).
    # The aircraft is on the holdback here: a full stick change moves its pitch on the gear by ~0.1 deg
    # within a second (elevator moment against the struts); without the input the difference is exactly 0.
    no_key = replay_pitch(scenario, [dataclass_replace(p, stick_pitch=stick[0]) for p in pilots[: k_joy + 1]], commands)
    no_joy = replay_pitch(scenario, [p if k < k_joy else dataclass_replace(p, stick_pitch=stick[k_joy - 1])
                                     for k, p in enumerate(pilots)], commands)
    d_key = [math.degrees(a - b) for a, b in zip(recorded, no_key, strict=False)]  # steps 0..k_joy + 1
    d_joy = [math.degrees(a - b) for a, b in zip(recorded, no_joy, strict=True)]
    # causal: no effect before the input (the state of step k + 1 is the first the input of step k moves)
    assert d_key[: k_key + 1] == [0.0] * (k_key + 1) and d_joy[: k_joy + 1] == [0.0] * (k_joy + 1)
    # aft stick (key) -> nose up; forward stick (joystick) -> nose down; 0.01 deg = a tenth of the expected
    assert max(d_key[k_key:k_joy]) > 0.01 and sum(d_key[k_key:k_joy]) > 0.0
    assert min(d_joy[k_joy:]) < -0.01 and sum(d_joy[k_joy:]) < 0.0


def dataclass_replace(obj, **changes):
    """A copy of a state record (a named tuple) with some fields changed."""
    return obj._replace(**changes)


# -- consoles quit cleanly, also after the run, and show the run's state --------------------------------------
EXITED = re.compile(r"console exited with (\d+)")


def exit_status(terminal: Terminal) -> int:
    screen = terminal.wait("the console's exit", lambda s: EXITED.search(s) is not None)
    assert "terminate called" not in screen and "Traceback" not in screen, screen
    return int(EXITED.search(screen).group(1))


def test_lso_console_shows_the_run_end_and_its_outcome_then_quits_cleanly_on_q(
    tmp_path: Path, domain_id: int, terminal: Terminal
) -> None:
    path = scenario_file(tmp_path, "human_lso", 2.0)
    terminal.start(console("lso", domain_id), env_for(domain_id))
    terminal.wait("the run's state before the run", lambda s: "RUN       waiting for the simulation" in s)
    proc, log = start_run(path, tmp_path / "run", domain_id)
    terminal.wait("the run running", lambda s: "RUN       running" in s, proc)
    finish_run(proc, log)
    # nobody said LAUNCH: the run ends with the aircraft on the holdback, and the console says so
    screen = terminal.wait("the run's end", lambda s: "RUN       ENDED" in s and "link: LSO node gone" in s)
    assert "RUN       ENDED: no launch (the holdback was never released)" in screen and "clock: finished" in screen
    terminal.keys("q")
    assert exit_status(terminal) == 0


@pytest.mark.parametrize("which", ["pilot", "lso"])
def test_console_quits_cleanly_on_ctrl_c_with_no_run(which: str, tmp_path: Path, domain_id: int, terminal: Terminal) -> None:
    terminal.start(console(which, domain_id), env_for(domain_id))
    terminal.wait("the console's screen", lambda s: "RUN       waiting for the simulation" in s)
    terminal.keys("C-c")
    assert exit_status(terminal) == 0


def test_holding_a_key_deflects_the_stick_and_releasing_it_returns_to_the_trim(
    tmp_path: Path, domain_id: int, terminal: Terminal
) -> None:
    path = scenario_file(tmp_path, "human_pilot", 6.0, ROUND_TRIM)
    # the test's presses come from a tmux command each, which a busy machine can delay by more than
    # the default 0.12 s between repeats (the stick then springs back mid-hold): allow 0.5 s
    terminal.start(console("pilot", domain_id, "--stick-rate", "1.5", "--key-repeat-gap", "0.5"), console_env(domain_id, tmp_path))
    proc, log = start_run(path, tmp_path / "run", domain_id)
    terminal.wait("the run with the pre-pull stick in use", lambda s: in_use_pitch(s) == -0.6 and sim_t(s) >= 1.0, proc)
    # "Down" held (the press, then a terminal's auto-repeat at ~30 Hz) until the node uses at least
    # 0.6 of travel aft of the trim (0.4 s at 1.5 per s): held for what the run shows, not for a
    # fixed time, which a loaded machine could spend before the first repeat reaches the console
    deadline = time.monotonic() + WAIT_S
    while (pitch := in_use_pitch(terminal.screen())) is None or pitch < 0.0:
        if time.monotonic() > deadline or proc.poll() is not None:
            pytest.fail(f"the held key never moved the stick in use to 0.0 or more; screen:\n{terminal.screen()}")
        for _ in range(3):
            terminal.keys("Down")
            time.sleep(1 / 30)
    terminal.wait("the stick in use back at the trim", lambda s: in_use_pitch(s) == -0.6, proc)
    finish_run(proc, log)

    bag = open_bag(tmp_path / "run" / "bag")
    stick = [bag.decode(m).stick_pitch for m in bag.messages(["/pilot/input"])]
    # held until the node used >= 0.0 (0.6 of travel from the trim), clamped at +1.0 (full aft)
    assert 0.0 <= max(stick) <= 1.0
    assert stick[0] == -0.6 and stick[-1] == -0.6  # from the trim (the pre-pull), back to exactly it
    assert min(stick) == -0.6  # never past the trim on the way back
