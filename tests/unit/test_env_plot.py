"""env_plot writes readable PNGs of the deck, deck motion and airwake for a scenario."""

from __future__ import annotations

import numpy as np

from skijump.models import airwake, carrier_motion, deck
from skijump.params import Config
from skijump.tools.env_plot import build_environment, plot_environment


def scenario(seed=3, **carrier):
    return Config({"seed": seed, "deck": deck.SPEC.validate({}, "deck"),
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
