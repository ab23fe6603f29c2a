"""Time stepping of the aircraft over one macro step: RK4 inner steps, phase crossings (compiled).

Classical RK4 with a fixed inner step h = dt / n inside each macro step dt (the caller picks n from
``inner_step_s``, or ``inner_step_airborne_s`` once airborne); the carrier at the RK4 stages comes
from :func:`~skijump.models.carrier_extrapolation.carrier_stages` (constant linear and angular
acceleration over the step); wind, controls and holdback anchors are held. The quaternion is
renormalized after each inner step.

Phase crossings are timed on the main axles (legs with ``L_MAIN``), the gear that carries ~90 % of
the weight: deck_run -> ramp when the rearmost main axle passes the ramp entry, ramp -> airborne
when it passes the lip; the crossing time and the speed relative to the deck are interpolated
linearly within the inner step.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel
from skijump.models.aircraft.dynamics import rhs, work_size
from skijump.models.carrier_extrapolation import C_POS, C_R, carrier_stages
from skijump.models.deck import D_ENTRY_X, D_LIP_X
from skijump.models.frames import quat_rows
from skijump.models.gear import L_EX, L_EY, L_EZ, L_GX, L_GY, L_GZ, L_MAIN, L_R

# phase codes: the index into skijump.models.states.PHASES
HOLDBACK, DECK_RUN, RAMP, AIRBORNE = 0, 1, 2, 3
# crossing records written by advance(): [time s, speed relative to the deck m/s], nan if none
CROSS_ENTRY, CROSS_EXIT = 0, 1


@kernel
def rk4_step(K, y, h, s0, sh, s1, wind, u_ctl, anchors, k1, k2, k3, k4, tmp, work, nodiag):
    """One classical RK4 step of the aircraft from ``y`` (returns the new state array); stage rows
    at the start, midpoint and end of the step."""
    hh = 0.5 * h
    rhs(K, y, s0, wind, u_ctl, anchors, k1, work, nodiag)
    for i in range(y.shape[0]):
        tmp[i] = y[i] + hh * k1[i]
    rhs(K, tmp, sh, wind, u_ctl, anchors, k2, work, nodiag)
    for i in range(y.shape[0]):
        tmp[i] = y[i] + hh * k2[i]
    rhs(K, tmp, sh, wind, u_ctl, anchors, k3, work, nodiag)
    for i in range(y.shape[0]):
        tmp[i] = y[i] + h * k3[i]
    rhs(K, tmp, s1, wind, u_ctl, anchors, k4, work, nodiag)
    h6 = h / 6.0
    out = np.empty_like(y)
    for i in range(y.shape[0]):
        out[i] = y[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])
    return out


@kernel
def normalize_quaternion(y):
    n = 1.0 / math.sqrt(y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9])
    for k in range(6, 10):
        y[k] *= n


@kernel
def axles(K, y, st):
    """(x_S of the rearmost main axle, lowest wheel bottom above the mean sea surface, m) for state
    ``y`` at carrier stage ``st``."""
    legs = K.legs
    n = legs.shape[0]
    b = quat_rows(y[6], y[7], y[8], y[9])
    rows = np.empty(9)
    for i in range(3):
        for j in range(3):
            rows[3 * i + j] = st[C_R + 3 * i] * b[j] + st[C_R + 3 * i + 1] * b[3 + j] + st[C_R + 3 * i + 2] * b[6 + j]
    x_main = math.inf
    low = math.inf
    for i in range(n):
        L = legs[i]
        s = y[13 + i]
        gx, gy, gz = L[L_GX] - s * L[L_EX], L[L_GY] - s * L[L_EY], L[L_GZ] - s * L[L_EZ]
        ax_ = y[0] + rows[0] * gx + rows[1] * gy + rows[2] * gz
        ay_ = y[1] + rows[3] * gx + rows[4] * gy + rows[5] * gz
        az_ = y[2] + rows[6] * gx + rows[7] * gy + rows[8] * gz
        if L[L_MAIN] != 0.0:
            x_main = min(x_main, ax_)
        zI = st[C_POS + 2] + st[C_R + 2] * ax_ + st[C_R + 5] * ay_ + st[C_R + 8] * az_
        low = min(low, -zI - L[L_R])
    return x_main, low


@kernel
def _speed_between(y0, y1, fr):
    vx = y0[3] + fr * (y1[3] - y0[3])
    vy = y0[4] + fr * (y1[4] - y0[4])
    vz = y0[5] + fr * (y1[5] - y0[5])
    return math.sqrt(vx * vx + vy * vy + vz * vz)


@kernel
def advance(K, y, t, dt, n, carrier, wind, u_ctl, anchors, phase, diag, crossings, last_stage):
    """Integrate ``y`` (in place) from t to t + dt in n RK4 steps, the carrier from its input row
    ``carrier``. Returns (new phase code, lowest wheel above the sea at t + dt); writes the
    diagnostics at t + dt into ``diag``, the crossings found (CROSS_*) into ``crossings`` and the
    carrier stage at t + dt into ``last_stage``."""
    h = dt / n
    stages = carrier_stages(carrier, dt, 2 * n)
    m = y.shape[0]
    k1, k2, k3, k4, tmp = np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    work = np.empty(work_size(K.legs.shape[0]))
    nodiag = np.empty(0)
    crossings[:, :] = math.nan
    D = K.deck
    y0 = y
    y = y0.copy()
    x_prev, _ = axles(K, y, stages[0])
    for j in range(n):
        y_new = rk4_step(K, y, h, stages[2 * j], stages[2 * j + 1], stages[2 * j + 2], wind, u_ctl, anchors,
                         k1, k2, k3, k4, tmp, work, nodiag)
        normalize_quaternion(y_new)
        t0 = t + j * h
        if phase in (DECK_RUN, RAMP):
            xm, _ = axles(K, y_new, stages[2 * j + 2])
            if phase == DECK_RUN and xm >= D[D_ENTRY_X] > x_prev:
                fr = (D[D_ENTRY_X] - x_prev) / (xm - x_prev)
                phase = RAMP
                crossings[CROSS_ENTRY, 0] = t0 + fr * h
                crossings[CROSS_ENTRY, 1] = _speed_between(y, y_new, fr)
            if phase == RAMP and xm >= D[D_LIP_X] > x_prev:
                fr = (D[D_LIP_X] - x_prev) / (xm - x_prev)
                phase = AIRBORNE
                crossings[CROSS_EXIT, 0] = t0 + fr * h
                crossings[CROSS_EXIT, 1] = _speed_between(y, y_new, fr)
            x_prev = xm
        y = y_new
    last = stages[2 * n]
    last_stage[:] = last
    rhs(K, y, last, wind, u_ctl, anchors, k1, work, diag)
    _, low = axles(K, y, last)
    y0[:] = y
    return phase, low
