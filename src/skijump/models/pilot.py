"""Pilot model (the paper's Table 1): full afterburner, stick at trim until the pull, pull after the exit.

Outputs the same normalized controls a human console gives (``PilotInput``: stick -1..1, +1 full
aft = nose up; throttle 0..1, 1 = full afterburner).

    throttle = throttle setting (1: full afterburner, from the holdback on)
    before the pull:  u_cmd = u_trim                                      (pre_pull_stick)
    after the pull:   stick mode     u_cmd = pull_stick                   (fixed aft stick, held: the
                                                                           paper's "pulling stick"; no limiter)
                      attitude mode  u_cmd = u_trim + k_theta (theta_cmd - theta) - k_q q
                      aoa mode       u_cmd = u_trim + k_alpha (alpha_cmd - alpha) - k_q q
                      rate mode      u_cmd = u_trim + k_q (q_cmd - q)
                      AoA limiter (every mode but stick):
                                     u_cmd = min(u_cmd, u_trim + k_alpha (alpha_lim - alpha) - k_q q)
    stick:            u' = (sat(u_cmd) - u) / tau_p  (pilot lag, exact discretization over each step)
    roll:             stick_roll = sat(-k_phi phi - k_p p)   (wings level)

theta: pitch attitude relative to I (rad), alpha: angle of attack (rad), q: body pitch rate (rad/s),
phi/p: roll and roll rate.

Trim: ``pre_pull_stick`` is the stick at which the pitching moment about the c.m. (aerodynamic, flaps
down, out of ground effect, plus the thrust line's) vanishes at the deck run's angle of attack (0 deg:
the paper's section 6.2, "AOA close to zero" on the deck) and the exit airspeed, computed for the
aircraft by :func:`skijump.models.trim.pitch_trim_stick` and written into the scenario (a test checks
that it is the trim). Chosen over a zero stick because it is what a pilot sets before the launch: the
aircraft leaves the lip without a pitching moment of the pilot's making, so the pull (and only the
pull) rotates it; B+/C+ hold this stick for the delay (no forward push). With the pull, the closed
loops play the part of the pilot and the Su-27 family's fly-by-wire together (the aircraft model has no
control loop of its own): to a target attitude or AoA, never past the AoA limit ``aoa_limit_deg``.

The pull starts ``pull_delay_s`` after the pilot sees the deck exit (aircraft phase "airborne"):
0 s for the paper's B-/C- modes, 1 s for B+/C+. Deterministic: state only in the lag filter and the
remembered exit time. The law is one compiled function (:func:`pilot_law`) over the config's
parameters and that state, read by :class:`Pilot` from an aircraft state or from the six numbers a
node reads of its message (:data:`READS`). Units SI, angles in the config in degrees.
"""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel, specialization
from skijump.models.states import AircraftState, PilotInput
from skijump.params import Choice, Number, Section

MODES = ("stick", "attitude", "aoa", "rate")

SPEC = Section(
    "pilot model (Table 1 of the paper)",
    {
        "throttle": Number("-", 0.0, 1.0, default=1.0, doc="throttle setting (1 = full afterburner)"),
        "pre_pull_stick": Number("-", -1.0, 1.0, default=0.0,
                                 doc="stick held on the holdback, the deck run and until the pull: the trim stick"
                                     " (trim.pitch_trim_stick; negative = forward)"),
        "pull_delay_s": Number("s", 0.0, 10.0, default=0.0, doc="pull this long after the ramp exit (B-/C- 0, B+/C+ 1)"),
        "mode": Choice(MODES, default="attitude",
                       doc="pull to a fixed stick position, a pitch attitude, an angle of attack or a pitch rate"),
        "pull_stick": Number("-", -1.0, 1.0, default=0.7, doc="stick position of the pull in stick mode (+ aft)"),
        "pitch_command_deg": Number("deg", -10.0, 40.0, default=14.0, doc="commanded pitch attitude (attitude mode)"),
        "aoa_command_deg": Number("deg", 0.0, 40.0, default=20.0, doc="commanded angle of attack (aoa mode)"),
        "pitch_rate_command_dps": Number("deg/s", -20.0, 30.0, default=4.0, doc="commanded pitch rate (rate mode)"),
        "aoa_limit_deg": Number("deg", 5.0, 45.0, default=26.0,
                                doc="angle of attack the pull never exceeds (fly-by-wire AoA limiter)"),
        "k_theta": Number("1/rad", 0.0, 50.0, default=4.0, doc="stick per rad of attitude error"),
        "k_alpha": Number("1/rad", 0.0, 50.0, default=4.0, doc="stick per rad of AoA error (aoa mode, limiter)"),
        "k_q": Number("s/rad", 0.0, 50.0, default=2.0, doc="stick per rad/s of pitch rate"),
        "lag_s": Number("s", 0.01, 5.0, default=0.3, doc="pilot lag tau_p"),
        "k_phi": Number("1/rad", 0.0, 50.0, default=2.0, doc="wings-level stick per rad of roll"),
        "k_p": Number("s/rad", 0.0, 50.0, default=0.5, doc="wings-level stick per rad/s of roll rate"),
    },
)


# the law's parameters, in its array (Pilot.params): mode (index into MODES), trim stick, pull
# stick, gains k_theta (1/rad), k_alpha (1/rad), k_q (s/rad), commands theta, alpha (rad), AoA
# limit (rad), q command (rad/s), pull delay (s), lag tau_p (s), wings-level gains k_phi (1/rad), k_p (s/rad)
(P_MODE, P_TRIM, P_PULL, P_K_THETA, P_K_ALPHA, P_K_Q, P_THETA, P_ALPHA, P_ALPHA_LIM, P_Q, P_DELAY, P_LAG, P_K_PHI,
 P_K_P, P_WIDTH) = range(15)
# the law's state: the stick (lag filter), the time of the last step (nan before the first), the exit time seen (nan before)
S_STICK, S_T_PREV, S_T_EXIT, S_WIDTH = range(4)
STICK, ATTITUDE, AOA, RATE = range(4)  # MODES' codes
assert MODES[STICK] == "stick" and MODES[ATTITUDE] == "attitude" and MODES[AOA] == "aoa" and MODES[RATE] == "rate"


@kernel
def pull_command(p, theta, alpha, q):
    """Unsaturated stick command of the pull (module docstring) at attitude, AoA (rad), pitch rate (rad/s)."""
    mode, trim = p[P_MODE], p[P_TRIM]
    if mode == STICK:
        return p[P_PULL]
    if mode == ATTITUDE:
        u = trim + p[P_K_THETA] * (p[P_THETA] - theta) - p[P_K_Q] * q
    elif mode == AOA:
        u = trim + p[P_K_ALPHA] * (min(p[P_ALPHA], p[P_ALPHA_LIM]) - alpha) - p[P_K_Q] * q
    else:
        u = trim + p[P_K_Q] * (p[P_Q] - q)
    return min(u, trim + p[P_K_ALPHA] * (p[P_ALPHA_LIM] - alpha) - p[P_K_Q] * q)


@kernel
def pilot_law(p, s, t, airborne, theta, alpha, q, phi, roll_rate):
    """(stick_pitch, stick_roll) at time t (s) for the aircraft airborne or not, at attitude theta,
    AoA alpha, pitch rate q, roll phi and roll rate (rad, rad/s); advances the state ``s`` (S_*)."""
    if airborne and not math.isfinite(s[S_T_EXIT]):
        s[S_T_EXIT] = t
    pull = math.isfinite(s[S_T_EXIT]) and t >= s[S_T_EXIT] + p[P_DELAY] - 1e-9
    u_cmd = pull_command(p, theta, alpha, q) if pull else p[P_TRIM]
    u_cmd = max(-1.0, min(1.0, u_cmd))
    dt = 0.0 if math.isnan(s[S_T_PREV]) else t - s[S_T_PREV]
    s[S_T_PREV] = t
    s[S_STICK] += (1.0 - math.exp(-dt / p[P_LAG])) * (u_cmd - s[S_STICK])
    roll = max(-1.0, min(1.0, -p[P_K_PHI] * phi - p[P_K_P] * roll_rate)) if airborne else 0.0
    return s[S_STICK], roll


# What the pilot reads of the aircraft state, in pilot_law's order: airborne or not, pitch attitude
# in I (rad), angle of attack (rad), body pitch rate (rad/s), roll in I (rad), body roll rate (rad/s).
# A plain tuple (a node builds one a step from the aircraft message: a named tuple costs a Python call).
AircraftReads = tuple[bool, float, float, float, float, float]
READS = ("airborne", "theta", "alpha", "q", "phi", "p")


def reads_of(ac: AircraftState) -> AircraftReads:
    """What the pilot reads of an aircraft state record (:data:`READS`)."""
    return (ac.phase == "airborne", float(ac.euler_I[1]), float(ac.alpha), float(ac.omega_B[1]), float(ac.euler_I[0]),
            float(ac.omega_B[0]))


class Pilot:
    """Automatic pilot of Table 1 (module docstring): the compiled :func:`pilot_law` over the
    config's parameters (``params``) and its own state."""

    def __init__(self, cfg) -> None:
        self.cfg = cfg
        self.params = np.empty(P_WIDTH)
        self.params[[P_MODE, P_TRIM, P_PULL, P_K_THETA, P_K_ALPHA, P_K_Q, P_DELAY, P_LAG, P_K_PHI, P_K_P]] = (
            MODES.index(cfg.mode), cfg.pre_pull_stick, cfg.pull_stick, cfg.k_theta, cfg.k_alpha, cfg.k_q,
            cfg.pull_delay_s, cfg.lag_s, cfg.k_phi, cfg.k_p)
        self.params[[P_THETA, P_ALPHA, P_ALPHA_LIM, P_Q]] = (math.radians(cfg.pitch_command_deg),
                                                             math.radians(cfg.aoa_command_deg),
                                                             math.radians(cfg.aoa_limit_deg),
                                                             math.radians(cfg.pitch_rate_command_dps))
        self.state = np.array([cfg.pre_pull_stick, math.nan, math.nan])
        self._throttle = cfg.throttle
        # the compiled law for these arrays (no type resolution at every step)
        self._law = specialization(pilot_law, self.params, self.state, 0.0, False, 0.0, 0.0, 0.0, 0.0, 0.0)

    @classmethod
    def from_config(cls, cfg) -> Pilot:
        return cls(cfg)

    @property
    def t_exit(self) -> float:
        """When the pilot saw the deck exit, s (nan before)."""
        return float(self.state[S_T_EXIT])

    def pull_command(self, theta: float, alpha: float, q: float) -> float:
        """Unsaturated stick command of the pull (module docstring) at attitude, AoA (rad), pitch rate (rad/s)."""
        return float(pull_command(self.params, theta, alpha, q))

    def step(self, t: float, ac: AircraftState | AircraftReads) -> PilotInput:
        """The controls at t from the aircraft state (or what the pilot reads of it: a node's view)."""
        # a record is a named tuple (a subclass of tuple): its reads are made of it
        r = ac if type(ac) is tuple else reads_of(ac)  # type: ignore[arg-type]
        stick, roll = self._law(self.params, self.state, t, *r)
        return PilotInput(t, stick, roll, self._throttle, "automatic")
