"""The carrier's motion over one macro step, extrapolated from its state at the step's start.

Over t_k <= t_k + tau <= t_k + dt the carrier is extrapolated from its state at t_k
(``CarrierState``) with constant linear and angular acceleration::

    R_IS(tau) = R_IS(0) Exp(phi(tau)),   phi = omega_S tau + domega_S tau^2 / 2   (rotation vector in S(0))
    omega_S(tau) = omega_S + domega_S tau,   v_I(tau) = v_I + a_I tau,   p_I(tau) = p_I + v_I tau + a_I tau^2/2

The coupling error is O(jerk dt^3): for ship motion (omega ~ 0.8 rad/s, pitch ~ 1 deg) below 1e-7 m
and 1e-8 rad per 10 ms step. The aircraft kernel evaluates the carrier at the RK4 stages
tau = j dt / n_half, j = 0..n_half.

A carrier state, and each stage, is one row of ``STAGE_WIDTH`` floats (entries at the ``C_*``
offsets): R_SI (9, row-major), omega_S (3), domega_S (3), then a_S = R_SI a_I at the stages but a_I
in the input row (3), v_I (3), p_I (3). Units SI; frames I (inertial) and S (carrier) as in
:mod:`skijump.models`.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel
from skijump.models.frames import euler_to_matrix
from skijump.models.states import CarrierState

C_R, C_OMEGA, C_DOMEGA, C_ACC, C_VEL, C_POS = 0, 9, 12, 15, 18, 21
STAGE_WIDTH = 24


def carrier_row(c: CarrierState | np.ndarray) -> np.ndarray:
    """The input row of a carrier state (a_I, not a_S, at ``C_ACC``); an array is returned as it
    is: a row, or the state's vectors (``MOTION_WIDTH`` floats, a node's view of the DeckState
    message), which the aircraft's macro step turns into its row (:func:`motion_row`)."""
    if isinstance(c, np.ndarray):
        return c
    row = np.empty(STAGE_WIDTH)
    _fill_row(np.asarray(c.R_IS, dtype=float), c.omega_S, c.omega_dot_S, c.acceleration_I, c.velocity_I,
              c.position_I, row)
    return row


# the order of a carrier state's vectors in ``motion``, the argument of motion_row: position,
# velocity and acceleration in I, Euler angles (roll, pitch, yaw), their rates, omega_S, domega_S
M_POS, M_VEL, M_ACC, M_EULER, M_RATE, M_OMEGA, M_DOMEGA = 0, 3, 6, 9, 12, 15, 18
MOTION_WIDTH = 21
assert MOTION_WIDTH != STAGE_WIDTH  # the macro step tells the two apart by their length


@kernel
def motion_row(motion):
    """The input row of a carrier state given as its vectors (``M_*`` offsets), ``R_IS`` rebuilt
    from the Euler angles as :func:`~skijump.models.frames.euler_to_matrix` rebuilds it."""
    R_IS = euler_to_matrix(motion[M_EULER], motion[M_EULER + 1], motion[M_EULER + 2])
    row = np.empty(STAGE_WIDTH)
    _fill_row(R_IS, motion[M_OMEGA:M_OMEGA + 3], motion[M_DOMEGA:M_DOMEGA + 3], motion[M_ACC:M_ACC + 3],
              motion[M_VEL:M_VEL + 3], motion[M_POS:M_POS + 3], row)
    return row


@kernel
def _fill_row(R_IS, omega, domega, acc, vel, pos, row):
    for i in range(3):
        for k in range(3):
            row[C_R + 3 * i + k] = R_IS[k, i]  # R_SI = R_IS^T
        row[C_OMEGA + i], row[C_DOMEGA + i] = omega[i], domega[i]
        row[C_ACC + i], row[C_VEL + i], row[C_POS + i] = acc[i], vel[i], pos[i]


@kernel
def carrier_stages(c, dt, n_half):
    """Stage rows at tau = j dt / n_half, j = 0..n_half, from the input row ``c`` (module docstring)."""
    out = np.empty((n_half + 1, STAGE_WIDTH))
    for j in range(n_half + 1):
        tau = dt * j / n_half
        # rotation vector of S(tau) relative to S(0), in S(0)
        px = c[C_OMEGA] * tau + 0.5 * c[C_DOMEGA] * tau * tau
        py = c[C_OMEGA + 1] * tau + 0.5 * c[C_DOMEGA + 1] * tau * tau
        pz = c[C_OMEGA + 2] * tau + 0.5 * c[C_DOMEGA + 2] * tau * tau
        th = math.sqrt(px * px + py * py + pz * pz)
        # E = Exp(phi) (Rodrigues), its entries as scalars (no matrix allocated per stage)
        e00, e01, e02, e10, e11, e12, e20, e21, e22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
        if th > 1e-12:
            kx, ky, kz = px / th, py / th, pz / th
            s, cth = math.sin(th), math.cos(th)
            v = 1.0 - cth
            e00, e01, e02 = cth + kx * kx * v, kx * ky * v - kz * s, kx * kz * v + ky * s
            e10, e11, e12 = ky * kx * v + kz * s, cth + ky * ky * v, ky * kz * v - kx * s
            e20, e21, e22 = kz * kx * v - ky * s, kz * ky * v + kx * s, cth + kz * kz * v
        row = out[j]
        # R_SI(tau) = E^T R_SI(0): row i of R_SI(tau) = sum_m E[m, i] R_SI(0)[m]
        for i in range(3):
            a0, a1, a2 = (e00, e10, e20) if i == 0 else ((e01, e11, e21) if i == 1 else (e02, e12, e22))
            for k in range(3):
                row[C_R + 3 * i + k] = a0 * c[C_R + k] + a1 * c[C_R + 3 + k] + a2 * c[C_R + 6 + k]
        for i in range(3):
            row[C_OMEGA + i] = c[C_OMEGA + i] + c[C_DOMEGA + i] * tau
            row[C_DOMEGA + i] = c[C_DOMEGA + i]
            row[C_VEL + i] = c[C_VEL + i] + c[C_ACC + i] * tau
            row[C_POS + i] = c[C_POS + i] + c[C_VEL + i] * tau + 0.5 * c[C_ACC + i] * tau * tau
        for i in range(3):
            row[C_ACC + i] = (row[C_R + 3 * i] * c[C_ACC] + row[C_R + 3 * i + 1] * c[C_ACC + 1]
                              + row[C_R + 3 * i + 2] * c[C_ACC + 2])
    return out
