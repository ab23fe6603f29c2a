"""The paper's scenario, and the MiG-29K from INS Vikramaditya (another aircraft and carrier, as data),
distributed over six node processes equal the in-process run."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
import yaml
from rosrun import skijump, write_scenario

from skijump.record.bag import open_bag
from skijump.sim.lockstep import dt_to_ns, step_count
from skijump.sim.scenario import validate_scenario
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]


# scenario, end time, time after the ramp exit at which the run ends (None: the scenario's): release,
# deck run, ramp and exit included (paper: release ~6.8 s, exit ~15 s; MiG-29K: release ~9.0 s, exit
# ~13.9 s); the last case ends early (0.3 s after the exit, before its end time: the aircraft's request)
CASES = [("paper_sea_state_4", 16.0, None), ("mig29k_vikramaditya", 15.0, None), ("mig29k_vikramaditya", 16.0, 0.3)]


@pytest.fixture(params=CASES, ids=["paper_sea_state_4", "mig29k_vikramaditya", "mig29k_early_end"])
def short_paper(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The scenario cut at its end time."""
    name, end, after_exit = request.param
    doc = yaml.safe_load((ROOT / "scenarios" / f"{name}.yaml").read_text())
    doc["sim"]["end_time_s"] = end
    if after_exit is not None:
        doc["sim"]["after_exit_s"] = after_exit
    return write_scenario(tmp_path_factory.mktemp(name) / f"{name}.yaml", doc)


def test_distributed_run_equals_in_process_run(short_paper: Path, tmp_path: Path, domain_id: int, realtime_allowed: bool) -> None:
    res = skijump(["run", str(short_paper), "--out", str(tmp_path / "dist"), "--domain-id", str(domain_id)], domain_id, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr
    for name in ("carrier", "airwake", "aircraft", "pilot", "lso", "recorder"):
        assert f"[{name}] [INFO] registered with the lockstep clock" in res.stdout  # its own process
    # the chain of every step (airwake, pilot, LSO, aircraft) ran under SCHED_FIFO where the kernel
    # allows it (the scenario's clock.realtime_priority 1), the others at normal priority: each
    # node's last line gives its main thread's policy as the kernel reported it at its close
    fifo = "SCHED_FIFO priority 1" if realtime_allowed else "normal scheduling"
    for name, said in (("airwake", fifo), ("aircraft", fifo), ("pilot", fifo), ("lso", fifo),
                       ("carrier", "normal scheduling"), ("recorder", "normal scheduling")):
        assert re.search(rf"\[{name}\] \[INFO\] compute .*, {said} \(done\)", res.stdout), (name, res.stdout[-3000:])
    scenario = validate_scenario(yaml.safe_load(short_paper.read_text()))
    result = run_in_process(scenario, tmp_path / "inproc")

    dist, inproc = open_bag(tmp_path / "dist" / "bag"), open_bag(tmp_path / "inproc")
    assert dist.complete and inproc.complete
    # nothing foreign in a run of its own nodes, the early end's surplus of the final step included
    # (made before its producer knew the step was final: not a foreign message)
    assert dist.extra["skijump.foreign_messages"] == "0" and "foreign" not in res.stdout, res.stdout[-3000:]
    a = [(m.topic, m.time_ns, m.data) for m in dist.messages()]
    b = [(m.topic, m.time_ns, m.data) for m in inproc.messages()]
    # identical: same messages, same order, same bytes (both drive the same steppers in the same
    # schedule with lossless float64 messages, so not even rounding may differ)
    assert len(a) == len(b)
    assert a == b

    n = step_count(scenario.sim.end_time_s, dt_to_ns(scenario.sim.dt_s))
    if scenario.sim.after_exit_s < 1.0:  # the early end: the last step is the one after_exit_s past the exit
        exit_t = next(e.t for e in result.events if e.kind == "ramp_exit")
        n = math.ceil((exit_t + scenario.sim.after_exit_s) / scenario.sim.dt_s - 1e-6)  # the first step at or after it
        assert n < step_count(scenario.sim.end_time_s, dt_to_ns(scenario.sim.dt_s))
    for topic in ("/clock", "/lockstep/tick", "/carrier/deck_state", "/aircraft/state", "/aircraft/gear",
                  "/tf", "/carrier/odom", "/aircraft/odom"):
        assert dist.counts[topic] == n + 1, topic
    for topic in ("/airwake/wind", "/pilot/input", "/lso/launch_command", "/lso/status"):
        assert dist.counts[topic] == n, topic
    assert dist.counts["/tf_static"] == dist.counts["/scene/markers"] == 1
    kinds = [dist.decode(m).kind for m in dist.messages(["/aircraft/events"])]
    assert kinds == [e.kind for e in result.events]
    assert {"release", "ramp_entry", "ramp_exit", "end"} <= set(kinds)
