"""What a node's stepper is given (skijump.nodes.convert.stage_input): each stage's stepper, fed its
inputs as a node gets them (the messages' bytes decoded, then converted: the views where
``VIEWS`` says, the records elsewhere), computes every output of a whole run bit for bit as the
in-process run computed it from the models' own records (numpy arrays)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from skijump.nodes.convert import (
    FROM_MSG,
    VIEWS,
    aircraft_view,
    carrier_samples,
    kinematics_to_msg,
    stage_input,
    step_data,
    stream_messages,
)
from skijump.record import codec
from skijump.record.steptable import STAGES, STREAM
from skijump.sim.runner import run
from skijump.sim.scenario import load_scenario
from skijump.sim.schedule import StepOutputs
from skijump.sim.steppers import STEPPERS

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "paper_sea_state_4.yaml"


@pytest.fixture(scope="module")
def steps() -> list[StepOutputs]:
    held: list[StepOutputs] = []
    run(load_scenario(SCENARIO), observer=lambda k, out: held.append(out))
    return held


def _wire(out: StepOutputs, stream: str) -> list[bytes]:
    """The CDR bytes of one stream's messages of a step, as its node publishes them."""
    data = out._asdict()
    return [codec.encode(m) for m in stream_messages(STREAM[stream], data[stream], out.step, data)]


def _outputs_bytes(st: Any, step: int, values: Any, inputs: dict[str, Any]) -> list[bytes]:
    """The CDR bytes of a stage's outputs of a step, as its node makes them from its inputs."""
    data = step_data(st.outputs, values, inputs)
    return [codec.encode(m) for s in st.outputs for m in stream_messages(s, data[s.name], step, data)]


@pytest.mark.parametrize("stage", [st.node for st in STAGES if st.inputs])
def test_a_stepper_fed_as_a_node_computes_the_in_process_outputs_bit_for_bit(stage: str, steps: list[StepOutputs]) -> None:
    st = next(s for s in STAGES if s.node == stage)
    assert any((stage, name) in VIEWS for name in st.inputs)  # the views are in use here
    stepper = STEPPERS[stage](load_scenario(SCENARIO))
    convert = {name: stage_input(stage, name) for name in st.inputs}
    final = len(steps) - 1
    for k, out in enumerate(steps[:-1] if st.lead else steps):
        if k == final and not st.on_final:
            continue
        inputs = {}
        for name in st.inputs:
            (raw,) = _wire(out, name)
            inputs[name] = convert[name](codec.decode(raw, STREAM[name].msgtype), out.t)
        values = stepper.step(out.t, *inputs.values())
        # a lead stage's outputs of step k are step k+1's data (and made without its inputs)
        expected = steps[k + 1] if st.lead else out
        got = _outputs_bytes(st, expected.step, values, {} if st.lead else inputs)
        want = [b for s in st.outputs for b in _wire(expected, s.name)]
        assert got == want, f"{stage} at step {k}"


def test_views_hold_the_records_values_in_tuples(steps: list[StepOutputs]) -> None:
    # the views are the records' values (float64 to float64), component for component
    out = steps[len(steps) // 2]
    for view, stream in ((aircraft_view, "aircraft"), (carrier_samples, "carrier")):
        (raw,) = _wire(out, stream)
        msg = codec.decode(raw, STREAM[stream].msgtype)
        record, seen = FROM_MSG[stream](msg, out.t), view(msg, out.t)
        for name, a, b in zip(record._fields, record, seen, strict=True):
            if b is None:
                assert view is carrier_samples and name == "R_IS"  # the one part a view leaves out
            elif isinstance(a, np.ndarray):
                assert np.asarray(b).tobytes() == a.tobytes()
            else:
                assert type(a) is type(b) and (a == b or a != a)


def test_the_carrier_nodes_blocks_give_the_in_process_deck_states_byte_for_byte(steps: list[StepOutputs]) -> None:
    """The carrier node computes its motion in blocks of steps (CarrierStepper.rows) and builds each
    message from its row: the same bytes as the in-process run's messages of the records, every
    step, with blocks that start anywhere (the node's start at the step it needs)."""
    from skijump.nodes.carrier import BLOCK_STEPS

    stepper = STEPPERS["carrier"](load_scenario(SCENARIO))
    dt = load_scenario(SCENARIO).sim.dt_s
    got: list[bytes] = []
    first = 0
    for size in (1, BLOCK_STEPS, 7, len(steps)):  # blocks of several sizes, the last to the end
        ks = range(first, min(first + size, len(steps)))
        rows = stepper.rows(np.array(ks) * dt).tolist()
        got += [codec.encode(kinematics_to_msg(k * dt, row, k)) for k, row in zip(ks, rows, strict=True)]
        first = ks.stop
    assert got == [b for out in steps for b in _wire(out, "carrier")]
