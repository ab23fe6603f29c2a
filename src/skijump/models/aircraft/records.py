"""The aircraft's state records (``states.AircraftState``, ``states.GearState``) from the kernel's
state vector, carrier stage and diagnostics (the derived quantities in one compiled function)."""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel
from skijump.models.aircraft import dynamics as dyn
from skijump.models.carrier_extrapolation import C_OMEGA, C_POS, C_R, C_VEL
from skijump.models.states import AircraftState, GearLeg, GearState

# derived values written by derived(): positions and velocities in I, Euler angles, heights, path angle
(V_POS_I, V_VEL_I, V_EULER_S, V_EULER_I) = 0, 3, 6, 9
V_H_DECK, V_H_SEA, V_GAMMA, V_WIDTH = 12, 13, 14, 15


@kernel
def _euler(d, o):
    """(roll, pitch, yaw) z-y-x of the row-major rotation matrix at d[o:o+9] (|pitch| < 90 deg)."""
    theta = -math.asin(min(max(d[o + 6], -1.0), 1.0))
    return math.atan2(d[o + 7], d[o + 8]), theta, math.atan2(d[o + 3], d[o])


@kernel
def derived(y, st, diag, n_legs, out):
    """The record's derived values (V_* offsets, into ``out``) for state y at carrier stage st with
    diagnostics diag."""
    r0, r1, r2 = y[0], y[1], y[2]
    w0, w1, w2 = st[C_OMEGA], st[C_OMEGA + 1], st[C_OMEGA + 2]
    # v + omega_S x r, in S
    u0 = y[3] + (w1 * r2 - w2 * r1)
    u1 = y[4] + (w2 * r0 - w0 * r2)
    u2 = y[5] + (w0 * r1 - w1 * r0)
    for i in range(3):  # R_IS = R_SI^T
        out[V_POS_I + i] = st[C_POS + i] + st[C_R + i] * r0 + st[C_R + 3 + i] * r1 + st[C_R + 6 + i] * r2
        out[V_VEL_I + i] = st[C_VEL + i] + st[C_R + i] * u0 + st[C_R + 3 + i] * u1 + st[C_R + 6 + i] * u2
    out[V_EULER_S], out[V_EULER_S + 1], out[V_EULER_S + 2] = _euler(diag, dyn.DG_R_SB)
    out[V_EULER_I], out[V_EULER_I + 1], out[V_EULER_I + 2] = _euler(diag, dyn.DG_R_IB)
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


def aircraft_state(t: float, phase: str, y: np.ndarray, stage: np.ndarray, diag: np.ndarray, n_legs: int,
                   weight: float, ready: bool) -> AircraftState:
    """The aircraft's record at t (``weight`` = M g, N, for the load factor)."""
    v = np.empty(V_WIDTH)
    derived(y, stage, diag, n_legs, v)
    s = y[0:13].copy()  # position, velocity, quaternion, omega_B: one copy, its parts viewed
    d = diag.item
    # positional, in AircraftState's field order (t, phase, position_S, velocity_S, euler_S, position_I,
    # velocity_I, euler_I, omega_B, airspeed, alpha, beta, flight_path, load_factor, heights, ready)
    return AircraftState(
        t, phase, s[0:3], s[3:6], v[V_EULER_S:V_EULER_S + 3], v[V_POS_I:V_POS_I + 3], v[V_VEL_I:V_VEL_I + 3],
        v[V_EULER_I:V_EULER_I + 3], s[10:13], d(dyn.DG_V), d(dyn.DG_ALPHA), d(dyn.DG_BETA), v.item(V_GAMMA),
        -d(dyn.DG_F_B + 2) / weight, v.item(V_H_DECK), v.item(V_H_SEA), ready,
    )


def gear_state(t: float, diag: np.ndarray, names: tuple[str, ...]) -> GearState:
    """The gear's record at t, legs ``names`` in the model's order."""
    legs = []
    for i, name in enumerate(names):
        g = diag[dyn.DG_LEGS + dyn.LD_WIDTH * i:dyn.DG_LEGS + dyn.LD_WIDTH * (i + 1)].tolist()
        legs.append(GearLeg(name, g[dyn.LD_STROKE], g[dyn.LD_RATE], g[dyn.LD_DEFLECTION], g[dyn.LD_NORMAL],
                            g[dyn.LD_FRICTION], g[dyn.LD_STRUT], g[dyn.LD_CONTACT] != 0.0))
    return GearState(t, tuple(legs))
