"""Landing gear: oleo-pneumatic strut (prismatic joint) and tyre, one class each, plus the leg.

Strut (NACA Report 1154, Milwitzky & Cook 1953; datasheet section 2). Stroke ``s`` (m) is the
compression from full extension, ``sdot`` its rate (m/s, positive compressing). The strut force
``F_s`` (N) acts along the strut axis, positive pushing the axle out of the strut (resisting
compression)::

    F_air  = p0 A_a [V0 / (V0 - A_a s)]^n                  polytropic air spring (p0: fully extended)
    F_oil  = rho A_h^3 / (2 (C_d A_o)^2) sdot |sdot|       orifice damping; A_o -> r A_o on rebound
    F_fric = (mu_s |F_air| + mu_b |F_side|) tanh(sdot / v_f)  seal and bearing friction
    F_lim  = k_l (s - S) + c_l sdot   for s > S            bottoming
           = k_l s + c_l sdot         for s < 0            top-out stop (holds the preload)
    F_s    = F_air + F_oil + F_fric + F_lim

The bearing normal loads are approximated by the side load on the axle (|F_side|, the tyre force
component normal to the strut axis); the friction sign function is smoothed over ``v_f`` so that
the static equilibrium is unique and the explicit integrator stays stable.

Tyre (point contact against the local deck surface; datasheet section 2)::

    N   = max(0, k_t delta + c_t delta_dot)   delta = deck penetration of the undeformed tyre disc
    f_r = -mu_r N tanh(v_t / v_r)            rolling friction along the deck tangent
    f_y = -mu_y N tanh(v_y / v_y0)           lateral (cornering) friction, smoothed Coulomb

Leg: the strut axis ``e`` (unit, body frame B, pointing from the strut toward the axle, i.e. the
extension direction), the axle at full extension ``g_ext`` (B, m), the unsprung mass at the axle
(the paper's G_i, section 3.4). Axle at stroke s: ``g = g_ext - s e``.

Units SI; frames: strut quantities are scalars along ``e``; tyre quantities in the deck contact
frame D_i (normal, tangent, lateral). Parameters: ``data/su33_gear_nose.yaml``,
``data/su33_gear_main.yaml`` (tags DOC/REC/EST as in the datasheet).
"""

from __future__ import annotations

import math

from skijump.params import Number, Section

LEG_FIELDS = {
    # geometry (body frame B: x forward, y right, z down; origin at the aircraft c.m.)
    "axle_x_m": Number("m", -20.0, 20.0, doc="axle x_B at full extension"),
    "axle_y_m": Number("m", 0.0, 10.0, doc="axle |y_B| at full extension (mains: right +y, left -y)"),
    "axle_z_m": Number("m", -5.0, 10.0, doc="axle z_B at full extension (down positive)"),
    "rake_deg": Number("deg", -30.0, 30.0, default=0.0, doc="strut axis tilt from z_B, axle forward positive"),
    # strut
    "stroke_m": Number("m", 0.05, 2.0, doc="full stroke S"),
    "air_area_m2": Number("m^2", 1e-5, 0.1, doc="air-spring piston area A_a"),
    "preload_pa": Number("Pa", 1e4, 1e8, doc="gas pressure p0 at full extension"),
    "gas_volume_m3": Number("m^3", 1e-5, 0.1, doc="gas volume V0 at full extension (> A_a S)"),
    "polytropic_n": Number("-", 1.0, 1.4, doc="polytropic exponent n"),
    "oil_area_m2": Number("m^2", 1e-5, 0.1, doc="hydraulic area A_h"),
    "oil_density_kg_m3": Number("kg/m^3", 500.0, 1200.0, doc="oil density rho"),
    "discharge_coeff": Number("-", 0.3, 1.0, doc="orifice discharge coefficient C_d"),
    "orifice_area_m2": Number("m^2", 1e-7, 0.01, doc="net orifice area A_o (compression)"),
    "rebound_area_ratio": Number("-", 0.05, 1.0, doc="rebound orifice area / compression orifice area"),
    "seal_friction": Number("-", 0.0, 0.5, doc="seal friction coefficient mu_s on the air force"),
    "bearing_friction": Number("-", 0.0, 0.5, doc="bearing friction coefficient mu_b on the side load"),
    "friction_velocity_m_s": Number("m/s", 1e-4, 1.0, doc="smoothing speed v_f of the strut friction"),
    "stop_stiffness_n_m": Number("N/m", 1e5, 1e10, doc="top-out / bottoming stop stiffness k_l"),
    "stop_damping_n_s_m": Number("N*s/m", 0.0, 1e7, doc="stop damping c_l (inside the stop zones only)"),
    "unsprung_mass_kg": Number("kg", 1.0, 2000.0, doc="moving mass at the axle m_G"),
    # tyre
    "tyre_radius_m": Number("m", 0.1, 2.0, doc="undeformed tyre radius r"),
    "tyre_stiffness_n_m": Number("N/m", 1e4, 1e8, doc="radial stiffness k_t"),
    "tyre_damping_n_s_m": Number("N*s/m", 0.0, 1e6, doc="radial damping c_t"),
    "rolling_friction": Number("-", 0.0, 0.2, doc="rolling-resistance coefficient mu_r"),
    "rolling_velocity_m_s": Number("m/s", 1e-4, 1.0, doc="smoothing speed v_r of the rolling friction"),
    "side_friction": Number("-", 0.0, 1.5, doc="lateral friction coefficient mu_y"),
    "side_velocity_m_s": Number("m/s", 1e-4, 1.0, doc="smoothing speed v_y0 of the lateral friction"),
}

NOSE_SPEC = Section("nose gear leg (strut + tyre)", LEG_FIELDS, data_file="su33_gear_nose.yaml")
MAIN_SPEC = Section("main gear legs, right and left mirrored (strut + tyre)", LEG_FIELDS,
                    data_file="su33_gear_main.yaml")
SPEC = Section("landing gear", {"nose": NOSE_SPEC, "main": MAIN_SPEC})


class Strut:
    """Oleo-pneumatic strut: force along its axis from stroke, rate and side load (module docstring)."""

    __slots__ = ("A", "S", "V0", "c_comp", "c_l", "c_reb", "k_l", "mu_b", "mu_s", "n", "p0", "p0A", "v_f")

    def __init__(self, stroke: float, air_area: float, preload: float, gas_volume: float, n: float,
                 oil_area: float, oil_density: float, cd: float, orifice: float, rebound_ratio: float,
                 mu_seal: float, mu_bearing: float, v_friction: float, k_stop: float, c_stop: float) -> None:
        if gas_volume <= air_area * stroke:
            from skijump.errors import ConfigError
            raise ConfigError("gas_volume_m3", f"{gas_volume:g} m^3 must exceed A_a*S = {air_area * stroke:g} m^3")
        self.S, self.A, self.p0, self.V0, self.n = stroke, air_area, preload, gas_volume, n
        self.p0A = preload * air_area
        self.c_comp = oil_density * oil_area**3 / (2.0 * (cd * orifice) ** 2)
        self.c_reb = oil_density * oil_area**3 / (2.0 * (cd * orifice * rebound_ratio) ** 2)
        self.mu_s, self.mu_b, self.v_f = mu_seal, mu_bearing, v_friction
        self.k_l, self.c_l = k_stop, c_stop

    def air_force(self, s: float) -> float:
        """Polytropic air-spring force (N) at stroke s (clamped below 99.9 % gas compression)."""
        V = max(self.V0 - self.A * s, 1e-3 * self.V0)
        return self.p0A * (self.V0 / V) ** self.n

    def oil_force(self, sdot: float) -> float:
        c = self.c_comp if sdot >= 0.0 else self.c_reb
        return c * sdot * abs(sdot)

    def friction_force(self, s: float, sdot: float, side_load: float) -> float:
        return (self.mu_s * abs(self.air_force(s)) + self.mu_b * abs(side_load)) * math.tanh(sdot / self.v_f)

    def limit_force(self, s: float, sdot: float) -> float:
        if s > self.S:
            return self.k_l * (s - self.S) + self.c_l * sdot
        if s < 0.0:
            return self.k_l * s + self.c_l * sdot
        return 0.0

    def force(self, s: float, sdot: float, side_load: float = 0.0) -> float:
        """Total strut force F_s (N), positive resisting compression."""
        Fa = self.air_force(s)
        c = self.c_comp if sdot >= 0.0 else self.c_reb
        F = Fa + c * sdot * abs(sdot) + (self.mu_s * Fa + self.mu_b * abs(side_load)) * math.tanh(sdot / self.v_f)
        if s > self.S:
            F += self.k_l * (s - self.S) + self.c_l * sdot
        elif s < 0.0:
            F += self.k_l * s + self.c_l * sdot
        return F

    def static_stroke(self, load: float) -> float:
        """Stroke (m) at which the air spring alone carries ``load`` (N): the polytropic solution
        s = (V0/A)(1 - (p0 A / F)^(1/n)); 0 below the preload (strut on its top-out stop)."""
        if load <= self.p0A:
            return 0.0
        return self.V0 / self.A * (1.0 - (self.p0A / load) ** (1.0 / self.n))

    def air_energy(self, s: float) -> float:
        """Work (J) stored in the air spring from full extension to stroke s (0 <= s < V0/A)."""
        n, V0, V = self.n, self.V0, self.V0 - self.A * s
        if n == 1.0:
            return self.p0 * V0 * math.log(V0 / V)
        return self.p0 * V0 / (n - 1.0) * ((V0 / V) ** (n - 1.0) - 1.0)


class Tyre:
    """Tyre as a radial spring-damper at the deck contact, with rolling and lateral friction."""

    __slots__ = ("c", "k", "mu_r", "mu_y", "r", "v_r", "v_y")

    def __init__(self, radius: float, k: float, c: float, mu_roll: float, v_roll: float,
                 mu_side: float, v_side: float) -> None:
        self.r, self.k, self.c = radius, k, c
        self.mu_r, self.v_r, self.mu_y, self.v_y = mu_roll, v_roll, mu_side, v_side

    def normal_force(self, deflection: float, deflection_rate: float) -> float:
        """N (N, >= 0) from deflection (m) and its rate (m/s); 0 when clear of the deck."""
        if deflection <= 0.0:
            return 0.0
        N = self.k * deflection + self.c * deflection_rate
        return N if N > 0.0 else 0.0

    def rolling_force(self, normal: float, v_tangent: float) -> float:
        """Along-deck friction (N, along the tangent toward the bow) opposing the rolling speed."""
        return -self.mu_r * normal * math.tanh(v_tangent / self.v_r)

    def side_force(self, normal: float, v_side: float) -> float:
        return -self.mu_y * normal * math.tanh(v_side / self.v_y)


class Leg:
    """One gear leg: strut axis and axle position in B, unsprung mass, strut and tyre."""

    __slots__ = ("ex", "ey", "ez", "gx", "gy", "gz", "m", "name", "strut", "tyre")

    def __init__(self, name: str, cfg, side: float) -> None:
        self.name = name
        rake = math.radians(cfg.rake_deg)
        self.gx, self.gy, self.gz = cfg.axle_x_m, side * cfg.axle_y_m, cfg.axle_z_m
        self.ex, self.ey, self.ez = math.sin(rake), 0.0, math.cos(rake)
        self.m = cfg.unsprung_mass_kg
        self.strut = Strut(cfg.stroke_m, cfg.air_area_m2, cfg.preload_pa, cfg.gas_volume_m3, cfg.polytropic_n,
                           cfg.oil_area_m2, cfg.oil_density_kg_m3, cfg.discharge_coeff, cfg.orifice_area_m2,
                           cfg.rebound_area_ratio, cfg.seal_friction, cfg.bearing_friction,
                           cfg.friction_velocity_m_s, cfg.stop_stiffness_n_m, cfg.stop_damping_n_s_m)
        self.tyre = Tyre(cfg.tyre_radius_m, cfg.tyre_stiffness_n_m, cfg.tyre_damping_n_s_m, cfg.rolling_friction,
                         cfg.rolling_velocity_m_s, cfg.side_friction, cfg.side_velocity_m_s)

    def axle(self, s: float) -> tuple[float, float, float]:
        """Axle position in B (m) at stroke s."""
        return (self.gx - s * self.ex, self.gy - s * self.ey, self.gz - s * self.ez)


class LandingGear:
    """The three legs in the paper's order: nose, right main, left main."""

    def __init__(self, legs: tuple[Leg, Leg, Leg]) -> None:
        self.legs = legs

    @classmethod
    def from_config(cls, cfg) -> LandingGear:
        return cls((Leg("nose", cfg.nose, 0.0), Leg("right_main", cfg.main, 1.0), Leg("left_main", cfg.main, -1.0)))

    @property
    def unsprung_mass(self) -> float:
        return sum(leg.m for leg in self.legs)
