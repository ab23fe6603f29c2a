"""The lockstep floor (skijump.nodes.floor): the run's exchange graph without model compute."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest
import yaml
from rosrun import env_for

from skijump.nodes import topics
from skijump.sim.scenario import NODE_KINDS, load_scenario

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = ROOT / "scenarios" / "paper_sea_state_4.yaml"


def _endpoints(node) -> tuple[set[tuple[str, str]], set[tuple[str, str]]]:
    """(topic, type) of a node's subscriptions and publishers, ROS's own (parameters, rosout) left out."""
    own = ("/parameter_events", "/rosout")
    subs = {(s.topic_name, s.msg_type.__name__) for s in node.subscriptions if s.topic_name not in own}
    pubs = {(p.topic_name, p.msg_type.__name__) for p in node.publishers if p.topic_name not in own}
    return subs, pubs


@pytest.mark.parametrize("kind", ["carrier", "airwake", "aircraft", "pilot", "lso", "recorder"])
def test_a_floor_participant_has_the_real_nodes_inputs_and_outputs(kind: str, tmp_path: Path) -> None:
    import importlib

    import rclpy

    from skijump.nodes.floor import FloorNode
    from skijump.nodes.participant import LockstepNode

    scenario = load_scenario(DEFAULT)
    name = next(n.name for n in scenario.nodes if n.kind == kind)
    module = importlib.import_module(NODE_KINDS[kind])
    real_cls = next(v for v in vars(module).values() if isinstance(v, type) and v.__module__ == module.__name__
                    and issubclass(v, LockstepNode))  # fmt: skip
    rclpy.init()
    try:
        real = real_cls(name, scenario, tmp_path, "mcap") if kind == "recorder" else real_cls(name, scenario)
        floor = FloorNode(name, scenario, kind)
        # the same inputs with the same step lags and final-tick rule: the same dependency order
        assert floor.gate.inputs == real.gate.inputs
        real_subs, real_pubs = _endpoints(real)
        floor_subs, floor_pubs = _endpoints(floor)
        events = {(topics.EVENTS, "Event")}  # the floor's aircraft announces no events (a run has a handful)
        assert floor_subs == real_subs - events
        assert floor_pubs == real_pubs - events
        if kind == "recorder":
            real.bag.close(False, "test", None, {})
        real.destroy_node()
        floor.destroy_node()
    finally:
        rclpy.try_shutdown()


@pytest.mark.parametrize("scenario_file", ["paper_sea_state_4.yaml", "mig29k_vikramaditya.yaml"])
def test_the_floors_gear_state_moves_as_many_bytes_as_the_runs(scenario_file: str) -> None:
    # the run's gear message of step 0 (built as the aircraft node builds it) against the floor's:
    # the same legs by name, and the same CDR size once the run's header frame id is blanked (every
    # number is of fixed size: only the sequence's length and the strings can make them differ)
    from skijump.nodes.convert import gear_to_msg
    from skijump.nodes.floor import shaped
    from skijump.record.codec import encode
    from skijump.sim.steppers import AircraftStepper

    scenario = load_scenario(ROOT / "scenarios" / scenario_file)
    run = gear_to_msg(AircraftStepper(scenario).initial()[1], 0)
    floor = shaped("skijump_interfaces/msg/GearState", scenario)
    assert [leg.name for leg in floor.legs] == [leg.name for leg in run.legs] and len(run.legs) >= 3
    assert len(encode(floor)) == len(encode(run._replace(header_frame_id="")))


def test_the_floor_of_the_default_scenario_runs_every_step(tmp_path: Path, domain_id: int) -> None:
    import subprocess

    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"base": str(DEFAULT), "sim": {"end_time_s": 2.0}}), encoding="utf-8")  # shortened
    res = subprocess.run([sys.executable, "-m", "skijump.tools.launcher", str(path), "--out", str(tmp_path / "out"),
                          "--domain-id", str(domain_id), "--floor"], env=env_for(domain_id), capture_output=True, text=True,
                         timeout=180)  # fmt: skip
    assert res.returncode == 0, res.stdout + res.stderr
    assert "run complete: 200 steps" in res.stdout  # 2.0 s at 10 ms, all participants acknowledging each step
    assert "foreign" not in res.stdout  # every floor message is this run's, signed and in step
    for name in ("carrier", "airwake", "aircraft", "pilot", "lso", "recorder"):
        m = re.search(rf"\[{name}\] \[INFO\] compute [0-9.]+ s \(on-step CPU [0-9.]+ s\) in (\d+) steps", res.stdout)
        assert m is not None and int(m.group(1)) == 201, name  # steps 0..200, the final tick included
    assert not (tmp_path / "out" / "bag").exists()  # the floor records nothing
