"""Initial state: the trimmed holdback equilibrium (the paper's initial-states module, its Fig. 4).

Unknowns (longitudinal, aircraft symmetric about its x-z plane, on the deck centreline):
``u = (z_BS, theta_BS, s_1, ..., s_m, e)`` -- c.m. height in S, pitch of B relative to S, one strut
stroke per group of alike legs (:func:`stroke_groups`: legs that are mirror images share a stroke; the
Su-33's groups are the nose and the main pair), and the holdback stretch e (restraint anchor = main axle x - e).
The first main axle is placed at the takeoff position ``x_start`` (Deck.start_x), which fixes x_BS.
Equations: the accelerations of eqs. (1)-(3) vanish, i.e. ``Aircraft.derivatives`` gives
``(x'', z'', q', s_1'', ..., s_m'') = 0`` (each group's first leg) with zero velocities, solved by scipy's ``root``
(Powell hybrid) to machine precision.

The carrier is frozen at its t0 attitude without roll (pitch and yaw kept, angular velocity and
accelerations set to zero) so that the problem stays longitudinal; the aircraft is then placed on the
real carrier at t0 with zero velocity relative to the deck and omega_BI = omega_SI (turning with the
deck). On a still carrier this is an exact equilibrium; on a moving one the transient left by the
frozen trim settles during the holdback. If the net force along the deck points aft (no thrust, bow
up), the restraint (a unilateral stop ahead of the main wheels) carries nothing and x is not solved.

Pitch trim stick (:func:`pitch_trim_stick`): the normalized stick at which the pitching moment about the
c.m. vanishes in free air (aerodynamic, out of ground effect, zero pitch rate, plus the thrust line's) at a
given airspeed, angle of attack and throttle; the pilot model's ``pre_pull_stick`` (``models.pilot``).

Units SI, frames as in ``aircraft``. Reference: Wang, Wang & Qu (2013) section 5.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq, root

from skijump.compiled import kernel, specialization
from skijump.errors import SkijumpError
from skijump.models.aircraft import Aircraft, stage_at
from skijump.models.aircraft.dynamics import P_RHO, rhs, work_size
from skijump.models.frames import euler_to_matrix, matrix_to_quat, rot_y
from skijump.models.gear import L_EX, L_EZ, L_GX, L_GY, L_GZ, L_MAIN
from skijump.models.states import CarrierState

N_CONTINUATION = 3  # thrust steps 0 -> throttle (Powell's method converges from each previous solution)
MAX_HALVINGS = 6  # a step that does not converge is halved, at most this many times in all
RESIDUAL_TOL = 1e-6  # largest acceleration of a trimmed state, m/s^2 or rad/s^2


class TrimError(SkijumpError):
    """The holdback equilibrium could not be found."""


def _frozen_carrier(c: CarrierState) -> CarrierState:
    zero = np.zeros(3)
    R = euler_to_matrix(0.0, float(c.euler[1]), float(c.euler[2]))
    return CarrierState(c.t, np.asarray(c.position_I, float), np.asarray(c.velocity_I, float), zero,
                        np.array([0.0, c.euler[1], c.euler[2]]), zero, zero, zero, R)


def stroke_groups(model: Aircraft) -> np.ndarray:
    """Group index of each leg (int array, groups numbered in order of first appearance): legs whose
    rows are equal but for the sign of y_B (a mirrored pair) share a stroke in the trim."""
    keys: list[bytes] = []
    out = np.empty(model.n_legs, dtype=np.int64)
    for i, row in enumerate(model.kernel.legs):
        r = row.copy()
        r[L_GY] = abs(r[L_GY])
        if r.tobytes() not in keys:
            keys.append(r.tobytes())
        out[i] = keys.index(r.tobytes())
    return out


def _state(model: Aircraft, u, x_start: float, R_IS, omega_S, group: np.ndarray) -> np.ndarray:
    m = int(group.max()) + 1
    return holdback_state(np.asarray(u[:m + 2], dtype=float), x_start, np.asarray(R_IS, dtype=float),
                          np.asarray(omega_S, dtype=float), model.kernel.legs, model.main_legs[0], group)


@kernel
def holdback_residual(K, u, x_start, R_IS, stage, wind, u_ctl, i_leg, group, firsts, out):
    """The accelerations that vanish at the trim (into ``out``): with the holdback engaged (m + 3
    unknowns for m stroke groups, u[m + 2] its stretch e) x'', then z'', q' and the stroke acceleration
    of each group's first leg ``firsts``; released, all but x''."""
    legs = K.legs
    n = legs.shape[0]
    m = firsts.shape[0]
    y = holdback_state(u, x_start, R_IS, np.zeros(3), legs, i_leg, group)
    with_holdback = out.shape[0] == m + 3
    anchors = np.empty(n)
    holdback_anchors(u, x_start, u[m + 2] if with_holdback else 0.0, legs, i_leg, group, anchors)
    dy = np.empty(y.shape[0])
    rhs(K, y, stage, wind, u_ctl, anchors, dy, np.empty(work_size(n)), np.empty(0))
    k = 0
    if with_holdback:
        out[0] = dy[3]
        k = 1
    out[k], out[k + 1] = dy[5], dy[11]
    for j in range(m):
        out[k + 2 + j] = dy[13 + n + firsts[j]]


@kernel
def holdback_anchors(u, x_start, e, legs, i_main, group, out):
    """The restraint anchors (x_S per leg, into ``out``) at stretch e for the unknowns u: each main
    leg's at its own axle's x_S less e (a tandem's legs each on their restraint; the legs of a pair
    at x_start - e exactly), the other legs' at x_start - e (unused)."""
    R_SB = rot_y(u[1])

    def axle_x(i):
        L, s = legs[i], u[2 + group[i]]
        return R_SB[0, 0] * (L[L_GX] - s * L[L_EX]) + R_SB[0, 2] * (L[L_GZ] - s * L[L_EZ])

    x0 = axle_x(i_main)
    for i in range(legs.shape[0]):
        out[i] = x_start - e + (axle_x(i) - x0 if legs[i, L_MAIN] != 0.0 else 0.0)


@kernel
def holdback_state(u, x_start, R_IS, omega_S, legs, i_main, group):
    """State vector of the unknowns u = (z_BS, theta_BS, s_1, ..., s_m): main axle ``i_main`` at
    x_start, leg i at the stroke of its group ``group[i]``, at rest relative to S."""
    z, th = u[0], u[1]
    sm = u[2 + group[i_main]]
    R_SB = rot_y(th)
    L = legs[i_main]
    gx, gz = L[L_GX] - sm * L[L_EX], L[L_GZ] - sm * L[L_EZ]
    n = legs.shape[0]
    y = np.zeros(13 + 2 * n)
    y[0], y[2] = x_start - (R_SB[0, 0] * gx + R_SB[0, 2] * gz), z
    y[6:10] = matrix_to_quat(R_IS @ R_SB)
    y[10:13] = R_SB.T @ omega_S
    for i in range(n):
        y[13 + i] = u[2 + group[i]]
    return y


def trim_holdback(model: Aircraft, x_start: float, carrier0: CarrierState, wind_I=(0.0, 0.0, 0.0),
                  throttle: float = 1.0, stick_pitch: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Trimmed holdback state ``y0`` (layout: ``aircraft.dynamics``) and the restraint anchors (x_S per leg)."""
    frozen = _frozen_carrier(carrier0)
    cs = stage_at(frozen)
    wind = np.array([float(v) for v in wind_I])
    legs = model.gear.legs
    group = stroke_groups(model)
    m = int(group.max()) + 1
    firsts = np.array([list(group).index(j) for j in range(m)], dtype=np.int64)
    others = [leg for leg in legs if not leg.main]
    nose, main = others[0], legs[model.main_legs[0]]
    n_main = len(model.main_legs)
    flat = model.deck.surface_z(x_start)
    if not math.isfinite(flat):
        raise TrimError(f"takeoff position x_S = {x_start:g} m is off the deck")
    # initial guess: c.m. 2.3 m above the deck, level, struts at the air-spring strokes of the weight shares
    # (lever rule between the mean axle x of the main legs and of the others, shared equally); then
    # continuation in thrust (0 -> throttle) so that each solve starts close to its solution
    W = model.M * model.g
    xn = sum(leg.gx for leg in others) / len(others)
    xm = sum(legs[i].gx for i in model.main_legs) / n_main
    share = {True: (1.0 / n_main) * W * xn / (xn - xm), False: (1.0 / len(others)) * W * (-xm) / (xn - xm)}
    u = [flat - 0.5 * (nose.gz + main.gz), 0.0,
         *(legs[i].strut.static_stroke(share[legs[i].main]) for i in firsts), 0.0]

    R_IS, K, i_leg = np.ascontiguousarray(frozen.R_IS, dtype=float), model.kernel, model.main_legs[0]
    controls: dict[tuple[float, bool], np.ndarray] = {}  # the control array of each (throttle, holdback)
    unknowns = np.empty(m + 3)  # the unknowns and the stretch, as holdback_residual takes them
    residual = specialization(holdback_residual, K, unknowns, float(x_start), R_IS, cs, wind, np.empty(4), i_leg,
                              group, firsts, np.empty(m + 3))

    def resid(v, e: float, thr: float, with_holdback: bool):
        """The accelerations (holdback_residual) at the unknowns v[:m + 2] and the stretch e."""
        ctl = controls.get((thr, with_holdback))
        if ctl is None:
            ctl = controls[thr, with_holdback] = model.controls(thr, stick_pitch, 0.0, with_holdback).array()
        unknowns[:m + 2] = v[:m + 2]
        unknowns[m + 2] = e
        out = np.empty(m + 3 if with_holdback else m + 2)
        residual(K, unknowns, float(x_start), R_IS, cs, wind, ctl, i_leg, group, firsts, out)
        return out

    def solve(u, thr: float):
        """(solution, holdback engaged, converged) at throttle thr, starting from u."""
        sol = root(lambda v: resid(v, 0.0, thr, False), u[:m + 2], method="hybr", options={"xtol": 1e-13})
        u4 = list(sol.x)
        y = _state(model, [*u4, 0.0], x_start, frozen.R_IS, np.zeros(3), group)
        fx = model.derivatives(y, cs, wind, model.controls(thr, stick_pitch, 0.0, False))[3]
        hb = fx > 0.0
        if hb:
            # the stretch e is eliminated: at rest on the flat deck the restraints' force along x is
            # n_main k_hb e, so e = M x''(e = 0) / (n_main k_hb) exactly; Powell's method then never
            # steps into e < 0, where the unilateral restraint is slack and the residual flat
            def stretch(v) -> float:
                return max(model.M * resid(v, 0.0, thr, True)[0] / (n_main * model.k_hb), 0.0)

            sol = root(lambda v: resid(v, stretch(v), thr, True)[1:], u[:m + 2], method="hybr",
                       options={"xtol": 1e-13})
            u_new = [*list(sol.x), stretch(sol.x)]
        else:
            u_new = [*u4, 0.0]
        worst = max(abs(v) for v in resid(u_new, u_new[m + 2], thr, hb))
        # trimmed: every acceleration below 1e-6 (m/s^2, rad/s^2); Powell's method may stall at that
        # level near a strut's top-out stop (a kink) and report no progress although it is there
        return u_new, hb, worst <= RESIDUAL_TOL, worst, sol.message

    # continuation in thrust: N_CONTINUATION equal steps, each halved (up to MAX_HALVINGS times) when
    # Powell's method does not converge from the previous solution
    with_hb = False
    done, pending = 0.0, [throttle * k / N_CONTINUATION for k in range(N_CONTINUATION + 1)]
    halvings = 0
    while pending:
        thr = pending[0]
        u_try, hb, ok, worst, message = solve(u, thr)
        if ok:
            u, with_hb, done = u_try, hb, thr
            pending.pop(0)
        elif halvings < MAX_HALVINGS and thr > done:
            halvings += 1
            pending.insert(0, 0.5 * (done + thr))
        else:
            raise TrimError(f"holdback trim did not converge at throttle {thr:g} (residual {worst:.3g}): {message}")
    e = u[m + 2] if with_hb else 0.0
    # place on the real carrier: attitude relative to S as trimmed, omega_BI = omega_SI
    y0 = _state(model, u, x_start, carrier0.R_IS, carrier0.omega_S, group)
    anchors = np.empty(model.n_legs)
    holdback_anchors(np.asarray(u, dtype=float), x_start, e, model.kernel.legs, i_leg, group, anchors)
    anchors[[i for i in range(model.n_legs) if i not in model.main_legs]] = math.nan
    return y0, anchors


def pitch_trim_stick(model: Aircraft, airspeed: float, alpha: float, throttle: float) -> float:
    """Stick (-1..1, + aft) zeroing the pitching moment about the c.m. at ``airspeed`` (m/s), ``alpha``
    (rad) and ``throttle`` in free air (module docstring); TrimError when full travel cannot trim it."""
    rho = float(model.kernel.airframe[P_RHO])
    u, w = airspeed * math.cos(alpha), airspeed * math.sin(alpha)
    thrust_moment = model.engine.force_moment(model.engine.thrust(airspeed, throttle))[2]

    def moment(stick: float) -> float:
        d_s, _ = model.surfaces(stick, 0.0)
        return model.aero.forces(u, 0.0, w, 0.0, 0.0, 0.0, rho, math.nan, d_s, 0.0)[4] + thrust_moment

    lo, hi = moment(-1.0), moment(1.0)
    if lo * hi > 0.0:
        raise TrimError(f"no stick in [-1, 1] trims the pitching moment at {airspeed:g} m/s, "
                        f"alpha {math.degrees(alpha):g} deg (moments {lo:.4g} .. {hi:.4g} N m)")
    return float(brentq(moment, -1.0, 1.0, xtol=1e-12))
