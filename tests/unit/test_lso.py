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
    assert sign * pred.predicted_deck_pitch_rate > 0
    true_rate = motion.state(pred.predicted_exit_time).euler_rate[1]
    assert pred.predicted_deck_pitch_rate == pytest.approx(true_rate, abs=0.05 * A1 * W1)  # AR + central difference
    _, st = lso.step(t, motion.state(t), ac_state(t, "airborne", deck.lip_x))
    assert st.realized_exit_time == pytest.approx(t)
    assert st.realized_deck_pitch_rate == pytest.approx(true_rate, abs=0.02 * A1 * W1)  # 0.01 s sampling
