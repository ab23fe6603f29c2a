"""The model against independent published ski-jump figures (src/skijump/data/validation/), and the
sensitivity tool's bookkeeping on rows with known changes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from skijump.sim.runner import run
from skijump.sim.scenario import load_scenario
from skijump.sim.steppers import build_deck
from skijump.tools.analysis import summary_from_result
from skijump.tools.sensitivity import CASES_FILE, agreement, judged, load_cases, sensitivity_table

ROOT = Path(__file__).resolve().parents[2]
DATA = yaml.safe_load((ROOT / "src" / "skijump" / "data" / "validation" / "ski_jump_trials.yaml").read_text())


@pytest.fixture(scope="module")
def paper_run():
    """The paper's example to 2 s past its ramp exit (release ~6.5 s, exit ~8.2 s after it)."""
    spec = DATA["kuznetsov_exit_speed"]
    assert spec["scenario"] == DATA["ramp_load"]["scenario"]
    sc = load_scenario(ROOT / spec["scenario"], [("sim.end_time_s", 17.0)])
    r = run(sc)
    assert r.event("ramp_exit") is not None
    return sc, r, summary_from_result(r, sc)


def test_exit_speed_within_the_published_kuznetsov_range(paper_run):
    """The published range is the tolerance, widened by the source's own rounding (it gives round
    figures, 120-140 km/h, and no more)."""
    spec = DATA["kuznetsov_exit_speed"]
    v = paper_run[2][spec["metric"]]
    half = spec["resolution"]["value"]
    assert spec["low"]["value"] - half <= v <= spec["high"]["value"] + half


def test_ramp_load_increment_follows_the_arc_kinematics(paper_run):
    """Summed tyre normal force on the circular ramp minus its mean over the last second of flat
    deck, against m V^2 / R (V the deck-relative speed at each sample): the ratio of the means lies in
    the data file's band (lift gain on the ramp below, gear oscillation above). The first 0.3 s on
    the ramp (the nose gear's entry transient) and the last 0.2 s (the nose wheel leaves the lip) are
    left out."""
    sc, r, _ = paper_run
    spec = DATA["ramp_load"]
    H, t = r.histories, r.t
    deck = build_deck(sc)
    R = deck.profile.radius
    assert math.isclose(R, deck.profile.length / math.sin(deck.exit_angle), rel_tol=1e-12)
    N = H["normal_nose"] + H["normal_right_main"] + H["normal_left_main"]
    te, tx = r.event("ramp_entry").t, r.event("ramp_exit").t
    flat = (t > te - 1.0) & (t < te)
    ramp = (t > te + 0.3) & (t < tx - 0.2)
    m = sc.aircraft.mass_kg
    centripetal = float(np.mean(m * H["speed_deck"][ramp] ** 2 / R))
    ratio = (float(np.mean(N[ramp])) - float(np.mean(N[flat]))) / centripetal
    assert spec["ratio_low"]["value"] <= ratio <= spec["ratio_high"]["value"]


def _min_run(sc_path: Path, angle_deg: float, mass_kg: float, lo: float, hi: float, tol: float) -> float:
    """Shortest named-position run (m) on a ramp of ``angle_deg`` from which no wheel reaches the sea,
    by bisection between ``lo`` (fails) and ``hi`` (succeeds) to ``tol``."""

    def flies(run_m: float) -> bool:
        sc = load_scenario(sc_path, [("deck.exit_angle_deg", angle_deg), ("deck.positions.paper", run_m),
                                     ("aircraft.mass_kg", mass_kg)])
        return summary_from_result(run(sc), sc)["end_reason"] == "after exit"

    assert flies(hi) and not flies(lo)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if flies(mid) else (mid, hi)
    return hi


def test_ski_jump_shortens_the_run_as_the_f18_land_trials_report():
    """The shortest run on the 9 deg ramp over that on a flat deck (data file: criterion, tolerance band
    and why). Bisection to 2 m: on runs of ~80 and ~200 m the ratio's error is below 2/80 x 0.4 + 2/200
    ~ 0.02, inside the band's width."""
    spec = DATA["run_shortening"]
    path = ROOT / spec["scenario"]
    m = spec["mass_kg"]["value"]
    ramp = _min_run(path, spec["exit_angle_deg"]["value"], m, 60.0, 300.0, 2.0)
    flat = _min_run(path, spec["flat_angle_deg"]["value"], m, 60.0, 300.0, 2.0)
    assert spec["ratio_low"]["value"] <= ramp / flat <= spec["ratio_high"]["value"], (ramp, flat)


def test_sensitivity_agreement_and_table():
    """Signs: a change beyond the resolution agrees when its sign is the expected one; a change
    within it (or a NaN, or no expectation) is judged accordingly; the table has one line per
    case and metric with the measured difference."""
    assert agreement(0.5, 1, "exit_speed_deck_mps") == "yes"
    assert agreement(-0.5, 1, "exit_speed_deck_mps") == "NO"
    assert agreement(0.005, 1, "exit_speed_deck_mps") == "NO"  # within 0.01 m/s: no change
    assert agreement(-3.0, -1, "trough_height_sea_m") == "yes"
    assert agreement(math.nan, -1, "trough_height_sea_m") == "—"
    assert agreement(2.0, 0, "max_aoa_deg") == "—"
    # a trough missing from the case: climbed throughout (a rise), ended at the sea (a fall), or still falling
    base_row = {"trough_height_sea_m": 20.0}
    climbs = {"trough_height_sea_m": math.nan, "sink_below_exit_m": 0.0, "end_reason": "after exit"}
    sea = {"trough_height_sea_m": math.nan, "sink_below_exit_m": 21.0, "end_reason": "sea"}
    falls = {"trough_height_sea_m": math.nan, "sink_below_exit_m": 5.0, "end_reason": "after exit"}
    assert judged(base_row, climbs, "trough_height_sea_m", 1) == ("none (climbs)", "up", "yes")
    assert judged(base_row, sea, "trough_height_sea_m", -1) == ("sea", "down", "yes")
    assert judged(base_row, sea, "trough_height_sea_m", 1)[2] == "NO"
    assert judged(base_row, falls, "trough_height_sea_m", -1) == ("none (falls)", "—", "—")
    doc = load_cases(CASES_FILE)
    base = {m: 10.0 for m in doc["metrics"]}
    rows = [{m: 10.0 + (i + 1) * (j + 1) for j, m in enumerate(doc["metrics"])} for i in range(len(doc["cases"]))]
    table = sensitivity_table(doc, base, rows).splitlines()
    n = sum(len(c["expect"]) for c in doc["cases"])
    assert len(table) == 2 + n
    first = doc["cases"][0]
    metric = next(iter(first["expect"]))
    j = list(doc["metrics"]).index(metric)
    assert f"| {1 * (j + 1):+.2f} |" in table[2]


def test_sensitivity_cases_cover_the_factors_and_are_valid():
    doc = load_cases(CASES_FILE)
    assert {c["factor"] for c in doc["cases"]} >= {"mass", "thrust", "ramp angle", "wind over deck", "sea state", "pilot"}
    for c in doc["cases"]:  # every override names a scenario key that validates
        load_scenario(ROOT / doc["base"], list(c["set"].items()))
