"""``./skijump modes [--out DIR]``: the four control modes of the paper's Table 1, a preset of the sweep.

B- / B+: bow up at the ramp exit (LSO policy ``bow_up``), stick pulled at / 1 s after the exit;
C- / C+: bow down (``bow_down``), likewise. The preset is :mod:`skijump.tools.sweep` over
``paper_sea_state_4.yaml`` at its seed with the grid ``lso.policy=bow_up,bow_down`` x
``pilot.pull_delay_s=0,1`` and bags, into ``DIR/sweep/`` (runs.csv, events.csv, bags/; each cell is
the scenario of ``scenarios/paper_b_minus.yaml`` ... ``paper_c_plus.yaml`` but for its name);
then :func:`skijump.tools.analysis.analyze` writes the per-run Figs. 5-13, the comparison Figs. 14-18
(``DIR/figures/compare``) and ``DIR/summary.csv`` / ``summary.md`` with the runs labelled B-, B+, C-, C+.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError

ROOT = Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "scenarios" / "paper_sea_state_4.yaml"
MODES = (  # label, scenario, Table 1's setting (ship motion at the ramp exit, time of the stick pull)
    ("B-", "paper_b_minus", "bow up, pull at the ramp exit"),
    ("B+", "paper_b_plus", "bow up, pull 1 s after the exit"),
    ("C-", "paper_c_minus", "bow down, pull at the ramp exit"),
    ("C+", "paper_c_plus", "bow down, pull 1 s after the exit"),
)
POLICIES = {"B": "bow_up", "C": "bow_down"}  # Table 1 deck state at the exit -> LSO policy
PULL_DELAY_S = {"-": 0.0, "+": 1.0}  # Table 1: stick pulled at the exit / 1 s after


def modes_plan(end_time_s: float | None = None):
    """The sweep plan of Table 1: one cell per mode, in the order of MODES."""
    from skijump.sim.scenario import load_scenario
    from skijump.tools.sweep import make_plan

    grid: list[tuple[str, list[Any]]] = [("lso.policy", list(POLICIES.values())),
                                         ("pilot.pull_delay_s", list(PULL_DELAY_S.values()))]
    sets = [] if end_time_s is None else [("sim.end_time_s", float(end_time_s))]
    return make_plan(SCENARIO, [load_scenario(SCENARIO).seed], grid, sets)


def label(cell) -> str:
    """The Table 1 label (B-, B+, C-, C+) of a cell of :func:`modes_plan`."""
    values = dict(cell.values)
    state = next(s for s, pol in POLICIES.items() if pol == values["lso.policy"])
    return state + next(sign for sign, d in PULL_DELAY_S.items() if d == values["pilot.pull_delay_s"])


def run_modes(out: Path, end_time_s: float | None = None, jobs: int | None = None) -> list[dict]:
    """Run B-, B+, C-, C+ (a sweep with bags) and analyse them into ``out``; returns the summary rows."""
    from skijump.tools.analysis import analyze
    from skijump.tools.sweep import run_sweep

    plan = modes_plan(end_time_s)
    res = run_sweep(plan, out / "sweep", workers=jobs, bags=True)
    failed = [f"{label(plan.cells[r.cell])}: {row['error']}" for r, row in zip(plan.runs, res.rows, strict=True) if row["error"]]
    if failed:
        raise ConfigError("modes", "run(s) failed: " + "; ".join(failed))
    runs = sorted(plan.runs, key=lambda r: [m for m, _, _ in MODES].index(label(plan.cells[r.cell])))
    labels = [label(plan.cells[r.cell]) for r in runs]
    settings = {m: setting for m, _, setting in MODES}
    return analyze([out / "sweep" / "bags" / r.run_id for r in runs], out, labels,
                   legends=[f"{m}: {settings[m]}" for m in labels])


def add_modes_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, help="output directory (default runs/modes-<time>)")
    p.add_argument("--end-time", type=float, metavar="S", help="override sim.end_time_s of the four runs")
    p.add_argument("--jobs", type=int, metavar="N", help="runs in parallel (default: one per CPU, at most 4)")


def cmd_modes(args: argparse.Namespace) -> int:
    from skijump.tools.analysis import COLUMNS, markdown_table

    out = getattr(args, "out", None) or ROOT / "runs" / f"modes-{time.strftime('%Y%m%d-%H%M%S')}"
    end = getattr(args, "end_time", None)
    if end is not None and not end > 0.0:
        raise ConfigError("--end-time", f"{end} must be > 0 s")
    jobs = getattr(args, "jobs", None)
    if jobs is not None and jobs < 1:
        raise ConfigError("--jobs", f"{jobs} must be >= 1")
    rows = run_modes(out, end, jobs)
    print(markdown_table(rows, COLUMNS))
    print(f"Table 1 modes in {out}: summary.csv, summary.md, figures/compare/fig14..18; the sweep in {out / 'sweep'}")
    return 0
