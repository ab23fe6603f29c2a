"""Helpers for tests that start real node processes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import yaml

NODE_ENV_KEYS = ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE")


def write_scenario(path: Path, doc: dict[str, Any]) -> Path:
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return path


def probe_scenario(n: int, end_time_s: float = 1.0, dt_s: float = 0.01, **clock: Any) -> dict[str, Any]:
    return {
        "name": f"probes_{n}",
        "sim": {"dt_s": dt_s, "end_time_s": end_time_s},
        "clock": {"timeout_s": 5.0, "discovery_timeout_s": 30.0, **clock},
        "nodes": [{"name": f"probe_{i}", "kind": "probe"} for i in range(1, n + 1)],
    }


def env_for(domain_id: int) -> dict[str, str]:
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(domain_id)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["PYTHONUNBUFFERED"] = "1"
    return env


def skijump(args: list[str], domain_id: int, timeout: float = 120.0) -> subprocess.CompletedProcess[str]:
    """Run the CLI (as ./skijump does, in this already set-up environment)."""
    return subprocess.run(
        [sys.executable, "-m", "skijump.cli", *args],
        env=env_for(domain_id), capture_output=True, text=True, timeout=timeout,
    )


def node(module: str, scenario: Path, name: str, domain_id: int, out: Path | None = None) -> subprocess.Popen[str]:
    """Start one node process by hand (no launcher)."""
    cmd = [sys.executable, "-m", module, "--scenario", str(scenario), "--name", name]
    if out is not None:
        cmd += ["--out", str(out)]
    return subprocess.Popen(cmd, env=env_for(domain_id), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def probe_log(out: Path, name: str) -> list[dict[str, Any]]:
    path = out / f"probe_{name}.jsonl"
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
