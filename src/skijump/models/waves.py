"""Ocean wave spectra (one-sided, in wave frequency omega, rad/s) and the Bales sea-state table.

Spectra (Hs significant wave height, m; Tp = 2 pi / omega_p modal period, s):

- ITTC / modified Pierson-Moskowitz (two parameters)::

      S_PM(omega) = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4)        [m^2 s/rad]

  (= 487 Hs^2/T0^4 omega^-5 exp(-1949/(T0^4 omega^4)), Fossen MSS waveSpectrum.m; m0 = Hs^2/16).
- JONSWAP: S_J = C S_PM gamma^r, r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
  sigma = sigma_a (omega <= omega_p) or sigma_b; C normalizes numerically so that m0 = Hs^2/16.

Spectral moments m_n = int omega^n S domega; significant height Hs = 4 sqrt(m0).
Sea states: Bales (1983) North Atlantic table, data/sea_states.yaml (physics datasheet section 4).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from skijump.params import Number, Section, load_data_file

SEA_STATE = Section(
    "one row of the Bales (1983) sea-state table",
    {
        "hs_m": Number("m", 0.0, 20.0, doc="mean significant wave height"),
        "hs_min_m": Number("m", 0.0, 20.0),
        "hs_max_m": Number("m", 0.0, 20.0),
        "tp_s": Number("s", 1.0, 30.0, doc="most probable modal period"),
        "tp_min_s": Number("s", 1.0, 30.0),
        "tp_max_s": Number("s", 1.0, 30.0),
        "wind_mps": Number("m/s", 0.0, 50.0, doc="mean sustained wind at 19.5 m"),
    },
)

SEA_STATES = {f"ss{n}": SEA_STATE for n in (3, 4, 5, 6)}


def sea_state(number: int):
    """The Bales table row (a Config) for sea state 3..6."""
    return _sea_states()[f"ss{number}"]


@cache
def _sea_states() -> dict:
    """The sea-state table, read once a process (a file of the installed package)."""
    return load_data_file("sea_states.yaml", SEA_STATES)


class WaveSpectrum:
    """One-sided wave elevation spectrum S(omega), m^2 s/rad (see module docstring)."""

    def __init__(self, family: str, hs: float, tp: float, gamma: float = 3.3,
                 sigma_a: float = 0.07, sigma_b: float = 0.09) -> None:
        if family not in ("ittc", "jonswap"):
            raise ValueError(f"unknown spectrum family {family!r}")
        self.family = family
        self.hs = hs
        self.tp = tp
        self.omega_p = 2.0 * math.pi / tp
        self.gamma, self.sigma_a, self.sigma_b = gamma, sigma_a, sigma_b
        self._c = 1.0
        if family == "jonswap":
            # normalize so that m0 = Hs^2/16 (fine quadrature over the spectrum's support)
            w = np.linspace(0.05 * self.omega_p, 20.0 * self.omega_p, 200001)
            self._c = (hs * hs / 16.0) / np.trapezoid(self(w), w)

    def __call__(self, omega):
        w = np.asarray(omega, dtype=float)
        wp = self.omega_p
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            s = 5.0 / 16.0 * self.hs**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (wp / w) ** 4)
            if self.family == "jonswap":
                sig = np.where(w <= wp, self.sigma_a, self.sigma_b)
                s = s * self._c * self.gamma ** np.exp(-((w - wp) ** 2) / (2.0 * sig**2 * wp**2))
        return np.where(w > 0.0, np.nan_to_num(s), 0.0)

    def moment(self, n: int, w_lo: float = 1e-3, w_hi: float | None = None) -> float:
        """m_n over [w_lo, w_hi] (default: up to 20 omega_p), by fine trapezoidal quadrature."""
        w = np.linspace(w_lo, w_hi or 20.0 * self.omega_p, 200001)
        return float(np.trapezoid(w**n * self(w), w))
