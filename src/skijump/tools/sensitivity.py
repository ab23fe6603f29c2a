"""``./skijump sensitivity [--out FILE]``: one-at-a-time sensitivity of the takeoff, as a table.

The cases (``src/skijump/data/sensitivity.yaml``): each changes one parameter of the base scenario
(``--set KEY=VALUE`` overrides, same seed) and names the sign physics expects for each metric (a
summary column of :mod:`skijump.tools.analysis`). The tool runs the base and every case in-process,
and writes a Markdown table (default ``docs/sensitivity.md``): per case and metric the measured change
from the base, the expected sign, and whether they agree (``yes`` / ``NO``; ``—`` where no direction
is expected or a value is missing). A case without a trough whose path never sank below its exit
height has climbed throughout: a trough raised out of existence, shown as "none (climbs)"; one whose run
ended with a wheel at the sea (summary ``end_reason`` "sea") sank below any trough: "sea". A change smaller than
the metric's resolution (:data:`RESOLUTION`) counts as no change.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import yaml

from skijump.errors import ConfigError

ROOT = Path(__file__).resolve().parents[3]
CASES_FILE = Path(__file__).resolve().parents[1] / "data" / "sensitivity.yaml"
DEFAULT_OUT = ROOT / "docs" / "sensitivity.md"
COMMAND = "./skijump sensitivity --out docs/sensitivity.md"
# below these a change is numerical noise (the exit values are interpolated between 10 ms steps;
# heights and AoA after the exit are sampled every 10 ms): m/s, deg, m
RESOLUTION = {"_mps": 0.01, "_deg": 0.01, "_m": 0.01}


def resolution(metric: str) -> float:
    return next((r for sfx, r in RESOLUTION.items() if metric.endswith(sfx)), 0.0)


def load_cases(path: Path = CASES_FILE) -> dict[str, Any]:
    """The case file, checked: base scenario, metrics, cases with set / change / expect / why."""
    doc = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    where = str(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("cases"), list) or not isinstance(doc.get("metrics"), dict):
        raise ConfigError(where, "needs a 'metrics' mapping and a 'cases' list")
    for i, case in enumerate(doc["cases"]):
        at = f"{where}: cases[{i}]"
        for key in ("factor", "set", "change", "expect", "why"):
            if key not in case:
                raise ConfigError(f"{at}.{key}", "missing")
        if not isinstance(case["set"], dict) or not case["set"]:
            raise ConfigError(f"{at}.set", "give at least one KEY: VALUE override")
        for metric, sign in case["expect"].items():
            if metric not in doc["metrics"]:
                raise ConfigError(f"{at}.expect.{metric}", f"not a metric; allowed: {', '.join(doc['metrics'])}")
            if sign not in (-1, 0, 1):
                raise ConfigError(f"{at}.expect.{metric}", f"{sign!r} is not allowed; expected -1, 0 or 1")
    return doc


def agreement(delta: float, expect: int, metric: str) -> str:
    """``yes`` if the measured change has the expected sign (a change within the resolution counts
    as none, which agrees with nothing but 0), ``NO`` if not, ``—`` without an expectation or value."""
    if expect == 0 or not math.isfinite(delta):
        return "—"
    if abs(delta) <= resolution(metric):
        return "NO"
    return "yes" if (delta > 0) == (expect > 0) else "NO"


def run_case(base: Path, sets: list[tuple[str, Any]], end_time_s: float | None = None) -> dict[str, Any]:
    """The summary row of the base scenario with the overrides ``sets``, run in-process."""
    from skijump.sim.runner import run
    from skijump.sim.scenario import load_scenario
    from skijump.tools.analysis import summary_from_result

    if end_time_s is not None:
        sets = [*sets, ("sim.end_time_s", float(end_time_s))]
    sc = load_scenario(base, sets)
    return summary_from_result(run(sc), sc)


def judged(base_row: dict[str, Any], row: dict[str, Any], metric: str, expect: int) -> tuple[str, str, str]:
    """(case value, measured change, agreement) as the table shows them. A run without a trough
    (NaN) whose c.m. never sank below its exit height climbed throughout: shown as "none (climbs)",
    a rise of the trough (it agrees with +); one that ended at the sea: "sea", a fall of the trough (it
    agrees with -); otherwise "none (falls)" (still falling at the end)."""
    b, v = float(base_row[metric]), float(row[metric])
    if metric == "trough_height_sea_m" and not math.isfinite(v) and math.isfinite(b):
        if row.get("end_reason") == "sea":
            return "sea", "down", "—" if expect == 0 else ("yes" if expect < 0 else "NO")
        if float(row.get("sink_below_exit_m", math.nan)) == 0.0:
            return "none (climbs)", "up", "—" if expect == 0 else ("yes" if expect > 0 else "NO")
        return "none (falls)", "—", "—"
    d = v - b
    return ("—" if not math.isfinite(v) else f"{v:.2f}"), ("—" if not math.isfinite(d) else f"{d:+.2f}"), \
        agreement(d, expect, metric)


def sensitivity_table(doc: dict[str, Any], base_row: dict[str, Any], rows: list[dict[str, Any]]) -> str:
    """The Markdown table: one line per case and metric."""
    lines = ["| factor | change | metric | base | case | measured change | expected | agrees |",
             "|---|---|---|---:|---:|---:|:---:|:---:|"]
    sign = {-1: "−", 0: "0 (none)", 1: "+"}
    for case, row in zip(doc["cases"], rows, strict=True):
        for metric, exp in case["expect"].items():
            b = float(base_row[metric])
            v, d, ok = judged(base_row, row, metric, exp)
            lines.append(f"| {case['factor']} | {case['change']} | {doc['metrics'][metric]} | "
                         f"{'—' if not math.isfinite(b) else f'{b:.2f}'} | {v} | {d} | {sign[exp]} | {ok} |")
    return "\n".join(lines)


def sensitivity_markdown(doc: dict[str, Any], base_row: dict[str, Any], rows: list[dict[str, Any]]) -> str:
    reasons = "\n".join(f"- {c['factor']}, {c['change']}: {c['why']}." for c in doc["cases"])
    agrees = [judged(base_row, r, m, e)[2] for c, r in zip(doc["cases"], rows, strict=True) for m, e in c["expect"].items()]
    return f"""# Sensitivity of the takeoff to its main parameters

Generated by `{COMMAND}` (cases and expected directions: `src/skijump/data/sensitivity.yaml`);
regenerate it after any change to the physics. Base: `{doc['base']}` (its seed), run to
{doc.get('end_time_s', 'its end')} s of sim time, release at sim time {base_row['release_time_s']:.2f} s;
each case changes one parameter of it (`--set`), the rest identical. The measured change is case -
base; "expected" is the sign physics gives (reasons below); "agrees" compares the two (a change
within 0.01 of the unit counts as none). A trough "none (climbs)": the c.m. never sank below its
exit height and climbed to the end (no dip at all); "sea": the run ended with a wheel at the sea
(below any trough); "none (falls)": still falling at the end of the run.
{sum(a == 'yes' for a in agrees)} of {sum(a != '—' for a in agrees)} judged entries agree.

{sensitivity_table(doc, base_row, rows)}

Why each direction is expected:

{reasons}

One run per case and one seed: the table shows the model's response, not a statistic; with the sea
(sea state, the LSO's timing of the release) a different seed moves the deck state at the exit.
"""


def run_sensitivity(out: Path, cases_file: Path = CASES_FILE, end_time_s: float | None = None) -> str:
    """Run the base and every case (sim end: ``end_time_s``, else the case file's ``end_time_s``, else
    the scenario's) and write the Markdown to ``out``; returns it."""
    doc = load_cases(cases_file)
    if end_time_s is None and doc.get("end_time_s") is not None:
        end_time_s = float(doc["end_time_s"])
    base = ROOT / doc["base"]
    base_row = run_case(base, [], end_time_s)
    rows = []
    for case in doc["cases"]:
        rows.append(run_case(base, list(case["set"].items()), end_time_s))
        print(f"[sensitivity] {case['factor']}: {case['change']} done", flush=True)
    text = sensitivity_markdown(doc, base_row, rows)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    return text


def add_sensitivity_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help="Markdown file to write (default docs/sensitivity.md)")
    p.add_argument("--cases", type=Path, default=CASES_FILE, help="case file (default src/skijump/data/sensitivity.yaml)")
    p.add_argument("--end-time", type=float, default=None, metavar="S",
                   help="sim end time of every run (default: the case file's end_time_s)")


def cmd_sensitivity(args: argparse.Namespace) -> int:
    text = run_sensitivity(args.out, args.cases, args.end_time)
    print(text)
    print(f"sensitivity table: {args.out}")
    return 0
