"""env_plot writes readable PNGs of the deck, deck motion and airwake for a scenario."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skijump.models import airwake, carrier_motion, deck
from skijump.params import Config
from skijump.tools.analysis import lip_height
from skijump.tools.env_plot import build_environment, deck_heights, plot_environment


def scenario(seed=3, deck_section=None, **carrier):
    return Config({"seed": seed, "deck": deck.SPEC.validate(deck_section or {}, "deck"),
                   "carrier": carrier_motion.SPEC.validate(carrier, "carrier"),
                   "airwake": airwake.SPEC.validate({}, "airwake")})


def test_plot_environment_writes_three_pngs(tmp_path):
    paths = plot_environment(scenario(model="spectrum"), tmp_path / "out", duration_s=20.0)
    assert [p.name for p in paths] == ["env_deck_profile.png", "env_deck_motion.png", "env_airwake.png"]
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000


def test_build_environment_uses_the_deck_cm_height_and_seed():
    d, c, a = build_environment(scenario())
    assert c.cm_height_wl == deck.SPEC.validate({}, "deck").cm_height_wl_m
    _, c2, _ = build_environment(scenario())
    assert np.array_equal(c.state(4.0).euler, c2.state(4.0).euler)
    assert a.wind_over_deck() > 0.0 and d.lip_x > d.ramp_entry_x


def test_deck_profile_heights_agree_with_the_deck_data_and_the_analysis_lip_height():
    """The profile's heights above the waterline: the flat deck at the data's deck_height_wl_m and the
    lip R (1 - cos theta_e) higher (circular ramp, horizontal length L: R = L / sin theta_e), whatever
    the height of S; and the lip's height as the analysis computes it from a carrier at rest."""
    data = deck.SPEC.validate({}, "deck")
    for h_cm in (data.cm_height_wl_m, 0.0, 7.5):  # the height of S must not move the deck
        s = scenario(deck_section={"cm_height_wl_m": h_cm})
        d = deck.Deck.from_config(s.deck)
        flat = deck_heights(s, [d.stern_x + 1.0, d.ramp_entry_x - 1.0])
        assert np.allclose(flat, data.deck_height_wl_m, rtol=0, atol=1e-12)  # round-off of z_f arithmetic
        theta = math.radians(s.deck.exit_angle_deg)
        radius = s.deck.ramp_length_m / math.sin(theta)
        lip = float(deck_heights(s, d.lip_x)[0])
        assert lip == pytest.approx(data.deck_height_wl_m + radius * (1 - math.cos(theta)), abs=1e-9)  # float round-off
        # the analysis (summary's lip_height_sea_m, Fig. 7's lip): carrier at rest, S h_cm above the mean sea, level
        H = {"carrier_heave": np.array([h_cm]), "carrier_pitch": np.zeros(1), "carrier_roll": np.zeros(1)}
        assert float(lip_height(H, d)[0]) == pytest.approx(lip, abs=1e-9)
