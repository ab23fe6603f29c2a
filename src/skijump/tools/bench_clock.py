"""``./skijump bench clock``: how long ``./skijump clock status|pause|resume|step`` take during a run.

Starts a paced run of the lockstep backbone (two probe participants, 1x, 120 s of sim time) with
``./skijump run``, waits until it is running, then times each command as a person types it (a new
``./skijump`` process each, wrapper and set-up check included) several times, and stops the run.
Prints each command's wall times and the median; the last line is ``clock_command_median_s=<x>``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[3]
COMMANDS = (["status"], ["pause"], ["status"], ["step", "5"], ["resume"])
ROUNDS = 3


def main(args: argparse.Namespace, domain: int) -> int:
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
    with tempfile.TemporaryDirectory() as tmp:
        scenario = Path(tmp) / "bench_clock.yaml"
        scenario.write_text(yaml.safe_dump({
            "name": "bench_clock", "sim": {"dt_s": 0.01, "end_time_s": 120.0},
            "clock": {"mode": "paced", "rate": 1.0, "timeout_s": 10.0},
            "nodes": [{"name": "probe_1", "kind": "probe"}, {"name": "probe_2", "kind": "probe"}],
        }))
        run = subprocess.Popen([str(ROOT / "skijump"), "run", str(scenario), "--out", str(Path(tmp) / "run"),
                                "--domain-id", str(domain)], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True)
        try:
            assert run.stdout is not None  # PIPE
            for line in run.stdout:  # until the first tick
                if "all participants registered" in line:
                    break
            walls: dict[str, list[float]] = {}
            failed: list[str] = []
            for _ in range(ROUNDS):
                for cmd in COMMANDS:
                    t0 = time.perf_counter()
                    res = subprocess.run([str(ROOT / "skijump"), "clock", *cmd, "--domain-id", str(domain)], env=env,
                                         capture_output=True, text=True, timeout=60)
                    wall = time.perf_counter() - t0
                    if res.returncode != 0:
                        failed.append(f"clock {' '.join(cmd)} after {wall:.2f} s: {res.stderr.strip()}")
                    walls.setdefault(" ".join(cmd), []).append(wall)
        finally:
            run.terminate()
            run.wait(timeout=30)
    print(f"bench clock: {ROUNDS} rounds of {len(COMMANDS)} commands during a paced run (domain {domain})")
    for name, w in walls.items():
        print(f"  clock {name:8s} " + " ".join(f"{x:.2f}" for x in w) + " s")
    for f in failed:
        print(f"  FAILED {f}")
    print(f"load average at the end: {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPU(s)")
    every = [x for w in walls.values() for x in w]
    print(f"clock_command_max_s={max(every):.2f}")
    print(f"clock_command_median_s={statistics.median(every):.2f}")
    return 0
