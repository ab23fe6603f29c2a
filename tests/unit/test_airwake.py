"""Airwake: wind over deck, component sums, determinism, turbulence statistics, periodic wake, bow gust."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skijump.errors import ConfigError
from skijump.models.airwake import (
    COMPONENTS,
    FT,
    ROW_COMPONENTS,
    ROW_OVER_DECK,
    ROW_POINT,
    ROW_TOTAL,
    ROW_TOTAL_S,
    ROW_WIDTH,
    SPEC,
    Airwake,
)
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


def test_a_samples_row_is_the_wind_at_the_point_in_both_frames_with_the_speed_over_the_deck():
    # sample() (one compiled call: R_IS from the Euler angles) against wind() (the same kernel for
    # the components) and numpy for the rest: the same components and total bit for bit, the total
    # in S as R_IS^T total and the speed over the deck as |v_carrier - total| (to rounding: 1e-12 m/s
    # of winds of ~10 m/s), at points over the deck and ahead of the bow, on a moving carrier
    aw = make()
    cm = CarrierMotion.from_config(CARRIER_SPEC.validate({}, "carrier"), seed=2)
    for t, x in ((0.0, -50.0), (4.0, 175.0), (9.5, 260.0)):
        cs = cm.state(t)
        p = at(cs, x)
        w, s = aw.wind(t, p, cs), aw.sample(t, p, cs)
        row = s.row
        assert row.shape == (ROW_WIDTH,) and s.t == t and s.components_I == {}
        assert row[ROW_POINT:ROW_POINT + 3].tobytes() == p.tobytes()
        assert s.total_I.tobytes() == w.total_I.tobytes() == row[ROW_TOTAL:ROW_TOTAL + 3].tobytes()
        parts = np.concatenate([w.components_I[n] for n in COMPONENTS])
        assert row[ROW_COMPONENTS:ROW_OVER_DECK].tobytes() == parts.tobytes()
        np.testing.assert_allclose(row[ROW_TOTAL_S:ROW_TOTAL_S + 3], cs.R_IS.T @ w.total_I, rtol=0, atol=1e-12)
        assert row[ROW_OVER_DECK] == pytest.approx(np.linalg.norm(cs.velocity_I - w.total_I), rel=0, abs=1e-12)
        assert np.linalg.norm(w.total_I) > 1.0  # a wind, not zeros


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


def _acf_time(x: np.ndarray, dt: float) -> float:
    """The lag (s) at which the sample autocorrelation of x first falls to 1/e (linear between lags)."""
    x = x - x.mean()
    var = float(x @ x)
    prev = 1.0
    for m in range(1, len(x) // 4):
        r = float(x[:-m] @ x[m:]) / var
        if r <= math.exp(-1.0):
            return dt * (m - 1 + (prev - math.exp(-1.0)) / (prev - r))
        prev = r
    return math.inf


def test_random_wake_intensity_and_time_constant_vary_with_distance_as_tabled():
    """At each node X_k the random wake has std sigma_k WOD and an exponential autocorrelation of
    time constant tau_k (MIL-F-8785C: both functions of the distance from the ship); between nodes
    the variance-preserving blend keeps the interpolated sigma; ahead of the bow it vanishes."""
    aw = make(scale={**ONLY, "random": 1.0})
    c = SPEC.validate({}, "airwake")
    wod = aw.wind_over_deck()
    xs, sig, taus = c.random_x_m, c.random_sigma_wod, c.random_tau_s
    for X, s_k, tau in zip(xs, sig, taus, strict=True):
        if s_k == 0.0:
            assert np.all(aw.random_S(3.0, X) == 0.0)
            continue
        dt = tau / 10.0
        ts = np.arange(0.0, 590.0, dt)
        u = np.array([aw.random_S(t, X)[0] for t in ts])
        # 590 s / tau gives >= 147 independent samples: rel SE of the std <= sqrt(1/(2 x 147)) = 6 %
        # (3 SE: 18 %, 20 % allowed)
        assert np.std(u) == pytest.approx(s_k * wod, rel=0.2), X
        # the 1/e time of an exponential ACF from T/tau >= 147 time constants: SE ~ sqrt(2 tau / T)
        # ~ 12 %; plus the linear-interpolation loss (grid tau/20): allow 30 %
        assert _acf_time(u, dt) == pytest.approx(tau, rel=0.3), X
    # time constants differ along the wake: the far-aft node is slower than the ship's by the tables' ratio
    assert taus[0] / taus[2] > 2.0
    # between two nodes: unit-variance blend, so the std follows the interpolated sigma
    X = 0.5 * (xs[0] + xs[1])
    ts = np.arange(0.0, 590.0, 0.4)
    u = np.array([aw.random_S(t, X)[2] for t in ts])
    assert np.std(u) == pytest.approx(np.interp(X, xs, sig) * wod, rel=0.2)
    # scales with the wind over deck
    fast = make(scale={**ONLY, "natural": 1.0, "random": 1.0}, natural_speed_mps=10.0)
    assert fast.random_S(7.0, xs[2])[0] / fast.wind_over_deck() != 0.0
    assert np.std([fast.random_S(t, xs[2])[0] for t in ts]) == pytest.approx(sig[2] * fast.wind_over_deck(), rel=0.2)


def _bow(aw, x_S, h_sea):
    """Bow flow in S at x_S and height h_sea above the waterline: (u fore +, w up +)."""
    v = aw.bow_gust_S(x_S, DECK.waterline_z - h_sea)
    return v[0], -v[2]


def test_bow_flow_is_the_half_body_potential_flow():
    """The flow over the bow and ramp against the Rankine half-body's closed-form properties: the
    stem (sea level) is a stagnation point, the dividing streamline rises to the lip's height h_L far
    aft (mass flux), the field is irrotational and divergence-free, it scales with the headwind,
    decays as 1/r ahead, and the up-wash above the stem at lip height is (1/pi)/(1 + 1/pi^2) U."""
    aw = make(scale={**ONLY, "bow_gust": 1.0})
    c = SPEC.validate({}, "airwake")
    U = aw.wind_over_deck()  # still air, dead ahead: all of it is headwind
    hL = DECK.waterline_z - DECK.lip_z
    assert hL == pytest.approx(c_deck_height() + DECK.profile.lip_height, abs=1e-9)
    x_stem = DECK.lip_x + c.bow_stem_m
    # stagnation at the stem: the perturbation cancels the oncoming stream (-U fore)
    u, w = _bow(aw, x_stem, 1e-9)
    assert u == pytest.approx(U, rel=1e-6) and w == pytest.approx(0.0, abs=1e-6)
    # up-wash above the stem at the lip's height: source h_L/pi aft of the stem
    u, w = _bow(aw, x_stem, hL)
    q = 1.0 / math.pi
    assert w == pytest.approx(U * q / (1 + q * q), rel=1e-9)
    assert u == pytest.approx(U * q * q / (1 + q * q), rel=1e-9)
    # mass flux: far aft (where the perturbation's u -> -U h_L/(pi xi) vanishes too slowly) the flux
    # of the perturbation through a vertical line from the sea up equals Q/2 = U h_L (half the source)
    xs_src = x_stem - hL / math.pi
    for X in (xs_src - 2000.0, xs_src + 2000.0):
        z = np.linspace(0.0, 2e5, 400_001)
        flux = np.trapezoid([abs(_bow(aw, X, h)[0]) for h in z[::100]], z[::100])
        assert flux == pytest.approx(U * hL / 2, rel=0.02)  # the half of Q/2 going each way: U h_L / 2
    # irrotational and divergence-free (central differences, step 1 mm; error ~ (1e-3/r)^2)
    for x, h in ((DECK.lip_x + 5.0, hL + 3.0), (DECK.lip_x + 40.0, hL + 10.0), (DECK.lip_x - 30.0, hL + 2.0)):
        e = 1e-3
        du_dx = (_bow(aw, x + e, h)[0] - _bow(aw, x - e, h)[0]) / (2 * e)
        dw_dh = (_bow(aw, x, h + e)[1] - _bow(aw, x, h - e)[1]) / (2 * e)
        du_dh = (_bow(aw, x, h + e)[0] - _bow(aw, x, h - e)[0]) / (2 * e)
        dw_dx = (_bow(aw, x + e, h)[1] - _bow(aw, x - e, h)[1]) / (2 * e)
        scale = U / hL
        assert abs(du_dx + dw_dh) < 1e-6 * scale and abs(du_dh - dw_dx) < 1e-6 * scale
    # 1/r decay ahead: doubling the distance from the source halves the speed of the perturbation
    far = [math.hypot(*_bow(aw, xs_src + r * math.cos(0.3), r * math.sin(0.3))) for r in (500.0, 1000.0)]
    assert far[1] / far[0] == pytest.approx(0.5, rel=1e-9)
    # the up-wash is largest ahead of the lip near lip height and falls off over ~h_L ahead of it
    ahead = [_bow(aw, DECK.lip_x + d, hL + 2.0)[1] for d in (0.0, 20.0, 50.0, 100.0)]
    assert ahead[0] > ahead[1] > ahead[2] > ahead[3] > 0.0
    assert ahead[3] / ahead[0] < 0.2
    # scales with the headwind component of the wind over deck, and k
    strong = make(scale={**ONLY, "natural": 1.0, "bow_gust": 1.0}, natural_speed_mps=10.0, bow_k=0.5)
    np.testing.assert_allclose(strong.bow_gust_S(DECK.lip_x + 10.0, DECK.lip_z - 2.0),
                               0.5 * (U + 10.0) / U * aw.bow_gust_S(DECK.lip_x + 10.0, DECK.lip_z - 2.0), rtol=1e-12)
    cross = make(scale={**ONLY, "natural": 1.0, "bow_gust": 1.0}, natural_speed_mps=5.0, natural_from_deg=90.0)
    np.testing.assert_allclose(cross.bow_gust_S(DECK.lip_x + 10.0, DECK.lip_z - 2.0),
                               aw.bow_gust_S(DECK.lip_x + 10.0, DECK.lip_z - 2.0), rtol=1e-12)  # headwind unchanged
    # rotated with the carrier: an up-gust in S is expressed in I through R_IS
    cm = CarrierMotion.from_config(CARRIER_SPEC.validate({"model": "spectrum"}, "carrier"), seed=9)
    cs = cm.state(2.0)
    g = aw.wind(2.0, at(cs, DECK.lip_x + 10.0, DECK.lip_z - 1.0), cs).components_I["bow_gust"]
    np.testing.assert_allclose(g, cs.R_IS @ aw.bow_gust_S(DECK.lip_x + 10.0, DECK.lip_z - 1.0), atol=1e-12)


def c_deck_height() -> float:
    return DECK_SPEC.validate({}, "deck").deck_height_wl_m


def test_config_errors():
    with pytest.raises(ConfigError, match="airwake.bow_k"):
        SPEC.validate({"bow_k": -1.0}, "airwake")
    with pytest.raises(ConfigError, match="strictly increasing"):
        make(steady_x_m=[0.0, -1.0, 2.0, 3.0, 4.0, 5.0])
