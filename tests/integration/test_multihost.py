"""Runs split over several hosts: network namespaces on veth links to a bridge (tests/integration/netns.py).

Every host is a network namespace of its own with one address on the private test subnet
10.77.0.0/24; the nodes of a host are started by the launcher's subset mode (``--only``), as on real
machines. Network runs use setup/fastdds_network.xml (UDP only: no shared memory, which would
otherwise connect processes of one machine across namespaces; 20 ms heartbeats).
"""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import netns
import pytest
import yaml
from netns import TestNet, bag_messages, launcher_cmd, paper_doc, rtps_ports, wall_of_run
from rosrun import probe_log, probe_scenario, write_scenario

from skijump.record.bag import open_bag
from skijump.sim.scenario import validate_scenario
from skijump.tools.inprocess import run_in_process

pytestmark = pytest.mark.skipif(netns.available() is not None, reason=str(netns.available()))

# host -> nodes started there (host 1 also holds the clock and the recorder)
LAYOUT = {1: ("clock", "carrier", "recorder"), 2: ("airwake", "aircraft"), 3: ("pilot", "lso")}
RUN_TIMEOUT_S = 150.0  # one short physics run on 2 cores takes ~20 s, ~30 s with 5 % loss


@pytest.fixture
def net() -> TestNet:
    with TestNet(3) as n:  # namespaces deleted even when the test fails
        yield n


def run_on_hosts(net: TestNet, scenario: Path, out: Path, domain_id: int, layout: dict, network: bool = True,
                 peers: dict | None = None, key: Path | None = None) -> dict[int, str]:
    """Start each host's launcher on its subset (with the shared run key ``key``, if given), wait
    for all; returns each host's output."""
    procs = {}
    for host, names in layout.items():
        cmd = launcher_cmd(scenario, out / f"h{host}", domain_id, names, network, (peers or {}).get(host, ()))
        cmd += ["--key", str(key)] if key is not None else []
        procs[host] = net.popen(host, cmd, netns_env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    texts = {}
    deadline = time.monotonic() + RUN_TIMEOUT_S
    for host, proc in procs.items():
        texts[host], _ = proc.communicate(timeout=max(1.0, deadline - time.monotonic()))
    # every host's output when one fails: the cause is often on another host than the one that reports it
    assert all(p.returncode == 0 for p in procs.values()), "\n".join(
        f"host {h} (exit {p.returncode}):\n{texts[h][-3000:]}" for h, p in procs.items())
    return texts


def netns_env() -> dict[str, str]:
    import os

    env = dict(os.environ)
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)  # the launcher chooses the network profile
    env.pop("ROS_STATIC_PEERS", None)
    return env


@pytest.mark.skipif(netns.nft_available() is not None, reason=str(netns.nft_available()))
def test_physics_run_over_three_hosts_equals_the_single_host_run_with_and_without_loss(
    net: TestNet, tmp_path: Path, domain_id: int
) -> None:
    doc = paper_doc(2.0, timeout_s=10.0)
    scenario = write_scenario(tmp_path / "paper2.yaml", doc)
    # the single-host reference: the in-process run, which equals a distributed run on one host
    # message for message and byte for byte (tests/integration/test_distributed.py)
    reference = bag_messages(run_in_process_bag(doc, tmp_path / "inproc"))

    from skijump.nodes.auth import write_key

    key = write_key(tmp_path / "run.key")  # one key for the three hosts: every message authenticated
    before = {h: net.link_bytes(h) for h in LAYOUT}
    texts = run_on_hosts(net, scenario, tmp_path / "clean", domain_id, LAYOUT, key=key)
    after = {h: net.link_bytes(h) for h in LAYOUT}
    assert "authenticated with the run key" in texts[1] and not any("no run key" in t for t in texts.values())
    assert "Fast DDS profile" in texts[1] and "fastdds_network.xml" in texts[1]
    bag = open_bag(tmp_path / "clean" / "h1" / "bag")
    assert bag.complete
    got = bag_messages(tmp_path / "clean" / "h1" / "bag")
    assert got == reference  # same messages, same order, same bytes

    # The data really went over the veth links (UDP), not through shared memory: host 2 sent at
    # least one copy of every aircraft, gear and wind message to the recorder on host 1 and one to
    # the pilot and LSO on host 3 (RTPS adds headers, so the link count can only be larger).
    from_h2 = sum(len(d) for t, _, d in got if t in ("/aircraft/state", "/aircraft/gear", "/airwake/wind"))
    sent_h2 = after[2][1] - before[2][1]
    assert sent_h2 > 2 * from_h2, (sent_h2, from_h2)
    received_h1 = after[1][0] - before[1][0]
    assert received_h1 > from_h2, (received_h1, from_h2)
    wall_clean = wall_of_run(texts[1])

    # 5 % of the RTPS datagrams (the domain's UDP ports) crossing the bridge are dropped, on every link
    net.add_loss(5, rtps_ports(domain_id))
    texts = run_on_hosts(net, scenario, tmp_path / "lossy", domain_id, LAYOUT, key=key)
    seen, dropped = net.loss_counters()
    assert dropped > 0.02 * seen and seen > 1000, (seen, dropped)  # loss really injected (~5 %)
    assert bag_messages(tmp_path / "lossy" / "h1" / "bag") == reference  # identical results ...
    wall_lossy = wall_of_run(texts[1])
    # (the slowdown itself is measured on the probe run below: here the models' compute dominates)
    print(f"\nthree hosts, {len(reference)} messages: wall {wall_clean:.2f} s clean, {wall_lossy:.2f} s with 5 % loss "
          f"({dropped} of {seen} datagrams dropped)")


@pytest.mark.skipif(netns.nft_available() is not None, reason=str(netns.nft_available()))
def test_lossy_links_change_nothing_in_the_lockstep(net: TestNet, tmp_path: Path, domain_id: int) -> None:
    """Probes (no model compute) over a link that drops 5 % of the run's datagrams: every step, once,
    in order, as over a clean link."""
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=4.0))
    layout = {1: ("clock",), 2: ("probe_1", "probe_2")}
    walls, logs = {}, {}
    for loss in (0, 5):
        if loss:
            net.add_loss(loss, rtps_ports(domain_id))
        texts = run_on_hosts(net, scenario, tmp_path / f"loss{loss}", domain_id, layout)
        walls[loss] = wall_of_run(texts[1])
        logs[loss] = [[(e["step"], e["t_ns"], e["final"]) for e in probe_log(tmp_path / f"loss{loss}" / "h2", n)]
                      for n in ("probe_1", "probe_2")]
    seen, dropped = net.loss_counters()
    assert dropped > 0.02 * seen, (seen, dropped)
    assert logs[5] == logs[0] and [s for s, _, _ in logs[0][0]] == list(range(401))  # every step, once, in order
    # A lost tick or acknowledgement stalls the lockstep until the next heartbeat (20 ms,
    # setup/fastdds_network.xml) asks for the resend; with grant windows the 400 steps take a handful
    # of round trips (~20 ms clean), so whether a loss lands on one is chance: the wall times are
    # printed, not compared (a timing, and a coin toss)
    print(f"\nprobes over a link, 400 steps: wall {walls[0]:.2f} s clean, {walls[5]:.2f} s with 5 % loss "
          f"(x{walls[5] / walls[0]:.1f}; {dropped} of {seen} datagrams dropped)")


def run_in_process_bag(doc: dict, path: Path) -> Path:
    run_in_process(validate_scenario(yaml.safe_load(yaml.safe_dump(doc))), path)
    return path


def test_static_peers_connect_hosts_without_multicast_discovery(net: TestNet, tmp_path: Path, domain_id: int) -> None:
    """``ROS_STATIC_PEERS`` with discovery left on the local host (no --network): unicast to the
    named peers only. The clock's host names the probe host and vice versa."""
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=1.0))
    layout = {1: ("clock", "probe_1"), 2: ("probe_2",)}
    peers = {1: (net.address(2),), 2: (net.address(1),)}
    texts = run_on_hosts(net, scenario, tmp_path, domain_id, layout, network=False, peers=peers)
    assert "discovery on the local host and static peers 10.77.0.2" in texts[1]
    for host, name in ((1, "probe_1"), (2, "probe_2")):
        assert [e["step"] for e in probe_log(tmp_path / f"h{host}", name)] == list(range(101))
