"""Aerodynamics with ground effect, and engine thrust (one class each).

Aerodynamics (body frame B: x forward, y right, z down; moments about the aircraft c.m.). With the
air-relative velocity ``(u, v, w)`` in B, ``V = |(u, v, w)|``, ``alpha = atan2(w, u)``,
``beta = asin(v / V)``, dynamic pressure ``qbar = rho V^2 / 2``, stabilator ``d_s`` (rad, trailing
edge down positive), aileron ``d_a`` (rad, right-wing trailing edge up positive -> roll right)::

    CL  = k_CL(h/b) [CL0(alpha) + CL_ds(alpha) d_s] + dCL_flap
    CD  = CD0(alpha) + dCD_gear + dCD_flap - (1 - k_CDi(h/b)) K CL_oge^2     K = 1 / (pi e AR)
    Cm  = Cm0(alpha) + Cm_ds(alpha) d_s + Cmq(alpha) c q / (2V)      (about the tables' reference R)
    CY  = CY_beta beta;  Cl = Cl_beta beta + Cl_p b p/(2V) + Cl_da d_a;  Cn = Cn_beta beta + Cn_r b r/(2V)
    L, D, Y = qbar S (CL, CD, CY);  F_B = L (sin a, 0, -cos a) - D (u, v, w)/V + Y (0, 1, 0)
    M_B = qbar S (b Cl, c Cm, b Cn) + (0, d_R F_z, 0)

d_R is the distance of the Cm tables' moment reference R aft of the aircraft c.m. (``moment_ref_aft_chords``
times c): the aerodynamic force acts at R, so the pitching moment about the c.m. is qbar S c Cm + d_R F_z
(F_z < 0 for lift: nose down when R is aft of the c.m.). For the F-14A set, R is the JSBSim AERORP
(x 419 in) and the c.g. of the model is at x 403 in: d_R = 16 in = 0.136 c; the Su-33's c.m. is assumed
to lie at the same chord fraction ahead of the reference (with the Su-33 lift below, dCm/dalpha about
the c.m. ~ -0.9/rad, a static margin ~0.23 c). The lateral coefficients are placeholders about the c.m.
and are not transferred.

Tables (``data/f14a_aero.yaml``): Cm0, Cmq and the stabilator terms are the F-14A JSBSim set built on the
AFWAL-TR-80-3141 wind-tunnel data (datasheet section 1.3), applied as coefficients to the Su-33's wing
area, span and chord: a stated substitute, since no Su-33 pitch data are public. CL0 and CD0 are the
Su-33's own (DCS SFM lift slope 0.070/deg to CLmax 1.6, aspect ratio 3.5; drag CD0 + r(alpha) CL tan(alpha)
with the F-14A's suction ratio r): the F-14A's 22 deg-swept, aspect-ratio-7 wing lift would overstate
the Su-33's by ~40 %.

Ground effect (datasheet section 6): ``h`` is the height of the wing reference point above the
surface below it (the deck while the point is over the deck, the mean sea surface after the bow), so
the effect vanishes at the lip (the sea is ~20 m below it, h/b > 1); k_CL and k_CDi are tabulated
against h/b (``data/ground_effect.yaml``: JSBSim F-16 lift factor, Wieselsberger/JSBSim-737 induced
drag factor).

Thrust (``Engine``): total thrust of both engines against Mach from the DCS Su-33 table (datasheet
section 1.1), throttle 0..1 mapped linearly to 0..T_max (military) up to ``throttle_mil`` and on to
T_ab (full afterburner) at 1; times ``thrust_scale`` (installation); along the thrust line (angle
``alpha_t`` to x_B, in the x-z plane) through the nozzle point, whose offset below the c.m. gives
the nose-up moment at the holdback.
"""

from __future__ import annotations

import math
from bisect import bisect_right

from skijump.errors import ConfigError
from skijump.params import Flag, Number, Section, Vector

N_ALPHA = 10
AERO_SPEC = Section(
    "aerodynamic coefficients against angle of attack (F-14A wind-tunnel tables)",
    {
        "alpha_deg": Vector(N_ALPHA, "deg", -90.0, 90.0, doc="angle-of-attack grid, increasing"),
        "cl": Vector(N_ALPHA, "-", doc="CL at zero stabilator"),
        "cd": Vector(N_ALPHA, "-", doc="CD at zero stabilator"),
        "cm": Vector(N_ALPHA, "-", doc="Cm at zero stabilator (about the reference c.m.)"),
        "cmq": Vector(N_ALPHA, "-", doc="pitch damping Cmq per c q/(2V)"),
        "cm_ds_per_deg": Vector(N_ALPHA, "1/deg", doc="stabilator effectiveness dCm/d(d_s)"),
        "cl_ds_per_deg": Vector(N_ALPHA, "1/deg", doc="stabilator lift dCL/d(d_s)"),
        "moment_ref_aft_chords": Number("-", -0.5, 0.5, doc="moment reference of the Cm tables aft of the c.m., in chords"),
        "oswald_e": Number("-", 0.3, 1.0, doc="span efficiency e (induced part of CD for ground effect)"),
        "cd_gear": Number("-", 0.0, 0.1, doc="gear-down drag increment"),
        "flaps_down": Flag(default=True, doc="takeoff flaps deflected"),
        "cl_flap": Number("-", 0.0, 1.5, doc="flap lift increment"),
        "cd_flap": Number("-", 0.0, 0.3, doc="flap drag increment"),
        "cy_beta": Number("1/rad", -5.0, 0.0, doc="side force per sideslip"),
        "cl_beta": Number("1/rad", -2.0, 0.5, doc="dihedral effect"),
        "cl_p": Number("-", -2.0, 0.0, doc="roll damping per b p/(2V)"),
        "cl_da": Number("1/rad", 0.0, 1.0, doc="aileron roll effectiveness"),
        "cn_beta": Number("1/rad", -1.0, 2.0, doc="weathercock stability"),
        "cn_r": Number("-", -2.0, 0.0, doc="yaw damping per b r/(2V)"),
        "min_airspeed_m_s": Number("m/s", 0.01, 10.0, default=1.0,
                                   doc="airspeed below which angles and rate terms are frozen (holdback in calm)"),
    },
    data_file="f14a_aero.yaml",
)

N_GE = 12
GROUND_EFFECT_SPEC = Section(
    "ground effect factors against wing height / span",
    {
        "enabled": Flag(default=True),
        "h_over_b": Vector(N_GE, "-", 0.0, 10.0, doc="grid of h/b, increasing"),
        "k_cl": Vector(N_GE, "-", 0.5, 2.0, doc="lift factor CL_IGE/CL_OGE"),
        "k_cdi": Vector(N_GE, "-", 0.0, 1.0, doc="induced-drag factor CDi_IGE/CDi_OGE"),
    },
    data_file="ground_effect.yaml",
)

N_MACH = 5
ENGINE_SPEC = Section(
    "engines (both), thrust against Mach",
    {
        "mach": Vector(N_MACH, "-", 0.0, 3.0, doc="Mach grid, increasing"),
        "thrust_max_n": Vector(N_MACH, "N", 0.0, 1e7, doc="total military (MAX) thrust"),
        "thrust_ab_n": Vector(N_MACH, "N", 0.0, 1e7, doc="total full-afterburner thrust"),
        "throttle_mil": Number("-", 0.05, 0.95, doc="throttle position of military power"),
        "thrust_scale": Number("-", 0.5, 1.2, default=1.0, doc="installed / table thrust"),
        "nozzle_x_m": Number("m", -20.0, 20.0, doc="thrust point x_B"),
        "nozzle_z_m": Number("m", -5.0, 5.0, doc="thrust point z_B (below the c.m. positive)"),
        "thrust_angle_deg": Number("deg", -15.0, 15.0, doc="thrust line angle alpha_t to x_B, nose-up positive"),
        "speed_of_sound_m_s": Number("m/s", 250.0, 400.0, doc="speed of sound for Mach"),
    },
    data_file="su33_engine.yaml",
)


def _increasing(v: tuple[float, ...], path: str) -> list[float]:
    if any(b <= a for a, b in zip(v, v[1:], strict=False)):
        raise ConfigError(path, "grid must be strictly increasing")
    return list(v)


def _bracket(grid: list[float], x: float) -> tuple[int, float]:
    """Index i and weight f with x = (1-f) grid[i] + f grid[i+1], clamped to the grid's ends."""
    n = len(grid)
    if x <= grid[0]:
        return 0, 0.0
    if x >= grid[-1]:
        return n - 2, 1.0
    i = bisect_right(grid, x) - 1
    return i, (x - grid[i]) / (grid[i + 1] - grid[i])


class GroundEffect:
    """k_CL(h/b), k_CDi(h/b) by linear interpolation, 1 beyond the table (datasheet section 6)."""

    def __init__(self, hb: list[float], k_cl: list[float], k_cdi: list[float], enabled: bool = True) -> None:
        self.hb, self.k_cl, self.k_cdi, self.enabled = hb, k_cl, k_cdi, enabled

    @classmethod
    def from_config(cls, cfg) -> GroundEffect:
        return cls(_increasing(cfg.h_over_b, "ground_effect.h_over_b"), list(cfg.k_cl), list(cfg.k_cdi), cfg.enabled)

    def factors(self, h_over_b: float) -> tuple[float, float]:
        """(k_CL, k_CDi) at h/b (nan or beyond the table: out of ground effect, (1, 1))."""
        if not self.enabled or not h_over_b < self.hb[-1]:  # also catches nan
            return 1.0, 1.0
        i, f = _bracket(self.hb, max(h_over_b, 0.0))
        g = 1.0 - f
        return g * self.k_cl[i] + f * self.k_cl[i + 1], g * self.k_cdi[i] + f * self.k_cdi[i + 1]


class Aerodynamics:
    """Forces and moments in B from the air-relative velocity, body rates and controls."""

    def __init__(self, cfg, wing_area: float, span: float, chord: float, ground_effect: GroundEffect) -> None:
        self.alpha = [math.radians(a) for a in _increasing(cfg.alpha_deg, "aero.alpha_deg")]
        per_rad = 180.0 / math.pi
        # rows per alpha: (CL, CD, Cm, Cmq, Cm_ds, CL_ds), control derivatives per rad
        self.rows = [
            (cfg.cl[i], cfg.cd[i], cfg.cm[i], cfg.cmq[i], cfg.cm_ds_per_deg[i] * per_rad, cfg.cl_ds_per_deg[i] * per_rad)
            for i in range(N_ALPHA)
        ]
        self.S, self.b, self.c = wing_area, span, chord
        self.K = 1.0 / (math.pi * cfg.oswald_e * span * span / wing_area)
        flaps = cfg.flaps_down
        self.dCL = cfg.cl_flap if flaps else 0.0
        self.dCD = cfg.cd_gear + (cfg.cd_flap if flaps else 0.0)
        self.cy_b, self.cl_b, self.cl_p, self.cl_da = cfg.cy_beta, cfg.cl_beta, cfg.cl_p, cfg.cl_da
        self.cn_b, self.cn_r = cfg.cn_beta, cfg.cn_r
        self.v_min = cfg.min_airspeed_m_s
        self.ge = ground_effect
        self.d_ref = cfg.moment_ref_aft_chords * chord  # m, reference point aft of the c.m.

    def coefficients(self, alpha: float, d_s: float, qhat: float, h_over_b: float) -> tuple[float, float, float]:
        """(CL, CD, Cm) at alpha (rad), stabilator d_s (rad), qhat = c q/(2V), h/b."""
        i, f = _bracket(self.alpha, alpha)
        a, b = self.rows[i], self.rows[i + 1]
        g = 1.0 - f
        cl0 = g * a[0] + f * b[0]
        cd0 = g * a[1] + f * b[1]
        cm0 = g * a[2] + f * b[2]
        cmq = g * a[3] + f * b[3]
        cmds = g * a[4] + f * b[4]
        clds = g * a[5] + f * b[5]
        cl_oge = cl0 + clds * d_s
        kcl, kcdi = self.ge.factors(h_over_b)
        CL = kcl * cl_oge + self.dCL
        CD = cd0 + self.dCD - (1.0 - kcdi) * self.K * cl_oge * cl_oge
        Cm = cm0 + cmds * d_s + cmq * qhat
        return CL, CD, Cm

    def forces(self, u: float, v: float, w: float, p: float, q: float, r: float, rho: float,
               h_over_b: float, d_s: float, d_a: float) -> tuple[float, ...]:
        """(Fx, Fy, Fz, Mx, My, Mz) in B (N, N m), then (V, alpha, beta, CL, CD)."""
        V = math.sqrt(u * u + v * v + w * w)
        Vc = V if self.v_min < V else self.v_min
        alpha = math.atan2(w, u) if self.v_min < V else 0.0
        beta = math.asin(max(-1.0, min(1.0, v / Vc))) if self.v_min < V else 0.0
        CL, CD, Cm = self.coefficients(alpha, d_s, self.c * q / (2.0 * Vc), h_over_b)
        qS = 0.5 * rho * V * V * self.S
        L, D, Y = qS * CL, qS * CD, qS * self.cy_b * beta
        sa, ca = math.sin(alpha), math.cos(alpha)
        if V > 0.0:
            dx, dy, dz = u / V, v / V, w / V
        else:
            dx, dy, dz = 1.0, 0.0, 0.0
        Fx = L * sa - D * dx
        Fy = -D * dy + Y
        Fz = -L * ca - D * dz
        hb = self.b / (2.0 * Vc)
        Mx = qS * self.b * (self.cl_b * beta + self.cl_p * hb * p + self.cl_da * d_a)
        My = qS * self.c * Cm + self.d_ref * Fz  # transfer from the table's reference to the c.m.
        Mz = qS * self.b * (self.cn_b * beta + self.cn_r * hb * r)
        return Fx, Fy, Fz, Mx, My, Mz, V, alpha, beta, CL, CD


class Engine:
    """Total thrust (N) against Mach and throttle, and its line in B (module docstring)."""

    def __init__(self, cfg) -> None:
        self.mach = _increasing(cfg.mach, "aircraft.engine.mach")
        self.t_max = list(cfg.thrust_max_n)
        self.t_ab = list(cfg.thrust_ab_n)
        self.t_mil = cfg.throttle_mil
        self.scale = cfg.thrust_scale
        self.x, self.z = cfg.nozzle_x_m, cfg.nozzle_z_m
        a = math.radians(cfg.thrust_angle_deg)
        self.cos_t, self.sin_t = math.cos(a), math.sin(a)
        self.a_sound = cfg.speed_of_sound_m_s

    def thrust(self, airspeed: float, throttle: float) -> float:
        """Total thrust (N) at airspeed (m/s) and throttle in [0, 1] (1 = full afterburner)."""
        i, f = _bracket(self.mach, airspeed / self.a_sound)
        tmax = (1.0 - f) * self.t_max[i] + f * self.t_max[i + 1]
        if throttle <= self.t_mil:
            return self.scale * tmax * max(throttle, 0.0) / self.t_mil
        tab = (1.0 - f) * self.t_ab[i] + f * self.t_ab[i + 1]
        return self.scale * (tmax + (min(throttle, 1.0) - self.t_mil) / (1.0 - self.t_mil) * (tab - tmax))

    def force_moment(self, T: float) -> tuple[float, float, float, float]:
        """(Fx, Fz, My) in B for thrust T along the thrust line through the nozzle point (Fy, Mx, Mz = 0)."""
        Fx, Fz = T * self.cos_t, -T * self.sin_t
        return Fx, Fz, self.z * Fx - self.x * Fz
