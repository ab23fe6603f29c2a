"""The aircraft model: its scenario section, and the compiled kernel's arrays built from it.

:class:`Aircraft` gathers the airframe (mass, inertia scaled with mass, reference geometry), the
aerodynamics and engine (:mod:`skijump.models.aero`), the gear legs (:mod:`skijump.models.gear`) and
the deck (:mod:`skijump.models.deck`) into one :class:`~.dynamics.AircraftKernel`, and evaluates the
right-hand side of eqs. (1)-(3) (:func:`~.dynamics.rhs`) for trim, analysis and tests. Controls:
normalized stick -1..1 (pitch +1 full aft = nose up) mapped to stabilator (trailing edge down +,
``stab_up_deg`` / ``stab_down_deg`` travel) and aileron (roll right +); throttle 0..1.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from skijump.errors import ConfigError
from skijump.models import gear as gear_mod
from skijump.models.aero import AERO_SPEC, ENGINE_SPEC, GROUND_EFFECT_SPEC, Aerodynamics, Engine
from skijump.models.aircraft import dynamics as dyn
from skijump.models.carrier_extrapolation import carrier_row, carrier_stages
from skijump.models.catalog import AIRCRAFT_TYPE
from skijump.models.deck import Deck
from skijump.models.states import CarrierState
from skijump.params import Number, Section, Text, Vector

SPEC = Section(
    "aircraft: airframe, engines, landing gear, aerodynamics of the selected type (data/aircraft/<type>/)",
    {
        "type": AIRCRAFT_TYPE,
        "mass_kg": Number("kg", 15000.0, 40000.0, doc="takeoff mass M (airframe + gear moving parts)"),
        "position": Text(default="long", doc="named takeoff position on the deck (deck.positions)"),
        "ref_mass_kg": Number("kg", 1000.0, 100000.0, doc="mass at which inertia_ref applies"),
        "inertia_ref_kg_m2": Vector(4, "kg*m^2", doc="Ixx, Iyy, Izz, Ixz at ref_mass (scaled with mass)"),
        "wing_area_m2": Number("m^2", 1.0, 500.0),
        "span_m": Number("m", 1.0, 100.0),
        "chord_m": Number("m", 0.1, 20.0, doc="mean aerodynamic chord"),
        "wing_ref_x_m": Number("m", -20.0, 20.0, doc="ground-effect reference point x_B"),
        "wing_ref_z_m": Number("m", -5.0, 5.0, doc="ground-effect reference point z_B"),
        "air_density_kg_m3": Number("kg/m^3", 0.5, 1.5),
        "gravity_m_s2": Number("m/s^2", 9.0, 10.5),
        "stab_up_deg": Number("deg", 0.0, 40.0, doc="stabilator trailing-edge-up travel (full aft stick)"),
        "stab_down_deg": Number("deg", 0.0, 40.0, doc="stabilator trailing-edge-down travel (full forward stick)"),
        "aileron_deg": Number("deg", 0.0, 40.0, doc="roll control travel (full lateral stick)"),
        "holdback_stiffness_n_m": Number("N/m", 1e4, 1e9, doc="restraint stiffness at each main wheel"),
        "holdback_damping_n_s_m": Number("N*s/m", 0.0, 1e8, doc="restraint damping at each main wheel"),
        "inner_step_s": Number("s", 1e-5, 0.01, doc="RK4 inner step (upper bound; dt is split evenly)"),
        "inner_step_airborne_s": Number("s", 1e-5, 0.01,
                                        doc="RK4 inner step once airborne (no tyre contact: stiffest mode the top-out stops)"),
        "engine": ENGINE_SPEC,
        "aero": AERO_SPEC,
        "ground_effect": GROUND_EFFECT_SPEC,
        "gear": gear_mod.SPEC,
    },
    data_file="aircraft/{aircraft}/airframe.yaml",
    selects={"aircraft": ("type",)},
)


class Controls(NamedTuple):
    """Control inputs held over a macro step."""

    throttle: float  # 0..1, 1 = full afterburner
    d_s: float  # stabilator, rad, trailing edge down +
    d_a: float  # aileron, rad, roll right +
    holdback: bool  # restraint engaged on the main wheels

    def array(self) -> np.ndarray:
        return np.array([self.throttle, self.d_s, self.d_a, 1.0 if self.holdback else 0.0])


class LegDiagnostics(NamedTuple):
    """One gear leg as the right-hand side saw it (SI; S frame for positions)."""

    stroke: float
    rate: float
    deflection: float  # tyre deflection, >= 0
    normal: float  # deck normal reaction, N
    friction: float  # along-deck friction, positive opposing forward rolling, N
    strut: float  # strut force, N
    contact: bool
    penetration: float  # signed (negative: clear of the deck by that much)
    on_deck: bool  # axle over the deck (not past the lip or the stern)
    contact_x: float
    contact_z: float
    axle: tuple[float, float, float]
    sdd: float  # stroke acceleration, m/s^2


class Diagnostics(NamedTuple):
    """Named view of the diagnostics array written by :func:`~.dynamics.rhs`."""

    V: float
    alpha: float
    beta: float
    CL: float
    CD: float
    thrust: float
    h_wing: float
    F_B: tuple[float, float, float]
    R_SB: np.ndarray
    R_IB: np.ndarray
    acc_S: tuple[float, float, float]
    domega: tuple[float, float, float]
    legs: tuple[LegDiagnostics, ...]

    @property
    def sdd(self) -> tuple[float, ...]:
        return tuple(leg.sdd for leg in self.legs)

    @classmethod
    def of(cls, d: np.ndarray, n_legs: int) -> Diagnostics:
        def vec(o: int) -> tuple[float, float, float]:
            return float(d[o]), float(d[o + 1]), float(d[o + 2])

        legs = []
        for i in range(n_legs):
            o = dyn.DG_LEGS + dyn.LD_WIDTH * i
            g = [float(v) for v in d[o:o + dyn.LD_WIDTH]]
            legs.append(LegDiagnostics(g[dyn.LD_STROKE], g[dyn.LD_RATE], g[dyn.LD_DEFLECTION], g[dyn.LD_NORMAL],
                                       g[dyn.LD_FRICTION], g[dyn.LD_STRUT], g[dyn.LD_CONTACT] != 0.0,
                                       g[dyn.LD_PENETRATION], g[dyn.LD_ON_DECK] != 0.0, g[dyn.LD_CONTACT_X],
                                       g[dyn.LD_CONTACT_Z], vec(o + dyn.LD_AXLE_X), g[dyn.LD_SDD]))
        return cls(float(d[dyn.DG_V]), float(d[dyn.DG_ALPHA]), float(d[dyn.DG_BETA]), float(d[dyn.DG_CL]),
                   float(d[dyn.DG_CD]), float(d[dyn.DG_THRUST]), float(d[dyn.DG_H_WING]), vec(dyn.DG_F_B),
                   d[dyn.DG_R_SB:dyn.DG_R_SB + 9].reshape(3, 3).copy(), d[dyn.DG_R_IB:dyn.DG_R_IB + 9].reshape(3, 3).copy(),
                   vec(dyn.DG_ACC_S), vec(dyn.DG_DOMEGA), tuple(legs))


def stage_at(c: CarrierState) -> np.ndarray:
    """The carrier stage row of state ``c`` (no extrapolation)."""
    return carrier_stages(carrier_row(c), 0.0, 1)[0]


class Aircraft:
    """Aircraft with its gear on a deck: parameters, kernel arrays and right-hand side."""

    def __init__(self, cfg, deck: Deck) -> None:
        self.cfg = cfg
        self.deck = deck
        self.gear = gear_mod.LandingGear.from_config(cfg.gear)
        self.n_legs = len(self.gear.legs)
        self.M = cfg.mass_kg
        if self.gear.unsprung_mass >= 0.2 * self.M:
            raise ConfigError("aircraft.gear", "unsprung masses exceed 20 % of the takeoff mass")
        k = cfg.mass_kg / cfg.ref_mass_kg
        Ixx, Iyy, Izz, Ixz = (k * v for v in cfg.inertia_ref_kg_m2)
        self.I = (Ixx, Iyy, Izz, Ixz)
        # inverse of [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]] (body-axis product of inertia Ixz)
        det = Ixx * Izz - Ixz * Ixz
        self.aero = Aerodynamics(cfg.aero, cfg.ground_effect, cfg.wing_area_m2, cfg.span_m, cfg.chord_m)
        self.engine = Engine(cfg.engine)
        self.g = cfg.gravity_m_s2
        self.span = cfg.span_m
        # the stick's travel, rad, in dyn.T_* order: stabilator up (full aft), down (full forward), aileron
        self.travel = np.array([math.radians(cfg.stab_up_deg), math.radians(cfg.stab_down_deg),
                                math.radians(cfg.aileron_deg)])
        self.k_hb = cfg.holdback_stiffness_n_m
        P = np.zeros(dyn.P_WIDTH)
        P[dyn.P_MASS] = self.M
        P[[dyn.P_IXX, dyn.P_IYY, dyn.P_IZZ, dyn.P_IXZ]] = self.I
        P[[dyn.P_J11, dyn.P_J22, dyn.P_J33, dyn.P_J13]] = Izz / det, 1.0 / Iyy, Ixx / det, Ixz / det
        P[dyn.P_RHO], P[dyn.P_G], P[dyn.P_SPAN] = cfg.air_density_kg_m3, self.g, self.span
        P[dyn.P_WING_X], P[dyn.P_WING_Z] = cfg.wing_ref_x_m, cfg.wing_ref_z_m
        P[dyn.P_K_HB], P[dyn.P_C_HB] = self.k_hb, cfg.holdback_damping_n_s_m
        self.kernel = dyn.AircraftKernel(P, self.aero.tables, self.engine.tables, self.gear.rows, deck.array)

    @property
    def main_legs(self) -> list[int]:
        """Indices of the main legs (they carry the holdback and time the deck exit)."""
        return [i for i, leg in enumerate(self.gear.legs) if leg.main]

    def anchors(self, x: float) -> np.ndarray:
        """Holdback anchor array with every main leg's anchor at x_S = x (nan on the other legs)."""
        a = np.full(self.n_legs, math.nan)
        a[self.main_legs] = x
        return a

    def surfaces(self, stick_pitch: float, stick_roll: float) -> tuple[float, float]:
        """Stabilator d_s (TE down +) and aileron d_a (roll right +), rad, from normalized stick."""
        return dyn.control_surfaces(self.travel, float(stick_pitch), float(stick_roll))

    def controls(self, throttle: float, stick_pitch: float, stick_roll: float, holdback: bool) -> Controls:
        d_s, d_a = self.surfaces(stick_pitch, stick_roll)
        return Controls(throttle, d_s, d_a, holdback)

    def evaluate(self, y, stage: np.ndarray, wind_I, controls: Controls,
                 anchors: np.ndarray | None = None) -> tuple[np.ndarray, Diagnostics]:
        """dy/dt and the diagnostics for state ``y`` (``dynamics`` layout) at carrier stage ``stage``."""
        diag = np.empty(dyn.diagnostics_size(self.n_legs))
        dy = self.rhs_into(y, stage, wind_I, controls, anchors, diag)
        return dy, Diagnostics.of(diag, self.n_legs)

    def derivatives(self, y, stage: np.ndarray, wind_I, controls: Controls,
                    anchors: np.ndarray | None = None) -> np.ndarray:
        """dy/dt for state ``y`` at carrier stage ``stage`` (see :meth:`evaluate`)."""
        return self.rhs_into(y, stage, wind_I, controls, anchors, np.empty(0))

    def rhs_into(self, y, stage, wind_I, controls: Controls, anchors, diag) -> np.ndarray:
        """dy/dt (returned) with the diagnostics written into ``diag`` (an empty array: none)."""
        y = np.asarray(y, dtype=float)
        dy = np.empty_like(y)
        a = self.anchors(0.0) if anchors is None else np.asarray(anchors, dtype=float)
        dyn.rhs(self.kernel, y, stage, np.asarray(wind_I, dtype=float), controls.array(), a, dy,
                np.empty(dyn.work_size(self.n_legs)), diag)
        return dy
