"""Closed-form heave, pitch and roll response amplitude operators of a ship in regular waves.

After Jensen, Mansour & Olsen, "Estimation of ship motions using closed-form expressions", Ocean
Engineering 31 (2004) 61-85 (as implemented in Fossen's MSS waveresponse345.m; physics datasheet
section 4). Per unit wave amplitude, for wave frequency omega (rad/s), ship speed U (m/s) and wave
direction beta relative to the ship (beta = pi: head seas, 0: following)::

    k = omega^2/g,  omega_e = omega - k U cos(beta),  k_e = |k cos(beta)|,  sigma = k_e L/2
    kappa = exp(-k_e T),  alpha = omega_e/omega
    A = 2 sin(k B alpha^2/2) exp(-k T alpha^2),  f = sqrt((1 - kT)^2 + (A^2/(k B alpha^3))^2)
    F = kappa f sin(sigma)/sigma                                  (heave excitation, -)
    G = kappa f (6/L) (1/sigma) (sin(sigma)/sigma - cos(sigma))    (pitch excitation, rad/m)
    omega_n = sqrt(g/(2T)),  zeta = A^2/(B alpha^3) sqrt(1/(8 k^3 T))
    heave, pitch: X = {F, G} omega_n^2 / sqrt((omega_n^2 - omega_e^2)^2 + (2 zeta omega_n omega_e)^2)
    roll: M/C44 = sin(beta) sqrt(2 zeta4 g / (omega4 omega_e nabla GM_T)),  omega4 = 2 pi/T4,
          Phi = (M/C44) omega4^2 / sqrt((omega4^2 - omega_e^2)^2 + (2 zeta4 omega4 omega_e)^2)

Each response lags its excitation by eps = atan2(2 zeta omega_n omega_e, omega_n^2 - omega_e^2).
Following/quartering seas: |omega_e| and |alpha| are used (the response's frequency is the magnitude
of the encounter frequency; the sign only mirrors the random phase), with |alpha| >= 1e-3.
Hull parameters: data/carrier_kuznetsov.yaml (L, B, T, Cb, GM_T, T4, zeta4). Units SI, rad.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.constants import g as G_ACC

from skijump.params import Number, Section

HULL = Section(
    "hull data for the closed-form ship response",
    {
        "length_wl_m": Number("m", 10.0, 500.0, doc="waterline length L"),
        "beam_wl_m": Number("m", 2.0, 100.0, doc="waterline beam B"),
        "draft_m": Number("m", 0.5, 30.0, doc="draught T"),
        "block_coefficient": Number("-", 0.3, 1.0, doc="Cb"),
        "gm_t_m": Number("m", 0.1, 20.0, doc="transverse metacentric height GM_T"),
        "roll_period_s": Number("s", 2.0, 60.0, doc="natural roll period T4"),
        "roll_damping": Number("-", 0.01, 1.0, doc="relative roll damping zeta4"),
    },
    data_file="carriers/{carrier}/hull.yaml",
)

_ALPHA_MIN = 1e-3  # keeps the closed forms finite where omega_e -> 0 (following seas)


def _oscillator(omega_n, zeta, omega_e):
    """Amplitude ratio omega_n^2/|..| and phase lag of a damped oscillator at omega_e."""
    den = np.hypot(omega_n**2 - omega_e**2, 2.0 * zeta * omega_n * omega_e)
    return omega_n**2 / den, np.arctan2(2.0 * zeta * omega_n * omega_e, omega_n**2 - omega_e**2)


class ShipResponse:
    """Heave (m/m), pitch (rad/m) and roll (rad/m) RAOs of a hull (see module docstring)."""

    def __init__(self, hull) -> None:
        self.L = hull.length_wl_m
        self.B = hull.beam_wl_m
        self.T = hull.draft_m
        self.nabla = hull.block_coefficient * self.L * self.B * self.T
        self.gm = hull.gm_t_m
        self.omega4 = 2.0 * math.pi / hull.roll_period_s
        self.zeta4 = hull.roll_damping

    @staticmethod
    def encounter_frequency(omega, speed: float, beta: float):
        """omega_e = omega - omega^2 U cos(beta)/g (signed), rad/s."""
        omega = np.asarray(omega, dtype=float)
        return omega - omega**2 / G_ACC * speed * math.cos(beta)

    def rao(self, omega, speed: float, beta: float):
        """(|omega_e|, amplitudes (3, n) heave/pitch/roll per m of wave, phase lags (3, n)) at omega."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        L, B, T = self.L, self.B, self.T
        k = w**2 / G_ACC
        we_signed = w - k * speed * math.cos(beta)
        we = np.maximum(np.abs(we_signed), _ALPHA_MIN * w)
        ke = np.abs(k * math.cos(beta))
        sigma = ke * L / 2.0
        kappa = np.exp(-ke * T)
        alpha = we / w
        A = 2.0 * np.sin(k * B * alpha**2 / 2.0) * np.exp(-k * T * alpha**2)
        f = np.sqrt((1.0 - k * T) ** 2 + (A**2 / (k * B * alpha**3)) ** 2)
        small = sigma < 1e-4  # series limits: sin(s)/s -> 1, (sin(s)/s - cos(s))/s -> s/3
        s = np.where(small, 1.0, sigma)
        sinc = np.where(small, 1.0 - sigma**2 / 6.0, np.sin(s) / s)
        pitch_shape = np.where(small, sigma / 3.0, (np.sin(s) / s - np.cos(s)) / s)
        F = kappa * f * sinc
        Gp = kappa * f * (6.0 / L) * pitch_shape
        omega_n = math.sqrt(G_ACC / (2.0 * T))
        zeta = (A**2 / (B * alpha**3)) * np.sqrt(1.0 / (8.0 * k**3 * T))
        gain, lag = _oscillator(omega_n, zeta, we)
        m_over_c = abs(math.sin(beta)) * np.sqrt(2.0 * self.zeta4 * G_ACC / (self.omega4 * we * self.nabla * self.gm))
        gain4, lag4 = _oscillator(self.omega4, self.zeta4, we)
        amps = np.vstack([F * gain, Gp * gain, m_over_c * gain4])
        lags = np.vstack([lag, lag, lag4])
        return we, amps, lags
