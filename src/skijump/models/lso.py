"""Launch decision (the LSO / deck commander of the paper's Fig. 3): predict the deck at the exit, decide.

Sampling: deck pitch theta (rad) and heave zeta (m, up positive, = -z_I of S) every ``sample_period_s``
from the carrier states the LSO is given, over the last ``window_s``. With ``prehistory`` the LSO has
watched the deck for one window before t0 (it samples the scenario's own carrier motion at t < 0,
which is a pure function of time), so a decision is possible soon after the start.

Prediction (``ARPredictor``): an autoregressive model x_k = sum_{i=1..p} a_i x_{k-i} (+ mean) fitted
by least squares to the window, refitted every ``refit_period_s``, iterated forward to the predicted
exit time t_x = t + T_run, T_run = sqrt(2 d / a_run) (d: main-axle run to the lip, a_run: the mean
run acceleration, a configured figure). Pitch rate and heave rate at t_x by central differences of
the predicted series.

Policy (launch when all gates pass and the policy's condition holds at the predicted exit). Deck
pitch statistics over the window: mean theta_m, standard deviation sigma, significant amplitude
A_s = 2 sigma (the mean of the highest third of the amplitudes of a narrow-band Gaussian process:
Rayleigh-distributed amplitudes, REC: Journee & Massie, Offshore Hydromechanics, 2001, ch. 5).
The condition must hold over the whole predicted exit window t_x +- ``exit_time_tolerance_s`` (the
exit time is itself a prediction), with margin m = ``pitch_margin`` x A_s (Table 1: half the
significant amplitude), and for bow up/down at ``prediction_confidence`` k standard deviations
sigma_h of the AR model's h-step prediction error (sigma_e sqrt(sum_{j<h} psi_j^2), psi the model's
impulse response; Box & Jenkins, Time Series Analysis, ch. 5, REC):
- ``bow_up`` (the paper's state B): predicted pitch - k sigma_h >= theta_m + m over the window
- ``bow_down`` (state C): predicted pitch + k sigma_h <= theta_m - m over the window
- ``safest``: predicted upward lip velocity (heave rate + pitch rate * lip_x) >= 0 and
  |predicted pitch - theta_m| <= m (deck near its mean and rising)
- ``immediate``: as soon as ready and the gates pass
Forecast (:meth:`Lso.forecast`, in the status until the release, for a person at the LSO console):
the same prediction carried ``forecast_s`` further, refreshed at every deck sample, and the
policy's condition tried for a release at every sample time ahead: when the next window opens and
how long it stays open, so the person can act on it in time (the gates, measured at the release,
are not forecast).

Gates (measured now): |pitch| <= max_pitch, |roll| <= max_roll, |heave rate| <= max_heave_rate,
wind over deck (the aircraft's airspeed at the holdback) >= min_wod; aircraft ready; at least
``min_hold_s`` since t0. The realized deck state at the actual exit (aircraft phase "airborne") is
reported next to the prediction. Units SI (config angles in degrees).
"""

from __future__ import annotations

import math

import numpy as np

from skijump.compiled import kernel
from skijump.models.states import AircraftState, CarrierState, LaunchCommand, LsoStatus
from skijump.params import Choice, Flag, Number, Section

SPEC = Section(
    "launch decision (LSO)",
    {
        "policy": Choice(("bow_up", "bow_down", "safest", "immediate"), default="safest",
                         doc="deck state wanted at the ramp exit"),
        "min_hold_s": Number("s", 0.0, 600.0, default=2.0, doc="earliest launch after t0 (trim settling)"),
        "sample_period_s": Number("s", 0.01, 1.0, default=0.1, doc="deck sampling period"),
        "window_s": Number("s", 5.0, 600.0, default=40.0, doc="fitting window"),
        "ar_order": Number("-", 1, 40, default=10, integer=True, doc="AR model order p"),
        "refit_period_s": Number("s", 0.05, 60.0, default=1.0, doc="refit period"),
        "prehistory": Flag(default=True, doc="deck watched for one window before t0"),
        "run_acceleration_m_s2": Number("m/s^2", 0.5, 20.0, default=5.7,
                                        doc="mean run acceleration for the predicted exit time"),
        "pitch_margin": Number("-", 0.0, 2.0, default=0.5,
                               doc="bow up/down margin from the mean pitch, in significant amplitudes (2 sigma)"),
        "exit_time_tolerance_s": Number("s", 0.0, 3.0, default=0.5,
                                        doc="the policy's condition must hold this long either side of the predicted exit"),
        "prediction_confidence": Number("-", 0.0, 3.0, default=1.0,
                                        doc="bow up/down: the margin must hold this many prediction-error sigmas beyond the prediction"),
        "forecast_s": Number("s", 0.0, 60.0, default=15.0,
                             doc="advising a person: how far ahead the next launch window is looked for"),
        "max_pitch_deg": Number("deg", 0.0, 20.0, default=3.0, doc="gate on |deck pitch|"),
        "max_roll_deg": Number("deg", 0.0, 30.0, default=5.0, doc="gate on |deck roll|"),
        "max_heave_rate_m_s": Number("m/s", 0.0, 10.0, default=2.0, doc="gate on |heave rate|"),
        "min_wod_m_s": Number("m/s", 0.0, 60.0, default=8.0, doc="gate on wind over deck"),
    },
)


@kernel
def ar_iterate(a, mean, last, n):
    """The next n samples of the AR model x_k - mean = sum_i a_i (x_{k-i} - mean) after the record
    whose last len(a) values are ``last`` (oldest first)."""
    p = a.shape[0]
    hist = np.empty(p + n)
    for i in range(p):
        hist[i] = last[i] - mean
    out = np.empty(n)
    for k in range(n):
        v = 0.0
        for i in range(p):
            v += a[i] * hist[p + k - 1 - i]
        hist[p + k] = v
        out[k] = v + mean
    return out


class ARPredictor:
    """Least-squares AR(p) model with mean, fitted to a uniformly sampled record."""

    def __init__(self, order: int) -> None:
        self.p = order
        self.a = np.zeros(order)
        self.mean = 0.0
        self.sigma_e = 0.0  # standard deviation of the one-step residuals of the fit
        ar_iterate(self.a, 0.0, self.a, 1)  # loads the compiled recursion now, not at the first prediction (~5 ms)

    def fit(self, x) -> None:
        x = np.asarray(x, dtype=float)
        self.mean = float(x.mean())
        d = x - self.mean
        p = self.p
        if len(d) <= 2 * p:
            self.a = np.zeros(p)
            return
        X = np.column_stack([d[p - i - 1: len(d) - i - 1] for i in range(p)])
        self.a, *_ = np.linalg.lstsq(X, d[p:], rcond=None)
        self.sigma_e = float(np.std(d[p:] - X @ self.a))

    def error_std(self, n: int) -> np.ndarray:
        """Standard deviation of the 1..n-step-ahead prediction errors: sigma_e sqrt(sum_{j<h} psi_j^2),
        psi_j the impulse response of the fitted model (psi_0 = 1); the model taken as exact."""
        impulse = np.zeros(self.p)
        impulse[-1] = 1.0
        psi = np.concatenate(([1.0], ar_iterate(self.a, 0.0, impulse, max(n - 1, 0))))
        return self.sigma_e * np.sqrt(np.cumsum(psi * psi))

    def predict(self, x, n: int) -> np.ndarray:
        """The next n samples after the record x (its last p values seed the recursion)."""
        last = np.asarray(x[-self.p:], dtype=float)
        if len(last) < self.p:  # a record shorter than the order: the missing values at the mean
            last = np.concatenate((np.full(self.p - len(last), self.mean), last))
        return ar_iterate(self.a, self.mean, last, n)


class Lso:
    """The launch decision (module docstring)."""

    def __init__(self, cfg, deck, carrier_motion=None) -> None:
        self.cfg = cfg
        self.deck = deck
        self.ts = cfg.sample_period_s
        self.n_win = round(cfg.window_s / self.ts)
        # the gates in the units the step compares (read at every step: plain numbers, not the section's fields)
        self._gates = (cfg.min_hold_s, math.radians(cfg.max_pitch_deg), math.radians(cfg.max_roll_deg),
                       cfg.max_heave_rate_m_s, cfg.min_wod_m_s)
        tol = cfg.exit_time_tolerance_s  # the exit window's sample offsets from the predicted exit
        self._window_offsets = np.arange(-tol, tol + 1e-9, self.ts) / self.ts
        self.pitch: list[float] = []
        self.heave: list[float] = []
        self.k_next = 0  # index of the next sample time k * ts
        self._series: tuple[np.ndarray, ...] | None = None  # predictions from the record and fit now (_predicted)
        self._stats_of = -1  # the record count self.stats were computed at
        self._count = 0  # samples added so far
        if cfg.prehistory and carrier_motion is not None:
            for k in range(-self.n_win, 0):
                c = carrier_motion.state(k * self.ts)
                self._add(c)
        self.ar_pitch = ARPredictor(cfg.ar_order)
        self.ar_heave = ARPredictor(cfg.ar_order)
        self.t_fit = -math.inf
        self.released = False
        self.t_release = math.nan
        self.t_exit = math.nan
        self.realized = (math.nan, math.nan, math.nan)
        self.pred = (math.nan, math.nan, math.nan, math.nan)
        self._exit_window: tuple[float, np.ndarray, np.ndarray] = (math.nan, np.empty(0), np.empty(0))  # (_predict)
        self.stats = (math.nan, math.nan)  # (mean pitch, significant amplitude) at the last decision
        self.window = (math.nan, math.nan)  # the forecast launch window (opens in, open for), s
        self.k_forecast = -1  # the deck sample count at the last forecast

    @classmethod
    def from_config(cls, cfg, deck, carrier_motion=None) -> Lso:
        return cls(cfg, deck, carrier_motion)

    def _add(self, c: CarrierState) -> None:
        self.pitch.append(float(c.euler[1]))
        self.heave.append(-float(c.position_I[2]))
        if len(self.pitch) > self.n_win:
            del self.pitch[0], self.heave[0]
        self._series = None
        self._count += 1

    def _predicted(self, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(pitch, heave, pitch prediction-error std) of the next n samples after the record, from the
        models fitted last. They change only with a new sample or a refit: kept until then, computed
        for the longest n asked (an AR recursion's first n samples do not depend on how many follow)."""
        if self._series is None or self._series[0].shape[0] < n:
            self._series = (self.ar_pitch.predict(self.pitch, n), self.ar_heave.predict(self.heave, n),
                            self.ar_pitch.error_std(n))
        pp, hh, err = self._series
        return pp[:n], hh[:n], err[:n]

    def _predict(self, t: float, t_run: float) -> tuple[float, float, float, float]:
        """(exit time, pitch, pitch rate, heave rate) predicted at t + t_run; keeps what
        :meth:`exit_window` needs for the predicted pitch over the exit window t + t_run +-
        exit_time_tolerance_s (computed only when a policy asks for it)."""
        t_last = (self.k_next - 1) * self.ts
        tol = self.cfg.exit_time_tolerance_s
        n = max(3, math.ceil((t + t_run + tol - t_last) / self.ts) + 3)
        pp, hh, err = self._predicted(n)
        tau = (t + t_run - t_last) / self.ts  # in samples after the last one (index 0 <-> tau 1)
        i = min(max(int(tau) - 1, 1), n - 3)
        f = tau - 1 - i
        # samples i - 1 .. i + 2 as floats (the same arithmetic as on the arrays' elements)
        p, h = pp[i - 1:i + 3].tolist(), hh[i - 1:i + 3].tolist()
        pitch = p[1] + f * (p[2] - p[1])

        def rate_at(x):  # central differences at samples i and i + 1, interpolated to tau
            r0, r1 = (x[2] - x[0]) / (2 * self.ts), (x[3] - x[1]) / (2 * self.ts)
            return r0 + f * (r1 - r0)

        self._exit_window = (tau, pp, err)
        return t + t_run, pitch, rate_at(p), rate_at(h)

    def exit_window(self) -> tuple[np.ndarray, np.ndarray]:
        """(pitch, pitch prediction-error std), rad, predicted over the exit window of the last
        prediction, interpolated in the predicted series (index j <-> time t_last + (j + 1) ts)."""
        tau, pp, err = self._exit_window
        at, index = (tau + self._window_offsets) - 1.0, np.arange(len(pp))
        return np.interp(at, index, pp), np.interp(at, index, err)

    def step(self, t: float, carrier: CarrierState, ac: AircraftState) -> tuple[LaunchCommand, LsoStatus]:
        c = self.cfg
        while self.k_next * self.ts <= t + 1e-9:
            self._add(carrier)  # the state at the step time stands for the sample at or just before it
            self.k_next += 1
        pitch, roll = float(carrier.euler[1]), float(carrier.euler[0])
        heave_rate = -float(carrier.velocity_I[2])
        wod = ac.airspeed
        if ac.phase == "airborne" and not math.isfinite(self.t_exit):
            self.t_exit = t
            self.realized = (pitch, float(carrier.euler_rate[1]), heave_rate)
        action, reason, go = "none", "", False
        if not self.released:
            if t - self.t_fit >= c.refit_period_s - 1e-9:
                self.ar_pitch.fit(self.pitch)
                self.ar_heave.fit(self.heave)
                self.t_fit = t
                self._series = None
            # run from the c.m. (0.6 m ahead of the main axles: ~0.01 s on the predicted exit time)
            d = max(self.deck.lip_x - float(ac.position_S[0]), 0.0)
            t_run = math.sqrt(2.0 * d / c.run_acceleration_m_s2)
            self.pred = self._predict(t, t_run)
            if self._stats_of != self._count:  # the record's statistics change with a new sample only
                rec = np.asarray(self.pitch)
                self.stats = (float(rec.mean()), 2.0 * float(rec.std())) if len(rec) else (math.nan, math.nan)
                self._stats_of = self._count
            go, reason = self._decide(t, ac, pitch, roll, heave_rate, wod)
            if self.k_next != self.k_forecast:  # once per deck sample
                self.window, self.k_forecast = self.forecast(t, t_run), self.k_next
            action = "launch" if go else "hold"
            if go:
                self.released = True
                self.t_release = t
        else:
            go, reason = True, "launched"
            self.window = (math.nan, math.nan)
        # positional, in LsoStatus's field order
        status = LsoStatus(t, go, reason, *self.pred, pitch, roll, wod, self.t_exit, *self.realized, *self.stats, *self.window)
        return LaunchCommand(t, action, "automatic", reason), status

    def forecast(self, t: float, t_run: float) -> tuple[float, float]:
        """(s from t until the policy's window opens for a release, s it stays open) within the next
        ``forecast_s``, predicted from the deck model fitted last and the window's statistics
        (``self.stats``), for a run of ``t_run`` s to the exit; (0, ...) when open now, (nan, nan)
        when no window is predicted in that time. Windows are resolved to the sampling period."""
        c = self.cfg
        horizon = c.forecast_s
        if c.policy == "immediate":
            return 0.0, horizon
        t_last = (self.k_next - 1) * self.ts
        tol = c.exit_time_tolerance_s
        n = max(3, math.ceil((t + horizon + t_run + tol - t_last) / self.ts) + 3)
        pp, hh, err = self._predicted(n)
        times = t_last + (np.arange(n) + 1.0) * self.ts  # time of predicted sample j
        mean, m = self.stats[0], c.pitch_margin * self.stats[1]  # as _decide's margin
        if c.policy == "safest":  # level and rising at the exit sample
            lip_up = np.gradient(hh, self.ts) + np.gradient(pp, self.ts) * self.deck.lip_x
            good = (lip_up >= 0.0) & (np.abs(pp - mean) <= m)
            half = 0
        else:
            err = c.prediction_confidence * err
            good = (pp - err >= mean + m) if c.policy == "bow_up" else (pp + err <= mean - m)
            half = round(tol / self.ts)  # the whole exit window must hold
        releases = np.arange(0.0, horizon + 1e-9, self.ts)
        centre = np.rint((t + releases + t_run - times[0]) / self.ts).astype(int)
        # every sample of the window [centre - half, centre + half] good: counted with a cumulative sum
        count = np.concatenate(([0], np.cumsum(good)))
        lo, hi = np.clip(centre - half, 0, n), np.clip(centre + half + 1, 0, n)
        ok = count[hi] - count[lo] == hi - lo
        if not ok.any():
            return math.nan, math.nan
        first = int(np.argmax(ok))
        length = int(np.argmin(ok[first:])) if not ok[first:].all() else len(ok) - first
        return float(releases[first]), length * self.ts

    def _decide(self, t, ac, pitch, roll, heave_rate, wod) -> tuple[bool, str]:
        c = self.cfg
        min_hold, max_pitch, max_roll, max_heave_rate, min_wod = self._gates
        if ac.phase != "holdback":
            return False, "aircraft not on the holdback"
        if not ac.ready:
            return False, "aircraft not ready"
        if t < min_hold - 1e-9:
            return False, "settling on the holdback"
        if abs(pitch) > max_pitch:
            return False, "deck pitch gate"
        if abs(roll) > max_roll:
            return False, "deck roll gate"
        if abs(heave_rate) > max_heave_rate:
            return False, "heave rate gate"
        if wod < min_wod:
            return False, "wind over deck below minimum"
        if c.policy == "immediate":
            return True, "ready, gates passed"
        _, pp, pr, ph = self.pred
        mean, a_sig = self.stats
        m = c.pitch_margin * a_sig
        if c.policy in ("bow_up", "bow_down"):  # the whole exit window, with its prediction error
            win, std = self.exit_window()
            err = c.prediction_confidence * std
            if c.policy == "bow_up":
                ok = bool(np.all(win - err >= mean + m))
                return ok, "predicted bow up at exit" if ok else "waiting for bow up at exit"
            ok = bool(np.all(win + err <= mean - m))
            return ok, "predicted bow down at exit" if ok else "waiting for bow down at exit"
        lip_up = ph + pr * self.deck.lip_x
        ok = lip_up >= 0.0 and abs(pp - mean) <= m
        return ok, "predicted deck level and rising at exit" if ok else "waiting for a level, rising deck at exit"
