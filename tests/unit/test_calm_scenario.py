"""scenarios/calm.yaml is what its name says: a still sea (no deck motion), no natural wind and no
turbulence, the carrier at the paper's 12.86 m/s; the wind over the deck is then the ship speed."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from skijump.sim.scenario import load_scenario
from skijump.tools.env_plot import build_environment

CALM = Path(__file__).resolve().parents[2] / "scenarios" / "calm.yaml"


def test_calm_scenario_has_a_still_deck_no_natural_wind_and_no_turbulence() -> None:
    scenario = load_scenario(CALM)
    deck, carrier, airwake = build_environment(scenario)
    assert carrier.speed == 12.86  # paper section 6.1 (25 kn)
    rest = carrier.state(0.0)
    for t in np.linspace(0.0, 60.0, 61):
        c = carrier.state(float(t))
        # still: the deck keeps its attitude and height exactly; only the course advances at U t
        assert np.array_equal(c.euler, rest.euler) and c.position_I[2] == rest.position_I[2]
        assert c.position_I[0] - rest.position_I[0] == np.float64(12.86) * t
    # wind over deck = |U - natural| = U with no natural wind
    assert abs(airwake.wind_over_deck() - 12.86) < 1e-12
    for t in (0.0, 3.7, 11.0):
        c = carrier.state(t)
        for x in (deck.stern_x + 5.0, deck.ramp_entry_x, deck.lip_x + 20.0):
            p = c.position_I + c.R_IS @ np.array([x, 0.0, deck.lip_z - 2.0])
            w = airwake.wind(t, p, c)
            # no natural wind, no free-air or random turbulence, no pitch-driven periodic wake: exactly 0
            for name in ("natural", "free_air", "random", "periodic"):
                assert not np.any(w.components_I[name]), (name, t, x, w.components_I[name])
    # the remaining wake is deterministic: the same point at two times sees the same wind (frozen in S)
    a = airwake.wind(1.0, carrier.state(1.0).position_I, carrier.state(1.0))
    b = airwake.wind(9.0, carrier.state(9.0).position_I, carrier.state(9.0))
    assert np.allclose(a.total_I, b.total_I, rtol=0, atol=1e-12)  # float round-off of R_IS @ p only
