"""Multi-body dynamics of the aircraft and its gear legs on the moving carrier (paper eqs. 1-3).

Bodies: the airframe (c.m. B, mass m_B, inertia I_B) and the moving parts of each gear leg (masses
m_Gi at the axles, each on a prismatic strut along a fixed body axis e_i; the paper's three legs are
nose, right main, left main). The carrier's motion is an input (a stage row of
:mod:`skijump.models.carrier_extrapolation`). Frames (``skijump.models``): I inertial, S carrier,
B body, D_i deck contact.

State vector ``y`` (13 + 2 n floats for n legs, SI):

    y[0:3]          s_BS   c.m. position relative to S, components in S                 m
    y[3:6]          ds_BS/dt seen from S, components in S                               m/s
    y[6:10]         q_IB   unit quaternion (w, x, y, z) of B relative to I (R_IB)        -
    y[10:13]        omega_BI in B (p, q, r)                                              rad/s
    y[13:13+n]      strut strokes s_i, compression positive                              m
    y[13+n:13+2n]   stroke rates ds_i/dt                                                 m/s

Equations, with M the takeoff mass and F = [T]_SB (F_a + F_t) + sum_i F_di (all non-gravity
external forces, in S)::

    (1) d2 s_BS/dt2 = F/M + [T]_SI g - dOmega_SI/dt x s_BS - 2 Omega_SI x ds_BS/dt
                      - Omega_SI x (Omega_SI x s_BS) - [T]_SI d2 s_SI/dt2
    (2) d omega_BI/dt = I_B^-1 ( M_a + M_t + sum_i s_DiB x F_di - omega_BI x I_B omega_BI )   (dI_B/dt = 0)
    (3) d2 s_i/dt2 = -e_i . F_di/m_Gi - F_si/m_Gi + e_i . (domega_BI/dt x s_GiB)
                     + e_i . (omega_BI x (omega_BI x s_GiB)) + e_i . [T]_BS F / M

(3) is the paper's eq. (3) projected on the strut axis: the axle's acceleration relative to B is
-s_i'' e_i, the Coriolis term 2 omega x (-s_i' e_i) is normal to e_i, and the body's inertial
acceleration [T]_BI d2 s_BI/dt2 = [T]_BS F/M + g_B from (1) cancels gravity on the gear mass.
F_si is the strut force (``gear.strut_force``: air spring, oil, friction, limit stops); F_di is the
deck reaction on tyre i (``deck.deck_tyre_contact``: normal from the tyre's deflection against the
local deck surface, rolling and lateral friction along the deck, and the holdback restraint on the
main wheels until release). As in the paper (its section 3.4), the c.m. is fixed in the airframe and
eq. (1) carries the whole mass: the gear masses' motion relative to B (2.2 % of the mass) is left out
of (1) and (2). Attitude: dq/dt = q (x) (0, omega_BI) / 2.

Aerodynamics and thrust: ``aero.aero_forces`` with the air velocity v_BI - wind, ground effect from
the height of the wing reference point above the deck (over the deck); past the bow lip, the deck's
factor at the height above the lip weighted by ``aero.lip_weight`` (1 at the lip: continuous) plus the
mean sea surface's factor weighted by the rest; ``aero.engine_thrust`` along its line.

Compiled (:func:`rhs`, numba): scalars and hand-written 3-vector algebra. Its parameters are one
:class:`AircraftKernel` of arrays; the airframe scalars are at the ``P_*`` indices, the controls at
the ``U_*`` indices, and the diagnostics it writes at the ``DG_*`` and, per leg, ``LD_*`` offsets.
References: Wang, Wang & Qu (2013) eqs. (1)-(3); docs/model-notes.md.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from skijump.compiled import kernel
from skijump.models.aero import (
    AeroTables,
    EngineTables,
    aero_forces,
    engine_force_moment,
    engine_thrust,
    ground_effect_blend,
    ground_effect_factors,
    lip_weight,
)
from skijump.models.carrier_extrapolation import C_ACC, C_DOMEGA, C_OMEGA, C_POS, C_R, C_VEL
from skijump.models.deck import D_LIP_X, D_LIP_Z, D_STERN_X, deck_surface_z, deck_tyre_contact
from skijump.models.frames import quat_rows
from skijump.models.gear import (
    L_EX,
    L_EY,
    L_EZ,
    L_GX,
    L_GY,
    L_GZ,
    L_MAIN,
    L_MASS,
    L_R,
    strut_force,
    tyre_normal,
    tyre_rolling,
    tyre_side,
)

# airframe scalars
(P_MASS, P_IXX, P_IYY, P_IZZ, P_IXZ, P_J11, P_J22, P_J33, P_J13, P_RHO, P_G, P_SPAN, P_WING_X, P_WING_Z,
 P_K_HB, P_C_HB) = range(16)
P_WIDTH = 16
# controls: throttle 0..1, stabilator d_s and aileron d_a (rad), holdback engaged (1) or released (0)
U_THROTTLE, U_DS, U_DA, U_HOLDBACK = range(4)
U_WIDTH = 4
# the stick's travel: stabilator trailing edge up at full aft stick, down at full forward, aileron (rad)
T_STAB_UP, T_STAB_DOWN, T_AILERON, T_WIDTH = range(4)
# diagnostics
(DG_V, DG_ALPHA, DG_BETA, DG_CL, DG_CD, DG_THRUST, DG_H_WING) = range(7)
DG_F_B, DG_R_SB, DG_R_IB, DG_ACC_S, DG_DOMEGA, DG_LEGS = 7, 10, 19, 28, 31, 34
(LD_STROKE, LD_RATE, LD_DEFLECTION, LD_NORMAL, LD_FRICTION, LD_STRUT, LD_CONTACT, LD_PENETRATION,
 LD_ON_DECK, LD_CONTACT_X, LD_CONTACT_Z, LD_AXLE_X, LD_AXLE_Y, LD_AXLE_Z, LD_SDD) = range(15)
LD_WIDTH = 15


def state_size(n_legs: int) -> int:
    return 13 + 2 * n_legs


def diagnostics_size(n_legs: int) -> int:
    return DG_LEGS + LD_WIDTH * n_legs


WORK_PER_LEG = 2  # rhs's scratch per leg: the contact force along the strut axis, the strut force


@kernel
def work_size(n_legs):
    """Size of the scratch array :func:`rhs` needs."""
    return WORK_PER_LEG * n_legs


@kernel
def control_surfaces(travel, stick_pitch, stick_roll):
    """Stabilator d_s (TE down +) and aileron d_a (roll right +), rad, from normalized stick
    (-1..1, saturated) and the travel (T_*)."""
    sp = max(-1.0, min(1.0, stick_pitch))
    d_s = -sp * (travel[T_STAB_UP] if sp > 0.0 else travel[T_STAB_DOWN])
    return d_s, max(-1.0, min(1.0, stick_roll)) * travel[T_AILERON]


class AircraftKernel(NamedTuple):
    """Everything :func:`rhs` reads: airframe scalars (P_*), aero and engine tables, the legs' rows
    (``gear.leg_row``), the deck (``Deck.array``)."""

    airframe: np.ndarray
    aero: AeroTables
    engine: EngineTables
    legs: np.ndarray
    deck: np.ndarray


@kernel
def rhs(K, y, st, wind, u_ctl, anchors, dy, work, diag):
    """dy/dt (into ``dy``) for state ``y`` at carrier stage ``st``, wind (3, I, m/s), controls
    ``u_ctl`` (U_*), holdback anchors (x_S per leg, used on main legs). ``work``: scratch of
    ``work_size(n)`` floats.
    With ``diag`` of ``diagnostics_size(n)`` floats, the diagnostics are written into it."""
    P = K.airframe
    legs = K.legs
    D = K.deck
    n = legs.shape[0]
    x, yy, z, vx, vy, vz = y[0], y[1], y[2], y[3], y[4], y[5]
    q0, q1, q2, q3, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11], y[12]
    a11, a12, a13 = st[C_R], st[C_R + 1], st[C_R + 2]
    a21, a22, a23 = st[C_R + 3], st[C_R + 4], st[C_R + 5]
    a31, a32, a33 = st[C_R + 6], st[C_R + 7], st[C_R + 8]
    wx, wy, wz = st[C_OMEGA], st[C_OMEGA + 1], st[C_OMEGA + 2]
    dwx, dwy, dwz = st[C_DOMEGA], st[C_DOMEGA + 1], st[C_DOMEGA + 2]
    throttle, d_s, d_a, hb_on = u_ctl[U_THROTTLE], u_ctl[U_DS], u_ctl[U_DA], u_ctl[U_HOLDBACK] != 0.0
    # R_IB from the quaternion (normalized here; renormalized after each step)
    nq = 1.0 / math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
    q0 *= nq
    q1 *= nq
    q2 *= nq
    q3 *= nq
    b11, b12, b13, b21, b22, b23, b31, b32, b33 = quat_rows(q0, q1, q2, q3)
    # R_SB = R_SI R_IB
    m11 = a11 * b11 + a12 * b21 + a13 * b31
    m12 = a11 * b12 + a12 * b22 + a13 * b32
    m13 = a11 * b13 + a12 * b23 + a13 * b33
    m21 = a21 * b11 + a22 * b21 + a23 * b31
    m22 = a21 * b12 + a22 * b22 + a23 * b32
    m23 = a21 * b13 + a22 * b23 + a23 * b33
    m31 = a31 * b11 + a32 * b21 + a33 * b31
    m32 = a31 * b12 + a32 * b22 + a33 * b32
    m33 = a31 * b13 + a32 * b23 + a33 * b33
    # omega of B relative to S, in S: R_SB omega_BI - omega_SI
    ox = m11 * p + m12 * q + m13 * r - wx
    oy = m21 * p + m22 * q + m23 * r - wy
    oz = m31 * p + m32 * q + m33 * r - wz
    # air-relative velocity of the c.m. in S: v + omega_S x s + R_SI (v_SI - wind)
    ex_, ey_, ez_ = st[C_VEL] - wind[0], st[C_VEL + 1] - wind[1], st[C_VEL + 2] - wind[2]
    ux = vx + (wy * z - wz * yy) + a11 * ex_ + a12 * ey_ + a13 * ez_
    uy = vy + (wz * x - wx * z) + a21 * ex_ + a22 * ey_ + a23 * ez_
    uz = vz + (wx * yy - wy * x) + a31 * ex_ + a32 * ey_ + a33 * ez_
    u = m11 * ux + m21 * uy + m31 * uz
    v = m12 * ux + m22 * uy + m32 * uz
    ww = m13 * ux + m23 * uy + m33 * uz
    # ground effect of the wing reference point: over the deck its height above the deck; past the lip
    # the deck's share decays with the distance past it (aero.lip_weight) and the sea's takes over
    wxr, wzr = P[P_WING_X], P[P_WING_Z]
    px_ = x + m11 * wxr + m13 * wzr
    pz_ = z + m31 * wxr + m33 * wzr
    b_span = P[P_SPAN]
    if D[D_STERN_X] <= px_ <= D[D_LIP_X]:
        h_wing = deck_surface_z(D, px_) - pz_
        k_cl, k_cdi = ground_effect_factors(K.aero, h_wing / b_span)
    else:
        py_ = yy + m21 * wxr + m23 * wzr
        h_wing = -(st[C_POS + 2] + a13 * px_ + a23 * py_ + a33 * pz_)
        h_lip = D[D_LIP_Z] - pz_
        w_lip = lip_weight(px_ - D[D_LIP_X], h_lip) if px_ > D[D_LIP_X] else 0.0
        k_cl, k_cdi = ground_effect_blend(K.aero, h_lip / b_span, h_wing / b_span, w_lip)
    Fx, Fy, Fz, Mx, My, Mz, V, alpha, beta, CL, CD = aero_forces(
        K.aero, u, v, ww, p, q, r, P[P_RHO], k_cl, k_cdi, d_s, d_a)
    T = engine_thrust(K.engine, V, throttle)
    tFx, tFz, tMy = engine_force_moment(K.engine, T)
    Fx += tFx
    Fz += tFz
    My += tMy
    # aero + thrust in S
    FSx = m11 * Fx + m12 * Fy + m13 * Fz
    FSy = m21 * Fx + m22 * Fy + m23 * Fz
    FSz = m31 * Fx + m32 * Fy + m33 * Fz
    # gear: contact forces (S) and their moments about B (S)
    GMx = GMy = GMz = 0.0
    out = diag.shape[0] > 0
    for i in range(n):
        L = legs[i]
        s = y[13 + i]
        sd = y[13 + n + i]
        ex, ey, ez = L[L_EX], L[L_EY], L[L_EZ]
        gbx, gby, gbz = L[L_GX] - s * ex, L[L_GY] - s * ey, L[L_GZ] - s * ez
        gsx = m11 * gbx + m12 * gby + m13 * gbz
        gsy = m21 * gbx + m22 * gby + m23 * gbz
        gsz = m31 * gbx + m32 * gby + m33 * gbz
        esx = m11 * ex + m12 * ey + m13 * ez
        esy = m21 * ex + m22 * ey + m23 * ez
        esz = m31 * ex + m32 * ey + m33 * ez
        ax_, ay_, az_ = x + gsx, yy + gsy, z + gsz
        vax = vx + (oy * gsz - oz * gsy) - sd * esx
        vay = vy + (oz * gsx - ox * gsz) - sd * esy
        vaz = vz + (ox * gsy - oy * gsx) - sd * esz
        pen, cx, cz, nx, nz, on_deck = deck_tyre_contact(D, ax_, az_, L[L_R])
        cfx = cfy = cfz = 0.0
        N = ft = 0.0
        if pen > 0.0:
            tx, tz = -nz, nx
            N = tyre_normal(L, pen, -(vax * nx + vaz * nz))
            ft = tyre_rolling(L, N, vax * tx + vaz * tz)
            fy = tyre_side(L, N, vay)
            fh = 0.0
            if hb_on and L[L_MAIN] != 0.0:
                fh = -P[P_K_HB] * (ax_ - anchors[i]) - P[P_C_HB] * vax
                if fh > 0.0:
                    fh = 0.0
            ftt = ft + fh
            cfx = N * nx + ftt * tx
            cfy = fy
            cfz = N * nz + ftt * tz
            dx_, dy_, dz_ = cx - x, ay_ - yy, cz - z
            GMx += dy_ * cfz - dz_ * cfy
            GMy += dz_ * cfx - dx_ * cfz
            GMz += dx_ * cfy - dy_ * cfx
            FSx += cfx
            FSy += cfy
            FSz += cfz
        # contact force in B
        cbx = m11 * cfx + m21 * cfy + m31 * cfz
        cby = m12 * cfx + m22 * cfy + m32 * cfz
        cbz = m13 * cfx + m23 * cfy + m33 * cfz
        e_fc = ex * cbx + ey * cby + ez * cbz
        sx, sy, sz = cbx - e_fc * ex, cby - e_fc * ey, cbz - e_fc * ez
        side = math.sqrt(sx * sx + sy * sy + sz * sz)
        Fs = strut_force(L, s, sd, side)
        work[WORK_PER_LEG * i] = e_fc
        work[WORK_PER_LEG * i + 1] = Fs
        if out:
            o = DG_LEGS + LD_WIDTH * i
            diag[o + LD_STROKE], diag[o + LD_RATE] = s, sd
            diag[o + LD_DEFLECTION], diag[o + LD_NORMAL] = max(pen, 0.0), N
            diag[o + LD_FRICTION], diag[o + LD_STRUT] = -ft, Fs
            diag[o + LD_CONTACT], diag[o + LD_PENETRATION] = 1.0 if pen > 0.0 else 0.0, pen
            diag[o + LD_ON_DECK] = 1.0 if on_deck else 0.0
            diag[o + LD_CONTACT_X], diag[o + LD_CONTACT_Z] = cx, cz
            diag[o + LD_AXLE_X], diag[o + LD_AXLE_Y], diag[o + LD_AXLE_Z] = ax_, ay_, az_
    Minv = 1.0 / P[P_MASS]
    # eq (1) in S
    gS = P[P_G]
    aSx, aSy, aSz = st[C_ACC], st[C_ACC + 1], st[C_ACC + 2]
    ddx = FSx * Minv + gS * a13 - (dwy * z - dwz * yy) - 2.0 * (wy * vz - wz * vy) \
        - (wy * (wx * yy - wy * x) - wz * (wz * x - wx * z)) - aSx
    ddy = FSy * Minv + gS * a23 - (dwz * x - dwx * z) - 2.0 * (wz * vx - wx * vz) \
        - (wz * (wy * z - wz * yy) - wx * (wx * yy - wy * x)) - aSy
    ddz = FSz * Minv + gS * a33 - (dwx * yy - dwy * x) - 2.0 * (wx * vy - wy * vx) \
        - (wx * (wz * x - wx * z) - wy * (wy * z - wz * yy)) - aSz
    # eq (2) in B
    MBx = Mx + m11 * GMx + m21 * GMy + m31 * GMz
    MBy = My + m12 * GMx + m22 * GMy + m32 * GMz
    MBz = Mz + m13 * GMx + m23 * GMy + m33 * GMz
    Ixx, Iyy, Izz, Ixz = P[P_IXX], P[P_IYY], P[P_IZZ], P[P_IXZ]
    hx = Ixx * p - Ixz * r
    hy = Iyy * q
    hz = Izz * r - Ixz * p
    rx = MBx - (q * hz - r * hy)
    ry = MBy - (r * hx - p * hz)
    rz = MBz - (p * hy - q * hx)
    dp = P[P_J11] * rx + P[P_J13] * rz
    dq = P[P_J22] * ry
    dr = P[P_J13] * rx + P[P_J33] * rz
    # eq (3): total non-gravity force in B
    FBx = m11 * FSx + m21 * FSy + m31 * FSz
    FBy = m12 * FSx + m22 * FSy + m32 * FSz
    FBz = m13 * FSx + m23 * FSy + m33 * FSz
    for i in range(n):
        L = legs[i]
        s = y[13 + i]
        ex, ey, ez, mG = L[L_EX], L[L_EY], L[L_EZ], L[L_MASS]
        gbx, gby, gbz = L[L_GX] - s * ex, L[L_GY] - s * ey, L[L_GZ] - s * ez
        e_fc, Fs = work[WORK_PER_LEG * i], work[WORK_PER_LEG * i + 1]
        # alpha x g, omega x (omega x g)
        agx = dq * gbz - dr * gby
        agy = dr * gbx - dp * gbz
        agz = dp * gby - dq * gbx
        wgx = q * gbz - r * gby
        wgy = r * gbx - p * gbz
        wgz = p * gby - q * gbx
        wwx = q * wgz - r * wgy
        wwy = r * wgx - p * wgz
        wwz = p * wgy - q * wgx
        dy[13 + n + i] = (-e_fc / mG - Fs / mG + ex * (agx + wwx) + ey * (agy + wwy) + ez * (agz + wwz)
                          + (ex * FBx + ey * FBy + ez * FBz) * Minv)
        dy[13 + i] = y[13 + n + i]
    dy[0], dy[1], dy[2], dy[3], dy[4], dy[5] = vx, vy, vz, ddx, ddy, ddz
    # quaternion kinematics
    dy[6] = 0.5 * (-q1 * p - q2 * q - q3 * r)
    dy[7] = 0.5 * (q0 * p + q2 * r - q3 * q)
    dy[8] = 0.5 * (q0 * q - q1 * r + q3 * p)
    dy[9] = 0.5 * (q0 * r + q1 * q - q2 * p)
    dy[10], dy[11], dy[12] = dp, dq, dr
    if out:
        diag[DG_V], diag[DG_ALPHA], diag[DG_BETA], diag[DG_CL], diag[DG_CD] = V, alpha, beta, CL, CD
        diag[DG_THRUST], diag[DG_H_WING] = T, h_wing
        diag[DG_F_B], diag[DG_F_B + 1], diag[DG_F_B + 2] = FBx, FBy, FBz
        R_SB = (m11, m12, m13, m21, m22, m23, m31, m32, m33)
        R_IB = (b11, b12, b13, b21, b22, b23, b31, b32, b33)
        for k in range(9):
            diag[DG_R_SB + k] = R_SB[k]
            diag[DG_R_IB + k] = R_IB[k]
        diag[DG_ACC_S], diag[DG_ACC_S + 1], diag[DG_ACC_S + 2] = ddx, ddy, ddz
        diag[DG_DOMEGA], diag[DG_DOMEGA + 1], diag[DG_DOMEGA + 2] = dp, dq, dr
        for i in range(n):
            diag[DG_LEGS + LD_WIDTH * i + LD_SDD] = dy[13 + n + i]
