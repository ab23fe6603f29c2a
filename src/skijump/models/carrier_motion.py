"""Carrier motion in a seaway: heave, pitch and roll as a stationary Gaussian random process.

Model (Wang et al. 2013 section 3.1: stationary, zero-mean, ergodic deck motion). Each degree of
freedom j in (heave, pitch, roll) is a sum of N harmonics with seeded random phases::

    x_j(t) = sum_i a_ji cos(omega_i t + eps_i - lag_ji + shift_j)
    x_j'(t) = -sum_i a_ji omega_i sin(...),   x_j''(t) = -sum_i a_ji omega_i^2 cos(...)   (analytic)

- model "sea": wave components at wave frequencies w_k, one per bin of width dw over
  [omega_min, omega_max] at a seeded random point inside its bin (so the record never repeats), with
  wave amplitude sqrt(2 S(w_k) dw) (waves.py: ITTC/PM or JONSWAP, Bales sea state 3..6, optional
  swell from its own direction), each mapped through the RAOs of ship_response.py:
  a_ji = sqrt(2 S(w_k) dw) RAO_j(w_k), omega_i = |omega_e(w_k)| (encounter frequency). One random
  phase per wave component is shared by the three dofs (heave, pitch, roll of one wave are coherent).
  Target one-sided spectrum in encounter frequency: S_j(omega_e) = RAO_j^2 S(w) / |d omega_e / d w|.
- model "spectrum": a deck-motion spectrum given directly per dof, the second-order shape
  S_j(w) = c_j / ((w_j^2 - w^2)^2 + (2 zeta w_j w)^2), c_j set so that 2 sqrt(m0) equals the configured
  significant amplitude; independent phases per dof.
- model "still": no wave motion.

Kinematics of S in I (I: x along the mean course, z down, origin on the mean sea surface at the
initial position of S; S: x bow, z down): position (U t, 0, -h_cm - heave), Euler angles
(roll, pitch, 0) z-y-x, omega_S = E(phi, theta) euler_rate, omega_dot_S = E euler_acc + E_dot euler_rate
(frames.py). Heave up positive, pitch bow up positive, roll starboard down positive. No surge, sway
or yaw. Significant single amplitude = 2 sqrt(m0).

Default (paper's example, Sea State 4): ITTC spectrum with the Bales SS4 mean Hs 1.88 m but modal
period 13 s (inside the Bales SS4 range 6.1-15.2 s), waves 45 deg off the bow (beta 135 deg), 12.86 m/s:
heave 0.38 m, pitch 0.46 deg, roll 0.17 deg significant, mean pitch encounter frequency 0.68 rad/s
(physics datasheet section 4). The SS4 most probable period 8.8 s gives only 0.03 m / 0.05 deg: a
270 m hull barely responds to a 120 m wave, so realistic SS4 deck motion needs the long-period part
of the range (or a swell, or model "spectrum").
References: Jensen, Mansour & Olsen (2004); Fossen, Handbook of Marine Craft Hydrodynamics (2011).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from skijump.compiled import kernel
from skijump.models.catalog import CARRIER_TYPE
from skijump.models.frames import euler_rates_matrix, euler_rates_matrix_dot, euler_to_matrix
from skijump.models.ship_response import HULL, ShipResponse
from skijump.models.states import CarrierState
from skijump.models.waves import WaveSpectrum, sea_state
from skijump.params import Choice, Flag, Number, Section

DOFS = ("heave", "pitch", "roll")

SWELL = Section(
    "swell: a second, narrow (JONSWAP) wave system from its own direction",
    {
        "enabled": Flag(doc="add the swell"),
        "hs_m": Number("m", 0.0, 10.0, doc="swell significant height"),
        "tp_s": Number("s", 5.0, 30.0, doc="swell modal period"),
        "heading_deg": Number("deg", 0.0, 360.0, doc="swell direction relative to the ship (180 = from ahead)"),
        "gamma": Number("-", 1.0, 10.0, doc="JONSWAP peakedness of the swell"),
    },
    data_file="swell.yaml",
)

DECK_SPECTRUM = Section(
    "directly configured deck-motion spectrum (model 'spectrum'), second-order shape per dof",
    {
        "heave_sig_m": Number("m", 0.0, 20.0, doc="significant heave amplitude 2 sqrt(m0)"),
        "pitch_sig_deg": Number("deg", 0.0, 20.0, doc="significant pitch amplitude"),
        "roll_sig_deg": Number("deg", 0.0, 30.0, doc="significant roll amplitude"),
        "heave_omega_rps": Number("rad/s", 0.05, 5.0, doc="heave peak (encounter) frequency"),
        "pitch_omega_rps": Number("rad/s", 0.05, 5.0, doc="pitch peak frequency"),
        "roll_omega_rps": Number("rad/s", 0.05, 5.0, doc="roll peak frequency"),
        "damping": Number("-", 0.02, 1.0, doc="relative damping of the shape (bandwidth)"),
    },
    data_file="deck_motion_spectrum.yaml",
)

MOTION_MODELS: dict[str, Callable[..., CarrierMotion]] = {}
"""Carrier-motion model registry: name -> builder(cfg, rng, h_cm) of a :class:`CarrierMotion`
(filled below: "still", "sea", "spectrum"; :func:`register_motion_model` adds one)."""


def register_motion_model(name: str, builder: Callable[..., CarrierMotion]) -> None:
    """Plug in another carrier-motion model, selectable as ``carrier.model: <name>``."""
    MOTION_MODELS[name] = builder


SPEC = Section(
    "carrier motion (sea-state driven random deck motion)",
    {
        "type": CARRIER_TYPE,
        "speed_mps": Number("m/s", 0.0, 20.0, doc="ship speed U along its mean course"),
        "model": Choice(MOTION_MODELS.keys(), doc="motion model (MOTION_MODELS)"),
        "sea_state": Number("-", 3, 6, integer=True, doc="Bales sea state"),
        "spectrum": Choice(("ittc", "jonswap"), doc="wave spectrum family"),
        "hs_m": Number("m", 0.0, 20.0, doc="significant wave height; 0 = the sea state's mean"),
        "tp_s": Number("s", 0.0, 30.0, doc="modal period; 0 = the sea state's most probable"),
        "gamma": Number("-", 1.0, 10.0, doc="JONSWAP peakedness"),
        "heading_deg": Number("deg", 0.0, 360.0,
                              doc="wave direction relative to the ship: 180 head seas, 90 beam, 0 following"),
        "swell": SWELL,
        "n_components": Number("-", 8, 4000, integer=True, doc="harmonics per wave system"),
        "omega_min_rps": Number("rad/s", 0.01, 10.0, doc="lowest wave frequency"),
        "omega_max_rps": Number("rad/s", 0.05, 20.0, doc="highest wave frequency"),
        "hull": HULL,
        "deck_spectrum": DECK_SPECTRUM,
    },
    data_file="carriers/{carrier}/motion.yaml",
    selects={"carrier": ("type",)},
)


def _cm_height_default() -> float:
    from skijump.models.deck import SPEC as DECK_SPEC  # the deck's data file owns h_cm

    return DECK_SPEC.validate({}, "deck").cm_height_wl_m


@kernel
def harmonic_sums(re, im, omega, t):
    """Re(sum_i (re_ji + i im_ji) exp(i omega_i t)) for every row j (compiled)."""
    out = np.zeros(re.shape[0])
    for i in range(omega.shape[0]):
        c, s = math.cos(omega[i] * t), math.sin(omega[i] * t)
        for j in range(re.shape[0]):
            out[j] += re[j, i] * c - im[j, i] * s
    return out


# carrier_kinematics() output: position, velocity, acceleration of S in I; Euler angles, rates;
# omega_S and its derivative; R_IS (row-major)
K_POS, K_VEL, K_ACC, K_EULER, K_RATE, K_OMEGA, K_DOMEGA, K_R = 0, 3, 6, 9, 12, 15, 18, 21
K_WIDTH = K_R + 9  # floats of a row (R_IS row-major last)


@kernel
def carrier_kinematics(re, im, omega, t, speed, h_cm, out):
    """The carrier's motion at t (K_* offsets, into ``out``, K_WIDTH floats) from the harmonic
    coefficients (module docstring)."""
    v = harmonic_sums(re, im, omega, t)
    h, th, ph = v[0], v[1], v[2]
    hd, thd, phd = v[3], v[4], v[5]
    hdd, thdd, phdd = v[6], v[7], v[8]
    out[:] = 0.0
    out[K_POS], out[K_POS + 2] = speed * t, -h_cm - h
    out[K_VEL], out[K_VEL + 2] = speed, -hd
    out[K_ACC + 2] = -hdd
    out[K_EULER], out[K_EULER + 1] = ph, th
    out[K_RATE], out[K_RATE + 1] = phd, thd
    E = euler_rates_matrix(ph, th)
    Ed = euler_rates_matrix_dot(ph, th, phd, thd)
    rate = out[K_RATE:K_RATE + 3]
    acc = np.array([phdd, thdd, 0.0])
    out[K_OMEGA:K_OMEGA + 3] = E @ rate
    out[K_DOMEGA:K_DOMEGA + 3] = E @ acc + Ed @ rate
    out[K_R:K_R + 9] = euler_to_matrix(ph, th, 0.0).ravel()


@kernel
def carrier_kinematics_at(re, im, omega, times, speed, h_cm, out):
    """:func:`carrier_kinematics` at each of ``times`` (s), into the rows of ``out`` (len(times) x K_WIDTH)."""
    for i in range(times.shape[0]):
        carrier_kinematics(re, im, omega, times[i], speed, h_cm, out[i])


class CarrierMotion:
    """Seeded realization of the carrier's motion; :meth:`state` is a pure function of t."""

    def __init__(self, speed: float, omega, amps, phases, cm_height_wl: float) -> None:
        self.speed = float(speed)
        self.cm_height_wl = float(cm_height_wl)
        self.omega = np.asarray(omega, dtype=float)  # (N,) rad/s
        self.amps = np.asarray(amps, dtype=float).reshape(3, -1)  # (3, N) m, rad, rad
        self.phases = np.asarray(phases, dtype=float).reshape(3, -1)  # (3, N) rad
        # x_j = Re(sum_i c_ji exp(i omega_i t)), c = a exp(i phase); rows: x, x', x'' of the 3 dofs
        c = self.amps * np.exp(1j * self.phases)
        coef = np.vstack([c, c * (1j * self.omega), c * -(self.omega**2)])
        self._re, self._im = np.ascontiguousarray(coef.real), np.ascontiguousarray(coef.imag)

    @classmethod
    def from_config(cls, cfg, seed: int, cm_height_wl: float | None = None) -> CarrierMotion:
        """Build from the validated "carrier" section; ``cm_height_wl`` (m): height of S above the
        waterline, default the deck data file's value (pass ``Deck``'s to stay consistent)."""
        h_cm = _cm_height_default() if cm_height_wl is None else cm_height_wl
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x5EA]))
        return MOTION_MODELS[cfg.model](cfg, rng, h_cm)

    @classmethod
    def _still(cls, cfg, rng, h_cm: float) -> CarrierMotion:
        return cls(cfg.speed_mps, np.zeros(0), np.zeros((3, 0)), np.zeros((3, 0)), h_cm)

    @classmethod
    def _from_sea(cls, cfg, rng, h_cm: float) -> CarrierMotion:
        if cfg.omega_max_rps <= cfg.omega_min_rps:
            from skijump.errors import ConfigError

            raise ConfigError("carrier.omega_max_rps", f"must exceed omega_min_rps ({cfg.omega_min_rps:g})")
        row = sea_state(cfg.sea_state)
        hs = cfg.hs_m or row.hs_m
        tp = cfg.tp_s or row.tp_s
        if tp < 2.0:
            from skijump.errors import ConfigError

            raise ConfigError("carrier.tp_s", f"{tp:g} s is too short; allowed 0 (table) or [2, 30] s")
        systems = [(WaveSpectrum(cfg.spectrum, hs, tp, cfg.gamma), cfg.heading_deg)]
        if cfg.swell.enabled:
            systems.append((WaveSpectrum("jonswap", cfg.swell.hs_m, cfg.swell.tp_s, cfg.swell.gamma),
                            cfg.swell.heading_deg))
        resp = ShipResponse(cfg.hull)
        om, am, ph = [], [], []
        n = cfg.n_components
        dw = (cfg.omega_max_rps - cfg.omega_min_rps) / n
        for spectrum, heading in systems:
            w = cfg.omega_min_rps + (np.arange(n) + rng.uniform(0.0, 1.0, n)) * dw
            eps = rng.uniform(0.0, 2.0 * math.pi, n)
            beta = math.radians(heading)
            we, rao, lag = resp.rao(w, cfg.speed_mps, beta)
            a = np.sqrt(2.0 * spectrum(w) * dw)
            # pitch is the wave slope (sine) term, bow-up positive when the wave ahead is higher:
            # sign -cos(beta) (head seas: +), shift -pi/2 turns cos into sin.
            pitch_sign = -math.copysign(1.0, math.cos(beta)) if abs(math.cos(beta)) > 1e-12 else 1.0
            amps = rao * a
            amps[1] *= pitch_sign
            shift = np.array([[0.0], [-math.pi / 2.0], [0.0]])
            om.append(we)
            am.append(amps)
            ph.append(eps - lag + shift)
        return cls(cfg.speed_mps, np.concatenate(om), np.concatenate(am, axis=1), np.concatenate(ph, axis=1), h_cm)

    @classmethod
    def _from_deck_spectrum(cls, cfg, rng, h_cm: float) -> CarrierMotion:
        ds = cfg.deck_spectrum
        n = cfg.n_components
        sig = (ds.heave_sig_m, math.radians(ds.pitch_sig_deg), math.radians(ds.roll_sig_deg))
        peak = (ds.heave_omega_rps, ds.pitch_omega_rps, ds.roll_omega_rps)
        om, amps, phs = [], np.zeros((3, 3 * n)), np.zeros((3, 3 * n))
        for j in range(3):
            lo, hi = 0.2 * peak[j], 3.0 * peak[j]  # shape's power outside is < 1 % for damping <= 0.3
            dw = (hi - lo) / n
            w = lo + (np.arange(n) + rng.uniform(0.0, 1.0, n)) * dw
            shape = 1.0 / ((peak[j] ** 2 - w**2) ** 2 + (2.0 * ds.damping * peak[j] * w) ** 2)
            a = np.sqrt(2.0 * shape * dw)
            m0 = 0.5 * np.sum(a**2)
            a *= (sig[j] / 2.0) / math.sqrt(m0)  # 2 sqrt(m0) = significant amplitude
            om.append(w)
            amps[j, j * n:(j + 1) * n] = a
            phs[j, j * n:(j + 1) * n] = rng.uniform(0.0, 2.0 * math.pi, n)
        return cls(cfg.speed_mps, np.concatenate(om), amps, phs, h_cm)

    # -- evaluation ----------------------------------------------------------------------------

    def dof(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, x', x'') for (heave m up, pitch rad, roll rad) at time t (s)."""
        v = harmonic_sums(self._re, self._im, self.omega, float(t))
        return v[0:3], v[3:6], v[6:9]

    def state(self, t: float) -> CarrierState:
        """The carrier's motion at time t (s); a pure function of t, analytic derivatives."""
        v = np.empty(K_WIDTH)
        carrier_kinematics(self._re, self._im, self.omega, float(t), self.speed, self.cm_height_wl, v)
        return CarrierState(float(t), v[K_POS:K_POS + 3], v[K_VEL:K_VEL + 3], v[K_ACC:K_ACC + 3],
                            v[K_EULER:K_EULER + 3], v[K_RATE:K_RATE + 3], v[K_OMEGA:K_OMEGA + 3],
                            v[K_DOMEGA:K_DOMEGA + 3], v[K_R:K_R + 9].reshape(3, 3))

    def kinematics(self, times: np.ndarray) -> np.ndarray:
        """The motion at each of ``times`` (s) as :meth:`state` computes it (the same compiled
        function, the same bits), one row a time: position, velocity, acceleration of S in I,
        Euler angles, their rates, omega_S, its derivative, R_IS row-major (``K_*`` offsets,
        K_WIDTH floats). A node that publishes the motion of many steps computes them in one call."""
        times = np.ascontiguousarray(times, dtype=float)
        out = np.empty((times.shape[0], K_WIDTH))
        carrier_kinematics_at(self._re, self._im, self.omega, times, self.speed, self.cm_height_wl, out)
        return out

    # -- statistics of the realization ----------------------------------------------------------

    def moments(self, dof: str) -> tuple[float, float]:
        """(m0, m1) of the realized spectrum of ``dof`` (one of DOFS), in its unit^2 and x rad/s."""
        a2 = 0.5 * self.amps[DOFS.index(dof)] ** 2
        return float(np.sum(a2)), float(np.sum(a2 * self.omega))

    def significant_amplitude(self, dof: str) -> float:
        """2 sqrt(m0) of ``dof`` (m or rad)."""
        return 2.0 * math.sqrt(self.moments(dof)[0])

    def pitch_amplitude_frequency(self) -> tuple[float, float]:
        """(theta_s, omega_p): significant pitch amplitude 2 sqrt(m0) (rad) and mean pitch frequency
        m1/m0 (rad/s), the MIL-F-8785C periodic-wake inputs; (0, 0) without pitch motion."""
        m0, m1 = self.moments("pitch")
        if m0 <= 0.0:
            return 0.0, 0.0
        return 2.0 * math.sqrt(m0), m1 / m0


register_motion_model("still", CarrierMotion._still)
register_motion_model("sea", CarrierMotion._from_sea)
register_motion_model("spectrum", CarrierMotion._from_deck_spectrum)
