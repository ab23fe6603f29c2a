"""``./skijump analyze BAG... --out DIR``: the paper's figures and a summary table from run bags.

``analyze(bags, out)`` reads each bag (:func:`skijump.record.bag.open_bag`), rebuilds the run's time
histories from the recorded topics and its events from ``/aircraft/events``, and writes

- ``out/figures/fig05_carrier_pitch.png`` ... ``fig13_tyre_compressions.png`` for one run, or
  ``out/figures/<run>/fig05...`` for each of several (Figs. 5-13 of
  Wang, Wang & Qu 2013, :mod:`skijump.tools.figures`), and with several bags
  ``out/figures/compare/fig14_trajectories.png`` ... ``fig18_flight_path.png`` (Figs. 14-18);
- ``out/summary.csv`` (full precision, one row per run) and ``out/summary.md`` (rounded, one line
  per quantity, the runs side by side).

One implementation of the summary: :func:`histories_from_bag` builds from a bag the same history
arrays (same keys, same values) as :class:`skijump.sim.runner.RunResult`, and both
:func:`analyze` and :func:`summary_from_result` (for an in-process run) call :func:`summarize`.

Summary columns (:data:`COLUMNS`; times in s, angles in deg, lengths in m, forces in kN). One time
base: every time counts from the holdback release, except ``release_time_s``, the release's own sim
time (the origin of the others). Their order, names for people and units, and the writing of
summary.csv / summary.md: :mod:`skijump.tools.summary_table` (re-exported here).

- ``run``: the label (default: the scenario name).
- ``release_time_s``: sim time of the holdback release (the ``release`` event).
- ``ramp_entry_time_s``, ``ramp_exit_time_s``: the ``ramp_entry`` / ``ramp_exit`` events, seconds
  after the release (ramp exit = both main axles past the lip).
- ``exit_*``: values at the ``ramp_exit`` event time t_x, linearly interpolated between the macro
  steps that bracket it: ``exit_speed_deck_mps`` |ds_BS/dt| relative to the deck;
  ``exit_airspeed_mps`` relative to the local air (wind included); ``exit_pitch_deg`` the aircraft's
  pitch attitude and ``exit_flight_path_deg`` its inertial flight-path angle (climb +), both relative
  to the Earth's horizon (frame I); ``exit_deck_pitch_deg`` / ``exit_deck_pitch_rate_dps`` the
  carrier's pitch (bow up +) and its rate, from ``/carrier/deck_state``.
- ``max_aoa_deg``: largest angle of attack from t_x on (the value interpolated at t_x and every
  sample after it; the paper's stall concern is the AoA overshoot after the exit). NaN without an exit.
- ``min_height_sea_m``: lowest c.m. height above the mean sea surface from t_x on (likewise).
- ``sink_below_lip_m`` = h_lip(t_x) - ``min_height_sea_m``, where h_lip(t_x) is the height of the ramp
  lip (deck surface at x_S = lip_x, on the centreline y_S = 0) above the mean sea surface at t_x,
  from the recorded carrier heave, pitch and roll: h_lip = heave - (R_IS[2, 0] lip_x + R_IS[2, 2] lip_z).
  It compares the aircraft's *c.m.* with the lip: >= 0 means the c.m. sank to or below the height
  the lip had at the exit (the wheels are then ~2 m lower still); negative, the margin it kept.
- ``trough_height_sea_m``, ``trough_time_s``: the c.m. height and time (after the release) of the
  *trough*, the first local minimum of the c.m. height from t_x on (:mod:`skijump.tools.trough`):
  when the path first climbs, the dip the paper discusses, hidden in ``min_height_sea_m`` if the
  trough stays above the exit height; NaN when the height still falls at the end of the run.
- ``sink_below_exit_m``: c.m. height at t_x minus ``min_height_sea_m`` (>= 0).
- ``max_stroke_nose_m``, ``max_stroke_main_m``: largest strut stroke over the whole run of the legs
  of role nose, main (``gear.yaml``; main: the larger of the two mains), holdback included; NaN
  for an aircraft without a leg of that role.
- ``max_load_nose_kN``, ``max_load_main_kN``: largest *tyre normal force* N_i (deck reaction along
  the contact normal) over the whole run. The strut forces are in ``max_strut_*_kN``.
- ``leg_<leg>_max_stroke_m``, ``leg_<leg>_max_load_kN``, ``leg_<leg>_max_strut_kN``: the same for
  each leg by name (:data:`~skijump.tools.summary_table.LEG_COLUMN`), after the extra columns.

Extra columns follow (:data:`EXTRA_COLUMNS`): exit AoA and heights, the times of the extremes (after
the release), the LSO's predicted deck pitch and rate at the exit (``lso_predicted_*``, from
``/lso/status``; NaN without an LSO status), the end of the run (``end_after_release_s``, after the
release; NaN without one), why it ended and whether the bag is complete.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from skijump.errors import BagError, ConfigError
from skijump.models.frames import euler_to_matrix
from skijump.models.gear import leg_roles
from skijump.models.states import Event, LsoStatus
from skijump.nodes.convert import (
    aircraft_from_msg,
    carrier_from_msg,
    gear_from_msg,
    lso_status_from_msg,
    pilot_from_msg,
    wind_from_msg,
)
from skijump.record import topics
from skijump.record.bag import Bag, open_bag
from skijump.record.messages import stamp_ns
from skijump.sim.histories import Histories
from skijump.tools.summary_table import (  # noqa: F401 - the columns are part of this module's interface
    ALL_COLUMNS,
    COLUMNS,
    EXTRA_COLUMNS,
    QUANTITIES,
    leg_columns,
    markdown_table,
    quantity,
    summary_preview,
    write_summary,
)
from skijump.tools.trough import after_exit, first_trough, sink_below_exit
from skijump.units import NS_PER_S

# topics the analysis reads
DECK, AIRCRAFT, GEAR = topics.DECK_STATE, topics.AIRCRAFT_STATE, topics.GEAR_STATE
WIND, PILOT, EVENTS, LSO_STATUS = topics.WIND, topics.PILOT_INPUT, topics.EVENTS, topics.LSO_STATUS
ANALYSIS_TOPICS = (DECK, WIND, PILOT, AIRCRAFT, GEAR, EVENTS)


# -- histories -----------------------------------------------------------------------------------------
def histories_from_bag(bag: Bag) -> tuple[dict[str, np.ndarray], list[Event]]:
    """The run's time histories (the keys and values of ``RunResult.histories``, plus
    ``carrier_pitch_rate`` in rad/s) and its events, from a bag. Raises BagError if the bag holds no
    aircraft state or a step is missing."""
    deck: dict[int, Any] = {}
    ac: dict[int, Any] = {}
    gear: dict[int, Any] = {}
    wind: dict[int, Any] = {}
    pil: dict[int, Any] = {}
    events: list[Event] = []
    by_topic = {DECK: deck, AIRCRAFT: ac, GEAR: gear, WIND: wind, PILOT: pil}
    for m in bag.messages(ANALYSIS_TOPICS):
        msg = bag.decode_flat(m)
        if m.topic == EVENTS:
            events.append(
                Event(
                    t=stamp_ns(msg) / NS_PER_S,
                    kind=msg.kind,
                    value=float(msg.value),
                    detail=msg.detail,
                )
            )
        else:
            by_topic[m.topic][int(msg.step)] = msg
    if not ac:
        raise BagError(f"bag {bag.path} holds no {AIRCRAFT} messages: nothing to analyse")
    n = max(ac)
    for name, held in ((AIRCRAFT, ac), (GEAR, gear), (DECK, deck)):
        missing = sorted(set(range(n + 1)) - set(held))
        if missing:
            raise BagError(
                f"bag {bag.path}: {name} misses step(s) {missing[:5]}{' ...' if len(missing) > 5 else ''} of 0..{n}"
            )
    hist = Histories(n + 1, [leg.name for leg in gear[0].legs])
    last_w = last_p = None
    for k in range(n + 1):
        t = stamp_ns(ac[k]) / NS_PER_S
        w, p = wind.get(k), pil.get(k)  # absent at the final step: the last inputs, as the runner records
        last_w = wind_from_msg(w, t) if w is not None else last_w
        last_p = pilot_from_msg(p, t) if p is not None else last_p
        hist.record(k, t, aircraft_from_msg(ac[k], t), gear_from_msg(gear[k], t), carrier_from_msg(deck[k], t),
                    last_p, last_w)
    events.sort(key=lambda e: e.t)
    return hist.H, events


def lso_final_from_bag(bag: Bag) -> LsoStatus | None:
    """The last LSO status of a bag (as ``RunResult.lso_final``), or None when it holds none."""
    last = None
    for m in bag.messages((LSO_STATUS,)):
        last = m
    if last is None:
        return None
    msg = bag.decode_flat(last)
    return lso_status_from_msg(msg, stamp_ns(msg) / NS_PER_S)


# -- the summary (one implementation) --------------------------------------------------------------------
def _ns_time(t: Any) -> Any:
    """Times at the bag's nanosecond resolution (header stamps), so a bag and a RunResult agree."""
    return np.round(np.asarray(t, dtype=float) * NS_PER_S) / NS_PER_S


def carrier_point_height(H: dict[str, np.ndarray], x: Any, z: Any) -> np.ndarray:
    """Height above the mean sea surface of the carrier point (x_S, 0, z_S) (m; scalars or one value per
    sample) at each sample, m, from the carrier heave, pitch and roll (yaw does not change a height)."""
    row = np.array([euler_to_matrix(float(r), float(p), 0.0)[2]
                    for r, p in zip(H["carrier_roll"], H["carrier_pitch"], strict=True)]).reshape(-1, 3)
    return H["carrier_heave"] - (row[:, 0] * x + row[:, 2] * z)


def lip_height(H: dict[str, np.ndarray], deck: Any) -> np.ndarray:
    """Height of the ramp lip (x_S = lip_x, y_S = 0, z_S = lip_z) above the mean sea surface at each
    sample, m."""
    return carrier_point_height(H, deck.lip_x, deck.lip_z)


def deck_under_cm(H: dict[str, np.ndarray], deck: Any) -> np.ndarray:
    """Height above the mean sea surface of the deck surface point under the aircraft's c.m. (x_S of
    the c.m., centreline) at each sample, m; NaN where the c.m. is off the deck (ahead of the lip)."""
    z = np.array([deck.surface_z(float(x)) if math.isfinite(x) else math.nan for x in H["x_S"]])
    return carrier_point_height(H, H["x_S"], z)


def summarize(
    H: dict[str, np.ndarray],
    events: Sequence[Event],
    scenario: Any,
    run: str,
    complete: bool = True,
    lso: LsoStatus | None = None,
) -> dict[str, Any]:
    """The summary row (:data:`ALL_COLUMNS`) of one run from its histories and events; ``lso``: the
    run's last LSO status (its prediction at the release), None for none."""
    from skijump.sim.steppers import build_deck

    t = _ns_time(H["t"])
    first: dict[str, Event] = {}
    for e in sorted(events, key=lambda e: e.t):
        first.setdefault(e.kind, e)

    def ev_t(kind: str) -> float:
        e = first.get(kind)
        return float(_ns_time(e.t)) if e is not None else math.nan

    t_rel, t_ent, t_exit, t_end = (
        ev_t("release"),
        ev_t("ramp_entry"),
        ev_t("ramp_exit"),
        ev_t("end"),
    )

    def at(y: np.ndarray, te: float) -> float:
        return float(np.interp(te, t, y)) if math.isfinite(te) else math.nan

    h_lip = at(lip_height(H, build_deck(scenario)), t_exit)
    max_aoa, t_aoa = _extreme(t, H["alpha"], t_exit, np.nanargmax)
    min_h, t_h = _extreme(t, H["height"], t_exit, np.nanargmin)
    t_trough, h_trough = first_trough(t, H["height"], t_exit)
    max_aoa = math.degrees(max_aoa)
    roles = leg_roles(scenario.aircraft.gear)
    noses, mains = ([g for g, r in roles.items() if r == role] for role in ("nose", "main"))

    def largest(q: str, legs: list[str]) -> float:  # over the legs (nan without one)
        return float(max(np.nanmax(H[f"{q}_{g}"]) for g in legs)) if legs else math.nan
    exit_h = at(H["height"], t_exit)
    end = first.get("end")
    row: dict[str, Any] = {
        "run": run,
        "release_time_s": t_rel,
        "ramp_entry_time_s": t_ent - t_rel,
        "ramp_exit_time_s": t_exit - t_rel,
        "exit_speed_deck_mps": at(H["speed_deck"], t_exit),
        "exit_airspeed_mps": at(H["airspeed"], t_exit),
        "exit_pitch_deg": math.degrees(at(H["pitch"], t_exit)),
        "exit_flight_path_deg": math.degrees(at(H["flight_path"], t_exit)),
        "exit_deck_pitch_deg": math.degrees(at(H["carrier_pitch"], t_exit)),
        "exit_deck_pitch_rate_dps": math.degrees(at(H["carrier_pitch_rate"], t_exit)),
        "max_aoa_deg": max_aoa,
        "min_height_sea_m": min_h,
        "sink_below_lip_m": h_lip - min_h,
        "trough_height_sea_m": h_trough,
        "trough_time_s": t_trough - t_rel,
        "sink_below_exit_m": sink_below_exit(t, H["height"], t_exit),
        "max_stroke_nose_m": largest("stroke", noses),
        "max_stroke_main_m": largest("stroke", mains),
        "max_load_nose_kN": largest("normal", noses) / 1e3,
        "max_load_main_kN": largest("normal", mains) / 1e3,
        "exit_aoa_deg": math.degrees(at(H["alpha"], t_exit)),
        "exit_height_sea_m": exit_h,
        "lip_height_sea_m": h_lip,
        "max_aoa_time_s": t_aoa - t_rel,
        "min_height_time_s": t_h - t_rel,
        "lso_predicted_deck_pitch_deg": math.degrees(lso.predicted_deck_pitch) if lso else math.nan,
        "lso_predicted_deck_pitch_rate_dps": math.degrees(lso.predicted_deck_pitch_rate) if lso else math.nan,
        "lso_deck_pitch_mean_deg": math.degrees(lso.deck_pitch_mean) if lso else math.nan,
        "lso_deck_pitch_significant_deg": math.degrees(lso.deck_pitch_significant) if lso else math.nan,
        "max_strut_nose_kN": largest("strut", noses) / 1e3,
        "max_strut_main_kN": largest("strut", mains) / 1e3,
        "end_after_release_s": (t_end if math.isfinite(t_end) else float(t[-1])) - t_rel,
        "end_reason": end.detail if end is not None else "incomplete",
        "complete": bool(complete),
    }
    for g in roles:  # each leg by name (summary_table.LEG_COLUMN)
        row[f"leg_{g}_max_stroke_m"] = largest("stroke", [g])
        row[f"leg_{g}_max_load_kN"] = largest("normal", [g]) / 1e3
        row[f"leg_{g}_max_strut_kN"] = largest("strut", [g]) / 1e3
    return row


def _extreme(t: np.ndarray, y: np.ndarray, t_exit: float, arg) -> tuple[float, float]:
    """(value, time) of the extreme of y from t_exit on: the value interpolated at t_exit and every
    sample after it; (nan, nan) without an exit."""
    ts, ys = after_exit(t, y, t_exit)
    if not len(ys):
        return math.nan, math.nan
    i = int(arg(ys))
    return float(ys[i]), float(ts[i])


def summary_from_result(result: Any, scenario: Any, run: str | None = None) -> dict[str, Any]:
    """The summary row of an in-process run (:class:`skijump.sim.runner.RunResult`) of ``scenario``."""
    name = run if run is not None else str(getattr(scenario, "name", "run"))
    return summarize(dict(result.histories), result.events, scenario, name, lso=result.lso_final)


# -- bags -> files ------------------------------------------------------------------------------------------
def load_run(path: Path) -> tuple[Any, dict[str, np.ndarray], list[Event], Bag]:
    """(scenario, histories, events, bag) of one bag; BagError if it cannot be read (the LSO's last
    status: :func:`lso_final_from_bag`)."""
    from skijump.sim.scenario import validate_scenario

    bag = open_bag(Path(path))
    if not bag.scenario_yaml.strip():
        raise BagError(f"bag {bag.path} carries no scenario (metadata skijump.scenario or scenario.yaml)")
    try:
        scenario = validate_scenario(yaml.safe_load(bag.scenario_yaml), f"{bag.path} scenario")
    except (ConfigError, yaml.YAMLError) as exc:
        raise BagError(f"bag {bag.path}: its scenario does not validate: {exc}") from None
    H, events = histories_from_bag(bag)
    return scenario, H, events, bag


def _unique_labels(names: list[str]) -> list[str]:
    out: list[str] = []
    for n in names:
        label, i = n, 2
        while label in out:
            label, i = f"{n}_{i}", i + 1
        out.append(label)
    return out


def safe_name(label: str) -> str:
    """A file-system-safe folder name for a run label."""
    return re.sub(r"[^A-Za-z0-9_.+-]", "_", label) or "run"


def analyze(
    bags: list[Path],
    out: Path,
    labels: list[str] | None = None,
    figures: bool = True,
    legends: list[str] | None = None,
    fmt: str = "png",
    dpi: int | None = None,
) -> list[dict]:
    """Figures (per run; compared when several) and summary.csv / summary.md in ``out`` (see module
    docstring). ``legends``: what each run stands for, in the comparison legends and summary.md
    (default: the labels); ``fmt``, ``dpi``: the figures' file format and resolution. Returns the
    summary rows."""
    if not bags:
        raise ConfigError("bags", "give at least one bag")
    for name, given in (("--labels", labels), ("--legends", legends)):
        if given is not None and len(given) != len(bags):
            raise ConfigError(name, f"{len(given)} given for {len(bags)} bag(s); give one per bag")
    _output(fmt, dpi)  # bad options are refused before any bag is read
    runs = [(s, H, ev, bag.complete, lso_final_from_bag(bag)) for s, H, ev, bag in (load_run(Path(b)) for b in bags)]
    return analyze_runs(runs, out, labels, figures, legends, fmt, dpi)


def _output(fmt: str, dpi: int | None) -> Any:
    from skijump.tools import figures as figs

    if fmt not in figs.FORMATS:
        raise ConfigError("--format", f"{fmt!r} is not allowed; expected one of {', '.join(figs.FORMATS)}")
    dpi = figs.DEFAULT_DPI if dpi is None else dpi
    if not 20 <= dpi <= 1200:
        raise ConfigError("--dpi", f"{dpi} is out of range; allowed [20, 1200] dots per inch")
    return figs.Output(fmt, dpi)


def analyze_runs(
    runs: list[tuple],
    out: Path,
    labels: list[str] | None = None,
    figures: bool = True,
    legends: list[str] | None = None,
    fmt: str = "png",
    dpi: int | None = None,
    before_writing: Callable[[], None] | None = None,
) -> list[dict]:
    """:func:`analyze` of runs given as (scenario, histories, events, complete[, last LSO status]):
    those of bags, or of an in-process run (its histories are the bag's, bit for bit, up to the bag's
    nanosecond stamps). With ``before_writing`` the figures are drawn in memory, then it is called
    (an in-process run waits there for its bag), then the figures and the summary are written."""
    from skijump.tools import figures as figs

    output = _output(fmt, dpi)
    if before_writing is not None:
        output = dataclasses.replace(output, held=[])
    runs = [(*r, None) if len(r) == 4 else tuple(r) for r in runs]
    names = labels if labels is not None else [str(s.name) for s, *_ in runs]
    names = _unique_labels(list(names))
    legends = list(legends) if legends is not None else names
    rows = [summarize(H, ev, s, name, complete, lso) for name, (s, H, ev, complete, lso) in zip(names, runs, strict=True)]
    out.mkdir(parents=True, exist_ok=True)
    if figures:
        for name, (s, H, ev, *_) in zip(names, runs, strict=True):
            # one run: out/figures/fig*.<fmt> (the run command's output contract); several: one folder each
            where = out / "figures" if len(runs) == 1 else out / "figures" / safe_name(name)
            deck = _deck(s)
            figs.plot_run(H, ev, name, where, lip=lip_height(H, deck), deck=deck_under_cm(H, deck), out=output)
        if len(runs) > 1:
            figs.plot_comparison(
                [(legend, H, ev) for legend, (_, H, ev, *_) in zip(legends, runs, strict=True)],
                out / "figures" / "compare",
                output,
            )
    if before_writing is not None:
        before_writing()
        output.write_held()
    write_summary(rows, out, legends if legends != names else None)
    return rows


def _deck(scenario: Any) -> Any:
    from skijump.sim.steppers import build_deck

    return build_deck(scenario)


# -- CLI ----------------------------------------------------------------------------------------------------
def add_analyze_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "bags",
        nargs="+",
        type=Path,
        metavar="BAG",
        help="bag folder(s) (e.g. runs/<run>/bag)",
    )
    p.add_argument(
        "--out",
        type=Path,
        help="output directory (default: analysis/ beside the first bag)",
    )
    p.add_argument(
        "--labels",
        nargs="+",
        metavar="LABEL",
        help="one legend label per bag (default: scenario names)",
    )
    p.add_argument(
        "--legends",
        nargs="+",
        metavar="TEXT",
        help="one legend text per bag for the comparison figures and summary.md (default: the labels)",
    )
    p.add_argument("--no-figures", action="store_true", help="write the summary only")
    p.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure file format (default png)")
    p.add_argument("--dpi", type=int, default=None, help="raster resolution in dots per inch, [20, 1200] (default 150)")


def cmd_analyze(args: argparse.Namespace) -> int:
    out = args.out or Path(args.bags[0]).resolve().parent / "analysis"
    rows = analyze(list(args.bags), out, args.labels, figures=not args.no_figures, legends=args.legends, fmt=args.format,
                   dpi=args.dpi)
    print(markdown_table(rows, COLUMNS))
    print(f"summary: {out / 'summary.csv'}, {out / 'summary.md'}; figures: {out / 'figures'}")
    return 0
