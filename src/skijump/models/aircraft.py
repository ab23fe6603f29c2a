"""Multi-body dynamics of the aircraft and its three gear legs on the moving carrier (paper eqs. 1-3).

Bodies: the airframe (c.m. B, mass m_B, inertia I_B) and the moving parts of the nose, right and left
main gear (masses m_Gi at the axles, each on a prismatic strut along a fixed body axis e_i). The
carrier's motion is an input (``CarrierState``). Frames (``skijump.models``): I inertial, S carrier,
B body, D_i deck contact.

State vector ``y`` (19 floats, SI):

    y[0:3]   s_BS   c.m. position relative to S, components in S                      m
    y[3:6]   ds_BS/dt seen from S, components in S                                    m/s
    y[6:10]  q_IB   unit quaternion (w, x, y, z) of B relative to I (R_IB)             -
    y[10:13] omega_BI in B (p, q, r)                                                   rad/s
    y[13:16] strut strokes s_i (nose, right main, left main), compression positive    m
    y[16:19] stroke rates ds_i/dt                                                       m/s

Equations, with M = m_B + m_G1 + 2 m_G2 and F = [T]_SB (F_a + F_t) + sum_i F_di (all non-gravity
external forces, in S)::

    (1) d2 s_BS/dt2 = F/M + [T]_SI g - dOmega_SI/dt x s_BS - 2 Omega_SI x ds_BS/dt
                      - Omega_SI x (Omega_SI x s_BS) - [T]_SI d2 s_SI/dt2
    (2) d omega_BI/dt = I_B^-1 ( M_a + M_t + sum_i s_DiB x F_di - omega_BI x I_B omega_BI )   (dI_B/dt = 0)
    (3) d2 s_i/dt2 = -e_i . F_di/m_Gi - F_si/m_Gi + e_i . (domega_BI/dt x s_GiB)
                     + e_i . (omega_BI x (omega_BI x s_GiB)) + e_i . [T]_BS F / M

(3) is the paper's eq. (3) projected on the strut axis: the axle's acceleration relative to B is
-s_i'' e_i, the Coriolis term 2 omega x (-s_i' e_i) is normal to e_i, and the body's inertial
acceleration [T]_BI d2 s_BI/dt2 = [T]_BS F/M + g_B from (1) cancels gravity on the gear mass.
F_si is the strut force (``gear.Strut.force``: air spring, oil, friction, limit stops); F_di is the
deck reaction on tyre i from ``Deck.tyre_contact`` (normal from the tyre's deflection against the
local deck surface, rolling and lateral friction along the deck, and the holdback restraint on the
main wheels until release). As in the paper (its section 3.4), the c.m. is fixed in the airframe and
eq. (1) carries the whole mass: the gear masses' motion relative to B (2.2 % of the mass) is left out
of (1) and (2). Attitude: the quaternion of B relative to I, dq/dt = q (x) (0, omega_BI) / 2,
renormalized after each step.

Aerodynamics and thrust: ``aero.Aerodynamics`` with the air velocity v_BI - wind (the wind held over
the macro step), ground effect from the height of the wing reference point above the deck (over the
deck) or the mean sea surface (past the bow); ``aero.Engine`` thrust along its line.

Integration: classical RK4 with a fixed inner step h = dt/ceil(dt/inner_step_s) (1 ms by default)
inside each macro step dt; from the first macro step that starts airborne (past the lip, no tyre can
touch a deck) with ``inner_step_airborne_s`` (2 ms): the stiffest remaining mode is then the nose strut
on its top-out stop (913 rad/s, damping ratio 0.23: |lambda| h = 1.8, inside RK4's stability region).
Over the macro step the carrier is extrapolated from its state at t_k with constant linear and angular
acceleration (R_IS(tau) = R_IS(t_k) Exp(omega tau + domega tau^2/2)):
the coupling error is O(jerk dt^3), for ship motion (omega ~ 0.8 rad/s, pitch ~ 1 deg) below 1e-7 m
and 1e-8 rad per 10 ms step. Wind, pilot input and launch command are held over the macro step.

Phases: holdback -> deck_run (release, on the LSO's launch command) -> ramp (both main axles past
the ramp entry) -> airborne (both main axles past the lip: deck exit). Entry and exit are timed on the
same point, the main axles (the gear that carries ~90 % of the weight), so that the paper's 1.5 s
between ramp entry (6.7 s) and deck exit (8.2 s) is the main gear's run over the 55 m ramp. Events: release, ramp_entry,
ramp_exit (crossing times interpolated within the inner step), lowest_point (first minimum of the
c.m. height above the sea after exit), max_aoa (first maximum of the angle of attack after exit),
touchdown (a wheel reaches the mean sea surface).

Hot path (``rhs``): :mod:`math` scalars and hand-written 3-vector algebra, no numpy.
References: Wang, Wang & Qu (2013) eqs. (1)-(3); datasheet sections 1, 2, 6.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.models import gear as gear_mod
from skijump.models.aero import AERO_SPEC, ENGINE_SPEC, GROUND_EFFECT_SPEC, Aerodynamics, Engine, GroundEffect
from skijump.models.frames import matrix_to_euler, quat_to_matrix
from skijump.models.states import CarrierState, GearLeg, GearState
from skijump.params import Number, Section, Text, Vector

SPEC = Section(
    "aircraft: Su-33-class airframe, engines, landing gear, aerodynamics",
    {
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
    data_file="su33.yaml",
)

N_STATE = 19


def carrier_stages(c: CarrierState, dt: float, n_half: int) -> list[tuple[float, ...]]:
    """Carrier data at tau = j dt / n_half, j = 0..n_half, extrapolated from ``c`` with constant linear
    and angular acceleration. Each entry: R_SI (9, row-major), omega_S (3), domega_S (3),
    R_SI a_SI (3), R_SI v_SI (3), position_I (3) and R_SI (v_SI) is completed by the caller with wind."""
    R0 = c.R_SI
    w0 = [float(v) for v in c.omega_S]
    dw = [float(v) for v in c.omega_dot_S]
    a_I = [float(v) for v in c.acceleration_I]
    v_I = [float(v) for v in c.velocity_I]
    p_I = [float(v) for v in c.position_I]
    r0 = [[float(R0[i, j]) for j in range(3)] for i in range(3)]
    out = []
    for j in range(n_half + 1):
        tau = dt * j / n_half
        # rotation vector of S(tau) relative to S(0), in S(0)
        px = w0[0] * tau + 0.5 * dw[0] * tau * tau
        py = w0[1] * tau + 0.5 * dw[1] * tau * tau
        pz = w0[2] * tau + 0.5 * dw[2] * tau * tau
        th = math.sqrt(px * px + py * py + pz * pz)
        if th > 1e-12:
            kx, ky, kz = px / th, py / th, pz / th
            s, cth = math.sin(th), math.cos(th)
            v = 1.0 - cth
            E = [[cth + kx * kx * v, kx * ky * v - kz * s, kx * kz * v + ky * s],
                 [ky * kx * v + kz * s, cth + ky * ky * v, ky * kz * v - kx * s],
                 [kz * kx * v - ky * s, kz * ky * v + kx * s, cth + kz * kz * v]]
        else:
            E = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        # R_SI(tau) = E^T R_SI(0)
        R = [[E[0][i] * r0[0][k] + E[1][i] * r0[1][k] + E[2][i] * r0[2][k] for k in range(3)] for i in range(3)]
        w = [w0[i] + dw[i] * tau for i in range(3)]
        vI = [v_I[i] + a_I[i] * tau for i in range(3)]
        pI = [p_I[i] + v_I[i] * tau + 0.5 * a_I[i] * tau * tau for i in range(3)]
        aS = [R[i][0] * a_I[0] + R[i][1] * a_I[1] + R[i][2] * a_I[2] for i in range(3)]
        out.append((R, w, dw, aS, vI, pI))
    return out


class Aircraft:
    """The MBDS right-hand side (eqs. 1-3) and kinematics helpers; no time-stepping state."""

    def __init__(self, cfg, deck) -> None:
        self.cfg = cfg
        self.deck = deck
        self.gear = gear_mod.LandingGear.from_config(cfg.gear)
        self.M = cfg.mass_kg
        if self.gear.unsprung_mass >= 0.2 * self.M:
            from skijump.errors import ConfigError
            raise ConfigError("aircraft.gear", "unsprung masses exceed 20 % of the takeoff mass")
        k = cfg.mass_kg / cfg.ref_mass_kg
        Ixx, Iyy, Izz, Ixz = (k * v for v in cfg.inertia_ref_kg_m2)
        self.I = (Ixx, Iyy, Izz, Ixz)
        # inverse of [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]] (body-axis product of inertia Ixz)
        det = Ixx * Izz - Ixz * Ixz
        self.Iinv = (Izz / det, 1.0 / Iyy, Ixx / det, Ixz / det)
        self.ge = GroundEffect.from_config(cfg.ground_effect)
        self.aero = Aerodynamics(cfg.aero, cfg.wing_area_m2, cfg.span_m, cfg.chord_m, self.ge)
        self.engine = Engine(cfg.engine)
        self.rho = cfg.air_density_kg_m3
        self.g = cfg.gravity_m_s2
        self.span = cfg.span_m
        self.wing = (cfg.wing_ref_x_m, cfg.wing_ref_z_m)
        self.stab_up = math.radians(cfg.stab_up_deg)
        self.stab_down = math.radians(cfg.stab_down_deg)
        self.ail = math.radians(cfg.aileron_deg)
        self.k_hb = cfg.holdback_stiffness_n_m
        self.c_hb = cfg.holdback_damping_n_s_m
        self._legs = [(leg, leg.strut, leg.tyre, i) for i, leg in enumerate(self.gear.legs)]

    # -- controls --------------------------------------------------------------------------------

    def surfaces(self, stick_pitch: float, stick_roll: float) -> tuple[float, float]:
        """Stabilator d_s (TE down +) and aileron d_a (roll right +), rad, from normalized stick."""
        sp = max(-1.0, min(1.0, stick_pitch))
        d_s = -sp * (self.stab_up if sp > 0.0 else self.stab_down)
        return d_s, max(-1.0, min(1.0, stick_roll)) * self.ail

    # -- right-hand side -------------------------------------------------------------------------

    def rhs(self, y, cs, wind_I, ctl, out: dict | None = None) -> list[float]:
        """dy/dt for state ``y`` with carrier data ``cs`` (one entry of :func:`carrier_stages`),
        wind (3, I), controls ``ctl`` = (throttle, d_s, d_a, holdback_on, anchor_right_x, anchor_left_x).
        With ``out`` a dict, diagnostics (forces, contacts, air data) are stored in it."""
        x, yy, z, vx, vy, vz, q0, q1, q2, q3, p, q, r = y[:13]
        R, w, dw, aS, vI, pI = cs
        a11, a12, a13 = R[0]
        a21, a22, a23 = R[1]
        a31, a32, a33 = R[2]
        wx, wy, wz = w
        throttle, d_s, d_a, hb_on, anc_r, anc_l = ctl
        # R_IB from the quaternion (normalized here; renormalized after each step)
        nq = 1.0 / math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        q0 *= nq
        q1 *= nq
        q2 *= nq
        q3 *= nq
        b11 = 1.0 - 2.0 * (q2 * q2 + q3 * q3)
        b12 = 2.0 * (q1 * q2 - q0 * q3)
        b13 = 2.0 * (q1 * q3 + q0 * q2)
        b21 = 2.0 * (q1 * q2 + q0 * q3)
        b22 = 1.0 - 2.0 * (q1 * q1 + q3 * q3)
        b23 = 2.0 * (q2 * q3 - q0 * q1)
        b31 = 2.0 * (q1 * q3 - q0 * q2)
        b32 = 2.0 * (q2 * q3 + q0 * q1)
        b33 = 1.0 - 2.0 * (q1 * q1 + q2 * q2)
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
        ex_, ey_, ez_ = vI[0] - wind_I[0], vI[1] - wind_I[1], vI[2] - wind_I[2]
        ux = vx + (wy * z - wz * yy) + a11 * ex_ + a12 * ey_ + a13 * ez_
        uy = vy + (wz * x - wx * z) + a21 * ex_ + a22 * ey_ + a23 * ez_
        uz = vz + (wx * yy - wy * x) + a31 * ex_ + a32 * ey_ + a33 * ez_
        u = m11 * ux + m21 * uy + m31 * uz
        v = m12 * ux + m22 * uy + m32 * uz
        ww = m13 * ux + m23 * uy + m33 * uz
        # ground-effect height of the wing reference point: over the deck, else over the mean sea
        wxr, wzr = self.wing
        px_ = x + m11 * wxr + m13 * wzr
        pz_ = z + m31 * wxr + m33 * wzr
        deck = self.deck
        if deck.stern_x <= px_ <= deck.lip_x:
            h_wing = deck.surface_z(px_) - pz_
        else:
            py_ = yy + m21 * wxr + m23 * wzr
            h_wing = -(pI[2] + a13 * px_ + a23 * py_ + a33 * pz_)
        Fx, Fy, Fz, Mx, My, Mz, V, alpha, beta, CL, CD = self.aero.forces(
            u, v, ww, p, q, r, self.rho, h_wing / self.span, d_s, d_a)
        T = self.engine.thrust(V, throttle)
        tFx, tFz, tMy = self.engine.force_moment(T)
        Fx += tFx
        Fz += tFz
        My += tMy
        # aero + thrust in S
        FSx = m11 * Fx + m12 * Fy + m13 * Fz
        FSy = m21 * Fx + m22 * Fy + m23 * Fz
        FSz = m31 * Fx + m32 * Fy + m33 * Fz
        # gear: contact forces (S) and their moments about B (S)
        GMx = GMy = GMz = 0.0
        sdd_terms = []
        legs_out = [] if out is not None else None
        for leg, strut, tyre, i in self._legs:
            s = y[13 + i]
            sd = y[16 + i]
            ex, ey, ez = leg.ex, leg.ey, leg.ez
            gbx, gby, gbz = leg.gx - s * ex, leg.gy - s * ey, leg.gz - s * ez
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
            c = deck.tyre_contact(ax_, az_, tyre.r)
            pen = c.penetration
            cfx = cfy = cfz = 0.0
            N = ft = 0.0
            if pen > 0.0:
                nx, nz = c.normal
                tx, tz = c.tangent
                N = tyre.normal_force(pen, -(vax * nx + vaz * nz))
                ft = tyre.rolling_force(N, vax * tx + vaz * tz)
                fy = tyre.side_force(N, vay)
                fh = 0.0
                if hb_on and i > 0:
                    anc = anc_r if i == 1 else anc_l
                    fh = -self.k_hb * (ax_ - anc) - self.c_hb * vax
                    if fh > 0.0:
                        fh = 0.0
                ftt = ft + fh
                cfx = N * nx + ftt * tx
                cfy = fy
                cfz = N * nz + ftt * tz
                dx_, dy_, dz_ = c.contact_x - x, ay_ - yy, c.contact_z - z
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
            Fs = strut.force(s, sd, side)
            sdd_terms.append((gbx, gby, gbz, ex, ey, ez, e_fc, Fs, leg.m))
            if legs_out is not None:
                legs_out.append((s, sd, max(pen, 0.0), N, -ft, Fs, pen > 0.0, c, (ax_, ay_, az_)))
        Minv = 1.0 / self.M
        # eq (1) in S
        gS = self.g
        ddx = FSx * Minv + gS * a13 - (dw[1] * z - dw[2] * yy) - 2.0 * (wy * vz - wz * vy) \
            - (wy * (wx * yy - wy * x) - wz * (wz * x - wx * z)) - aS[0]
        ddy = FSy * Minv + gS * a23 - (dw[2] * x - dw[0] * z) - 2.0 * (wz * vx - wx * vz) \
            - (wz * (wy * z - wz * yy) - wx * (wx * yy - wy * x)) - aS[1]
        ddz = FSz * Minv + gS * a33 - (dw[0] * yy - dw[1] * x) - 2.0 * (wx * vy - wy * vx) \
            - (wx * (wz * x - wx * z) - wy * (wy * z - wz * yy)) - aS[2]
        # eq (2) in B
        MBx = Mx + m11 * GMx + m21 * GMy + m31 * GMz
        MBy = My + m12 * GMx + m22 * GMy + m32 * GMz
        MBz = Mz + m13 * GMx + m23 * GMy + m33 * GMz
        Ixx, Iyy, Izz, Ixz = self.I
        hx = Ixx * p - Ixz * r
        hy = Iyy * q
        hz = Izz * r - Ixz * p
        rx = MBx - (q * hz - r * hy)
        ry = MBy - (r * hx - p * hz)
        rz = MBz - (p * hy - q * hx)
        i11, i22, i33, i13 = self.Iinv
        dp = i11 * rx + i13 * rz
        dq = i22 * ry
        dr = i13 * rx + i33 * rz
        # eq (3): total non-gravity force in B
        FBx = m11 * FSx + m21 * FSy + m31 * FSz
        FBy = m12 * FSx + m22 * FSy + m32 * FSz
        FBz = m13 * FSx + m23 * FSy + m33 * FSz
        sdd = []
        for gbx, gby, gbz, ex, ey, ez, e_fc, Fs, mG in sdd_terms:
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
            sdd.append(-e_fc / mG - Fs / mG + ex * (agx + wwx) + ey * (agy + wwy) + ez * (agz + wwz)
                       + (ex * FBx + ey * FBy + ez * FBz) * Minv)
        # quaternion kinematics
        dq0 = 0.5 * (-q1 * p - q2 * q - q3 * r)
        dq1 = 0.5 * (q0 * p + q2 * r - q3 * q)
        dq2 = 0.5 * (q0 * q - q1 * r + q3 * p)
        dq3 = 0.5 * (q0 * r + q1 * q - q2 * p)
        if out is not None:
            out.update(V=V, alpha=alpha, beta=beta, CL=CL, CD=CD, thrust=T, h_wing=h_wing,
                       F_B=(FBx, FBy, FBz), legs=legs_out, R_SB=((m11, m12, m13), (m21, m22, m23), (m31, m32, m33)),
                       R_IB=((b11, b12, b13), (b21, b22, b23), (b31, b32, b33)), acc_S=(ddx, ddy, ddz),
                       domega=(dp, dq, dr), sdd=tuple(sdd))
        return [vx, vy, vz, ddx, ddy, ddz, dq0, dq1, dq2, dq3, dp, dq, dr,
                y[16], y[17], y[18], sdd[0], sdd[1], sdd[2]]


def rk4_step(f, y: list[float], h: float, f0_args, fh_args, f1_args) -> list[float]:
    """One classical RK4 step of dy/dt = f(y, args): ``f0_args`` at the start, ``fh_args`` at the
    midpoint, ``f1_args`` at the end of the step (time enters only through these arguments)."""
    k1 = f(y, *f0_args)
    hh = 0.5 * h
    k2 = f([a + hh * b for a, b in zip(y, k1)], *fh_args)
    k3 = f([a + hh * b for a, b in zip(y, k2)], *fh_args)
    k4 = f([a + h * b for a, b in zip(y, k3)], *f1_args)
    h6 = h / 6.0
    return [a + h6 * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(y, k1, k2, k3, k4)]


def normalize_quaternion(y: list[float]) -> None:
    n = 1.0 / math.sqrt(y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9])
    for k in range(6, 10):
        y[k] *= n


def quat_of(R) -> list[float]:
    from skijump.models.frames import matrix_to_quat
    return [float(v) for v in matrix_to_quat(np.asarray(R, dtype=float))]


def gear_state(t: float, legs_out) -> GearState:
    return GearState(t, tuple(GearLeg(float(s), float(sd), float(d), float(N), float(f), float(Fs), bool(c))
                              for s, sd, d, N, f, Fs, c, _, _ in legs_out))


def euler_from(R) -> np.ndarray:
    return matrix_to_euler(np.asarray(R, dtype=float))



class TakeoffDynamics:
    """Time stepping of :class:`Aircraft`: state vector, RK4 inner steps, phases and events.

    Built from an initial state ``y0`` (normally :func:`skijump.models.trim.trim_holdback`) and the
    holdback anchors (x_S of the restraint at the right and left main wheels).
    """

    def __init__(self, model: Aircraft, y0: list[float], anchors: tuple[float, float], t0: float = 0.0,
                 aoa_hysteresis: float = math.radians(1.0), height_hysteresis: float = 0.1) -> None:
        self.model = model
        self.deck = model.deck
        self.y = [float(v) for v in y0]
        self.t = t0
        self.anchors = anchors
        self.phase = "holdback"
        self.ended = False
        self.aoa_hyst = aoa_hysteresis
        self.h_hyst = height_hysteresis
        self._exit_t = math.nan
        self._h_max = -math.inf
        self._h_min = (math.inf, math.nan)
        self._a_max = (-math.inf, math.nan)
        self._sinking = False
        self._low_done = False
        self._aoa_done = False
        self.exit_record: dict = {}
        self.entry_record: dict = {}

    # axle x_S of the legs and lowest wheel height above the mean sea for state y at carrier stage cs
    def _axles(self, y, cs) -> tuple[list[float], float]:
        R = cs[0]
        q0, q1, q2, q3 = y[6:10]
        b = ((1.0 - 2.0 * (q2 * q2 + q3 * q3), 2.0 * (q1 * q2 - q0 * q3), 2.0 * (q1 * q3 + q0 * q2)),
             (2.0 * (q1 * q2 + q0 * q3), 1.0 - 2.0 * (q1 * q1 + q3 * q3), 2.0 * (q2 * q3 - q0 * q1)),
             (2.0 * (q1 * q3 - q0 * q2), 2.0 * (q2 * q3 + q0 * q1), 1.0 - 2.0 * (q1 * q1 + q2 * q2)))
        rows = [[sum(R[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
        xs = []
        low = math.inf
        pI = cs[5]
        for i, leg in enumerate(self.model.gear.legs):
            gx, gy, gz = leg.axle(y[13 + i])
            ax_ = y[0] + rows[0][0] * gx + rows[0][1] * gy + rows[0][2] * gz
            ay_ = y[1] + rows[1][0] * gx + rows[1][1] * gy + rows[1][2] * gz
            az_ = y[2] + rows[2][0] * gx + rows[2][1] * gy + rows[2][2] * gz
            xs.append(ax_)
            zI = pI[2] + R[0][2] * ax_ + R[1][2] * ay_ + R[2][2] * az_
            low = min(low, -zI - leg.tyre.r)
        return xs, low

    def advance(self, dt: float, carrier: CarrierState, wind_I, throttle: float, stick_pitch: float,
                stick_roll: float, launch: bool):
        """Integrate t -> t + dt. Returns (diagnostics dict at t + dt, list of (t, kind, value, detail))."""
        model = self.model
        step = model.cfg.inner_step_airborne_s if self.phase == "airborne" else model.cfg.inner_step_s
        n = max(1, math.ceil(dt / step - 1e-9))
        h = dt / n
        stages = carrier_stages(carrier, dt, 2 * n)
        wind = (float(wind_I[0]), float(wind_I[1]), float(wind_I[2]))
        events = []
        if launch and self.phase == "holdback":
            self.phase = "deck_run"
            events.append((self.t, "release", math.nan, ""))
        d_s, d_a = model.surfaces(stick_pitch, stick_roll)
        ctl = (throttle, d_s, d_a, self.phase == "holdback", self.anchors[0], self.anchors[1])
        f = model.rhs
        y = self.y
        deck = self.deck
        xs_prev, _ = self._axles(y, stages[0])
        for j in range(n):
            c0, ch, c1 = stages[2 * j], stages[2 * j + 1], stages[2 * j + 2]
            y_new = rk4_step(f, y, h, (c0, wind, ctl), (ch, wind, ctl), (c1, wind, ctl))
            normalize_quaternion(y_new)
            t0 = self.t + j * h
            if self.phase in ("deck_run", "ramp"):
                xs, low = self._axles(y_new, c1)
                xm_prev, xm = min(xs_prev[1], xs_prev[2]), min(xs[1], xs[2])
                if self.phase == "deck_run" and xm >= deck.ramp_entry_x > xm_prev:
                    fr = (deck.ramp_entry_x - xm_prev) / (xm - xm_prev)
                    self.phase = "ramp"
                    spd = _interp_speed(y, y_new, fr)
                    self.entry_record = {"t": t0 + fr * h, "speed": spd}
                    events.append((t0 + fr * h, "ramp_entry", spd, "main axles at the ramp entry"))
                if self.phase == "ramp" and xm >= deck.lip_x > xm_prev:
                    fr = (deck.lip_x - xm_prev) / (xm - xm_prev)
                    self.phase = "airborne"
                    spd = _interp_speed(y, y_new, fr)
                    self._exit_t = t0 + fr * h
                    self.exit_record = {"t": self._exit_t, "speed": spd, "carrier_t": carrier.t}
                    events.append((self._exit_t, "ramp_exit", spd, "main axles past the lip (deck exit)"))
                xs_prev = xs
            y = y_new
        self.y = y
        self.t += dt
        out: dict = {}
        model.rhs(y, stages[-1], wind, ctl, out)
        out["stage"] = stages[-1]
        out["wind"] = wind
        out["d_s"] = d_s
        _, low = self._axles(y, stages[-1])
        out["lowest_wheel_above_sea"] = low
        self._track(out, events)
        if low <= 0.0 and not self.ended:
            self.ended = True
            events.append((self.t, "touchdown", low, "a wheel reached the mean sea surface"))
        return out, events

    def _track(self, out: dict, events: list) -> None:
        """Lowest point and maximum angle of attack after the deck exit (first extremum, hysteresis)."""
        if self.phase != "airborne":
            return
        h = out["height_sea"] = self.height_above_sea(out)
        a = out["alpha"]
        if not self._aoa_done:
            if a > self._a_max[0]:
                self._a_max = (a, self.t)
            elif a < self._a_max[0] - self.aoa_hyst:
                self._aoa_done = True
                events.append((self._a_max[1], "max_aoa", self._a_max[0], "first maximum after exit"))
        if not self._low_done:
            if not self._sinking:
                self._h_max = max(self._h_max, h)
                if h < self._h_max - self.h_hyst:
                    self._sinking = True
            if self._sinking:
                if h < self._h_min[0]:
                    self._h_min = (h, self.t)
                elif h > self._h_min[0] + self.h_hyst:
                    self._low_done = True
                    events.append((self._h_min[1], "lowest_point", self._h_min[0], "first minimum after exit"))

    def pending_extremes(self) -> list:
        """Extremes not yet closed by the hysteresis (for the end of a run)."""
        ev = []
        if self.phase == "airborne":
            if not self._aoa_done and math.isfinite(self._a_max[0]):
                ev.append((self._a_max[1], "max_aoa", self._a_max[0], "maximum after exit (run ended)"))
            if not self._low_done and self._sinking:
                ev.append((self._h_min[1], "lowest_point", self._h_min[0], "minimum after exit (run ended)"))
        return ev

    def height_above_sea(self, out: dict) -> float:
        y, cs = self.y, out["stage"]
        R, pI = cs[0], cs[5]
        return -(pI[2] + R[0][2] * y[0] + R[1][2] * y[1] + R[2][2] * y[2])


def _interp_speed(y0, y1, fr: float) -> float:
    vx = y0[3] + fr * (y1[3] - y0[3])
    vy = y0[4] + fr * (y1[4] - y0[4])
    vz = y0[5] + fr * (y1[5] - y0[5])
    return math.sqrt(vx * vx + vy * vy + vz * vz)


__all__ = [
    "N_STATE",
    "SPEC",
    "Aircraft",
    "TakeoffDynamics",
    "carrier_stages",
    "euler_from",
    "gear_state",
    "normalize_quaternion",
    "quat_of",
    "quat_to_matrix",
    "rk4_step",
]
