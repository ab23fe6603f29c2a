"""Carrier motion: spectra, RAOs, synthesized random process, analytic derivatives, seeding."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import spectrogram

from skijump.errors import ConfigError
from skijump.models.carrier_motion import DOFS, SPEC, CarrierMotion
from skijump.models.frames import skew
from skijump.models.ship_response import HULL, ShipResponse
from skijump.models.waves import WaveSpectrum, sea_state


def cfg(**over):
    return SPEC.validate(over, "carrier")


def record(cm: CarrierMotion, t):
    """(3, len(t)) evaluation of the dofs from the amplitudes and phases, independent of dof()/state()."""
    c = cm.amps * np.exp(1j * cm.phases)  # (3, N)
    out = np.empty((3, len(t)))
    for k in range(0, len(t), 4096):
        tk = t[k:k + 4096]
        out[:, k:k + len(tk)] = (c @ np.exp(1j * np.outer(cm.omega, tk))).real
    return out


def target(spec_cfg, w=None):
    """Fine-grid RAO^2 S(omega) and encounter frequencies for a "sea" config (independent path)."""
    w = np.linspace(spec_cfg.omega_min_rps, spec_cfg.omega_max_rps, 40001) if w is None else w
    row = sea_state(spec_cfg.sea_state)
    S = WaveSpectrum(spec_cfg.spectrum, spec_cfg.hs_m or row.hs_m, spec_cfg.tp_s or row.tp_s, spec_cfg.gamma)(w)
    we, rao, _ = ShipResponse(spec_cfg.hull).rao(w, spec_cfg.speed_mps, math.radians(spec_cfg.heading_deg))
    return w, we, rao**2 * S


# ---------------------------------------------------------------------------------------------
# Spectra and RAOs


@pytest.mark.parametrize("family", ["ittc", "jonswap"])
def test_wave_spectrum_m0_is_hs_squared_over_16(family):
    s = WaveSpectrum(family, 1.88, 13.0)
    # PM m0 = Hs^2/16 analytically; JONSWAP is normalized to it; quadrature error << 0.1 %
    assert 4.0 * math.sqrt(s.moment(0)) == pytest.approx(1.88, rel=1e-3)
    w = np.linspace(0.2, 2.0, 20001)
    assert w[np.argmax(s(w))] == pytest.approx(2 * math.pi / 13.0, abs=1e-3)  # modal frequency


def test_ittc_equals_fossen_coefficients():
    # MSS waveSpectrum.m: A = 487 Hs^2/T0^4, B = 1949/T0^4. Those constants are 5/16 (2 pi)^4 and
    # 5/4 (2 pi)^4 rounded to 4 digits (errors 1e-4 and 4.1e-4 relative), so the two forms differ by
    # at most (1 + 1.1e-4) exp(4.3e-4 B/(T0 w)^4) - 1 relative (the exponent amplifies B's rounding).
    hs, t0 = 3.25, 9.7
    w = np.linspace(0.3, 2.0, 50)
    expo = 1949 / t0**4 / w**4
    mss = 487 * hs**2 / t0**4 * w**-5 * np.exp(-expo)
    rel = np.abs(WaveSpectrum("ittc", hs, t0)(w) / mss - 1.0)
    assert np.all(rel <= (1 + 1.1e-4) * np.exp(4.3e-4 * expo) - 1)


def test_bales_table():
    ss4 = sea_state(4)
    assert (ss4.hs_m, ss4.tp_s, ss4.tp_min_s, ss4.tp_max_s) == (1.88, 8.8, 6.1, 15.2)


# physics datasheet section 4 table: L 270, B 35.4, T 10, Cb 0.60, U 12.86 (printed to 0.01)
@pytest.mark.parametrize(
    "hs, tp, beta, heave, pitch_deg, roll_deg",
    [(1.88, 8.8, 180, 0.03, 0.05, None), (1.88, 13.0, 135, 0.38, 0.46, 0.17), (1.88, 15.5, 135, 0.56, 0.52, 0.43),
     (3.25, 9.7, 180, 0.08, 0.18, None), (5.0, 12.4, 180, 0.42, 0.85, None)],
)
def test_significant_amplitudes_match_datasheet_table(hs, tp, beta, heave, pitch_deg, roll_deg):
    c = cfg(hs_m=hs, tp_s=tp, heading_deg=beta)
    w, _, s = target(c)
    sig = 2.0 * np.sqrt(np.trapezoid(s, w, axis=1))
    assert sig[0] == pytest.approx(heave, abs=0.006)  # half a printed digit + quadrature
    assert math.degrees(sig[1]) == pytest.approx(pitch_deg, abs=0.006)
    if roll_deg is not None:
        assert math.degrees(sig[2]) == pytest.approx(roll_deg, abs=0.006)
    else:
        assert sig[2] < 1e-9  # head seas: no roll excitation (sin beta = 0)


def test_rao_long_wave_limits():
    # very long waves: the ship follows the surface; heave RAO -> 1, pitch RAO -> wave slope k
    r = ShipResponse(HULL.validate({}, "hull"))
    w = np.array([0.02])
    _, a, _ = r.rao(w, 0.0, math.pi)
    assert a[0, 0] == pytest.approx(1.0, abs=0.01)  # corrections O(kT, (kL)^2) ~ 1e-3
    assert a[1, 0] == pytest.approx(w[0] ** 2 / 9.80665, rel=0.01)


# ---------------------------------------------------------------------------------------------
# The synthesized process


@pytest.fixture(scope="module")
def sea():
    return CarrierMotion.from_config(cfg(), seed=7)


def test_realized_m0_matches_target_2sqrt_m0(sea):
    c = cfg()
    w, _, s = target(c)
    m0_target = np.trapezoid(s, w, axis=1)
    # The realization's m0 is a stratified random quadrature of the same integral (one component per
    # bin of 0.009 rad/s); its relative error is O(bin / spectral width) ~ 1 %: allow 3 %.
    for j, d in enumerate(DOFS):
        assert sea.moments(d)[0] == pytest.approx(m0_target[j], rel=0.03)
    # sample variance of a long record: cross terms between components decay as 1/(T dw); with
    # T = 20 000 s and dw ~ 0.009 rad/s they are ~0.5 % per pair; allow 5 % (checked over seeds below)
    t = np.arange(0.0, 20000.0, 1.0)
    x = record(sea, t)
    for j in range(len(DOFS)):
        assert 2.0 * np.std(x[j]) == pytest.approx(2.0 * math.sqrt(m0_target[j]), rel=0.05)


def test_significant_amplitude_over_seeds_is_unbiased():
    # mean of the sample variance over 12 independent short records (1 h each) equals the target;
    # tolerance: 3 standard errors of the mean of the 12 records
    c = cfg()
    w, _, s = target(c)
    m0 = np.trapezoid(s[1], w)
    t = np.arange(0.0, 3600.0, 1.0)
    v = np.array([np.var(record(CarrierMotion.from_config(c, seed=k), t)[1]) for k in range(12)])
    assert abs(v.mean() - m0) < 3.0 * v.std(ddof=1) / math.sqrt(len(v)) + 0.01 * m0


def test_power_spectrum_matches_rao_squared_times_wave_spectrum():
    # 2048 components (~48 per 0.1 rad/s band of encounter frequency) so that the stratified
    # quadrature error of a band is a few per cent; the default 256 gives ~6 per band (+-20 %).
    c = cfg(n_components=2048)
    cm = CarrierMotion.from_config(c, seed=7)
    fs = 0.5  # Nyquist 1.57 rad/s: the motion above it holds < 1e-4 of m0 (aliasing negligible)
    t = np.arange(0.0, 32768.0, 1.0 / fs)
    x = record(cm, t)
    # Welch by hand: Hann segments of 1024 samples, 50 % overlap -> 31 periodograms per dof
    f, _, pseg = spectrogram(x, fs=fs, window="hann", nperseg=1024, noverlap=512, scaling="density", axis=-1)
    we_grid = 2 * math.pi * f
    dwe = we_grid[1] - we_grid[0]
    w, we, s = target(c)
    edges = np.arange(0.3, 1.21, 0.1)
    checked = 0
    for j in range(3):
        total = np.trapezoid(s[j], w)
        for lo, hi in zip(edges[:-1], edges[1:]):
            band_target = np.trapezoid(np.where((we >= lo) & (we < hi), s[j], 0.0), w)
            if band_target < 0.05 * total:
                continue  # bands with little power are dominated by leakage from their neighbours
            sel = (we_grid >= lo) & (we_grid < hi)
            per_seg = np.sum(pseg[j, sel, :], axis=0) * dwe / (2 * math.pi)  # per rad/s -> band power
            band = per_seg.mean()
            # statistical tolerance: 3 standard errors of the mean over the segments (counting the
            # 50 %-overlapping segments as half as many independent ones), plus 4 % for the
            # stratified quadrature of the realization (~48 components per band) and window leakage
            se = per_seg.std(ddof=1) / math.sqrt(per_seg.size / 2)
            assert abs(band - band_target) < 3 * se + 0.04 * band_target, (DOFS[j], lo, band, band_target, se)
            checked += 1
    assert checked >= 6


def test_state_matches_dof_series(sea):
    t = np.array([0.0, 3.3, 17.25])
    x = record(sea, t)
    for k, tk in enumerate(t):
        st = sea.state(tk)
        assert st.position_I[2] == pytest.approx(-sea.cm_height_wl - x[0, k], abs=1e-12)
        assert st.euler[1] == pytest.approx(x[1, k], abs=1e-14)
        assert st.euler[0] == pytest.approx(x[2, k], abs=1e-14)
        assert st.position_I[0] == pytest.approx(12.86 * tk)


def test_analytic_derivatives_match_numerical_differentiation():
    cm = CarrierMotion.from_config(cfg(model="spectrum"), seed=3)  # larger motion: better-conditioned
    h = 1e-4
    for t in (1.0, 7.7, 33.0):
        s0, sp, sm = cm.state(t), cm.state(t + h), cm.state(t - h)
        # central differences: truncation h^2/6 x''' ~ 1e-9 relative, rounding eps/h ~ 1e-12
        np.testing.assert_allclose(s0.velocity_I, (sp.position_I - sm.position_I) / (2 * h), atol=1e-8)
        np.testing.assert_allclose(s0.acceleration_I, (sp.velocity_I - sm.velocity_I) / (2 * h), atol=1e-8)
        np.testing.assert_allclose(s0.euler_rate, (sp.euler - sm.euler) / (2 * h), atol=1e-9)
        # omega from the rotation matrix itself: [omega]x = R^T dR/dt
        W = s0.R_IS.T @ (sp.R_IS - sm.R_IS) / (2 * h)
        np.testing.assert_allclose(s0.omega_S, [W[2, 1], W[0, 2], W[1, 0]], atol=1e-9)
        np.testing.assert_allclose(skew(s0.omega_S), 0.5 * (W - W.T), atol=1e-9)
        np.testing.assert_allclose(s0.omega_dot_S, (sp.omega_S - sm.omega_S) / (2 * h), atol=1e-9)


def test_same_seed_identical_other_seed_different():
    a = CarrierMotion.from_config(cfg(), seed=11)
    b = CarrierMotion.from_config(cfg(), seed=11)
    c = CarrierMotion.from_config(cfg(), seed=12)
    for t in (0.0, 5.0, 123.456):
        sa, sb, sc = a.state(t), b.state(t), c.state(t)
        assert sa.position_I.tobytes() == sb.position_I.tobytes()
        assert sa.omega_dot_S.tobytes() == sb.omega_dot_S.tobytes()
        assert sa.euler[1] != sc.euler[1]
    # pure function of t: evaluation order does not matter
    assert a.state(5.0).euler.tobytes() == CarrierMotion.from_config(cfg(), seed=11).state(5.0).euler.tobytes()


def test_deck_spectrum_model_amplitudes_and_peak():
    c = cfg(model="spectrum")
    cm = CarrierMotion.from_config(c, seed=5)
    ds = c.deck_spectrum
    assert cm.significant_amplitude("heave") == pytest.approx(ds.heave_sig_m, rel=1e-12)  # normalized exactly
    assert cm.significant_amplitude("roll") == pytest.approx(math.radians(ds.roll_sig_deg), rel=1e-12)
    amp, w = cm.pitch_amplitude_frequency()
    assert amp == pytest.approx(math.radians(ds.pitch_sig_deg), rel=1e-12)
    # the mean frequency of the second-order shape lies near its peak (within the half-power width)
    assert abs(w - ds.pitch_omega_rps) < 2 * ds.damping * ds.pitch_omega_rps


def test_pitch_amplitude_frequency_matches_target_moments(sea):
    c = cfg()
    w, we, s = target(c)
    m0, m1 = np.trapezoid(s[1], w), np.trapezoid(s[1] * we, w)
    amp, wp = sea.pitch_amplitude_frequency()
    assert amp == pytest.approx(2 * math.sqrt(m0), rel=0.02)  # stratified quadrature, ~1 % (above)
    assert wp == pytest.approx(m1 / m0, rel=0.02)


def test_still_model_and_swell():
    st = CarrierMotion.from_config(cfg(model="still"), seed=1).state(2.0)
    assert np.all(st.euler == 0.0) and np.all(st.omega_S == 0.0)
    assert st.position_I[0] == pytest.approx(25.72) and st.velocity_I[0] == 12.86
    # a swell adds its variance to the wind sea's (independent phases): m0 roughly additive
    base = CarrierMotion.from_config(cfg(), seed=1).moments("heave")[0]
    swell = CarrierMotion.from_config(cfg(swell={"enabled": True}), seed=1).moments("heave")[0]
    assert swell > base


def test_bad_config_is_reported():
    with pytest.raises(ConfigError, match=r"carrier.sea_state.*\[3, 6\]"):
        cfg(sea_state=7)
    with pytest.raises(ConfigError, match="carrier.model"):
        cfg(model="rough")
