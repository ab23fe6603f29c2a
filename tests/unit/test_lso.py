"""LSO: AR prediction of narrow-band deck motion, policies, realized state at exit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skijump.models.deck import SPEC as DECK_SPEC
from skijump.models.deck import Deck
from skijump.models.lso import SPEC, ARPredictor, Lso
from skijump.models.states import AircraftState, CarrierState

W1, W2, A1, A2 = 0.7, 0.55, math.radians(0.5), math.radians(0.2)


class Sine:
    """Test double: deck pitch a sum of two sinusoids, heave one."""

    def state(self, t):
        th = A1 * math.sin(W1 * t) + A2 * math.sin(W2 * t + 1.0)
        rate = A1 * W1 * math.cos(W1 * t) + A2 * W2 * math.cos(W2 * t + 1.0)
        z = np.zeros(3)
        return CarrierState(t, np.array([0.0, 0.0, -0.3 * math.sin(0.6 * t)]), np.array([0, 0, -0.18 * math.cos(0.6 * t)]),
                            z, np.array([0.0, th, 0.0]), np.array([0.0, rate, 0.0]), z, z, np.eye(3))


def test_ar_predicts_two_tone_signal_8s_ahead():
    ts = np.arange(0, 40, 0.1)
    x = A1 * np.sin(W1 * ts) + A2 * np.sin(W2 * ts + 1.0)
    ar = ARPredictor(10)
    ar.fit(x)
    pred = ar.predict(x, 80)
    tf = ts[-1] + 0.1 * np.arange(1, 81)
    truth = A1 * np.sin(W1 * tf) + A2 * np.sin(W2 * tf + 1.0)
    # noise-free sum of sinusoids is exactly an AR(4) process: prediction error tiny vs amplitude
    assert np.max(np.abs(pred - truth)) < 1e-3 * (A1 + A2)


def ac_state(t, phase, x):
    z = np.zeros(3)
    return AircraftState(t, phase, np.array([x, 0, 0]), z, z, z, z, z, z, 22.0, 0, 0, 0, 1, 0, 20, phase == "holdback")


@pytest.mark.parametrize("policy, sign", [("bow_up", 1.0), ("bow_down", -1.0)])
def test_policy_launches_for_the_wanted_deck_state_and_reports_realized(policy, sign):
    deck = Deck.from_config(DECK_SPEC.validate({}, "deck"))
    motion = Sine()
    lso = Lso.from_config(SPEC.validate({"policy": policy, "run_acceleration_m_s2": 5.7}, "lso"), deck, motion)
    x0 = deck.start_x("long")
    t, t_rel = 0.0, None
    t_run = math.sqrt(2 * (deck.lip_x - x0) / 5.7)
    while t < 60.0:
        phase = "holdback" if t_rel is None else ("airborne" if t >= t_rel + t_run else "deck_run")
        cmd, st = lso.step(t, motion.state(t), ac_state(t, phase, x0))
        if cmd.action == "launch":
            t_rel = t
            pred = st
        if phase == "airborne":
            break
        t = round(t + 0.01, 10)
    assert t_rel is not None
    assert pred.predicted_exit_time == pytest.approx(t_rel + t_run)
    # Table 1's deck state: the predicted exit pitch beyond the window's mean by half the significant
    # amplitude (2 sigma of the window); the two-tone signal is exactly an AR(4) process, so the
    # prediction error (and its k-sigma allowance) is negligible
    assert sign * (pred.predicted_deck_pitch - pred.deck_pitch_mean) >= 0.5 * pred.deck_pitch_significant
    record = np.array([motion.state(k * 0.1).euler[1] for k in range(round(t_rel / 0.1) - 400, round(t_rel / 0.1) + 1)])
    assert pred.deck_pitch_significant == pytest.approx(2.0 * record.std(), rel=0.02)  # the last 40 s window
    true_pitch = motion.state(pred.predicted_exit_time).euler[1]
    true_rate = motion.state(pred.predicted_exit_time).euler_rate[1]
    assert pred.predicted_deck_pitch == pytest.approx(true_pitch, abs=0.01 * A1)
    assert pred.predicted_deck_pitch_rate == pytest.approx(true_rate, abs=0.05 * A1 * W1)  # AR + central difference
    _, st = lso.step(t, motion.state(t), ac_state(t, "airborne", deck.lip_x))
    assert st.realized_exit_time == pytest.approx(t)
    assert st.realized_deck_pitch_rate == pytest.approx(true_rate, abs=0.02 * A1 * W1)  # 0.01 s sampling
    # achieved at the exit by the margin (the exit came 0-0.01 s after the predicted time)
    assert sign * (st.realized_deck_pitch - pred.deck_pitch_mean) >= 0.5 * pred.deck_pitch_significant


def test_ar_prediction_error_grows_from_the_residual():
    """h-step prediction-error std of an AR(1) x_k = a x_{k-1} + e: sigma_e sqrt((1 - a^2h)/(1 - a^2))
    (psi_j = a^j), fitted on a long simulated record: the fit's a and sigma_e within their sampling
    errors (~1/sqrt(N) = 0.3 %), so the formula holds within 2 %."""
    rng = np.random.default_rng(4)
    a, n = 0.9, 100_000
    x = np.zeros(n)
    e = rng.standard_normal(n)
    for k in range(1, n):
        x[k] = a * x[k - 1] + e[k]
    ar = ARPredictor(1)
    ar.fit(x)
    h = np.arange(1, 21)
    want = np.sqrt((1 - a ** (2 * h)) / (1 - a * a))
    np.testing.assert_allclose(ar.error_std(20), want, rtol=0.02)


@pytest.fixture(scope="module")
def table1_runs():
    """The Table 1 scenarios, run to 2 s past their ramp exit (the deck state there is all they test)."""
    from pathlib import Path

    from skijump.sim.runner import run
    from skijump.sim.scenario import load_scenario
    from skijump.tools.analysis import summary_from_result

    root = Path(__file__).resolve().parents[2] / "scenarios"
    out = {}
    for name in ("paper_b_minus", "paper_b_plus", "paper_c_minus", "paper_c_plus"):
        sc = load_scenario(root / f"{name}.yaml", [("sim.end_time_s", 20.0)])
        r = run(sc)
        out[name] = (r, summary_from_result(r, sc))
    return out


@pytest.mark.parametrize("name, sign", [("paper_b_minus", 1.0), ("paper_b_plus", 1.0),
                                        ("paper_c_minus", -1.0), ("paper_c_plus", -1.0)])
def test_table1_runs_leave_bow_up_or_down_by_half_the_significant_amplitude(table1_runs, name, sign):
    """B runs (bow_up) leave with the deck pitch above its mean by at least half its significant
    amplitude, C runs (bow_down) below it: predicted at the release and achieved at the exit, both
    against the LSO's own window statistics reported in its status and in the summary."""
    r, row = table1_runs[name]
    s = r.lso_final
    assert r.event("ramp_exit") is not None and math.isfinite(s.realized_exit_time)
    margin = 0.5 * s.deck_pitch_significant
    assert margin > 0.0
    assert sign * (s.predicted_deck_pitch - s.deck_pitch_mean) >= margin
    assert sign * (s.realized_deck_pitch - s.deck_pitch_mean) >= margin
    # the summary shows the same figures (deg), the achieved exit pitch from the carrier's history
    assert row["lso_predicted_deck_pitch_deg"] == pytest.approx(math.degrees(s.predicted_deck_pitch), abs=1e-12)
    assert row["lso_deck_pitch_significant_deg"] == pytest.approx(math.degrees(s.deck_pitch_significant), abs=1e-12)
    # the LSO samples the deck at its macro step, the summary interpolates to the exit: within one step
    # of a ~9 s wave (|rate| <= 0.5 deg/s x 0.01 s)
    assert row["exit_deck_pitch_deg"] == pytest.approx(math.degrees(s.realized_deck_pitch), abs=0.005)
    assert sign * (row["exit_deck_pitch_deg"] - row["lso_deck_pitch_mean_deg"]) >= \
        0.5 * row["lso_deck_pitch_significant_deg"] - 0.005


@pytest.mark.parametrize("policy, sign", [("bow_up", 1.0), ("bow_down", -1.0)])
def test_forecast_finds_the_next_window_of_the_known_deck_motion(policy, sign):
    """The forecast window against the true one, found by brute force on the test double's own
    signal: releases every sample period, the policy's condition on the true pitch over the exit
    window, with the LSO's own mean and significant amplitude. The two-tone signal is an exact AR(4)
    process (prediction error ~1e-3 of its amplitude), so the two agree to one sample (0.1 s)."""
    deck = Deck.from_config(DECK_SPEC.validate({}, "deck"))
    motion = Sine()
    cfg = SPEC.validate({"policy": policy, "run_acceleration_m_s2": 5.7, "forecast_s": 15.0}, "lso")
    lso = Lso.from_config(cfg, deck, motion)
    x0 = deck.start_x("long")
    t_run = math.sqrt(2 * (deck.lip_x - x0) / 5.7)
    t = 0.0
    for k in range(1201):  # 12 s on the holdback, never ready: the LSO forecasts but never launches
        t = k * 0.01
        _, st = lso.step(t, motion.state(t), ac_state(t, "holdback", x0)._replace(ready=False))
    mean, margin = st.deck_pitch_mean, cfg.pitch_margin * st.deck_pitch_significant
    truth = []
    for j in range(round(cfg.forecast_s / 0.1) + 1):
        exits = t + j * 0.1 + t_run + np.arange(-5, 6) * 0.1  # the exit window, +- 0.5 s
        pitch = np.array([motion.state(x).euler[1] for x in exits])
        truth.append(bool(np.all(sign * (pitch - mean) >= margin)))
    first = truth.index(True)
    length = [*truth[first:], False].index(False)
    assert st.window_opens_in_s == pytest.approx(first * 0.1, abs=0.1 + 1e-9)
    assert st.window_open_for_s == pytest.approx(length * 0.1, abs=0.2 + 1e-9)  # both ends, one sample each
    assert first > 0  # a window ahead, not one open now: the test checks the look-ahead


def test_kept_predictions_and_statistics_equal_fresh_ones():
    """The LSO keeps its predicted series and window statistics between deck samples and refits (they
    change only then): at every step of a holdback they equal the ones computed afresh from the
    record and the fitted models, bit for bit (an AR recursion's first n samples do not depend on
    how many follow)."""
    deck = Deck.from_config(DECK_SPEC.validate({}, "deck"))
    motion = Sine()
    cfg = SPEC.validate({"policy": "bow_up", "refit_period_s": 0.5}, "lso")
    lso = Lso.from_config(cfg, deck, motion)
    x0 = deck.start_x("long")
    for k in range(301):  # 3 s on the holdback: 30 deck samples, 6 refits
        t = k * 0.01
        lso.step(t, motion.state(t), ac_state(t, "holdback", x0)._replace(ready=False))
        for n in (5, 40, 200):  # shorter and longer than the steps' own predictions
            pp, hh, err = lso._predicted(n)
            assert pp.tobytes() == lso.ar_pitch.predict(lso.pitch, n).tobytes()
            assert hh.tobytes() == lso.ar_heave.predict(lso.heave, n).tobytes()
            assert err.tobytes() == lso.ar_pitch.error_std(n).tobytes()
        rec = np.asarray(lso.pitch)
        assert lso.stats == (float(rec.mean()), 2.0 * float(rec.std()))
