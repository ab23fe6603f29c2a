"""``./skijump bench lockstep``: lockstep steps/s with 1, 2 and 4 probe participants, beside the
bare rclpy ping-pong round-trip rate between two processes measured in the same run (the floor).

The lockstep rate is taken from the clock's own report (steps over the wall time from tick 0 to
the final acknowledgement), so process start-up and discovery are excluded. The last line is
``lockstep_4_over_floor=<ratio>``.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from skijump.sim.scenario import validate_scenario
from skijump.tools.launcher import Launcher, node_env


def _pingpong(seconds: float, env: dict[str, str]) -> float:
    pong = subprocess.Popen([sys.executable, "-m", "skijump.tools.pingpong", "pong"], env=env, start_new_session=True)
    try:
        out = subprocess.run(
            [sys.executable, "-m", "skijump.tools.pingpong", "ping", str(seconds)],
            env=env, capture_output=True, text=True, timeout=seconds + 60, check=True,
        )
    finally:  # never leave the echo process behind, whatever happened
        os.killpg(pong.pid, signal.SIGINT)
        try:
            pong.wait(timeout=5)
        except subprocess.TimeoutExpired:
            os.killpg(pong.pid, signal.SIGKILL)
            pong.wait()
    return float(re.search(r"round_trips_per_s=([0-9.]+)", out.stdout).group(1))  # type: ignore[union-attr]


class Capture:
    """A text stream that keeps what the launcher prints (to read the clock's report)."""

    def __init__(self) -> None:
        self.lines: list[str] = []

    def write(self, text: str) -> None:
        self.lines.append(text)

    def flush(self) -> None:
        pass


def _lockstep(n: int, steps: int, domain: int, tmp: Path) -> float:
    doc = {
        "name": f"bench_lockstep_{n}",
        "sim": {"dt_s": 0.01, "end_time_s": steps * 0.01},
        "nodes": [{"name": f"probe_{i}", "kind": "probe"} for i in range(n)],
    }
    path = tmp / f"bench_{n}.yaml"
    path.write_text(yaml.safe_dump(doc))
    cap = Capture()
    Launcher(path, validate_scenario(doc), tmp / f"out_{n}", domain, stream=cap).run()  # type: ignore[arg-type]
    text = "".join(cap.lines)
    m = re.search(r"run complete: (\d+) steps, sim [0-9.]+ s, wall ([0-9.]+) s", text)
    if m is None:
        raise RuntimeError("the clock did not report the run:\n" + text[-2000:])
    return int(m.group(1)) / float(m.group(2))


def main(args: argparse.Namespace) -> int:
    domain = args.domain_id if args.domain_id is not None else int(os.environ.get("ROS_DOMAIN_ID", "0") or 0)
    env = node_env(domain, network=False)
    print(f"bench lockstep: {args.steps} steps per run, {os.cpu_count()} cores, ROS_DOMAIN_ID={domain}")
    floor = _pingpong(args.seconds, env)
    print(f"pingpong_round_trips_per_s={floor:.1f}")
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in (1, 2, 4):
            rates[n] = _lockstep(n, args.steps, domain, Path(tmp))
            print(f"lockstep_{n}_steps_per_s={rates[n]:.1f}  ({rates[n] / floor:.2f} of the floor)")
    print(f"lockstep_4_over_floor={rates[4] / floor:.3f}")
    return 0
