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
remembered exit time. Units SI, angles in the config in degrees.
"""

from __future__ import annotations

import math

from skijump.models.states import AircraftState, PilotInput
from skijump.params import Choice, Number, Section

SPEC = Section(
    "pilot model (Table 1 of the paper)",
    {
        "throttle": Number("-", 0.0, 1.0, default=1.0, doc="throttle setting (1 = full afterburner)"),
        "pre_pull_stick": Number("-", -1.0, 1.0, default=0.0,
                                 doc="stick held on the holdback, the deck run and until the pull: the trim stick"
                                     " (trim.pitch_trim_stick; negative = forward)"),
        "pull_delay_s": Number("s", 0.0, 10.0, default=0.0, doc="pull this long after the ramp exit (B-/C- 0, B+/C+ 1)"),
        "mode": Choice(("stick", "attitude", "aoa", "rate"), default="attitude",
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


class Pilot:
    """Automatic pilot of Table 1 (module docstring)."""

    def __init__(self, cfg) -> None:
        self.cfg = cfg
        self.trim = cfg.pre_pull_stick
        self.stick = self.trim
        self.t_prev: float | None = None
        self.t_exit = math.nan
        self.theta_cmd = math.radians(cfg.pitch_command_deg)
        self.alpha_cmd = math.radians(cfg.aoa_command_deg)
        self.alpha_lim = math.radians(cfg.aoa_limit_deg)
        self.q_cmd = math.radians(cfg.pitch_rate_command_dps)
        # the config's values used at every step, read once
        self._delay, self._lag, self._k_phi, self._k_p = cfg.pull_delay_s, cfg.lag_s, cfg.k_phi, cfg.k_p
        self._throttle = cfg.throttle

    @classmethod
    def from_config(cls, cfg) -> Pilot:
        return cls(cfg)

    def pull_command(self, theta: float, alpha: float, q: float) -> float:
        """Unsaturated stick command of the pull (module docstring) at attitude, AoA (rad), pitch rate (rad/s)."""
        c = self.cfg
        if c.mode == "stick":
            return c.pull_stick
        if c.mode == "attitude":
            u = self.trim + c.k_theta * (self.theta_cmd - theta) - c.k_q * q
        elif c.mode == "aoa":
            u = self.trim + c.k_alpha * (min(self.alpha_cmd, self.alpha_lim) - alpha) - c.k_q * q
        else:
            u = self.trim + c.k_q * (self.q_cmd - q)
        return min(u, self.trim + c.k_alpha * (self.alpha_lim - alpha) - c.k_q * q)

    def step(self, t: float, ac: AircraftState) -> PilotInput:
        airborne = ac.phase == "airborne"
        if airborne and not math.isfinite(self.t_exit):
            self.t_exit = t
        pull = math.isfinite(self.t_exit) and t >= self.t_exit + self._delay - 1e-9
        if pull:
            u_cmd = self.pull_command(float(ac.euler_I[1]), float(ac.alpha), float(ac.omega_B[1]))
        else:
            u_cmd = self.trim
        u_cmd = max(-1.0, min(1.0, u_cmd))
        dt = 0.0 if self.t_prev is None else t - self.t_prev
        self.t_prev = t
        self.stick += (1.0 - math.exp(-dt / self._lag)) * (u_cmd - self.stick)
        if airborne:
            phi, p = float(ac.euler_I[0]), float(ac.omega_B[0])
            roll = max(-1.0, min(1.0, -self._k_phi * phi - self._k_p * p))
        else:
            roll = 0.0
        return PilotInput(t, self.stick, roll, self._throttle, "automatic")
