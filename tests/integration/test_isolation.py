"""Isolation: runs on different domain ids never meet; default discovery stays on the local host."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import netns
import pytest
from netns import TestNet, launcher_cmd
from rosrun import env_for, probe_log, probe_scenario, write_scenario

from skijump.tools.launcher import NETWORK_PROFILE, node_env


def test_two_runs_on_different_domains_never_cross_talk(tmp_path: Path, domain_id: int, far_domain_id: int) -> None:
    """Same node names, same topics, overlapping in time (paced), different domain ids and step
    counts: each probe sees exactly its own run's ticks, each clock only its own participants."""
    other = far_domain_id
    runs = {}
    for dom, end in ((domain_id, 3.0), (other, 2.0)):
        sc = write_scenario(tmp_path / f"s{dom}.yaml", probe_scenario(2, end_time_s=end, mode="paced", rate=1.0))
        out = tmp_path / f"d{dom}"
        runs[dom] = (end, out, subprocess.Popen(launcher_cmd(sc, out, dom), env=env_for(dom), text=True,
                                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT))
    texts = {}
    for dom, (_, _, proc) in runs.items():
        texts[dom], _ = proc.communicate(timeout=120)
        assert proc.returncode == 0, texts[dom][-3000:]
    walls = {}
    for dom, (end, out, _) in runs.items():
        n = round(end / 0.01)
        for probe in ("probe_1", "probe_2"):
            log = probe_log(out, probe)
            assert [(e["step"], e["final"]) for e in log] == [(k, k == n) for k in range(n + 1)], (dom, probe)
        assert texts[dom].count("[clock] [INFO] registered probe_") == 2  # nobody else registered
        walls[dom] = (probe_log(out, "probe_1")[0]["wall"], probe_log(out, "probe_1")[-1]["wall"])
    (a0, a1), (b0, b1) = walls[domain_id], walls[other]
    assert max(a0, b0) < min(a1, b1), walls  # the two runs really were running at the same time


def test_the_launcher_keeps_discovery_on_the_local_host_unless_asked(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("ROS_STATIC_PEERS", raising=False)
    monkeypatch.delenv("FASTRTPS_DEFAULT_PROFILES_FILE", raising=False)
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET")  # whatever the caller had
    env = node_env(7, network=False)
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST" and env["ROS_DOMAIN_ID"] == "7"
    assert "ROS_STATIC_PEERS" not in env and "FASTRTPS_DEFAULT_PROFILES_FILE" not in env
    env = node_env(7, network=True)
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "SUBNET" and env["FASTRTPS_DEFAULT_PROFILES_FILE"] == str(NETWORK_PROFILE)
    env = node_env(7, network=False, peers=["10.0.0.2", "host-b"])
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST" and env["ROS_STATIC_PEERS"] == "10.0.0.2;host-b"


@pytest.mark.skipif(netns.available() is not None, reason=str(netns.available()))
def test_without_network_a_node_on_another_host_is_never_discovered(tmp_path: Path, domain_id: int) -> None:
    """The three-host layout of test_multihost, without --network: the clock on host 1 never hears
    of the probe on host 2 (reachable on the link, same domain) and says which one is missing."""
    doc = probe_scenario(2, end_time_s=1.0)
    doc["clock"]["discovery_timeout_s"] = 4.0
    scenario = write_scenario(tmp_path / "s.yaml", doc)
    with TestNet(2) as net:
        # (the same hosts do reach each other with --network or static peers: test_multihost.py)
        t0 = time.monotonic()
        a = net.popen(1, launcher_cmd(scenario, tmp_path / "h1", domain_id, ["clock", "probe_1"]), env_for(domain_id),
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        b = net.popen(2, launcher_cmd(scenario, tmp_path / "h2", domain_id, ["probe_2"]), env_for(domain_id),
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        ta, _ = a.communicate(timeout=90)
        tb, _ = b.communicate(timeout=90)
        assert "discovery on the local host" in ta
        assert a.returncode == 1 and "participant(s) probe_2 did not register within 4 s" in ta, ta[-2000:]
        assert b.returncode == 1 and "no lockstep clock answered" in tb, tb[-2000:]
        assert probe_log(tmp_path / "h2", "probe_2") == []
        assert time.monotonic() - t0 < 60
