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
- random (u4, v4, w4, S axes): sigma(X) WOD n(t + X/WOD; X), unit-variance first-order noise of time
  constant tau(X), convected with the wake. The spec gives sigma(X) and tau(X) as curves of the
  distance from the ship; here tables at nodes X_k (airwake.yaml), each node with its own unit
  process n_k of time constant tau_k, and between nodes k, k+1 (fraction f)
  n = cos(pi f/2) n_k + sin(pi f/2) n_{k+1}: unit variance everywhere, the node's own tau at a node,
  autocorrelation cos^2 e^(-s/tau_k) + sin^2 e^(-s/tau_{k+1}) between (no state: wind() stays a
  pure function). Outside the nodes the end values hold.
- bow_gust (S axes): the flow climbing the bow and ramp, as the potential flow over a 2-D Rankine
  half-body (a line source in the oncoming stream, mirrored in the sea surface; Anderson,
  Fundamentals of Aerodynamics, section 3.11, REC) whose height far aft is the lip's height above
  the waterline h_L and whose nose (stagnation point, at sea level) is the stem, ``bow_stem_m``
  ahead of the lip. With U the headwind component of the wind over deck, the source at x_src =
  x_stem - h_L/pi, xi = x_S - x_src (ahead +) and eta the height above the waterline:
  u_b = k U (h_L/pi) xi / r^2 (toward the bow: a headwind deficit), w_b = -k U (h_L/pi) eta / r^2
  (up-wash; down positive), r^2 = xi^2 + eta^2, k = ``bow_k``. Exact potential flow for k = 1:
  zero relative velocity at the stem, up-wash (h_L/pi)/(1 + 1/pi^2) U = 0.29 U above the stem at
  lip height, decaying as 1/r ahead (2-D: an upper bound beyond about one beam ahead, where a 3-D bow
  decays as 1/r^2). Separation at the bow edge (CFD: Yang et al. 2024, the Liaoning's up-turned bow
  separates the flow over the forward deck) is not modelled.

Validity: the spec's airwake describes the approach aft of the ship; its use over the deck and ahead
of the bow (as the paper does) is an assumption. Units: m, s, m/s, rad. Deterministic: noise tables are
built in the constructor from the seed; wind() has no state.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from skijump.compiled import kernel, specialization
from skijump.errors import ConfigError
from skijump.models.deck import Deck
from skijump.models.frames import euler_to_matrix
from skijump.models.states import CarrierState, WindSample
from skijump.models.turbulence import GridProcess, grid_sample
from skijump.params import Choice, Number, Section, Vector

FT = 0.3048  # m per ft
RANDOM_NODES = 6  # nodes of the random-wake sigma(X), tau(X) tables
COMPONENTS = ("natural", "free_air", "steady", "periodic", "random", "bow_gust")

SCALES = Section(
    "scale factor of each wind component (0 = off, 1 = as specified)",
    {name: Number("-", 0.0, 10.0, default=1.0) for name in COMPONENTS},
)

AIRWAKE_MODELS: dict[str, Any] = {}
"""Airwake model registry: name -> class with ``from_config(cfg, deck, ship_speed, seed, pitch)``,
``wind(t, point_I, carrier)`` and ``sample(t, point_I, carrier)`` (the wind with its row: ROW_*)
(filled below: "mil_f_8785c"; :func:`register_airwake_model` adds one)."""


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
        "random_x_m": Vector(RANDOM_NODES, "m", doc="X nodes of the random-wake tables (increasing)"),
        "random_sigma_wod": Vector(RANDOM_NODES, "-", 0.0, 1.0, doc="sigma4/WOD at the nodes (u, v and w alike)"),
        "random_tau_s": Vector(RANDOM_NODES, "s", 0.05, 60.0, doc="time constant tau4 of the random wake at the nodes"),
        "bow_k": Number("-", 0.0, 5.0, doc="bow flow strength k (1: the potential flow over the half-body)"),
        "bow_stem_m": Number("m", -50.0, 50.0, doc="x_S of the stem (waterline) minus that of the lip (flare: < 0)"),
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
(W_WOD, W_THETA_S, W_OMEGA_P, W_PHASE_P, W_AU, W_BU, W_AW, W_BW, W_BOW_SRC, W_BOW_WL, W_BOW_K, W_BOW_H, W_BOW_U,
 W_FREE_LO, W_FREE_STEP, W_RAND_LO, W_RAND_STEP) = range(17)
W_NAT, W_DIR, W_SCALE = 17, 20, 23  # natural_I (3), unit d (3), scale per COMPONENTS (6)
W_WIDTH = 29


class AirwakeKernel(NamedTuple):
    """Arrays of the wind field: scalars (W_*), steady table rows (X m, u2/WOD, w2/WOD), random-wake
    rows (X m, sigma4/WOD, tau4 s), the free air's noise table and the random wake's unit-noise
    tables, one per node (node, channel, sample)."""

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
    xs = K.random[0]
    sig = np.interp(X, xs, K.random[1]) * s[W_WOD]
    zeta = t + X / max(s[W_WOD], 1.0)
    m = xs.shape[0]
    x = X
    if x <= xs[0]:
        n = grid_sample(K.rand_table[0], s[W_RAND_LO], s[W_RAND_STEP], zeta)
    elif x >= xs[m - 1]:
        n = grid_sample(K.rand_table[m - 1], s[W_RAND_LO], s[W_RAND_STEP], zeta)
    else:
        k = int(np.searchsorted(xs, X, side="right")) - 1
        f = (X - xs[k]) / (xs[k + 1] - xs[k])
        a, b = math.cos(0.5 * math.pi * f), math.sin(0.5 * math.pi * f)
        n0 = grid_sample(K.rand_table[k], s[W_RAND_LO], s[W_RAND_STEP], zeta)
        n1 = grid_sample(K.rand_table[k + 1], s[W_RAND_LO], s[W_RAND_STEP], zeta)
        n = a * n0 + b * n1
    return sig * n[0], sig * n[1], sig * n[2]


@kernel
def bow_gust(K, x_S, z_S):
    """Perturbation of the half-body potential flow at (x_S, z_S) in S: (u fore, 0, w down), m/s."""
    s = K.scalars
    xi = x_S - s[W_BOW_SRC]
    eta = s[W_BOW_WL] - z_S
    r2 = xi * xi + eta * eta
    if eta <= 0.0 or r2 <= 1e-12:
        return 0.0, 0.0, 0.0
    c = s[W_BOW_K] * s[W_BOW_U] * s[W_BOW_H] / (math.pi * r2)
    return c * xi, 0.0, -c * eta


@kernel
def free_air(K, t, p):
    s = K.scalars
    xi = 0.0
    for i in range(3):
        xi += (p[i] - s[W_NAT + i] * t) * s[W_DIR + i]
    return grid_sample(K.free_table, s[W_FREE_LO], s[W_FREE_STEP], xi)


@kernel
def wind_components(K, t, p, R_IS, pos_I, out):
    """The six components of the wind in I at point p (I) and time t into the rows of ``out`` (7 x 3,
    COMPONENTS order), and their sum, the total, into its last row."""
    s = K.scalars
    d = p - pos_I
    pS = R_IS.T @ d
    X = pS[0]
    for i in range(3):
        out[0, i] = s[W_NAT + i]
    out[1] = s[W_SCALE + 1] * free_air(K, t, p)
    parts = (steady_wake(K, X), periodic_wake(K, t, X), random_wake(K, t, X), bow_gust(K, X, pS[2]))
    for k in range(4):
        v = parts[k]
        for i in range(3):
            out[2 + k, i] = s[W_SCALE + 2 + k] * (R_IS[i, 0] * v[0] + R_IS[i, 1] * v[1] + R_IS[i, 2] * v[2])
    for i in range(3):
        out[6, i] = out[0, i] + out[1, i] + out[2, i] + out[3, i] + out[4, i] + out[5, i]


# A wind sample's row (:meth:`Airwake.sample`), the numbers of a Wind message in its order: the
# point (I, m), the total (I, m/s), the total in S (R_SI total), the six components (I, COMPONENTS
# order), the speed of the air over the deck |v_carrier_I - total_I| (m/s)
ROW_POINT, ROW_TOTAL, ROW_TOTAL_S, ROW_COMPONENTS, ROW_OVER_DECK = 0, 3, 6, 9, 9 + 3 * len(COMPONENTS)
ROW_WIDTH = ROW_OVER_DECK + 1


@kernel
def wind_row(K, t, px, py, pz, ox, oy, oz, phi, theta, psi, vx, vy, vz, row):
    """The wind at point (px, py, pz) (I, m) at time t (s), the carrier's origin at (ox, oy, oz)
    (I, m) with Euler angles (phi, theta, psi) (rad, R_IS = euler_to_matrix) and velocity
    (vx, vy, vz) (I, m/s), into ``row`` (ROW_WIDTH floats: ROW_* order)."""
    R = euler_to_matrix(phi, theta, psi)
    out = np.empty((7, 3))
    wind_components(K, t, np.array((px, py, pz)), R, np.array((ox, oy, oz)), out)
    row[ROW_POINT], row[ROW_POINT + 1], row[ROW_POINT + 2] = px, py, pz
    tx, ty, tz = out[6, 0], out[6, 1], out[6, 2]
    for i in range(3):
        row[ROW_TOTAL + i] = out[6, i]
        row[ROW_TOTAL_S + i] = R[0, i] * tx + R[1, i] * ty + R[2, i] * tz
    for k in range(6):
        for i in range(3):
            row[ROW_COMPONENTS + 3 * k + i] = out[k, i]
    row[ROW_OVER_DECK] = math.sqrt((vx - tx) ** 2 + (vy - ty) ** 2 + (vz - tz) ** 2)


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
        s_free, r_rand, s_phase = ss.spawn(3)
        r_free, r_phase = np.random.default_rng(s_free), np.random.default_rng(s_phase)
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
        # random wake: unit noise in convected time zeta = t + X/WOD, one process per node (its tau)
        taus = list(cfg.random_tau_s)
        wod = max(self.wod, 1.0)
        z_lo = (deck.stern_x - cfg.extent_aft_m) / wod
        z_hi = cfg.duration_s + (deck.lip_x + cfg.extent_ahead_m) / wod
        step = min(taus) / cfg.grid_per_length
        self.rand = [GridProcess([1.0] * 3, [tau] * 3, z_lo, z_hi, step, rng)
                     for tau, rng in zip(taus, (np.random.default_rng(q) for q in r_rand.spawn(len(taus))), strict=True)]
        # bow: the half-body of the lip's height above the waterline, nose at the stem
        self.bow_height = deck.waterline_z - deck.lip_z
        self.bow_source_x = deck.lip_x + cfg.bow_stem_m - self.bow_height / math.pi
        self.bow_speed = max(float(rel[0]), 0.0)  # headwind component of the wind over deck
        sc = np.zeros(W_WIDTH)
        sc[W_WOD], sc[W_THETA_S], sc[W_OMEGA_P], sc[W_PHASE_P] = self.wod, self.theta_s, self.omega_p, self.phase_P
        (sc[W_AU], sc[W_BU]), (sc[W_AW], sc[W_BW]) = cfg.periodic_u, cfg.periodic_w
        sc[W_BOW_SRC], sc[W_BOW_WL], sc[W_BOW_K] = self.bow_source_x, deck.waterline_z, cfg.bow_k
        sc[W_BOW_H], sc[W_BOW_U] = self.bow_height, self.bow_speed
        sc[W_FREE_LO], sc[W_FREE_STEP] = self.free.lo, self.free.step
        sc[W_RAND_LO], sc[W_RAND_STEP] = self.rand[0].lo, self.rand[0].step
        sc[W_NAT:W_NAT + 3], sc[W_DIR:W_DIR + 3] = self.natural_I, self.d
        sc[W_SCALE:W_SCALE + 6] = [self.scale[name] for name in COMPONENTS]
        self.kernel = AirwakeKernel(sc, np.array([cfg.steady_x_m, cfg.steady_u_wod, cfg.steady_w_wod]),
                                    np.array([cfg.random_x_m, cfg.random_sigma_wod, cfg.random_tau_s]),
                                    self.free.table, np.ascontiguousarray(np.stack([g.table for g in self.rand])))
        self._point, self._origin, self._R = np.empty(3), np.empty(3), np.empty((3, 3))
        self._wind_components = specialization(wind_components, self.kernel, 0.0, self._point, self._R, self._origin,
                                               np.empty((7, 3)))
        self._wind_row: Any = specialization(wind_row, self.kernel, *[0.0] * 13, np.empty(ROW_WIDTH))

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
        self._point[:], self._origin[:], self._R[:] = point_I, carrier.position_I, carrier.R_IS
        out = np.empty((7, 3))
        self._wind_components(self.kernel, float(t), self._point, self._R, self._origin, out)
        return WindSample(float(t), out[6], dict(zip(COMPONENTS, out[:6], strict=True)))

    def sample(self, t: float, point_I, carrier: CarrierState) -> WindSample:
        """The wind at point_I (m, I) at time t (s) with its row (``WindSample.row``: the point, the
        total in I and S, the components, the speed over the deck), in one compiled call: the
        carrier's position, Euler angles and velocity are read (its ``R_IS`` is not: the call
        computes it from the angles). The total is a view of the row; the components are in the
        row only (``components_I`` is empty)."""
        row = np.empty(ROW_WIDTH)
        self._wind_row(self.kernel, float(t), *point_I, *carrier.position_I, *carrier.euler, *carrier.velocity_I, row)
        return WindSample(float(t), row[ROW_TOTAL:ROW_TOTAL + 3], {}, row)

    def wind_over_deck(self) -> float:
        """Mean wind over deck WOD (m/s): ship speed relative to the natural wind, horizontal."""
        return self.wod


register_airwake_model("mil_f_8785c", Airwake)
