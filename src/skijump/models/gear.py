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

The tyre's curve passes through its rating (rated load F_r at the rated deflection delta_r, a fraction of
the section height: Type VII aircraft tyres are rated at 32-35 %); n_t > 1 gives the stiffening shape of
measured aircraft-tyre load-deflection curves; past delta_b (the carcass pinched on the rim flange) the
curve continues with its slope plus the rim's much stiffer contact k_rim, so the force stays continuous.

Tyre (point contact against the local deck surface; datasheet section 2)::

    N   = max(0, F_t(delta) + c_t delta_dot)   delta = deck penetration of the undeformed tyre disc
    F_t = F_r (delta / delta_r)^n_t                             delta <= delta_b   (load-deflection curve)
        = F_t(delta_b) + [k_b + k_rim] (delta - delta_b)       delta >  delta_b   (bottomed on the rim)
                                                                k_b = dF_t/d delta at delta_b
    f_r = -mu_r N tanh(v_t / v_r)            rolling friction along the deck tangent
    f_y = -mu_y N tanh(v_y / v_y0)           lateral (cornering) friction, smoothed Coulomb

Leg: the strut axis ``e`` (unit, body frame B, pointing from the strut toward the axle, i.e. the
extension direction), the axle at full extension ``g_ext`` (B, m), the unsprung mass at the axle
(the paper's G_i, section 3.4). Axle at stroke s: ``g = g_ext - s e``.

Units SI; frames: strut quantities are scalars along ``e``; tyre quantities in the deck contact
frame D_i (normal, tangent, lateral). Parameters: the aircraft folder's ``gear.yaml`` (the legs: name,
unit, role, side) and one ``gear_<unit>.yaml`` per unit (e.g. ``data/aircraft/su33/gear_nose.yaml``,
``gear_main.yaml``; tags DOC/REC/EST as in the datasheet); :class:`GearSpec`.

Compiled core: a leg is one row of floats (:func:`leg_row`, columns named by the ``L_*`` indices);
the formulas above are the compiled functions ``strut_*`` and ``tyre_*`` (:mod:`skijump.compiled`),
which both the aircraft kernel and the :class:`Strut` / :class:`Tyre` objects call.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from skijump.compiled import kernel
from skijump.errors import ConfigError
from skijump.params import Choice, Config, ListOf, Number, Section, Text, data_name, data_path
from skijump.yamlsafe import short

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
    "tyre_rated_load_n": Number("N", 1e3, 1e7, doc="rated load F_r of the tyre (of the pair, twin wheels lumped)"),
    "tyre_rated_deflection_m": Number("m", 0.005, 0.5, doc="deflection delta_r at the rated load"),
    "tyre_curve_exponent": Number("-", 1.0, 2.0, doc="exponent n_t of the load-deflection curve"),
    "tyre_bottoming_m": Number("m", 0.01, 1.0, doc="deflection delta_b at which the tyre bottoms on the rim"),
    "rim_stiffness_n_m": Number("N/m", 1e5, 1e10, doc="added stiffness k_rim once bottomed"),
    "tyre_damping_n_s_m": Number("N*s/m", 0.0, 1e6, doc="radial damping c_t"),
    "rolling_friction": Number("-", 0.0, 0.2, doc="rolling-resistance coefficient mu_r"),
    "rolling_velocity_m_s": Number("m/s", 1e-4, 1.0, doc="smoothing speed v_r of the rolling friction"),
    "side_friction": Number("-", 0.0, 1.5, doc="lateral friction coefficient mu_y"),
    "side_velocity_m_s": Number("m/s", 1e-4, 1.0, doc="smoothing speed v_y0 of the lateral friction"),
}

ROLES = ("nose", "main", "tail")
"""What a leg is for: ``main`` legs carry the holdback restraint and time the deck exit (the trim and
the summary's ``*_main`` columns); ``nose`` legs give the summary's ``*_nose`` columns; ``tail`` legs
neither. An aircraft needs at least one main leg and one other."""
SIDES = {"centre": 0.0, "right": 1.0, "left": -1.0}
PAIR = "pair"  # side of a mirrored pair: legs right_<name> (y_B = +axle_y_m) and left_<name> (-axle_y_m)
MAX_LEGS = 16

LEG_SPEC = Section("gear leg unit (strut + tyre): aircraft/<type>/gear_<unit>.yaml", LEG_FIELDS)
LEG_ENTRY = Section("one entry of gear.legs", {
    "name": Text(max_len=40, doc="leg name (a letter, then letters, digits, '_'); with side pair the prefix-less name"),
    "unit": Text(max_len=40, doc="the leg's strut and tyre: data file gear_<unit>.yaml of the aircraft folder"),
    "role": Choice(ROLES, doc="nose, main or tail (ROLES)"),
    "side": Choice((*SIDES, PAIR), default="centre",
                   doc="centre (y_B = 0), right (+axle_y_m), left (-axle_y_m), or pair: right_<name>, left_<name>"),
    "axle_x_m": Number("m", -20.0, 20.0, default=None, doc="axle x_B at full extension, instead of the unit's"),
})
LEGS_SPEC = Section("gear legs", {"legs": ListOf(LEG_ENTRY, min_len=1, max_len=MAX_LEGS)},
                    data_file="aircraft/{aircraft}/gear.yaml")


class GearSpec(Section):
    """The landing gear: ``legs`` (data file ``gear.yaml``: name, unit, role, side, optional axle x; a
    mirrored pair written once with ``side: pair``) and ``units``, the strut and tyre of each unit the
    legs name (data file ``gear_<unit>.yaml``; a scenario's ``units.<unit>.<field>`` overrides it).

    Validated, ``legs`` holds one entry per leg (pairs expanded, side centre/right/left) in the
    aircraft's order, the order of every gear record, history and figure."""

    def validate(self, value: Any, path: str) -> Config:
        value = {} if value is None else value
        if not isinstance(value, Mapping):
            raise ConfigError(path, f"{short(repr(value))} is not a mapping; expected {self.describe()}")
        for key in value:
            if key not in ("legs", "units"):
                raise ConfigError(f"{path}.{short(str(key))}", "unknown key; allowed keys here: legs, units")
        raw = value.get("legs")
        if isinstance(raw, list | tuple):  # an unset axle_x_m may be written null (a dumped scenario)
            raw = [{k: v for k, v in e.items() if v is not None} if isinstance(e, Mapping) else e for e in raw]
        entries = LEGS_SPEC.validate({} if raw is None else {"legs": raw}, path).legs
        legs = _expand(entries, path)
        roles = [leg.role for leg, _ in legs]
        if "main" not in roles or all(r == "main" for r in roles):
            raise ConfigError(f"{path}.legs", f"roles {roles}: an aircraft needs at least one main leg (holdback, "
                              "deck exit) and one other (nose or tail)")
        units = _units(entries, value.get("units"), path)
        for leg, p in legs:
            if leg.side == "centre" and units[leg.unit].axle_y_m != 0.0:
                raise ConfigError(f"{p}.side", f"leg {leg.name!r} is on the centreline but its unit's axle_y_m "
                                  f"is {units[leg.unit].axle_y_m:g} m; give side right, left or pair")
        return Config({"legs": tuple(leg for leg, _ in legs), "units": Config(units, f"{path}.units")}, path)


def _expand(entries: tuple[Config, ...], path: str) -> list[tuple[Config, str]]:
    """(leg, path of its entry) of every leg, pairs expanded into right_<name> and left_<name>."""
    legs: list[tuple[Config, str]] = []
    for i, e in enumerate(entries):
        p = f"{path}.legs[{i}]"
        for key in ("name", "unit"):
            if not e[key].isidentifier():
                raise ConfigError(f"{p}.{key}", f"{short(repr(e[key]))} is not a name (a letter, then letters, digits, '_')")
        sides = ("right", "left") if e.side == PAIR else (e.side,)
        for side in sides:
            name = f"{side}_{e.name}" if e.side == PAIR else e.name
            if any(leg.name == name for leg, _ in legs):
                raise ConfigError(f"{p}.name", f"leg name {name!r} is given twice; every leg needs its own name")
            legs.append((Config({**e.to_dict(), "name": name, "side": side}, p), p))
    return legs


def _units(entries: tuple[Config, ...], over: Any, path: str) -> dict[str, Config]:
    """The validated unit of each unit name the legs use: its data file ``gear_<unit>.yaml`` of the
    aircraft folder, overridden by ``over[unit]`` (the scenario's ``units``)."""
    names = list(dict.fromkeys(e.unit for e in entries))
    over = {} if over is None else over
    if not isinstance(over, Mapping):
        raise ConfigError(f"{path}.units", f"{short(repr(over))} is not a mapping of unit names to fields")
    for key in over:
        if key not in names:
            raise ConfigError(f"{path}.units.{short(str(key))}", f"no leg uses this unit; units: {', '.join(names)}")
    folder = data_name("aircraft/{aircraft}")
    out = {}
    for u in names:
        name = f"{folder}/gear_{u}.yaml"
        if not data_path(name).is_file():
            i = next(i for i, e in enumerate(entries) if e.unit == u)
            known = sorted(f.stem.removeprefix("gear_") for f in data_path(folder).glob("gear_*.yaml"))
            raise ConfigError(f"{path}.legs[{i}].unit", f"{u!r}: no data file {name}; units of this aircraft: "
                              + ", ".join(known))
        out[u] = Section(LEG_SPEC.doc, LEG_FIELDS, data_file=name).validate(over.get(u), f"{path}.units.{u}")
    return out


SPEC = GearSpec("landing gear: legs (gear.yaml) and their units (gear_<unit>.yaml)")


def leg_names(cfg) -> tuple[str, ...]:
    """The leg names of a validated gear config, in the aircraft's order."""
    return tuple(leg.name for leg in cfg.legs)


def leg_roles(cfg) -> dict[str, str]:
    """Leg name -> role (ROLES) of a validated gear config."""
    return {leg.name: leg.role for leg in cfg.legs}


# -- a leg as one row of floats (the compiled kernel's view) ------------------------------------------
(L_GX, L_GY, L_GZ, L_EX, L_EY, L_EZ, L_MASS, L_MAIN,
 L_S, L_A, L_P0, L_P0A, L_V0, L_N, L_C_COMP, L_C_REB, L_MU_S, L_MU_B, L_V_F, L_K_L, L_C_L,
 L_R, L_T_LOAD, L_T_DEFL, L_T_EXP, L_T_BOTTOM, L_K_RIM, L_C_T, L_MU_R, L_V_R, L_MU_Y, L_V_Y) = range(32)
LEG_WIDTH = 32


def leg_row(cfg, side: float, main: bool, axle_x: float | None = None) -> np.ndarray:
    """The row of one leg from its unit's validated config; ``side`` +1 right, -1 left, 0 on the
    centreline; ``axle_x`` (m) the axle x_B instead of the unit's."""
    if cfg.gas_volume_m3 <= cfg.air_area_m2 * cfg.stroke_m:
        raise ConfigError("gas_volume_m3", f"{cfg.gas_volume_m3:g} m^3 must exceed A_a*S = "
                          f"{cfg.air_area_m2 * cfg.stroke_m:g} m^3")
    if cfg.tyre_bottoming_m <= cfg.tyre_rated_deflection_m:
        raise ConfigError("tyre_bottoming_m", f"{cfg.tyre_bottoming_m:g} m must exceed the rated deflection "
                          f"{cfg.tyre_rated_deflection_m:g} m")
    rake = math.radians(cfg.rake_deg)
    oil = cfg.oil_density_kg_m3 * cfg.oil_area_m2**3
    cdo = cfg.discharge_coeff * cfg.orifice_area_m2
    row = np.empty(LEG_WIDTH)
    row[[L_GX, L_GY, L_GZ]] = cfg.axle_x_m if axle_x is None else axle_x, side * cfg.axle_y_m, cfg.axle_z_m
    row[[L_EX, L_EY, L_EZ]] = math.sin(rake), 0.0, math.cos(rake)
    row[L_MASS], row[L_MAIN] = cfg.unsprung_mass_kg, 1.0 if main else 0.0
    row[L_S], row[L_A], row[L_P0], row[L_V0], row[L_N] = (cfg.stroke_m, cfg.air_area_m2, cfg.preload_pa,
                                                          cfg.gas_volume_m3, cfg.polytropic_n)
    row[L_P0A] = cfg.preload_pa * cfg.air_area_m2
    row[L_C_COMP] = oil / (2.0 * cdo**2)
    row[L_C_REB] = oil / (2.0 * (cdo * cfg.rebound_area_ratio) ** 2)
    row[L_MU_S], row[L_MU_B], row[L_V_F] = cfg.seal_friction, cfg.bearing_friction, cfg.friction_velocity_m_s
    row[L_K_L], row[L_C_L] = cfg.stop_stiffness_n_m, cfg.stop_damping_n_s_m
    row[L_R], row[L_C_T] = cfg.tyre_radius_m, cfg.tyre_damping_n_s_m
    row[L_T_LOAD], row[L_T_DEFL], row[L_T_EXP] = cfg.tyre_rated_load_n, cfg.tyre_rated_deflection_m, cfg.tyre_curve_exponent
    row[L_T_BOTTOM], row[L_K_RIM] = cfg.tyre_bottoming_m, cfg.rim_stiffness_n_m
    row[L_MU_R], row[L_V_R] = cfg.rolling_friction, cfg.rolling_velocity_m_s
    row[L_MU_Y], row[L_V_Y] = cfg.side_friction, cfg.side_velocity_m_s
    return row


# -- compiled formulas (module docstring) --------------------------------------------------------------


@kernel
def strut_air(L, s):
    """Polytropic air-spring force (N) at stroke s (clamped below 99.9 % gas compression)."""
    V = max(L[L_V0] - L[L_A] * s, 1e-3 * L[L_V0])
    return L[L_P0A] * (L[L_V0] / V) ** L[L_N]


@kernel
def strut_oil(L, sdot):
    c = L[L_C_COMP] if sdot >= 0.0 else L[L_C_REB]
    return c * sdot * abs(sdot)


@kernel
def strut_friction(L, air, sdot, side_load):
    """Seal and bearing friction for air-spring force ``air`` (N, > 0) and side load (N)."""
    return (L[L_MU_S] * air + L[L_MU_B] * abs(side_load)) * math.tanh(sdot / L[L_V_F])


@kernel
def strut_limit(L, s, sdot):
    if s > L[L_S]:
        return L[L_K_L] * (s - L[L_S]) + L[L_C_L] * sdot
    if s < 0.0:
        return L[L_K_L] * s + L[L_C_L] * sdot
    return 0.0


@kernel
def strut_force(L, s, sdot, side_load):
    """Total strut force F_s (N), positive resisting compression."""
    air = strut_air(L, s)
    return air + strut_oil(L, sdot) + strut_friction(L, air, sdot, side_load) + strut_limit(L, s, sdot)


@kernel
def tyre_spring(L, deflection):
    """Static tyre force F_t (N) at deflection (m, > 0): the load-deflection curve, bottoming included."""
    F_r, d_r, n, d_b = L[L_T_LOAD], L[L_T_DEFL], L[L_T_EXP], L[L_T_BOTTOM]
    if deflection <= d_b:
        return F_r * (deflection / d_r) ** n
    F_b = F_r * (d_b / d_r) ** n
    return F_b + (n * F_b / d_b + L[L_K_RIM]) * (deflection - d_b)


@kernel
def tyre_normal(L, deflection, deflection_rate):
    """N (N, >= 0) from deflection (m) and its rate (m/s); 0 when clear of the deck."""
    if deflection <= 0.0:
        return 0.0
    N = tyre_spring(L, deflection) + L[L_C_T] * deflection_rate
    return N if N > 0.0 else 0.0


@kernel
def tyre_rolling(L, normal, v_tangent):
    """Along-deck friction (N, along the tangent toward the bow) opposing the rolling speed."""
    return -L[L_MU_R] * normal * math.tanh(v_tangent / L[L_V_R])


@kernel
def tyre_side(L, normal, v_side):
    return -L[L_MU_Y] * normal * math.tanh(v_side / L[L_V_Y])


# -- objects over the rows (analysis, tests, trim) -----------------------------------------------------


class Strut:
    """Oleo-pneumatic strut of one leg row: force along its axis from stroke, rate and side load."""

    def __init__(self, row: np.ndarray) -> None:
        self.row = row
        self.S, self.A, self.p0, self.V0, self.n = (float(row[i]) for i in (L_S, L_A, L_P0, L_V0, L_N))
        self.p0A = float(row[L_P0A])
        self.k_l, self.c_l = float(row[L_K_L]), float(row[L_C_L])

    def air_force(self, s: float) -> float:
        return float(strut_air(self.row, s))

    def oil_force(self, sdot: float) -> float:
        return float(strut_oil(self.row, sdot))

    def friction_force(self, s: float, sdot: float, side_load: float) -> float:
        return float(strut_friction(self.row, strut_air(self.row, s), sdot, side_load))

    def limit_force(self, s: float, sdot: float) -> float:
        return float(strut_limit(self.row, s, sdot))

    def force(self, s: float, sdot: float, side_load: float = 0.0) -> float:
        """Total strut force F_s (N), positive resisting compression."""
        return float(strut_force(self.row, s, sdot, side_load))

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
    """Tyre of one leg row: radial spring-damper at the deck contact, rolling and lateral friction."""

    def __init__(self, row: np.ndarray) -> None:
        self.row = row
        self.r, self.c = float(row[L_R]), float(row[L_C_T])
        self.rated_load, self.rated_deflection = float(row[L_T_LOAD]), float(row[L_T_DEFL])
        self.n, self.bottoming, self.k_rim = float(row[L_T_EXP]), float(row[L_T_BOTTOM]), float(row[L_K_RIM])

    def spring_force(self, deflection: float) -> float:
        """Static force F_t (N) at deflection (m); 0 when clear."""
        return float(tyre_spring(self.row, deflection)) if deflection > 0.0 else 0.0

    def spring_energy(self, deflection: float) -> float:
        """Work (J) stored from contact to ``deflection`` (m): the integral of the curve F_t."""
        if deflection <= 0.0:
            return 0.0
        F_r, d_r, n, d_b = self.rated_load, self.rated_deflection, self.n, self.bottoming
        d = min(deflection, d_b)
        e = F_r * d_r / (n + 1.0) * (d / d_r) ** (n + 1.0)
        if deflection > d_b:
            x = deflection - d_b
            F_b = F_r * (d_b / d_r) ** n
            e += F_b * x + 0.5 * (n * F_b / d_b + self.k_rim) * x * x
        return e

    def normal_force(self, deflection: float, deflection_rate: float) -> float:
        return float(tyre_normal(self.row, deflection, deflection_rate))

    def rolling_force(self, normal: float, v_tangent: float) -> float:
        return float(tyre_rolling(self.row, normal, v_tangent))

    def side_force(self, normal: float, v_side: float) -> float:
        return float(tyre_side(self.row, normal, v_side))


class Leg:
    """One gear leg: strut axis and axle position in B, unsprung mass, strut and tyre."""

    def __init__(self, name: str, cfg, side: float, main: bool, axle_x: float | None = None) -> None:
        self.name = name
        self.row = leg_row(cfg, side, main, axle_x)
        self.gx, self.gy, self.gz = (float(self.row[i]) for i in (L_GX, L_GY, L_GZ))
        self.ex, self.ey, self.ez = (float(self.row[i]) for i in (L_EX, L_EY, L_EZ))
        self.m = float(self.row[L_MASS])
        self.main = main
        self.strut = Strut(self.row)
        self.tyre = Tyre(self.row)

    def axle(self, s: float) -> tuple[float, float, float]:
        """Axle position in B (m) at stroke s."""
        return (self.gx - s * self.ex, self.gy - s * self.ey, self.gz - s * self.ez)


class LandingGear:
    """The legs in the aircraft's order (``gear.yaml``; the Su-33's: nose, right main, left main, the
    paper's i = 1, 2, 3); ``rows`` stacks their rows."""

    def __init__(self, legs: tuple[Leg, ...]) -> None:
        self.legs = legs
        self.names = tuple(leg.name for leg in legs)
        self.rows = np.ascontiguousarray(np.vstack([leg.row for leg in legs]))

    @classmethod
    def from_config(cls, cfg) -> LandingGear:
        return cls(tuple(Leg(leg.name, cfg.units[leg.unit], SIDES[leg.side], leg.role == "main", leg.axle_x_m)
                         for leg in cfg.legs))

    @property
    def unsprung_mass(self) -> float:
        return sum(leg.m for leg in self.legs)
