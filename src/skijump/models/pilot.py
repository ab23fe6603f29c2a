"""Pilot model (the paper's Table 1): full afterburner, nose held down on deck, stick pull after the exit.

Outputs the same normalized controls a human console gives (``PilotInput``: stick -1..1, +1 full
aft = nose up; throttle 0..1, 1 = full afterburner).

    throttle = throttle_setting (1: full afterburner, from the holdback on)
    before the pull:  u_cmd = pre_pull_stick        (stick forward: alpha near zero on the deck run,
                                                     the paper's section 6.2 "drag reduced ... AOA close to zero")
    after the pull:   stick mode     u_cmd = pull_stick                (the stick pulled to a fixed aft position
                                                                        and held: the paper's "pulling stick")
                      attitude mode  u_cmd = k_theta (theta_cmd - theta) - k_q q
                      rate mode      u_cmd = k_q (q_cmd - q)
    stick:            u' = (sat(u_cmd) - u) / tau_p  (pilot lag, exact discretization over each step)
    roll:             stick_roll = sat(-k_phi phi - k_p p)   (wings level)

theta: pitch attitude relative to I (rad), q: body pitch rate (rad/s), phi/p: roll and roll rate.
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
        "pre_pull_stick": Number("-", -1.0, 1.0, default=-0.6,
                                 doc="stick held on the deck run and until the pull (negative = forward)"),
        "pull_delay_s": Number("s", 0.0, 10.0, default=0.0, doc="pull this long after the ramp exit (B-/C- 0, B+/C+ 1)"),
        "mode": Choice(("stick", "attitude", "rate"), default="stick",
                       doc="pull to a fixed stick position, a pitch attitude or a pitch rate"),
        "pull_stick": Number("-", -1.0, 1.0, default=0.7, doc="stick position of the pull in stick mode (+ aft)"),
        "pitch_command_deg": Number("deg", -10.0, 40.0, default=14.0, doc="commanded pitch attitude"),
        "pitch_rate_command_dps": Number("deg/s", -20.0, 30.0, default=4.0, doc="commanded pitch rate"),
        "k_theta": Number("1/rad", 0.0, 50.0, default=4.0, doc="stick per rad of attitude error"),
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
        self.stick = cfg.pre_pull_stick
        self.t_prev: float | None = None
        self.t_exit = math.nan
        self.theta_cmd = math.radians(cfg.pitch_command_deg)
        self.q_cmd = math.radians(cfg.pitch_rate_command_dps)

    @classmethod
    def from_config(cls, cfg) -> Pilot:
        return cls(cfg)

    def step(self, t: float, ac: AircraftState) -> PilotInput:
        c = self.cfg
        if ac.phase == "airborne" and not math.isfinite(self.t_exit):
            self.t_exit = t
        pull = math.isfinite(self.t_exit) and t >= self.t_exit + c.pull_delay_s - 1e-9
        theta, phi = float(ac.euler_I[1]), float(ac.euler_I[0])
        p, q = float(ac.omega_B[0]), float(ac.omega_B[1])
        if pull:
            if c.mode == "stick":
                u_cmd = c.pull_stick
            elif c.mode == "attitude":
                u_cmd = c.k_theta * (self.theta_cmd - theta) - c.k_q * q
            else:
                u_cmd = c.k_q * (self.q_cmd - q)
        else:
            u_cmd = c.pre_pull_stick
        u_cmd = max(-1.0, min(1.0, u_cmd))
        dt = 0.0 if self.t_prev is None else t - self.t_prev
        self.t_prev = t
        self.stick += (1.0 - math.exp(-dt / c.lag_s)) * (u_cmd - self.stick)
        roll = max(-1.0, min(1.0, -c.k_phi * phi - c.k_p * p)) if ac.phase == "airborne" else 0.0
        return PilotInput(t=t, stick_pitch=self.stick, stick_roll=roll, throttle=c.throttle, source="automatic")
