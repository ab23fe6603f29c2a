"""The compiled core: the path in use, and the same results as the pure-Python kernel it replaced.

``tests/fixtures/summaries_before_compiled_core.json`` holds the summaries and events of the default
and the four Table 1 scenarios computed by the pure-Python kernel (main at 9a1400c) before the
compiled core replaced it; every number must still agree.
"""

from __future__ import annotations

import json
import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from skijump.compiled import is_compiled
from skijump.models import aero, deck, gear
from skijump.models.aircraft import dynamics, integration
from skijump.sim.runner import run
from skijump.sim.scenario import load_scenario
from skijump.sim.steppers import AircraftStepper, CarrierStepper
from skijump.tools.analysis import summary_from_result

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = json.loads((ROOT / "tests" / "fixtures" / "summaries_before_compiled_core.json").read_text())
NAMES = sorted(k for k in FIXTURE if not k.startswith("_"))
# The compiled functions do the reference's arithmetic in the reference's order (no fastmath), so the
# results agree to rounding; 1e-6 relative (absolute 1e-9 near zero) leaves room for libm
# differences amplified over the ~2,600 steps of a run, and is far below any physical effect.
REL, ABS = 1e-6, 1e-9


def _run(name: str):
    sc = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    r = run(sc)
    return name, summary_from_result(r, sc), [(e.kind, e.t, e.value) for e in r.events]


@pytest.fixture(scope="module")
def results():
    with ProcessPoolExecutor(2) as pool:
        return {name: (row, ev) for name, row, ev in pool.map(_run, NAMES)}


def _same(a, b) -> bool:
    if a is None or b is None or (isinstance(a, float) and math.isnan(a)):
        return (a is None or math.isnan(a)) and (b is None or math.isnan(b))
    if isinstance(a, bool | str) or isinstance(b, bool | str):
        return a == b
    return math.isclose(a, b, rel_tol=REL, abs_tol=ABS)


# columns renamed since the fixture was recorded (the summary's one time base: times after the release)
RENAMED = {"end_time_s": ("end_after_release_s", lambda b: b["end_time_s"] - b["release_time_s"])}


@pytest.mark.parametrize("name", NAMES)
def test_summary_equals_the_pure_python_kernel(results, name):
    row, _ = results[name]
    before = dict(FIXTURE[name]["summary"])
    for old, (new, value) in RENAMED.items():
        before[new] = value(before)
        del before[old]
    diff = {k: (before[k], row[k]) for k in before if not _same(before[k], row[k])}
    assert not diff


@pytest.mark.parametrize("name", NAMES)
def test_events_equal_the_pure_python_kernel(results, name):
    _, events = results[name]
    before = FIXTURE[name]["events"]
    assert [k for k, _, _ in events] == [k for k, _, _ in before]
    for (_, t, v), (_, t0, v0) in zip(events, before, strict=True):
        assert _same(t0, t) and _same(v0, v)


def test_the_compiled_path_is_in_use():
    # every hot function is a numba dispatcher ...
    for fn in (dynamics.rhs, integration.advance, integration.rk4_step, gear.strut_force, gear.tyre_normal,
               aero.aero_forces, aero.engine_thrust, deck.deck_tyre_contact):
        assert is_compiled(fn), fn
    # ... and a run goes through it: the integrator has compiled (or loaded) a specialization
    sc = load_scenario(ROOT / "scenarios" / "paper_sea_state_4.yaml")
    st = AircraftStepper(sc)
    assert st.sim.model.kernel.legs.shape == (3, gear.LEG_WIDTH)
    y0 = st.sim.y.copy()
    st.sim.advance(sc.sim.dt_s, CarrierStepper(sc).step(0.0), (0.0, 0.0, 0.0), 1.0, -0.6, 0.0, False)
    assert integration.advance.signatures and dynamics.rhs.signatures
    assert st.sim.y.tobytes() != y0.tobytes()  # the compiled step moved the state
