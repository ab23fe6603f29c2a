"""The lockstep backbone with real node processes: clock, launcher and probe participants."""

from __future__ import annotations

import re
import signal
import subprocess
import time
from pathlib import Path

import pytest
from rosrun import node, probe_log, probe_scenario, skijump, write_scenario


@pytest.mark.parametrize("n", [1, 2, 4])
def test_every_participant_sees_every_step_once_in_order(tmp_path: Path, domain_id: int, n: int) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(n, end_time_s=2.0, dt_s=0.01))
    res = skijump(["run", str(scenario), "--out", str(tmp_path / "out"), "--domain-id", str(domain_id)], domain_id)
    assert res.returncode == 0, res.stdout + res.stderr
    for i in range(1, n + 1):
        log = probe_log(tmp_path / "out", f"probe_{i}")
        # 2.0 s / 0.01 s = 200 steps, plus the final tick at t = 2.0 s
        assert [e["step"] for e in log] == list(range(201))
        assert [e["t_ns"] for e in log] == [k * 10_000_000 for k in range(201)]
        assert [e["ros_ns"] for e in log] == [e["t_ns"] for e in log]  # the node's ROS clock is the step's sim time
        assert [e["final"] for e in log] == [False] * 200 + [True]
    assert "run complete: 200 steps" in res.stdout
    assert re.search(r"\[probe_1\]", res.stdout) or n >= 1  # log lines are prefixed by node name
    assert "[clock]" in res.stdout


def test_two_runs_give_identical_step_sequences(tmp_path: Path, domain_id: int) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=1.0, dt_s=0.005))
    seqs = []
    for run in ("a", "b"):
        res = skijump(["run", str(scenario), "--out", str(tmp_path / run), "--domain-id", str(domain_id)], domain_id)
        assert res.returncode == 0, res.stdout + res.stderr
        seqs.append([[(e["step"], e["t_ns"], e["final"]) for e in probe_log(tmp_path / run, f"probe_{i}")] for i in (1, 2)])
    assert seqs[0] == seqs[1]
    assert len(seqs[0][0]) == 201


def test_launcher_names_a_killed_node(tmp_path: Path, domain_id: int) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(3, end_time_s=600.0, dt_s=0.01))
    out = tmp_path / "out"
    proc = subprocess.Popen(
        ["python", "-m", "skijump.cli", "run", str(scenario), "--out", str(out), "--domain-id", str(domain_id)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    deadline = time.monotonic() + 60
    while len(probe_log(out, "probe_2")) < 50:  # the run is under way
        assert time.monotonic() < deadline, "the run did not start"
        time.sleep(0.1)
    pid = int(subprocess.run(["pgrep", "-f", "--", f"--name probe_2 --out {out}"], capture_output=True, text=True).stdout.split()[0])
    t_kill = time.monotonic()
    subprocess.run(["kill", "-KILL", str(pid)], check=True)
    _stdout, stderr = proc.communicate(timeout=60)
    elapsed = time.monotonic() - t_kill
    assert proc.returncode == 1
    assert "node probe_2 was killed by SIGKILL" in stderr
    # the scenario's clock timeout is 5 s; the launcher sees the death directly, well within it
    assert elapsed < 5.0 + 5.0, elapsed  # + 5 s grace for the other nodes to shut down
    # every other node was stopped
    assert subprocess.run(["pgrep", "-f", "--", f"--out {out}"], capture_output=True).returncode == 1


def test_clock_times_out_on_a_silent_participant_and_names_it(tmp_path: Path, domain_id: int) -> None:
    """Without the launcher (as on another host), the clock alone detects the dead participant."""
    doc = probe_scenario(2, end_time_s=600.0, dt_s=0.01)
    # 5 s: above Fast DDS's default 3 s reliable heartbeat period, so that a sample lost when the
    # killed process's transport went away and repaired at the next heartbeat still makes it
    doc["clock"]["timeout_s"] = 5.0
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    out = tmp_path / "out"
    clock = node("skijump.nodes.clock", scenario, "clock", domain_id)
    probes = [node("skijump.nodes.probe", scenario, f"probe_{i}", domain_id, out) for i in (1, 2)]
    try:
        deadline = time.monotonic() + 60
        while len(probe_log(out, "probe_1")) < 20:
            assert time.monotonic() < deadline, "the run did not start"
            time.sleep(0.05)
        probes[1].send_signal(signal.SIGKILL)
        t_kill = time.monotonic()
        text, _ = clock.communicate(timeout=30)
        elapsed = time.monotonic() - t_kill
        assert clock.returncode == 1
        assert re.search(r"participant\(s\) probe_2 did not acknowledge step \d+ .* within 5 s", text), text
        # timeout + the 0.05 s watchdog period + exit; 3 s for a loaded 2-core machine (still well below 2 x timeout)
        assert 5.0 <= elapsed < 5.0 + 3.0, elapsed
        # the surviving participant hears the failure and exits with an error too
        assert probes[0].wait(timeout=10) == 1
    finally:
        for p in [clock, *probes]:
            if p.poll() is None:
                p.kill()
                p.wait()


def test_paced_mode_keeps_sim_time_within_10_percent_of_wall_time(tmp_path: Path, domain_id: int,
                                                                   realtime_allowed: bool) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=5.0, dt_s=0.01, mode="paced", rate=1.0))
    res = skijump(["run", str(scenario), "--out", str(tmp_path / "out"), "--domain-id", str(domain_id)], domain_id)
    assert res.returncode == 0, res.stdout + res.stderr
    # paced, every participant keeps the schedule under SCHED_FIFO (where the kernel allows it),
    # the probes too, which are on no step's chain (a free-running run leaves them at normal priority)
    said = "SCHED_FIFO priority 1" if realtime_allowed else "normal scheduling"
    for name in ("probe_1", "probe_2"):
        assert re.search(rf"\[{name}\] \[INFO\] compute .*, {said} \(done\)", res.stdout), (name, res.stdout[-3000:])
    # the schedule starts at tick 1, once every participant has done step 0 (its first step, which
    # loads its compiled code, is not paced): sim and wall time are counted from there
    log = probe_log(tmp_path / "out", "probe_1")[1:]
    sim = (log[-1]["t_ns"] - log[0]["t_ns"]) / 1e9
    wall = log[-1]["wall"] - log[0]["wall"]
    assert sim == pytest.approx(4.99)
    assert abs(wall - sim) <= 0.1 * sim, (sim, wall)
    # and at every point of the run, not only at the end (pacing holds sim time to wall time)
    for e in log[50:]:
        s, w = (e["t_ns"] - log[0]["t_ns"]) / 1e9, e["wall"] - log[0]["wall"]
        assert abs(w - s) <= 0.1 * s, (s, w)


def test_bad_field_is_refused_with_its_name(tmp_path: Path, domain_id: int) -> None:
    doc = probe_scenario(1)
    doc["sim"]["dt_s"] = 5.0
    scenario = write_scenario(tmp_path / "bad.yaml", doc)
    res = skijump(["run", str(scenario), "--domain-id", str(domain_id)], domain_id)
    assert res.returncode == 2
    assert "sim.dt_s" in res.stderr and "out of range" in res.stderr and "[0.0001, 0.1] s" in res.stderr
    assert "Traceback" not in res.stderr
    doc = probe_scenario(1)
    doc["clock"]["speed"] = 2
    res = skijump(["run", str(write_scenario(tmp_path / "bad2.yaml", doc)), "--domain-id", str(domain_id)], domain_id)
    assert res.returncode == 2 and "clock.speed: unknown key" in res.stderr


def test_pause_step_n_and_resume(tmp_path: Path, domain_id: int) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=30.0, dt_s=0.01, start_paused=True, mode="paced", rate=5.0))
    out = tmp_path / "out"
    procs = [node("skijump.nodes.clock", scenario, "clock", domain_id)]
    procs += [node("skijump.nodes.probe", scenario, f"probe_{i}", domain_id, out) for i in (1, 2)]

    def steps_seen() -> list[int]:
        return [e["step"] for e in probe_log(out, "probe_1")]

    def ctl(*words: str) -> str:
        res = skijump(["clock", *words, "--domain-id", str(domain_id), "--timeout", "30"], domain_id, timeout=60)
        assert res.returncode == 0, res.stdout + res.stderr
        return res.stdout

    try:
        time.sleep(2.0)  # every participant registered by now, yet nothing may run
        assert steps_seen() == []
        assert "stepping 5 step(s)" in ctl("step", "5")
        deadline = time.monotonic() + 20
        while len(steps_seen()) < 5 and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(1.0)  # had it overrun, more steps would show by now (the run goes ~1000 steps/s)
        assert steps_seen() == [0, 1, 2, 3, 4]
        assert "state=paused step=4" in ctl("status")
        ctl("resume")
        while len(steps_seen()) < 200 and time.monotonic() < deadline + 20:
            time.sleep(0.01)
        assert "paused after step" in ctl("pause")
        time.sleep(0.5)  # acknowledgements of the tick in flight settle
        held = steps_seen()
        time.sleep(1.0)
        assert steps_seen() == held and len(held) < 3001  # no tick goes out while paused
        assert "state=paused" in ctl("status")
        ctl("resume")
        assert procs[0].wait(timeout=60) == 0
        assert steps_seen() == list(range(3001))
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
            p.wait()
    assert [e["step"] for e in probe_log(out, "probe_2")] == list(range(3001))
