"""The aircraft's state records (``states.AircraftState``, ``states.GearState``) from the kernel's
state vector, carrier stage and diagnostics (the derived quantities in one compiled function)."""

from __future__ import annotations

import math
from itertools import repeat

import numpy as np

from skijump.compiled import kernel
from skijump.models.aircraft import dynamics as dyn
from skijump.models.carrier_extrapolation import C_OMEGA, C_POS, C_R, C_VEL
from skijump.models.states import AircraftState, GearLeg, GearState

# the record's numbers written by values(), in AircraftState's order: position, velocity and Euler
# angles relative to S, position, velocity and Euler angles in I, omega_B, then the scalars
(V_POS_S, V_VEL_S, V_EULER_S, V_POS_I, V_VEL_I, V_EULER_I, V_OMEGA_B) = 0, 3, 6, 9, 12, 15, 18
V_AIRSPEED, V_ALPHA, V_BETA, V_GAMMA, V_LOAD, V_H_DECK, V_H_SEA, V_WIDTH = 21, 22, 23, 24, 25, 26, 27, 28


@kernel
def _euler(d, o):
    """(roll, pitch, yaw) z-y-x of the row-major rotation matrix at d[o:o+9] (|pitch| < 90 deg)."""
    theta = -math.asin(min(max(d[o + 6], -1.0), 1.0))
    return math.atan2(d[o + 7], d[o + 8]), theta, math.atan2(d[o + 3], d[o])


@kernel
def values(y, st, diag, n_legs, weight, out):
    """The record's numbers (V_* offsets, into ``out``) for state y at carrier stage st with
    diagnostics diag (``weight`` = M g, N, for the load factor)."""
    r0, r1, r2 = y[0], y[1], y[2]
    w0, w1, w2 = st[C_OMEGA], st[C_OMEGA + 1], st[C_OMEGA + 2]
    # v + omega_S x r, in S
    u0 = y[3] + (w1 * r2 - w2 * r1)
    u1 = y[4] + (w2 * r0 - w0 * r2)
    u2 = y[5] + (w0 * r1 - w1 * r0)
    for i in range(3):  # R_IS = R_SI^T
        out[V_POS_S + i] = y[i]
        out[V_VEL_S + i] = y[3 + i]
        out[V_OMEGA_B + i] = y[10 + i]
        out[V_POS_I + i] = st[C_POS + i] + st[C_R + i] * r0 + st[C_R + 3 + i] * r1 + st[C_R + 6 + i] * r2
        out[V_VEL_I + i] = st[C_VEL + i] + st[C_R + i] * u0 + st[C_R + 3 + i] * u1 + st[C_R + 6 + i] * u2
    out[V_EULER_S], out[V_EULER_S + 1], out[V_EULER_S + 2] = _euler(diag, dyn.DG_R_SB)
    out[V_EULER_I], out[V_EULER_I + 1], out[V_EULER_I + 2] = _euler(diag, dyn.DG_R_IB)
    out[V_AIRSPEED], out[V_ALPHA], out[V_BETA] = diag[dyn.DG_V], diag[dyn.DG_ALPHA], diag[dyn.DG_BETA]
    out[V_LOAD] = -diag[dyn.DG_F_B + 2] / weight
    h_deck = math.inf
    for i in range(n_legs):  # lowest wheel over the deck: the largest penetration
        o = dyn.DG_LEGS + dyn.LD_WIDTH * i
        if diag[o + dyn.LD_ON_DECK] != 0.0:
            h_deck = min(h_deck, -diag[o + dyn.LD_PENETRATION])
    out[V_H_DECK] = h_deck if h_deck < math.inf else math.nan
    out[V_H_SEA] = -out[V_POS_I + 2]
    vx, vy, vz = out[V_VEL_I], out[V_VEL_I + 1], out[V_VEL_I + 2]
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    out[V_GAMMA] = math.atan2(-vz, math.hypot(vx, vy)) if speed > 1e-9 else 0.0


assert AircraftState._fields[2:9] == ("position_S", "velocity_S", "euler_S", "position_I", "velocity_I", "euler_I",
                                      "omega_B")  # the V_* vectors' order
assert AircraftState._fields[9:16] == ("airspeed", "alpha", "beta", "flight_path", "load_factor", "height_above_deck",
                                       "height_above_sea")  # the V_* scalars' order


def aircraft_state(t: float, phase: str, v: list[float], ready: bool) -> AircraftState:
    """The aircraft's record at t from its numbers ``v`` (:func:`values`' output as a list); its
    vectors are tuples of floats."""
    w = tuple(v)
    return AircraftState._make((t, phase, w[0:3], w[3:6], w[6:9], w[9:12], w[12:15], w[15:18], w[18:21], *w[21:V_WIDTH],
                                ready))


_NEW = tuple.__new__  # a record from its fields in one C call (a named tuple's constructor is a Python function)
_NONZERO = (0.0).__ne__


def gear_state(t: float, diag: np.ndarray, names: tuple[str, ...]) -> GearState:
    """The gear's record at t, legs ``names`` in the model's order (each leg's fields taken across
    the legs by column, no Python call per leg)."""
    w = dyn.LD_WIDTH
    g = diag[dyn.DG_LEGS:dyn.DG_LEGS + w * len(names)].tolist()
    columns = zip(names, g[dyn.LD_STROKE::w], g[dyn.LD_RATE::w], g[dyn.LD_DEFLECTION::w], g[dyn.LD_NORMAL::w],
                  g[dyn.LD_FRICTION::w], g[dyn.LD_STRUT::w], map(_NONZERO, g[dyn.LD_CONTACT::w]))  # GearLeg's order
    return GearState(t, tuple(map(_NEW, repeat(GearLeg), columns)))
