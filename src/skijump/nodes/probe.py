"""Probe participant: takes part in the lockstep and logs every step it handles.

Used to check and benchmark the lockstep backbone without physics: each step it optionally busies
itself for ``work_ms`` (wall), then writes one JSON line ``{"step", "t_ns", "ros_ns", "final", "wall"}``
to ``<out>/probe_<name>.jsonl`` (when ``--out`` is given); ``ros_ns`` is the node's ROS clock (sim
time, set by the base class each step).

Run: ``python -m skijump.nodes.probe --scenario FILE --name NAME [--out DIR]``.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import IO, Any

from skijump.nodes.participant import LockstepNode
from skijump.nodes.runtime import node_spec, run_node
from skijump.params import Config


class ProbeNode(LockstepNode):
    def __init__(self, name: str, scenario: Config, out: Path | None) -> None:
        super().__init__(name, scenario)
        self.work_s = node_spec(scenario, name).work_ms / 1000.0
        self.log: IO[str] | None = None
        if out is not None:
            out.mkdir(parents=True, exist_ok=True)
            self.log = (out / f"probe_{name}.jsonl").open("w", encoding="utf-8", buffering=1)

    def on_step(self, step: int, time_ns: int, inputs: dict[str, Any], final: bool) -> None:
        if self.work_s:
            end = time.perf_counter() + self.work_s
            while time.perf_counter() < end:
                pass
        if self.log is not None:
            line = {"step": step, "t_ns": time_ns, "ros_ns": self.get_clock().now().nanoseconds, "final": final, "wall": time.time()}
            self.log.write(json.dumps(line) + "\n")
            if final:
                self.log.flush()

    def on_close(self, reason: str) -> None:
        if self.log is not None:
            self.log.close()
            self.log = None


def _factory(args: argparse.Namespace, scenario: Config) -> ProbeNode:
    return ProbeNode(args.name, scenario, args.out)


def main() -> None:
    run_node(_factory, "skijump lockstep probe node")


if __name__ == "__main__":
    main()
