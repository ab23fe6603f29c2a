"""Strut and tyre against the polytropic closed form, an independent solve_ivp drop test and energy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from skijump.models import gear

G = 9.80665


def rk4_step(f, y, h, *_):
    """Classical RK4 step of dy/dt = f(y) (the test's own integrator for the drop test)."""
    k1 = f(y)
    k2 = f([a + 0.5 * h * b for a, b in zip(y, k1, strict=True)])
    k3 = f([a + 0.5 * h * b for a, b in zip(y, k2, strict=True)])
    k4 = f([a + h * b for a, b in zip(y, k3, strict=True)])
    return [a + h / 6.0 * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(y, k1, k2, k3, k4, strict=True)]


@pytest.fixture(scope="module")
def main_leg() -> gear.Leg:
    return gear.LandingGear.from_config(gear.SPEC.validate({}, "aircraft.gear")).legs[1]


def test_static_stroke_is_polytropic_solution(main_leg):
    st = main_leg.strut
    cfg = gear.SPEC.validate({}, "aircraft.gear").units.main
    for load in (50e3, 120e3, 200e3):
        s = st.static_stroke(load)
        # independent closed form from the data file values: p0 A (V0/(V0 - A s))^n = F
        s_cf = cfg.gas_volume_m3 / cfg.air_area_m2 * (1 - (cfg.preload_pa * cfg.air_area_m2 / load) ** (1 / cfg.polytropic_n))
        assert s == pytest.approx(s_cf, rel=1e-12)
        assert st.force(s, 0.0) == pytest.approx(load, rel=1e-12)  # at rest only the air spring acts
    assert st.static_stroke(0.5 * st.p0A) == 0.0  # below the preload the strut sits on its top-out stop


def test_damping_orifice_smaller_on_rebound(main_leg):
    st = main_leg.strut
    s = 0.2
    comp = st.force(s, 1.0) - st.air_force(s) - st.friction_force(s, 1.0, 0.0)
    reb = st.force(s, -1.0) - st.air_force(s) - st.friction_force(s, -1.0, 0.0)
    cfg = gear.SPEC.validate({}, "aircraft.gear").units.main
    assert -reb / comp == pytest.approx(1 / cfg.rebound_area_ratio**2, rel=1e-12)  # F ~ 1/A_o^2


# --- drop test: sprung mass M on the strut, unsprung mass m on the tyre, dropped at v0 onto a flat deck

M, V0, H0 = 14000.0, 3.0, 0.05  # sprung mass (kg), sink rate (m/s), initial tyre clearance (m)


def reference_rhs(cfg):
    """The same 2-dof equations written from the datasheet formulas, independent of gear.py."""
    A, p0, Vg, n = cfg.air_area_m2, cfg.preload_pa, cfg.gas_volume_m3, cfg.polytropic_n
    ch = cfg.oil_density_kg_m3 * cfg.oil_area_m2**3 / (2 * (cfg.discharge_coeff * cfg.orifice_area_m2) ** 2)
    chr_ = ch / cfg.rebound_area_ratio**2
    m, ct = cfg.unsprung_mass_kg, cfg.tyre_damping_n_s_m
    Fr, dr, nt = cfg.tyre_rated_load_n, cfg.tyre_rated_deflection_m, cfg.tyre_curve_exponent
    S, kl, cl = cfg.stroke_m, cfg.stop_stiffness_n_m, cfg.stop_damping_n_s_m
    mus, vf = cfg.seal_friction, cfg.friction_velocity_m_s

    def strut(s, sd):
        Fa = p0 * A * (Vg / (Vg - A * s)) ** n
        F = Fa + (ch if sd >= 0 else chr_) * sd * abs(sd) + mus * Fa * math.tanh(sd / vf)
        if s > S:
            F += kl * (s - S) + cl * sd
        elif s < 0:
            F += kl * s + cl * sd
        return F

    def f(t, y):
        zb, vb, zu, vu = y  # heights (up) of the sprung and unsprung masses' reference points, velocities
        s, sd = zu - zb, vu - vb  # compression: unsprung rises relative to the body
        d, dd = -zu, -vu  # tyre deflection (deck at zu = 0)
        N = max(0.0, Fr * (d / dr) ** nt + ct * dd) if d > 0 else 0.0  # below bottoming (a 3 m/s drop)
        Fs = strut(s, sd)
        return [vb, (Fs - M * G) / M, vu, (N - Fs - m * G) / m]

    return f, strut


def test_drop_test_matches_solve_ivp_and_conserves_energy(main_leg):
    cfg = gear.SPEC.validate({}, "aircraft.gear").units.main
    st, ty, m = main_leg.strut, main_leg.tyre, main_leg.m
    f_ref, _ = reference_rhs(cfg)

    def f(y):
        zb, vb, zu, vu, _W = y
        s, sd = zu - zb, vu - vb
        N = ty.normal_force(-zu, -vu)
        Fs = st.force(s, sd)
        Fa = st.air_force(s)
        # dissipated power: strut (oil + friction + stop damping) and tyre damping
        P = (Fs - Fa - (st.k_l * (s - st.S) if s > st.S else st.k_l * s if s < 0 else 0.0)) * sd
        # tyre: damping, and the spring energy lost when the clipped force N = max(0, .) is below k d
        P += (N - ty.spring_force(-zu)) * (-vu) if zu < 0 else 0.0
        return [vb, (Fs - M * G) / M, vu, (N - Fs - m * G) / m, P]

    y = [H0, -V0, H0, -V0, 0.0]
    h, T = 1e-4, 1.0
    ts = np.arange(0, T + h / 2, h)
    traj = [y]
    for _ in ts[1:]:
        y = rk4_step(lambda yy: f(yy), y, h, (), (), ())
        traj.append(y)
    traj = np.array(traj)
    ref = solve_ivp(f_ref, (0, T), [H0, -V0, H0, -V0], t_eval=ts, rtol=1e-11, atol=1e-12, method="DOP853", max_step=1e-3)
    # RK4 at 0.1 ms against an adaptive 8th-order solution: both far below 1e-5 m (the tyre deflection is ~0.1 m)
    assert np.max(np.abs(traj[:, 0] - ref.y[0])) < 1e-5
    assert np.max(np.abs(traj[:, 2] - ref.y[2])) < 1e-5
    # energy: kinetic + gravity + air spring + tyre spring + dissipated work stays at its initial value
    zb, vb, zu, vu, W = traj.T

    def energy(i):
        s = zu[i] - zb[i]
        d = max(-zu[i], 0.0)
        stop = 0.5 * st.k_l * (s - st.S) ** 2 if s > st.S else 0.5 * st.k_l * s * s if s < 0 else 0.0
        return (0.5 * M * vb[i] ** 2 + 0.5 * m * vu[i] ** 2 + M * G * zb[i] + m * G * zu[i]
                + st.air_energy(s) + ty.spring_energy(d) + stop)

    E0 = energy(0)
    for i in range(0, len(ts), 500):
        # relative 1e-6: RK4 truncation (h^4) and the kinks of the contact/stop switches
        assert energy(i) + W[i] == pytest.approx(E0, rel=1e-6)
    assert W[-1] > 0.3 * (0.5 * (M + m) * V0**2)  # the damper really absorbed a good part of the impact
    assert np.all(np.diff(W) >= -1e-9)  # dissipation never returns energy


def test_drop_settles_at_polytropic_static_stroke(main_leg):
    st, ty, m = main_leg.strut, main_leg.tyre, main_leg.m

    def f(y):
        zb, vb, zu, vu = y
        N = ty.normal_force(-zu, -vu)
        Fs = st.force(zu - zb, vu - vb)
        return [vb, (Fs - M * G) / M, vu, (N - Fs - m * G) / m]

    y = [H0, -V0, H0, -V0]
    for _ in range(40000):  # 8 s at 0.2 ms: oscillation damped out
        y = rk4_step(f, y, 2e-4, (), (), ())
    s = y[2] - y[0]
    # at rest friction and damping vanish: the strut carries the sprung weight on its air spring alone;
    # residual motion after 8 s is < 1e-6 m/s so the stroke agrees to 1e-5 m
    assert abs(y[1]) < 1e-4
    assert s == pytest.approx(st.static_stroke(M * G), abs=1e-5)
    # the tyre carries both masses: its curve F_r (d/d_r)^n inverted
    assert -y[2] == pytest.approx(ty.rated_deflection * ((M + m) * G / ty.rated_load) ** (1 / ty.n), abs=1e-5)


@pytest.mark.parametrize("leg", [0, 1])
def test_tyre_curve_passes_its_rating_stiffens_and_bottoms(leg):
    t = gear.LandingGear.from_config(gear.SPEC.validate({}, "aircraft.gear")).legs[leg].tyre
    # through the rating; 32 % of the section height (Type VII rule) below the 0.85-height bottoming point
    assert t.spring_force(t.rated_deflection) == pytest.approx(t.rated_load, rel=1e-12)
    assert t.bottoming > t.rated_deflection / 0.32 * 0.8
    # stiffening below bottoming: the secant stiffness F/d grows with d (n > 1)
    ds = np.linspace(0.01, 0.99, 50) * t.bottoming
    secant = [t.spring_force(d) / d for d in ds]
    assert all(b > a for a, b in zip(secant, secant[1:], strict=False))
    # continuous at bottoming, then the rim: the tangent stiffness jumps by k_rim (1e8 N/m)
    e = 1e-10  # (k + k_rim) 2e ~ 0.02 N across the point, against the 1e-7 relative tolerance (0.05 N)
    b = t.bottoming
    assert t.spring_force(b + e) == pytest.approx(t.spring_force(b - e), rel=1e-7)
    k_below = (t.spring_force(b) - t.spring_force(b - 1e-4)) / 1e-4
    k_above = (t.spring_force(b + 1e-4) - t.spring_force(b)) / 1e-4
    assert k_above - k_below == pytest.approx(t.k_rim, rel=0.01)
    # the energy is the integral of the curve (trapezoid rule on a fine grid, past bottoming too)
    x = np.linspace(0.0, 1.2 * b, 20001)
    f = np.array([t.spring_force(v) for v in x])
    assert t.spring_energy(x[-1]) == pytest.approx(float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x))), rel=1e-6)
    # damping adds c_t rate; the normal force never pulls
    assert t.normal_force(0.05, 1.0) == pytest.approx(t.spring_force(0.05) + t.c)
    assert t.normal_force(0.001, -100.0) == 0.0 and t.normal_force(-0.01, 0.0) == 0.0


def test_bottoming_below_rating_is_refused():
    from skijump.errors import ConfigError

    cfg = gear.SPEC.validate({"units": {"main": {"tyre_bottoming_m": 0.05}}}, "aircraft.gear").units.main
    with pytest.raises(ConfigError, match="tyre_bottoming_m"):
        gear.leg_row(cfg, 1.0, True)
