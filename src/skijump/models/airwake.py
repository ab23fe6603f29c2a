"""Wind near the carrier: natural wind, free-air turbulence, carrier airwake and bow up-gust.

Composition (Wang et al. 2013: [V_WA]_I free-atmosphere wind in I, [V_WD]_S deck disturbance in S;
MIL-F-8785C section 3.7.4 / MIL-HDBK-1797 carrier airwake, u = u1+u2+u3+u4, v = v1+v4,
w = w1+w2+w3+w4)::

    total_I = natural_I + free_air_I + R_IS (steady_S + periodic_S + random_S + bow_gust_S)

total_I is the air velocity relative to the Earth (still air, ship steaming: total_I = 0; the wind
over deck is then the ship speed). Each component has a scale factor (0 switches it off).

- natural: steady wind V_n from direction psi_w relative to the ship's course (0 = from dead ahead,
  90 = from starboard): natural_I = -V_n (cos psi_w, sin psi_w, 0).
  Wind over deck WOD = |U e_x - natural_I| (ship speed U), along the unit vector d (ship relative
  to the air); X = x_S of the point (distance ahead of the pitch centre, m; the spec uses ft).
- free_air (u1, v1, w1, I axes): frozen 1-D turbulence carried by the air mass, sampled at
  xi = (p_I - natural_I t) . d, Dryden spectra Phi = Phi0/(1 + (L Omega)^2), L = 100 ft, so that
  sigma^2 = Phi0 pi/(2L) (Phi0 u 200, w 71.6 (ft/s)^2/(rad/ft); v assumed equal to w), shaping filter
  K/(1 + (L/V)s) realized as an exact AR(1) table in xi (turbulence.py).
- steady (u2, w2, S axes): u2 = WOD f_u(X), w2 = WOD f_w(X), tables in airwake.yaml (placeholder: the
  spec's burble curves were not available).
- periodic (u3, w3, S axes): u3 = theta_s WOD (a_u + b_u X_ft) cos(phi), w3 = theta_s WOD
  (a_w + b_w X_ft) cos(phi), phi = omega_p (t + X/WOD) + P: the pitch-induced disturbance convected
  aft with the wind over deck (the spec's t(1 - V/WOD) + X/WOD is this phase along an approach path);
  theta_s, omega_p the carrier's significant pitch amplitude and mean pitch frequency, P seeded uniform.
- random (u4, v4, w4, S axes): sigma(X) WOD n(t + X/WOD), n unit-variance first-order noise of time
  constant tau, convected with the wake (placeholder sigma(X), tau: spec figures not available).
- bow_gust (S axes, up = -z_S): w_b = -k_b WOD tan(theta_e) exp(-d/L_b) (1 - exp(-d/L_on))
  exp(-max(h, 0)/H_b) for d = x_S - lip_x > 0, h height above the lip, 0 elsewhere. No public
  quantitative model exists: this is the physics datasheet's placeholder form (section 5) with an
  onset length L_on that removes the step at the lip (an ASSUMPTION to calibrate against CFD).

Validity: the spec's airwake describes the approach aft of the ship; its use over the deck and ahead
of the bow (as the paper does) is an assumption. Units: m, s, m/s, rad. Deterministic: noise tables are
built in the constructor from the seed; wind() has no state.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from skijump.compiled import kernel
from skijump.errors import ConfigError
from skijump.models.deck import Deck
from skijump.models.states import CarrierState, WindSample
from skijump.models.turbulence import GridProcess, grid_sample
from skijump.params import Choice, Number, Section, Vector

FT = 0.3048  # m per ft
COMPONENTS = ("natural", "free_air", "steady", "periodic", "random", "bow_gust")

SCALES = Section(
    "scale factor of each wind component (0 = off, 1 = as specified)",
    {name: Number("-", 0.0, 10.0, default=1.0) for name in COMPONENTS},
)

AIRWAKE_MODELS: dict[str, Any] = {}
"""Airwake model registry: name -> class with ``from_config(cfg, deck, ship_speed, seed, pitch)`` and
``wind(t, point_I, carrier)`` (filled below: "mil_f_8785c"; :func:`register_airwake_model` adds one)."""


def register_airwake_model(name: str, cls: Any) -> None:
    """Plug in another airwake model, selectable as ``airwake.model: <name>``."""
    AIRWAKE_MODELS[name] = cls


SPEC = Section(
    "carrier airwake and natural wind",
    {
        "model": Choice(AIRWAKE_MODELS.keys(), default="mil_f_8785c",
                        doc="airwake model (AIRWAKE_MODELS): MIL-F-8785C components and the bow gust"),
        "scale": SCALES,
        "natural_speed_mps": Number("m/s", 0.0, 40.0, doc="natural wind speed V_n"),
        "natural_from_deg": Number("deg", -180.0, 180.0, doc="direction the wind comes from, re the course"),
        "free_air_phi0_u": Number("(ft/s)^2/(rad/ft)", 0.0, 1e4, doc="MIL-F-8785C Phi_u1 numerator"),
        "free_air_phi0_v": Number("(ft/s)^2/(rad/ft)", 0.0, 1e4, doc="Phi_v1 numerator"),
        "free_air_phi0_w": Number("(ft/s)^2/(rad/ft)", 0.0, 1e4, doc="Phi_w1 numerator"),
        "free_air_length_ft": Number("ft", 1.0, 5000.0, doc="scale length L of the free-air spectra"),
        "steady_x_m": Vector(6, "m", doc="X nodes of the steady-wake table (increasing)"),
        "steady_u_wod": Vector(6, "-", -1.0, 1.0, doc="u2/WOD at the nodes"),
        "steady_w_wod": Vector(6, "-", -1.0, 1.0, doc="w2/WOD at the nodes (down positive)"),
        "periodic_u": Vector(2, "-", doc="(a_u, b_u per ft) of u3/(theta_s WOD) = a_u + b_u X_ft"),
        "periodic_w": Vector(2, "-", doc="(a_w, b_w per ft) of w3/(theta_s WOD)"),
        "random_x_m": Vector(4, "m", doc="X nodes of the random-wake intensity table (increasing)"),
        "random_sigma_wod": Vector(4, "-", 0.0, 1.0, doc="sigma4/WOD at the nodes (u, v and w alike)"),
        "random_tau_s": Number("s", 0.01, 60.0, doc="time constant of the random wake"),
        "bow_k": Number("-", 0.0, 5.0, doc="bow gust strength k_b"),
        "bow_length_m": Number("m", 0.1, 500.0, doc="decay length L_b ahead of the lip"),
        "bow_onset_m": Number("m", 0.0, 50.0, doc="onset length L_on (0 = step at the lip)"),
        "bow_height_m": Number("m", 0.1, 200.0, doc="decay height H_b above the lip"),
        "duration_s": Number("s", 1.0, 1e5, doc="span of the precomputed noise tables (they repeat after)"),
        "extent_ahead_m": Number("m", 0.0, 1e5, doc="table margin ahead of the ship"),
        "extent_aft_m": Number("m", 0.0, 1e5, doc="table margin aft of the ship"),
        "grid_per_length": Number("-", 4, 200, integer=True, doc="grid nodes per correlation length"),
    },
    data_file="airwake.yaml",
)


def _increasing(values, path: str) -> None:
    if any(b <= a for a, b in zip(values, values[1:])):
        raise ConfigError(path, f"{list(values)} must be strictly increasing")


# scalars of the compiled wind field (indices into AirwakeKernel.scalars)
(W_WOD, W_THETA_S, W_OMEGA_P, W_PHASE_P, W_AU, W_BU, W_AW, W_BW, W_LIP_X, W_LIP_Z, W_BOW_K, W_BOW_L, W_BOW_ON,
 W_BOW_H, W_TAN_E, W_FREE_LO, W_FREE_STEP, W_RAND_LO, W_RAND_STEP) = range(19)
W_NAT, W_DIR, W_SCALE = 19, 22, 25  # natural_I (3), unit d (3), scale per COMPONENTS (6)
W_WIDTH = 31


class AirwakeKernel(NamedTuple):
    """Arrays of the wind field: scalars (W_*), steady table rows (X m, u2/WOD, w2/WOD), random-wake
    rows (X m, sigma4/WOD), and the noise tables of the free air and the random wake."""

    scalars: np.ndarray
    steady: np.ndarray
    random: np.ndarray
    free_table: np.ndarray
    rand_table: np.ndarray


@kernel
def steady_wake(K, X):
    w = K.scalars[W_WOD]
    st = K.steady
    return w * np.interp(X, st[0], st[1]), 0.0, w * np.interp(X, st[0], st[2])


@kernel
def periodic_wake(K, t, X):
    s = K.scalars
    wod = s[W_WOD]
    if s[W_THETA_S] == 0.0 or wod <= 1e-9:
        return 0.0, 0.0, 0.0
    Xft = X / FT
    c = math.cos(s[W_OMEGA_P] * (t + X / wod) + s[W_PHASE_P])
    k = s[W_THETA_S] * wod * c
    return k * (s[W_AU] + s[W_BU] * Xft), 0.0, k * (s[W_AW] + s[W_BW] * Xft)


@kernel
def random_wake(K, t, X):
    s = K.scalars
    sig = np.interp(X, K.random[0], K.random[1]) * s[W_WOD]
    zeta = t + X / max(s[W_WOD], 1.0)
    n = grid_sample(K.rand_table, s[W_RAND_LO], s[W_RAND_STEP], zeta)
    return sig * n[0], sig * n[1], sig * n[2]


@kernel
def bow_gust(K, x_S, z_S):
    s = K.scalars
    d = x_S - s[W_LIP_X]
    if d <= 0.0:
        return 0.0, 0.0, 0.0
    onset = 1.0 - math.exp(-d / s[W_BOW_ON]) if s[W_BOW_ON] > 0.0 else 1.0
    h = max(s[W_LIP_Z] - z_S, 0.0)
    w = s[W_BOW_K] * s[W_WOD] * s[W_TAN_E] * math.exp(-d / s[W_BOW_L]) * onset * math.exp(-h / s[W_BOW_H])
    return 0.0, 0.0, -w


@kernel
def free_air(K, t, p):
    s = K.scalars
    xi = 0.0
    for i in range(3):
        xi += (p[i] - s[W_NAT + i] * t) * s[W_DIR + i]
    return grid_sample(K.free_table, s[W_FREE_LO], s[W_FREE_STEP], xi)


@kernel
def wind_components(K, t, p, R_IS, pos_I):
    """The six components (rows, COMPONENTS order) of the wind in I at point p (I) and time t."""
    s = K.scalars
    d = p - pos_I
    pS = R_IS.T @ d
    X = pS[0]
    out = np.zeros((6, 3))
    for i in range(3):
        out[0, i] = s[W_NAT + i]
    out[1] = s[W_SCALE + 1] * free_air(K, t, p)
    parts = (steady_wake(K, X), periodic_wake(K, t, X), random_wake(K, t, X), bow_gust(K, X, pS[2]))
    for k in range(4):
        v = parts[k]
        for i in range(3):
            out[2 + k, i] = s[W_SCALE + 2 + k] * (R_IS[i, 0] * v[0] + R_IS[i, 1] * v[1] + R_IS[i, 2] * v[2])
    return out


class Airwake:
    """Deterministic, seeded wind field near the carrier (see module docstring)."""

    def __init__(self, cfg, deck: Deck, ship_speed: float, seed: int,
                 pitch: tuple[float, float] | None = None) -> None:
        _increasing(cfg.steady_x_m, "airwake.steady_x_m")
        _increasing(cfg.random_x_m, "airwake.random_x_m")
        self.cfg = cfg
        self.deck = deck
        self.scale = dict(cfg.scale)
        psi = math.radians(cfg.natural_from_deg)
        speed_n = self.scale["natural"] * cfg.natural_speed_mps
        self.natural_I = -speed_n * np.array([math.cos(psi), math.sin(psi), 0.0])
        rel = np.array([ship_speed, 0.0, 0.0]) - self.natural_I  # ship velocity relative to the air
        self.wod = float(np.hypot(rel[0], rel[1]))
        self.d = rel / self.wod if self.wod > 1e-9 else np.array([1.0, 0.0, 0.0])
        self.theta_s, self.omega_p = pitch if pitch is not None else (0.0, 0.0)
        ss = np.random.SeedSequence([int(seed), 0xA1B])
        r_free, r_rand, r_phase = (np.random.default_rng(s) for s in ss.spawn(3))
        self.phase_P = float(r_phase.uniform(0.0, 2.0 * math.pi))
        # free air: sigma^2 = Phi0 pi / (2L) in ft units, then to m/s
        L_ft = cfg.free_air_length_ft
        self.free_sigma = np.array([math.sqrt(p * math.pi / (2.0 * L_ft)) * FT for p in
                                    (cfg.free_air_phi0_u, cfg.free_air_phi0_v, cfg.free_air_phi0_w)])
        self.free_length = L_ft * FT
        span = self.wod * cfg.duration_s
        lo = deck.stern_x - cfg.extent_aft_m
        hi = deck.lip_x + span + cfg.extent_ahead_m
        self.free = GridProcess(self.free_sigma, [self.free_length] * 3, lo, hi,
                                self.free_length / cfg.grid_per_length, r_free)
        # random wake: unit noise in convected time zeta = t + X/WOD
        tau = cfg.random_tau_s
        wod = max(self.wod, 1.0)
        z_lo = (deck.stern_x - cfg.extent_aft_m) / wod
        z_hi = cfg.duration_s + (deck.lip_x + cfg.extent_ahead_m) / wod
        self.rand = GridProcess([1.0] * 3, [tau] * 3, z_lo, z_hi, tau / cfg.grid_per_length, r_rand)
        sc = np.zeros(W_WIDTH)
        sc[W_WOD], sc[W_THETA_S], sc[W_OMEGA_P], sc[W_PHASE_P] = self.wod, self.theta_s, self.omega_p, self.phase_P
        (sc[W_AU], sc[W_BU]), (sc[W_AW], sc[W_BW]) = cfg.periodic_u, cfg.periodic_w
        sc[W_LIP_X], sc[W_LIP_Z] = deck.lip_x, deck.lip_z
        sc[W_BOW_K], sc[W_BOW_L], sc[W_BOW_ON], sc[W_BOW_H] = cfg.bow_k, cfg.bow_length_m, cfg.bow_onset_m, cfg.bow_height_m
        sc[W_TAN_E] = math.tan(deck.exit_angle)
        sc[W_FREE_LO], sc[W_FREE_STEP] = self.free.lo, self.free.step
        sc[W_RAND_LO], sc[W_RAND_STEP] = self.rand.lo, self.rand.step
        sc[W_NAT:W_NAT + 3], sc[W_DIR:W_DIR + 3] = self.natural_I, self.d
        sc[W_SCALE:W_SCALE + 6] = [self.scale[name] for name in COMPONENTS]
        self.kernel = AirwakeKernel(sc, np.array([cfg.steady_x_m, cfg.steady_u_wod, cfg.steady_w_wod]),
                                    np.array([cfg.random_x_m, cfg.random_sigma_wod]), self.free.table, self.rand.table)

    @classmethod
    def from_config(cls, cfg, deck: Deck, ship_speed: float, seed: int,
                    pitch: tuple[float, float] | None = None) -> Airwake:
        """``pitch`` = (theta_s rad, omega_p rad/s) for the periodic wake, e.g.
        ``CarrierMotion.pitch_amplitude_frequency()``; None: no periodic wake (no pitch)."""
        return cls(cfg, deck, ship_speed, seed, pitch)

    # -- components (unscaled; S or I axes as named) ----------------------------------------------

    def steady_S(self, X: float) -> np.ndarray:
        return np.array(steady_wake(self.kernel, X))

    def periodic_S(self, t: float, X: float) -> np.ndarray:
        return np.array(periodic_wake(self.kernel, t, X))

    def random_S(self, t: float, X: float) -> np.ndarray:
        return np.array(random_wake(self.kernel, t, X))

    def bow_gust_S(self, x_S: float, z_S: float) -> np.ndarray:
        return np.array(bow_gust(self.kernel, x_S, z_S))

    def free_air_I(self, t: float, point_I) -> np.ndarray:
        return free_air(self.kernel, t, np.asarray(point_I, dtype=float))

    # -- the wind --------------------------------------------------------------------------------

    def wind(self, t: float, point_I, carrier: CarrierState) -> WindSample:
        """Air velocity (m/s, I, relative to the Earth) at point_I (m, I) at time t (s)."""
        comps = wind_components(self.kernel, float(t), np.asarray(point_I, dtype=float), carrier.R_IS,
                                np.asarray(carrier.position_I, dtype=float))
        total = comps[0] + comps[1] + comps[2] + comps[3] + comps[4] + comps[5]
        return WindSample(t=float(t), total_I=total, components_I=dict(zip(COMPONENTS, comps, strict=True)))

    def wind_over_deck(self) -> float:
        """Mean wind over deck WOD (m/s): ship speed relative to the natural wind, horizontal."""
        return self.wod


register_airwake_model("mil_f_8785c", Airwake)
