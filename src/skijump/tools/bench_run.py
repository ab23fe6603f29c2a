"""``./skijump bench run [SCENARIO]``: the default scenario distributed and in-process, and its floor.

The floor is the same exchange graph with no model compute (:mod:`skijump.nodes.floor`: the same
participants, topics, message types and dependency order), run distributed in the same invocation;
``distributed_over_floor`` is the distributed run's real-time factor over the floor's (1.0: the
models cost nothing beside the messaging). Prints, from one run of each on this machine: the real-time factors, the share of the distributed
wall time spent in the models (each node's wall time inside its step computation, publishing
included, summed over the nodes on the critical path: an upper bound, since on 2 cores a node's
step is also slowed by the others; each node's CPU time inside its steps beside it, which leaves
out the time other processes had its core) versus messaging and waiting, and the messages recorded
per second, and for the run and its floor the CPU of every node a step (from its registration to
its exit; the clock's from tick 0) with the real-time factor that CPU allows on this machine's
cores (``*_cpu_bound_rtf``: the bound were every core busy all the time). The last two lines are
``distributed_over_floor=<ratio>`` and ``distributed_rtf=<factor>``.

``--pairs N`` (default 5) runs the distributed run and its floor N times, alternating, and prints
each pair's real-time factors and ratio, then the medians (the per-node figures are the first
pair's): one pair's ratio varies by 0.1 or more on a shared machine (docs/performance.md).
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

import yaml

from skijump.nodes.runtime import peak_rss_mb
from skijump.params import Config
from skijump.record.bag import open_bag
from skijump.sim.scenario import load_scenario, scenario_document
from skijump.tools.bench_lockstep import Capture
from skijump.tools.inprocess import run_in_process
from skijump.tools.launcher import Launcher


class _Pair(NamedTuple):
    """One distributed run and its floor: steps, the clock's wall time (s), all nodes' CPU in the run (s)."""

    dist_steps: int
    dist_wall: float
    dist_cpu: float
    floor_steps: int
    floor_wall: float
    floor_cpu: float
    dt_s: float
    sim_s: float  # the scenario's simulated time (the in-process run's)

    @property
    def rtf(self) -> float:
        return self.sim_s / self.dist_wall

    @property
    def floor_rtf(self) -> float:
        return self.floor_steps * self.dt_s / self.floor_wall

    @property
    def over_floor(self) -> float:
        # per step: a run that ends early (a wheel in the sea) has fewer steps than its floor
        return (self.dist_steps * self.dt_s / self.dist_wall) / self.floor_rtf


def _distributed(path: Path, scenario: Config, out: Path, domain: int, floor: bool) -> tuple[int, float, float, str]:
    """Launch the scenario (or its floor); the steps run, the clock's wall time from tick 0 to the
    last acknowledgement, s, the CPU time of every node in the run (start-up left out), s, and
    everything the nodes printed."""
    tee = Capture()
    Launcher(path, scenario, out, domain, stream=tee, floor=floor).run()  # type: ignore[arg-type]
    text = "".join(tee.lines)
    m = re.search(r"run complete: (\d+) steps, sim ([0-9.]+) s, wall ([0-9.]+) s", text)
    if m is None:
        raise RuntimeError("the clock did not report the run:\n" + text[-2000:])
    return int(m.group(1)), float(m.group(3)), sum(_run_cpu(text).values()), text


def _run_cpu(text: str) -> dict[str, float]:
    """Each node's CPU in the run, s, from its last line (:func:`skijump.nodes.runtime.cpu_line`)."""
    return {n: float(c) for n, c in re.findall(r"\[(\w+)\] \[INFO\] .*process CPU [0-9.]+ s \(([0-9.]+) s of it in the run\)", text)}


def _cpu_figures(label: str, steps: int, cpu_s: float, dt_s: float) -> str:
    """CPU a step over all nodes, and the real-time factor that CPU allows on this machine's cores
    (were every core busy all the time: no real-time factor above it is possible)."""
    cores = len(os.sched_getaffinity(0))
    per_step = cpu_s / max(steps, 1)
    return (f"{label}_cpu_ms_per_step={per_step * 1e3:.2f}  {label}_cpu_bound_rtf={cores * dt_s / per_step:.2f} "
            f"(all nodes' CPU from registration to exit over {cores} cores)")


def main(args: argparse.Namespace, domain: int) -> int:
    path = args.scenario.resolve()
    scenario = load_scenario(path)
    print(f"bench run: {scenario.name}, at most {scenario.sim.end_time_s:g} s simulated, dt {scenario.sim.dt_s:g} s")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        result = run_in_process(scenario, Path(tmp) / "inproc")
        inproc_wall = time.perf_counter() - t0
        sim_s = float(result.t[-1])
        print(f"in_process_wall_s={inproc_wall:.2f}  in_process_rtf={sim_s / inproc_wall:.2f}  "
              f"in_process_peak_rss_mb={peak_rss_mb():.0f}")

        pairs: list[_Pair] = []
        for k in range(args.pairs):  # a distributed run, then its floor
            dist_steps, dist_wall, dist_cpu, out = _distributed(path, scenario, Path(tmp) / f"dist{k}", domain, floor=False)
            # the floor runs as many steps as the run did (its nodes never end a run early)
            floor_path = Path(tmp) / f"floor{k}.yaml"
            steps = [("sim.end_time_s", dist_steps * scenario.sim.dt_s)]
            floor_path.write_text(yaml.safe_dump(scenario_document(path, steps), sort_keys=False), encoding="utf-8")
            floor_steps, floor_wall, floor_cpu, _ = _distributed(floor_path, load_scenario(floor_path), Path(tmp) / f"floor{k}",
                                                                 domain, floor=True)
            pair = _Pair(dist_steps, dist_wall, dist_cpu, floor_steps, floor_wall, floor_cpu, scenario.sim.dt_s, sim_s)
            pairs.append(pair)
            if k == 0:
                text = out
                n_msgs = sum(open_bag(Path(tmp) / "dist0" / "bag").counts.values())
            if args.pairs > 1:
                print(f"pair {k + 1}: distributed_rtf={pair.rtf:.2f}  floor_rtf={pair.floor_rtf:.2f}  "
                      f"distributed_over_floor={pair.over_floor:.2f}")
        compute = {n: float(c) for n, c in re.findall(r"\[(\w+)\] \[INFO\] compute ([0-9.]+) s", text)}
        step_cpu = {n: float(c) for n, c in re.findall(r"\[(\w+)\] \[INFO\] compute .*on-step CPU ([0-9.]+) s", text)}
        rss = {n: float(m) for n, m in re.findall(r"\[(\w+)\] \[INFO\] compute .*peak RSS ([0-9.]+) MB", text)}
        # each node's scheduling in the run (skijump.nodes.priority), as its last line gives it
        sched = dict(re.findall(r"\[(\w+)\] \[INFO\] compute .*peak RSS [0-9.]+ MB, (SCHED_FIFO priority \d+|normal scheduling)", text))
        cpu = _run_cpu(text)
    dist_steps, dist_wall = pairs[0].dist_steps, pairs[0].dist_wall
    if args.pairs > 1:
        print(f"the distributed run of pair 1 (of {args.pairs}):")
    print(f"distributed_wall_s={dist_wall:.2f} (tick 0 to the last acknowledgement)")
    for name, c in sorted(compute.items()):
        print(f"  {name:10s} compute {c:6.2f} s  ({c / dist_wall:5.1%} of the wall time; CPU {step_cpu.get(name, 0.0):5.2f} s), "
              f"CPU in the run {cpu.get(name, 0.0):5.2f} s, peak RSS {rss.get(name, 0.0):.0f} MB, {sched.get(name, '?')}")
    print(f"  clock      CPU in the run {cpu.get('clock', 0.0):5.2f} s (a node's CPU since it registered; the clock's since tick 0)")
    physics = sum(c for n, c in compute.items() if n != "recorder")
    # the carrier works a step ahead (off the critical path); airwake, pilot and LSO run side by side
    critical = compute.get("aircraft", 0.0) + max(compute.get("airwake", 0.0), compute.get("pilot", 0.0), compute.get("lso", 0.0))
    print(f"physics_share_of_wall={critical / dist_wall:.2f} (critical path: slowest of airwake/pilot/lso + aircraft; "
          "a node's compute includes publishing its outputs)")
    print(f"messaging_and_waiting_share_of_wall={1 - critical / dist_wall:.2f}  (all models' compute: {physics:.2f} s)")
    print(f"recorder_compute_s={compute.get('recorder', 0.0):.2f}  messages_recorded={n_msgs}  "
          f"messages_per_s={n_msgs / dist_wall:.0f}")
    if args.pairs > 1:
        print(f"medians of the {args.pairs} pairs:")
    floor_steps = pairs[0].floor_steps  # every pair's run and floor run the same steps (deterministic)
    print(f"floor_wall_s={statistics.median(p.floor_wall for p in pairs):.2f}  "
          f"floor_rtf={statistics.median(p.floor_rtf for p in pairs):.2f}  ({floor_steps} steps of the same graph, no model compute)")
    print(_cpu_figures("distributed", dist_steps, statistics.median(p.dist_cpu for p in pairs), scenario.sim.dt_s))
    print(_cpu_figures("floor", floor_steps, statistics.median(p.floor_cpu for p in pairs), scenario.sim.dt_s))
    print(f"distributed_over_floor={statistics.median(p.over_floor for p in pairs):.2f}")
    print(f"distributed_rtf={statistics.median(p.rtf for p in pairs):.2f}")
    return 0
