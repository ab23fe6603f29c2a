"""The summary's columns and how they are written: ``summary.csv`` (one row per run, full precision)
and ``summary.md`` (a table to read: quantity, a value per run, unit), and the one-line preview.

The values themselves are computed by :func:`skijump.tools.analysis.summarize` (see its module
docstring for each column's definition); this module only names, orders and formats them.
"""

from __future__ import annotations

import csv
import math
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

COLUMNS = (
    "run", "release_time_s", "ramp_entry_time_s", "ramp_exit_time_s", "exit_speed_deck_mps",
    "exit_airspeed_mps", "exit_pitch_deg", "exit_flight_path_deg", "exit_deck_pitch_deg",
    "exit_deck_pitch_rate_dps", "max_aoa_deg", "min_height_sea_m", "sink_below_lip_m",
    "trough_height_sea_m", "trough_time_s", "sink_below_exit_m", "max_stroke_nose_m", "max_stroke_main_m",
    "max_load_nose_kN", "max_load_main_kN",
)
EXTRA_COLUMNS = (
    "exit_aoa_deg", "exit_height_sea_m", "lip_height_sea_m", "max_aoa_time_s", "min_height_time_s",
    "lso_predicted_deck_pitch_deg", "lso_predicted_deck_pitch_rate_dps", "lso_deck_pitch_mean_deg",
    "lso_deck_pitch_significant_deg", "max_strut_nose_kN", "max_strut_main_kN", "end_after_release_s", "end_reason", "complete",
)
ALL_COLUMNS = COLUMNS + EXTRA_COLUMNS
LEG_COLUMN = re.compile(r"leg_(\w+?)_max_(stroke_m|load_kN|strut_kN)")
"""The per-leg columns ``leg_<leg>_max_<quantity>``, after :data:`ALL_COLUMNS` (one set per leg by name)."""
_LEG_QUANTITIES = {"stroke_m": ("largest strut stroke", "m"), "load_kN": ("largest tyre normal force", "kN"),
                   "strut_kN": ("largest strut force", "kN")}


def leg_columns(rows: Sequence[dict]) -> list[str]:
    """The per-leg columns of ``rows``, in the order they first appear (the aircraft's leg order)."""
    return list(dict.fromkeys(c for r in rows for c in r if LEG_COLUMN.fullmatch(c)))


def row_columns(rows: Sequence[dict]) -> list[str]:
    """Every column of ``rows``: :data:`ALL_COLUMNS`, then the legs' (:func:`leg_columns`)."""
    return [*ALL_COLUMNS, *leg_columns(rows)]


def quantity(column: str) -> tuple[str, str]:
    """(quantity, unit) of a summary column for people."""
    m = LEG_COLUMN.fullmatch(column)
    if m is None:
        return QUANTITIES[column]
    name, u = _LEG_QUANTITIES[m.group(2)]
    return f"{name}, leg {m.group(1)}", u
# column -> (quantity, unit) for people: summary.md and the printed summary
QUANTITIES = {
    "run": ("run", ""),
    "release_time_s": ("holdback release (sim time)", "s"),
    "ramp_entry_time_s": ("ramp entry, after the release", "s"),
    "ramp_exit_time_s": ("ramp exit (main axles past the lip), after the release", "s"),
    "exit_speed_deck_mps": ("speed relative to the deck at the exit", "m/s"),
    "exit_airspeed_mps": ("airspeed at the exit", "m/s"),
    "exit_pitch_deg": ("pitch attitude at the exit (horizon)", "deg"),
    "exit_flight_path_deg": ("flight-path angle at the exit (inertial, climb +)", "deg"),
    "exit_deck_pitch_deg": ("carrier pitch at the exit (bow up +)", "deg"),
    "exit_deck_pitch_rate_dps": ("carrier pitch rate at the exit", "deg/s"),
    "max_aoa_deg": ("largest angle of attack from the exit on", "deg"),
    "min_height_sea_m": ("lowest c.m. height above the sea from the exit on", "m"),
    "sink_below_lip_m": ("sink below the lip's exit height (>= 0: at or below it)", "m"),
    "trough_height_sea_m": ("trough: first local minimum of the c.m. height after the exit", "m"),
    "trough_time_s": ("time of the trough, after the release", "s"),
    "sink_below_exit_m": ("c.m. sink below its exit height (>= 0)", "m"),
    "max_stroke_nose_m": ("largest nose strut stroke", "m"),
    "max_stroke_main_m": ("largest main strut stroke", "m"),
    "max_load_nose_kN": ("largest nose tyre normal force", "kN"),
    "max_load_main_kN": ("largest main tyre normal force", "kN"),
    "exit_aoa_deg": ("angle of attack at the exit", "deg"),
    "exit_height_sea_m": ("c.m. height above the sea at the exit", "m"),
    "lip_height_sea_m": ("lip height above the sea at the exit", "m"),
    "max_aoa_time_s": ("time of the largest AoA, after the release", "s"),
    "min_height_time_s": ("time of the lowest c.m., after the release", "s"),
    "lso_predicted_deck_pitch_deg": ("carrier pitch at the exit as the LSO predicted it at the release", "deg"),
    "lso_predicted_deck_pitch_rate_dps": ("carrier pitch rate at the exit as the LSO predicted it", "deg/s"),
    "lso_deck_pitch_mean_deg": ("mean carrier pitch over the LSO's window at the release", "deg"),
    "lso_deck_pitch_significant_deg": ("significant pitch amplitude (2 sigma) over the LSO's window", "deg"),
    "max_strut_nose_kN": ("largest nose strut force", "kN"),
    "max_strut_main_kN": ("largest main strut force", "kN"),
    "end_after_release_s": ("end of the run, after the release", "s"),
    "end_reason": ("why the run ended", ""),
    "complete": ("bag complete", ""),
}

def write_summary(rows: list[dict], out: Path, legends: Sequence[str] | None = None) -> tuple[Path, Path]:
    """``out/summary.csv`` (one row per run, floats at full precision, repr) and ``out/summary.md``
    (:func:`summary_markdown`, rounded)."""
    out.mkdir(parents=True, exist_ok=True)
    csv_path, md_path = out / "summary.csv", out / "summary.md"
    columns = row_columns(rows)
    with csv_path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:  # a leg another run's aircraft lacks: empty
            w.writerow([repr(r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in columns])
    md_path.write_text(summary_markdown(rows, legends), encoding="utf-8")
    return csv_path, md_path


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "—" if math.isnan(v) else f"{v:.3f}"
    return str(v)


def markdown_table(rows: list[dict], columns: Sequence[str] | None = None) -> str:
    """The summary as a table a person reads: one line per quantity (its name, value and unit); one
    value column per run, side by side, headed by the run's label ("value" for a single run);
    ``columns`` by default :data:`ALL_COLUMNS` and the legs' (:func:`leg_columns`)."""
    columns = row_columns(rows) if columns is None else columns
    heads = ["value"] if len(rows) == 1 else [str(r["run"]) for r in rows]
    lines = ["| quantity | " + " | ".join(heads) + " | unit |", "|---|" + "---:|" * len(heads) + "---|"]
    for c in columns:
        if c == "run":
            continue
        name, unit = quantity(c)
        lines.append(f"| {name} | " + " | ".join(_fmt(r.get(c, "")) for r in rows) + f" | {unit} |")
    return "\n".join(lines)


def summary_markdown(rows: list[dict], legends: Sequence[str] | None = None) -> str:
    """summary.md: the runs (with their legends, e.g. Table 1's modes), the table, the notes."""
    runs = legends if legends is not None else [str(r["run"]) for r in rows]
    head = "# Summary of " + ("the run " if len(rows) == 1 else f"{len(rows)} runs: ") + ", ".join(runs)
    return f"{head}\n\n{markdown_table(rows)}\n\n{_MD_NOTES}"


SUMMARY_PREVIEW = (("ramp_entry_time_s", "ramp entry"), ("ramp_exit_time_s", "ramp exit"),
                   ("exit_speed_deck_mps", "exit speed (deck)"), ("exit_airspeed_mps", "exit airspeed"),
                   ("max_aoa_deg", "max AoA"), ("min_height_sea_m", "min height above the sea"),
                   ("sink_below_lip_m", "sink below the lip"), ("trough_height_sea_m", "trough"),
                   ("trough_time_s", "trough at"))


def summary_preview(row: dict) -> str:
    """One line of the main figures, the time base said once: the release's sim time, then times after it."""
    items = ", ".join(f"{name} {_fmt(row[c])} {QUANTITIES[c][1]}" for c, name in SUMMARY_PREVIEW)
    return f"{row['run']}: holdback release at sim time {_fmt(row['release_time_s'])} s; times after it: {items}"


_MD_NOTES = """\
Times in s after the holdback release, except the release itself (its sim time); exit values at the
ramp exit (both main axles past the lip), interpolated between macro steps; angles relative to the
Earth's horizon (flight path: inertial); airspeed relative to the local air; the largest AoA and the
lowest height (c.m. above the mean sea surface) over the samples from the exit on; sink below the lip
= lip height above the sea at the exit - lowest height (>= 0: the c.m. sank to or below the lip's exit
height); the trough is the first local minimum of the c.m. height after the exit (— when the height
still falls at the end); sink below the exit = exit height - lowest height; the LSO's figures are
its prediction at the release (bow up / bow down: the predicted exit pitch beyond the mean by half
the significant amplitude) beside the achieved carrier pitch and rate at the exit; strokes over the
whole run; loads are tyre normal forces. Full precision and the column names: summary.csv; definitions: skijump.tools.analysis.
"""
