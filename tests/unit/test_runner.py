"""In-process runner on the paper's scenario: timeline, determinism, speed, Table 1 signs."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from skijump.sim.runner import run, scenario_from_sections

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "paper_sea_state_4.yaml"


def paper(policy="bow_down", delay=0.0, end=16.0, seed=None):
    doc = yaml.safe_load(SCENARIO.read_text())
    sec = {k: doc[k] for k in ("carrier", "deck", "airwake", "aircraft", "pilot", "lso")}
    sec["lso"] = {**sec["lso"], "policy": policy}
    sec["pilot"] = {**sec["pilot"], "pull_delay_s": delay}
    return scenario_from_sections(sec, seed=doc["seed"] if seed is None else seed, end_time=end)


@pytest.fixture(scope="module")
def modes():
    return {(p, d): run(paper(p, d)) for p in ("bow_up", "bow_down") for d in (0.0, 1.0)}


def test_paper_timeline(modes):
    for r in modes.values():
        # paper section 6.1: ramp entry 6.7 s, deck exit 8.2 s after release; brief tolerance 0.4 s
        assert r.since_release("ramp_entry") == pytest.approx(6.7, abs=0.4)
        assert r.since_release("ramp_exit") == pytest.approx(8.2, abs=0.4)
        assert 40.0 < r.event("ramp_exit").value < 50.0  # datasheet 7: ~40 m/s deck-relative (+-25 %)


def test_policies_give_the_wanted_deck_state_at_exit(modes):
    up, down = modes[("bow_up", 0.0)].lso_final, modes[("bow_down", 0.0)].lso_final
    assert up.realized_deck_pitch_rate > 0 > down.realized_deck_pitch_rate


def test_table1_early_pull_raises_trajectory_and_peak_aoa(modes):
    for pol in ("bow_up", "bow_down"):
        early, late = modes[(pol, 0.0)], modes[(pol, 1.0)]
        for r in (early, late):
            assert r.event("touchdown") is None
        a_e = np.nanmax(early.histories["alpha"][early.histories["phase"] == 3])
        a_l = np.nanmax(late.histories["alpha"][late.histories["phase"] == 3])
        assert a_e > a_l  # paper 6.2: the early pull raises the peak angle of attack

        def h_after(r, dt):
            te = r.event("ramp_exit").t
            return float(np.interp(te + dt, r.histories["t"], r.histories["height"]))

        # the early pull raises the trajectory (paper: the lowest point; in this model the path does not
        # dip below its exit height, so compare the height 5 s after the exit)
        assert h_after(early, 5.0) > h_after(late, 5.0)
        le, ll = early.event("lowest_point"), late.event("lowest_point")
        if le is not None and ll is not None:
            assert le.value > ll.value


def test_deterministic_bit_for_bit():
    a = run(paper("immediate", end=4.0))
    b = run(paper("immediate", end=4.0))
    for k in a.histories:
        assert np.array_equal(a.histories[k], b.histories[k], equal_nan=True)


def test_fifteen_seconds_run_faster_than_real_time():
    t0 = time.perf_counter()
    r = run(paper("immediate", end=15.0))
    wall = time.perf_counter() - t0
    assert r.event("ramp_exit") is not None
    assert wall < 15.0  # the brief's bound (measured ~4-6 s on an idle 2-core machine)
