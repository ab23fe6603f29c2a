"""Airwake: wind over deck, component sums, determinism, turbulence statistics, periodic wake, bow gust."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skijump.errors import ConfigError
from skijump.models.airwake import FT, SPEC, Airwake
from skijump.models.carrier_motion import SPEC as CARRIER_SPEC
from skijump.models.carrier_motion import CarrierMotion
from skijump.models.deck import SPEC as DECK_SPEC
from skijump.models.deck import Deck
from skijump.models.turbulence import GridProcess

DECK = Deck.from_config(DECK_SPEC.validate({}, "deck"))
STILL = CarrierMotion.from_config(CARRIER_SPEC.validate({"model": "still"}, "carrier"), seed=0)
ONLY = {k: 0.0 for k in ("natural", "free_air", "steady", "periodic", "random", "bow_gust")}


def make(seed=1, pitch=(0.01, 0.7), speed=12.86, **over) -> Airwake:
    return Airwake.from_config(SPEC.validate(over, "airwake"), DECK, speed, seed, pitch=pitch)


def at(cs, x_S, z_S=-20.0):
    return cs.position_I + cs.R_IS @ np.array([x_S, 0.0, z_S])


def test_still_air_gives_zero_wind_and_wod_is_ship_speed():
    aw = make(scale=ONLY)
    cs = STILL.state(3.0)
    w = aw.wind(3.0, at(cs, 100.0), cs)
    assert np.all(w.total_I == 0.0)
    assert aw.wind_over_deck() == pytest.approx(12.86)


def test_wind_over_deck_with_natural_wind():
    assert make(natural_speed_mps=9.77).wind_over_deck() == pytest.approx(12.86 + 9.77)  # headwind adds
    cross = make(natural_speed_mps=5.0, natural_from_deg=90.0)
    assert cross.wind_over_deck() == pytest.approx(math.hypot(12.86, 5.0))
    cs = STILL.state(0.0)
    nat = cross.wind(0.0, at(cs, 0.0), cs).components_I["natural"]
    assert nat == pytest.approx([0.0, -5.0, 0.0], abs=1e-12)  # from starboard blows toward port


def test_components_sum_to_total_and_names():
    aw = make()
    cm = CarrierMotion.from_config(CARRIER_SPEC.validate({}, "carrier"), seed=2)
    cs = cm.state(4.0)
    w = aw.wind(4.0, at(cs, 175.0), cs)
    assert set(w.components_I) == {"natural", "free_air", "steady", "periodic", "random", "bow_gust"}
    np.testing.assert_allclose(sum(w.components_I.values()), w.total_I, atol=1e-12)


def test_deterministic_and_order_independent():
    a, b, c = make(seed=5), make(seed=5), make(seed=6)
    cm = CarrierMotion.from_config(CARRIER_SPEC.validate({}, "carrier"), seed=2)
    pts = [(t, x) for t in (0.0, 1.5, 9.0) for x in (-50.0, 120.0, 180.0)]
    forward = [a.wind(t, at(cm.state(t), x), cm.state(t)).total_I.tobytes() for t, x in pts]
    backward = [b.wind(t, at(cm.state(t), x), cm.state(t)).total_I.tobytes() for t, x in reversed(pts)]
    assert forward == backward[::-1]
    other = [c.wind(t, at(cm.state(t), x), cm.state(t)).total_I.tobytes() for t, x in pts]
    assert all(f != o for f, o in zip(forward, other))


def test_grid_process_variance_and_correlation_length():
    L, h = 30.48, 30.48 / 20
    n_len = 20000  # record of 20 000 correlation lengths
    g = GridProcess([0.54, 0.32], [L, L], 0.0, n_len * L, h, np.random.default_rng(3))
    for j, sigma in enumerate((0.54, 0.32)):
        x = g.table[j]
        # AR(1) record of N = n_len L/h samples has ~ n_len/2 independent samples for the variance:
        # relative standard error sqrt(2/(n_len/2)) = 1.4 %; allow 3 standard errors
        assert np.var(x) == pytest.approx(sigma**2, rel=3 * math.sqrt(4.0 / n_len))
        k = 20  # lag of one correlation length
        rho = np.corrcoef(x[:-k], x[k:])[0, 1]
        # Bartlett: the sample ACF at lag L of an exponentially correlated record of T = n_len L has a
        # standard error of order sqrt(L/T) = 0.007; allow 0.035 (5 standard errors)
        assert rho == pytest.approx(math.exp(-1.0), abs=0.035)
        # correlation length by integrating the sample ACF to 5 L (tail beyond holds e^-5 of it);
        # the integral accumulates the ACF's errors (~0.007 each, correlated): allow 8 %
        acf = [np.corrcoef(x[:-m], x[m:])[0, 1] if m else 1.0 for m in range(0, 5 * 20 + 1)]
        assert np.trapezoid(acf, dx=h) == pytest.approx(L * (1 - math.exp(-5.0)), rel=0.08)


def test_free_air_intensities_from_the_spec_spectra():
    aw = make()
    # sigma^2 = Phi0 pi / (2L), Phi0 = 200 and 71.6 (ft/s)^2/(rad/ft), L = 100 ft (datasheet 5: 0.54, 0.32 m/s)
    assert aw.free_sigma[0] == pytest.approx(math.sqrt(200 * math.pi / 200) * FT, rel=1e-12)
    assert aw.free_sigma[0] == pytest.approx(0.54, abs=0.005)
    assert aw.free_sigma[2] == pytest.approx(0.32, abs=0.005)


def test_free_air_is_frozen_in_the_air_mass():
    # with a natural wind, a point moving with the air sees a constant free-air turbulence
    aw = make(natural_speed_mps=8.0, natural_from_deg=30.0)
    cs = STILL.state(0.0)
    p0 = np.array([50.0, 3.0, -20.0])
    v0 = aw.free_air_I(0.0, p0)
    for t in (1.0, 7.0, 20.0):
        np.testing.assert_allclose(aw.free_air_I(t, p0 + aw.natural_I * t), v0, atol=1e-12)
    assert not np.allclose(aw.free_air_I(5.0, p0), v0)  # a ship-fixed point does not
    assert cs.t == 0.0


def test_periodic_wake_matches_formula():
    theta_s, omega_p = 0.012, 0.68
    aw = make(pitch=(theta_s, omega_p), scale={**ONLY, "periodic": 1.0})
    wod = aw.wind_over_deck()
    for t, X_ft in [(0.0, -1000.0), (3.7, -250.0), (12.0, 300.0)]:
        X = X_ft * FT
        cs = STILL.state(t)
        w = aw.wind(t, at(cs, X), cs).components_I["periodic"]
        c = math.cos(omega_p * (t + X / wod) + aw.phase_P)
        assert w[0] == pytest.approx(theta_s * wod * (2.22 + 0.0009 * X_ft) * c, abs=1e-12)
        assert w[2] == pytest.approx(theta_s * wod * (4.98 + 0.0018 * X_ft) * c, abs=1e-12)
    # convected aft at the wind over deck: same phase at (X, t) and (X - WOD dt, t + dt)
    X, dt = 50.0, 2.5
    r1 = aw.periodic_S(1.0, X)[2] / (4.98 + 0.0018 * X / FT)
    r2 = aw.periodic_S(1.0 + dt, X - wod * dt)[2] / (4.98 + 0.0018 * (X - wod * dt) / FT)
    assert r1 == pytest.approx(r2, abs=1e-12)
    assert np.all(make(pitch=None).periodic_S(1.0, X) == 0.0)


def test_random_wake_intensity_matches_table():
    aw = make(scale={**ONLY, "random": 1.0})
    wod = aw.wind_over_deck()
    X = 0.0  # over the deck: table end value 0.035 held
    ts = np.arange(0.0, 590.0, 0.5)
    u = np.array([aw.random_S(t, X)[0] for t in ts])
    # 590 s / tau 1 s -> ~295 independent samples for the variance: rel SE 8 % on var, 4 % on std
    assert np.std(u) == pytest.approx(0.035 * wod, rel=0.15)


def test_bow_gust_decays_as_configured():
    aw = make(scale={**ONLY, "bow_gust": 1.0})
    c = SPEC.validate({}, "airwake")
    wod, tan_e = aw.wind_over_deck(), math.tan(DECK.exit_angle)
    lz = DECK.lip_z

    def w(d, h=0.0):
        return -aw.bow_gust_S(DECK.lip_x + d, lz - h)[2]  # up positive

    assert w(-1.0) == 0.0 and w(0.0) == 0.0  # none behind the lip, continuous at it
    for d in (5.0, 15.0, 40.0):
        expect = c.bow_k * wod * tan_e * math.exp(-d / c.bow_length_m) * (1 - math.exp(-d / c.bow_onset_m))
        assert w(d) == pytest.approx(expect, rel=1e-12)
    # pure exponential decay once the onset has passed: ratio over one L_b is e^-1 (onset terms < 1e-5)
    assert w(45.0) / w(30.0) == pytest.approx(math.exp(-1.0), rel=1e-5)
    assert w(20.0, h=c.bow_height_m) / w(20.0) == pytest.approx(math.exp(-1.0), rel=1e-12)
    # rotated with the carrier: an up-gust in S is expressed in I through R_IS
    cm = CarrierMotion.from_config(CARRIER_SPEC.validate({"model": "spectrum"}, "carrier"), seed=9)
    cs = cm.state(2.0)
    g = aw.wind(2.0, at(cs, DECK.lip_x + 10.0, lz - 1.0), cs).components_I["bow_gust"]
    np.testing.assert_allclose(g, cs.R_IS @ aw.bow_gust_S(DECK.lip_x + 10.0, lz - 1.0), atol=1e-12)


def test_config_errors():
    with pytest.raises(ConfigError, match="airwake.bow_k"):
        SPEC.validate({"bow_k": -1.0}, "airwake")
    with pytest.raises(ConfigError, match="strictly increasing"):
        make(steady_x_m=[0.0, -1.0, 2.0, 3.0, 4.0, 5.0])
