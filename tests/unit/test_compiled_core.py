"""The compiled core: the hot functions are compiled and a run goes through them.

When the compiled core replaced the pure-Python kernel (main at 9a1400c), the summaries and events of
the default and the four Table 1 scenarios were checked against ones recorded before the change
(largest relative change 6e-14, docs/compiled-core.md). That fixture was retired when the physics
itself changed (pilot, lift near stall, ground effect, tyres); the analytic tests are the oracle.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from skijump.compiled import is_compiled, specialization
from skijump.models import aero, airwake, carrier_extrapolation, deck, gear, pilot, trim
from skijump.models.aircraft import dynamics, integration, takeoff
from skijump.models.frames import euler_to_matrix, rot_z
from skijump.models.states import CarrierState
from skijump.sim.scenario import load_scenario
from skijump.sim.steppers import AircraftStepper, CarrierStepper, PilotStepper, World

ROOT = Path(__file__).resolve().parents[2]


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
    assert takeoff.macro_step.signatures and dynamics.rhs.signatures
    assert st.sim.y.tobytes() != y0.tobytes()  # the compiled step moved the state


def test_models_call_the_specializations_of_their_kernels():
    # the integrator, the wind and the trim residual are compiled, and the models hold their
    # compiled code for their own arrays (not the dispatcher, not a Python function) ...
    for fn in (airwake.wind_components, trim.holdback_residual, carrier_extrapolation.carrier_stages,
               takeoff.macro_step, pilot.pilot_law):
        assert is_compiled(fn), fn
    sc = load_scenario(ROOT / "scenarios" / "paper_sea_state_4.yaml")
    law = PilotStepper(sc).pilot._law
    assert type(law).__name__ == "builtin_function_or_method"  # the pilot's compiled entry point
    st = AircraftStepper(sc)
    assert not is_compiled(st.sim._step) and st.sim._step is not takeoff.macro_step
    assert type(st.sim._step).__name__ == "builtin_function_or_method"  # numba's compiled entry point
    # ... which computes what the dispatcher computes, bit for bit
    c = CarrierStepper(sc).step(0.0)
    twin = AircraftStepper(sc)
    for s in (st, twin):
        s.sim.advance(sc.sim.dt_s, c, (1.0, 0.0, -0.5), 1.0, -0.6, 0.0, True)
    y = twin.sim.y.copy()
    args = (twin.sim.model.kernel, y, twin.sim.t, sc.sim.dt_s, 10, carrier_extrapolation.carrier_row(c),
            np.array([1.0, 0.0, -0.5]), twin.sim._u, twin.sim.anchors, twin.sim.phase_code, np.empty_like(twin.sim.diag),
            np.empty((2, 2)), np.empty(carrier_extrapolation.STAGE_WIDTH))
    y_disp = y.copy()
    assert specialization(integration.advance, *args)(*args) == integration.advance(args[0], y_disp, *args[2:])
    assert y.tobytes() == y_disp.tobytes()
    st.sim.advance(sc.sim.dt_s, c, (1.0, 0.0, -0.5), 1.0, -0.6, 0.0, True)
    assert st.sim.y.tobytes() == y.tobytes()


def test_carrier_stages_turn_with_a_constant_rate_exactly():
    # constant yaw rate r about z_S, no angular acceleration: R_IS(tau) = R_IS(0) Rz(r tau), omega
    # held, and the stage accelerations a_S = R_SI(tau) a_I (independent: frames' rotation matrices)
    r, dt, n = 0.3, 0.01, 4
    R0 = euler_to_matrix(0.02, -0.01, 0.4)
    a_I = np.array([0.1, -0.2, 0.3])
    c = carrier_extrapolation.carrier_row(CarrierState(
        0.0, np.array([5.0, 0.0, -20.0]), np.array([12.0, 0.0, 0.1]), a_I, np.zeros(3), np.zeros(3),
        np.array([0.0, 0.0, r]), np.zeros(3), R0))
    rows = carrier_extrapolation.carrier_stages(c, dt, n)
    C = carrier_extrapolation
    for j in range(n + 1):
        tau = dt * j / n
        R_SI = (R0 @ rot_z(r * tau)).T
        np.testing.assert_allclose(rows[j, C.C_R:C.C_R + 9].reshape(3, 3), R_SI, atol=1e-15)  # rounding
        np.testing.assert_allclose(rows[j, C.C_OMEGA:C.C_OMEGA + 3], [0.0, 0.0, r], atol=0.0)
        np.testing.assert_allclose(rows[j, C.C_ACC:C.C_ACC + 3], R_SI @ a_I, atol=1e-15)
        assert math.isclose(rows[j, C.C_POS], 5.0 + 12.0 * tau + 0.5 * 0.1 * tau * tau, abs_tol=1e-13)


def test_wind_total_is_the_sum_of_its_components_in_order():
    # the kernel's total row is the components summed left to right (what a caller adding them gets)
    sc = load_scenario(ROOT / "scenarios" / "paper_sea_state_4.yaml")
    w = World(sc)
    c = w.motion.state(1.0)
    wind = w.airwake.wind(1.0, c.position_I + c.R_IS @ np.array([60.0, 0.0, -12.0]), c)
    comps = [wind.components_I[name] for name in airwake.COMPONENTS]
    total = comps[0] + comps[1] + comps[2] + comps[3] + comps[4] + comps[5]
    assert total.tobytes() == np.asarray(wind.total_I).tobytes()
    assert np.abs(total).max() > 0.0


# Run in a fresh interpreter for one stepper kind (argv[1]), with the first steps' records of the
# default scenario on stdin: prints the kernels whose compiled code the steps loaded after the
# stepper's construction.
_FIRST_STEPS_CHILD = """
import pickle, sys
from pathlib import Path
from skijump.compiled import is_compiled
from skijump.record.steptable import stage
from skijump.sim.scenario import load_scenario
from skijump.sim.steppers import STEPPERS

def loaded():
    return {(m.__name__, k): len(v.overloads) for m in list(sys.modules.values()) if m and m.__name__.startswith("skijump")
            for k, v in list(vars(m).items()) if is_compiled(v)}

kind, steps = sys.argv[1], pickle.load(sys.stdin.buffer)
stepper = STEPPERS[kind](load_scenario(Path(sys.argv[2])))
before = loaded()
for data in steps:
    stepper.step(data["t"], *(data[n] for n in stage(kind).inputs))
print(sorted(f"{m}.{k}" for (m, k), n in loaded().items() if n > before.get((m, k), 0)))
"""


def test_a_stepper_loads_the_compiled_code_of_its_steps_when_it_is_built():
    # A node builds its stepper before it registers, and the clock's wall time runs from tick 0:
    # a kernel first loaded at a node's first step (numba loads cached code on the first call:
    # 0.17 s for the carrier's motion) holds the run up then. In a fresh interpreter, each
    # stepper's first steps after its construction load no compiled code.
    import pickle
    import subprocess
    import sys

    from skijump.sim.runner import run
    from skijump.sim.steppers import STEPPERS

    path = ROOT / "scenarios" / "paper_sea_state_4.yaml"
    outs: list = []
    run(load_scenario(path, [("sim.end_time_s", 0.05)]), observer=lambda k, o: outs.append(o._asdict()))
    for kind in STEPPERS:
        proc = subprocess.run([sys.executable, "-c", _FIRST_STEPS_CHILD, kind, str(path)], input=pickle.dumps(outs[:3]),
                              capture_output=True, check=False)
        assert proc.returncode == 0, proc.stderr.decode()[-2000:]
        assert proc.stdout.decode().strip() == "[]", (kind, proc.stdout.decode())
