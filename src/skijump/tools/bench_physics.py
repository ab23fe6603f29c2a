"""``./skijump bench physics [SCENARIO]``: the physics alone, against JSBSim on this machine.

Runs the scenario in one process with the in-process runner, summary only (no bag, no figures),
after a warm-up run in the same process (compiled code loaded, caches warm); best of 3. Prints
``physics_rtf=<simulated s per wall s>`` and the peak resident memory of the process. When the
``jsbsim`` package is importable (a development dependency in the lock), it then times JSBSim's
F-16 (initial condition ``reset00``, full throttle, engines running, 15 s at dt = 1 ms; best of 3,
the model loading excluded) and prints ``jsbsim_rtf=`` and, last, ``physics_over_jsbsim=``: our
moving deck, ramp and oleo gears (RK4 at 1 ms inner steps) against JSBSim's flat-ground roll at the
same step. Both are measured in the same invocation, so their ratio holds on a busy machine too.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import time
from collections.abc import Iterator
from pathlib import Path

from skijump.nodes.runtime import peak_rss_mb
from skijump.sim.runner import run
from skijump.sim.scenario import load_scenario
from skijump.tools.analysis import summary_from_result

JSBSIM_SECONDS = 15.0
JSBSIM_DT = 0.001
REPEATS = 3


def physics_rtf(path: Path) -> tuple[float, float, dict]:
    """(best real-time factor, simulated seconds, summary row) of the scenario in this process."""
    scenario = load_scenario(path)
    run(load_scenario(path, [("sim.end_time_s", min(scenario.sim.end_time_s, 1.0))]))  # warm-up
    best, row, sim_s = 0.0, {}, 0.0
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        result = run(scenario)
        row = summary_from_result(result, scenario)
        wall = time.perf_counter() - t0
        sim_s = float(result.t[-1])
        best = max(best, sim_s / wall)
    return best, sim_s, row


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Silence file descriptor 1 (JSBSim's C++ start-up banner) for the duration."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "wb") as null:
        os.dup2(null.fileno(), 1)
        try:
            yield
        finally:
            os.dup2(saved, 1)
            os.close(saved)


def jsbsim_rtf() -> float | None:
    """Best real-time factor of JSBSim's F-16 takeoff roll, or None without the jsbsim package."""
    try:
        import jsbsim
    except ImportError:
        return None
    best = 0.0
    for _ in range(REPEATS):
        with _quiet_stdout():
            fdm = jsbsim.FGFDMExec(None)
            fdm.set_debug_level(0)
            fdm.load_model("f16")
            fdm.load_ic("reset00", True)
            fdm.set_dt(JSBSIM_DT)
            fdm["propulsion/set-running"] = -1
            fdm.run_ic()
        fdm["fcs/throttle-cmd-norm"] = 1.0
        t0 = time.perf_counter()
        while fdm.get_sim_time() < JSBSIM_SECONDS - 1e-9:
            fdm.run()
        best = max(best, fdm.get_sim_time() / (time.perf_counter() - t0))
    return best


def main(args: argparse.Namespace) -> int:
    path = args.scenario.resolve()
    rtf, sim_s, row = physics_rtf(path)
    print(f"bench physics: {path.name}, {sim_s:g} s simulated, in-process, summary only, best of {REPEATS}")
    print(f"  exit speed {row['exit_speed_deck_mps']:.2f} m/s, max AoA {row['max_aoa_deg']:.2f} deg")
    print(f"in_process_peak_rss_mb={peak_rss_mb():.0f}")
    print(f"physics_rtf={rtf:.1f}")
    ref = jsbsim_rtf()
    if ref is None:
        print("jsbsim not installed: no reference (it is a development dependency in setup/requirements.lock)")
        return 0
    print(f"jsbsim_rtf={ref:.1f}  (f16 reset00, full throttle, {JSBSIM_SECONDS:g} s at dt = {JSBSIM_DT * 1e3:g} ms)")
    print(f"physics_over_jsbsim={rtf / ref:.2f}")
    return 0
