"""``./skijump modes [--out DIR]``: the four control modes of the paper's Table 1, run and compared.

B- / B+: bow up at the ramp exit (LSO policy ``bow_up``), stick pulled at / 1 s after the exit;
C- / C+: bow down (``bow_down``), likewise (``scenarios/paper_b_minus.yaml`` ... ``paper_c_plus.yaml``,
copies of ``paper_sea_state_4.yaml``). Each runs in-process (its own worker process, the same bag as
a distributed run) into ``DIR/<scenario>/bag``; then :func:`skijump.tools.analysis.analyze` writes
the per-run Figs. 5-13, the comparison Figs. 14-18 (``DIR/figures/compare``) and ``DIR/summary.csv``
/ ``summary.md`` with the runs labelled B-, B+, C-, C+.
"""

from __future__ import annotations

import argparse
import os
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

from skijump.errors import ConfigError

ROOT = Path(__file__).resolve().parents[3]
MODES = (  # label, scenario, Table 1's setting (ship motion at the ramp exit, time of the stick pull)
    ("B-", "paper_b_minus", "bow up, pull at the ramp exit"),
    ("B+", "paper_b_plus", "bow up, pull 1 s after the exit"),
    ("C-", "paper_c_minus", "bow down, pull at the ramp exit"),
    ("C+", "paper_c_plus", "bow down, pull 1 s after the exit"),
)


def run_mode(scenario_file: str, bag: str, end_time_s: float | None = None) -> str:
    """Run one scenario file in-process into ``bag``; returns the bag path (a worker's job)."""
    from skijump.params import load_yaml
    from skijump.sim.scenario import load_scenario, validate_scenario
    from skijump.tools.inprocess import run_in_process

    if end_time_s is None:
        cfg = load_scenario(scenario_file)
    else:
        doc = load_yaml(Path(scenario_file), "scenario")
        doc.setdefault("sim", {})["end_time_s"] = float(end_time_s)
        cfg = validate_scenario(doc, scenario_file)
    run_in_process(cfg, Path(bag))
    return bag


def run_modes(
    out: Path,
    end_time_s: float | None = None,
    jobs: int | None = None,
    scenarios_dir: Path = ROOT / "scenarios",
) -> list[dict]:
    """Run B-, B+, C-, C+ and analyse them into ``out``; returns the summary rows."""
    from skijump.tools.analysis import analyze

    files = [scenarios_dir / f"{name}.yaml" for _, name, _ in MODES]
    missing = [str(f) for f in files if not f.exists()]
    if missing:
        raise ConfigError("modes", f"scenario file(s) missing: {', '.join(missing)}")
    bags = [out / name / "bag" for _, name, _ in MODES]
    workers = max(1, min(len(MODES), jobs or os.cpu_count() or 1))
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        done = list(
            pool.map(
                run_mode,
                [str(f) for f in files],
                [str(b) for b in bags],
                [end_time_s] * len(files),
            )
        )
    legends = [f"{label}: {setting}" for label, _, setting in MODES]
    return analyze([Path(b) for b in done], out, [label for label, _, _ in MODES], legends=legends)


def add_modes_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, help="output directory (default runs/modes-<time>)")
    p.add_argument(
        "--end-time",
        type=float,
        metavar="S",
        help="override sim.end_time_s of the four scenarios",
    )
    p.add_argument(
        "--jobs",
        type=int,
        metavar="N",
        help="runs in parallel (default: one per CPU, at most 4)",
    )


def cmd_modes(args: argparse.Namespace) -> int:
    from skijump.tools.analysis import COLUMNS, markdown_table

    out = getattr(args, "out", None) or ROOT / "runs" / f"modes-{time.strftime('%Y%m%d-%H%M%S')}"
    end = getattr(args, "end_time", None)
    if end is not None and not end > 0.0:
        raise ConfigError("--end-time", f"{end} must be > 0 s")
    rows = run_modes(out, end, getattr(args, "jobs", None))
    print(markdown_table(rows, COLUMNS))
    print(f"Table 1 modes in {out}: summary.csv, summary.md, figures/compare/fig14..18")
    return 0
