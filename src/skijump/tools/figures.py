"""The paper's figures (Wang, Wang & Qu 2013, Figs. 5-18) from a run's histories and events.

``plot_run(H, events, label, out_dir)``: one run, Figs. 5-13 (carrier pitch and roll, trajectory
profile, velocity, angle of attack, pitch angle, flight-path angle, gear strokes, tyre compressions).
``plot_comparison(runs, out_dir)``: several runs overlaid, Figs. 14-18 (trajectories, airspeeds, AoA,
pitch angles, flight-path angles); the legend is each run's label (with what it stands for, e.g.
Table 1's modes, when the caller gives it).

``H`` holds the history arrays of :class:`skijump.sim.runner.RunResult` (or
:func:`skijump.tools.analysis.histories_from_bag`). Time axes are seconds after the holdback release
(the paper's 0 s; sim time when there is no release): one run's time histories include the holdback
(negative times), the trajectories and the comparisons start at the release. The trajectory's x axis
is the distance along x_I from the c.m.'s position at the release; with ``deck`` it shows the deck
and ramp surface under the c.m. (as the aircraft met them) and with ``lip`` the lip at the exit. The
release, ramp entry and ramp exit are marked for every run (vertical lines on one run's time plots,
markers in the run's colour elsewhere, explained once in the legend); the trajectories (Figs. 7 and
14) also mark each run's trough, the first local minimum of the c.m. height after the exit
(:mod:`skijump.tools.trough`, as the summary's ``trough_height_sea_m``). Angles in degrees.

Files: ``<name>.<fmt>`` with ``fmt`` one of :data:`FORMATS`, rasters at ``dpi`` (default 150: 1200 x
675 pixels for the 8 x 4.5 in time plots).
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from skijump.errors import SkijumpError
from skijump.models.states import Event
from skijump.sim.histories import leg_names
from skijump.tools.forked import ChildFailed, Forked
from skijump.tools.trough import first_trough

MARKED = (("release", "release", "k", ":"), ("ramp_entry", "ramp entry", "C0", "--"),
          ("ramp_exit", "ramp exit", "C3", "--"))
SYMBOLS = {"release": "o", "ramp_entry": "s", "ramp_exit": "^"}
TROUGH_SYMBOL = "v"
FORMATS = ("png", "pdf", "svg")
DEFAULT_DPI = 150


@dataclass(frozen=True)
class Output:
    """How figures are written: file format (one of FORMATS) and raster resolution (dots per inch).
    With ``held`` (a list) each figure is rendered into memory and kept there, (path, bytes), until
    :meth:`write_held` writes them (so that rendering can overlap another writer of the same disk)."""

    fmt: str = "png"
    dpi: int = DEFAULT_DPI
    held: list[tuple[Path, bytes]] | None = None
    processes: int = 2  # 2: every other figure of a set drawn in a forked child (draw_split); 1: here

    def path(self, out_dir: Path, stem: str) -> Path:
        return out_dir / f"{stem}.{self.fmt}"

    def write_held(self) -> None:
        """Write the figures held in memory, in the order they were drawn."""
        for path, data in self.held or ():
            path.write_bytes(data)


def gear_label(leg: str) -> str:
    """Legend of a leg by name: ``right_main`` -> "right main gear"."""
    return leg.replace("_", " ") + " gear"


def _save(fig, path: Path, out: Output) -> Path:
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.12, top=0.91)  # fixed margins: no layout pass
    # no creation date in PDF/SVG metadata: the same run gives the same files
    meta = {"png": {}, "pdf": {"CreationDate": None}, "svg": {"Date": None}}[out.fmt]
    if out.held is None:
        fig.savefig(path, dpi=out.dpi, format=out.fmt, metadata=meta)
    else:
        buf = io.BytesIO()
        fig.savefig(buf, dpi=out.dpi, format=out.fmt, metadata=meta)
        out.held.append((path, buf.getvalue()))
    plt.close(fig)
    return path


def draw_split(draws: list[partial[Path]], out: Output) -> list[Path]:
    """Draw figures (each a call that draws and saves one, its first argument the file's path),
    every other one in a forked child on the other core: drawing is single-threaded CPU work,
    ~0.17 s a figure. The child writes its files (or, with ``out.held``, sends their bytes back to
    be held here, in the figures' order); a figure is the same file drawn in either process. This
    process draws them all with ``out.processes`` 1, on one core, or when it runs other threads (a
    fork copies only the calling thread). Returns the paths, in order."""
    paths = [d.args[0] for d in draws]
    if out.processes < 2 or len(draws) < 2 or len(os.sched_getaffinity(0)) < 2 or threading.active_count() > 1:
        for draw in draws:
            draw()
        return paths
    first = len(out.held) if out.held is not None else 0

    def draw_odd() -> list[tuple[Path, bytes]]:  # in the child: its figures (their bytes when held)
        for draw in draws[1::2]:
            draw()
        return out.held[first:] if out.held is not None else []

    child = Forked(draw_odd)
    try:
        for draw in draws[0::2]:
            draw()
    except BaseException:
        with contextlib.suppress(Exception):
            child.wait()  # reaped; this process's error is the one raised
        raise
    try:
        theirs = child.wait()
    except ChildFailed as exc:
        raise SkijumpError(f"drawing figures in a second process failed: {exc}") from None
    if out.held is not None:  # in the figures' order: this process's and the child's alternately
        mine = out.held[first:]
        out.held[first:] = [(mine if i % 2 == 0 else theirs)[i // 2] for i in range(len(draws))]
    return paths


def _first(events: Sequence[Event], kind: str) -> float:
    return next((e.t for e in events if e.kind == kind), math.nan)


def _t0(events: Sequence[Event]) -> float:
    t = _first(events, "release")
    return t if math.isfinite(t) else 0.0


def _mark_times(ax, events: Sequence[Event], t0: float) -> None:
    for kind, label, color, ls in MARKED:
        t = _first(events, kind)
        if math.isfinite(t):
            ax.axvline(t - t0, color=color, ls=ls, lw=1.0, label=f"{label} ({t - t0:.2f} s)")


def _time_figure(
    path: Path,
    out: Output,
    title: str,
    ylabel: str,
    t: np.ndarray,
    series: list[tuple[str, np.ndarray]],
    events: Sequence[Event],
    t0: float,
) -> Path:
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, y in series:
        ax.plot(t, y, lw=1.4, label=label)
    _mark_times(ax, events, t0)
    ax.set_title(title)
    ax.set_xlabel("time after holdback release (s)" if t0 else "sim time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="best")
    return _save(fig, path, out)


def plot_run(
    H: dict[str, np.ndarray],
    events: Sequence[Event],
    label: str,
    out_dir: Path,
    lip: np.ndarray | None = None,
    deck: np.ndarray | None = None,
    out: Output = Output(),
) -> list[Path]:
    """Figs. 5-13 of one run in ``out_dir``; ``lip`` (optional) the ramp lip's height above the sea at
    each sample, drawn on the trajectory at the exit; ``deck`` (optional) the deck surface's height
    under the c.m. at each sample (NaN off the deck), drawn under the trajectory."""
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = _t0(events)
    t = H["t"] - t0
    deg = np.degrees
    draws = [
        partial(
            _time_figure,
            out.path(out_dir, "fig05_carrier_pitch"),
            out,
            f"Fig. 5  Carrier pitch angle ({label})",
            "pitch angle (deg, bow up +)",
            t,
            [("carrier pitch", deg(H["carrier_pitch"]))],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig06_carrier_roll"),
            out,
            f"Fig. 6  Carrier roll angle ({label})",
            "roll angle (deg, starboard down +)",
            t,
            [("carrier roll", deg(H["carrier_roll"]))],
            events,
            t0,
        ),
        partial(
            _trajectory,
            out.path(out_dir, "fig07_trajectory"),
            out,
            f"Fig. 7  Trajectory profile ({label})",
            [(label, H, events)],
            lip=lip,
            deck=deck,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig08_velocity"),
            out,
            f"Fig. 8  Velocity ({label})",
            "speed (m/s)",
            t,
            [
                ("relative to the deck", H["speed_deck"]),
                ("airspeed (relative to the local air)", H["airspeed"]),
                ("inertial (relative to the Earth)", H["speed_I"]),
            ],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig09_aoa"),
            out,
            f"Fig. 9  Angle of attack ({label})",
            "angle of attack (deg)",
            t,
            [("angle of attack", deg(H["alpha"]))],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig10_pitch"),
            out,
            f"Fig. 10  Pitch angle ({label})",
            "pitch angle (deg, nose up +)",
            t,
            [
                ("pitch relative to the horizon", deg(H["pitch"])),
                ("pitch relative to the deck", deg(H["pitch_deck"])),
            ],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig11_flight_path"),
            out,
            f"Fig. 11  Flight-path angle ({label})",
            "inertial flight-path angle (deg, climb +)",
            t,
            [("flight-path angle", deg(H["flight_path"]))],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig12_gear_strokes"),
            out,
            f"Fig. 12  Strut strokes of the landing gears ({label})",
            "stroke (m, compression +)",
            t,
            [(gear_label(g), H[f"stroke_{g}"]) for g in leg_names(H)],
            events,
            t0,
        ),
        partial(
            _time_figure,
            out.path(out_dir, "fig13_tyre_compressions"),
            out,
            f"Fig. 13  Tyre compressions ({label})",
            "tyre compression (m)",
            t,
            [(gear_label(g), H[f"tyre_{g}"]) for g in leg_names(H)],
            events,
            t0,
        ),
    ]
    return draw_split(draws, out)


def _distance(H: dict[str, np.ndarray], events: Sequence[Event]) -> tuple[np.ndarray, float]:
    """Distance along x_I from the c.m.'s position at the release, m, and the release time."""
    t0 = _t0(events)
    x0 = float(np.interp(t0, H["t"], H["x_I"]))
    return H["x_I"] - x0, t0


def _event_key(ax, trough: bool = False) -> None:
    """Legend entries for the event markers, in black: the same symbols mark every run in its colour."""
    for kind, name, _, _ in MARKED:
        ax.plot([], [], SYMBOLS[kind], color="k", ms=7, mfc="none", label=name)
    if trough:
        ax.plot([], [], TROUGH_SYMBOL, color="k", ms=8, label="trough (first minimum after the exit)")


def _mark_trough(ax, H: dict, events: Sequence[Event], x: np.ndarray, color: str) -> None:
    """The trough on a trajectory (x over H["t"], the c.m. height), filled, with its height."""
    t_trough, h_trough = first_trough(H["t"], H["height"], _first(events, "ramp_exit"))
    if math.isfinite(t_trough):
        xt = float(np.interp(t_trough, H["t"], x))
        ax.plot(xt, h_trough, TROUGH_SYMBOL, color=color, ms=8)
        ax.annotate(f"{h_trough:.1f} m", (xt, h_trough), textcoords="offset points", xytext=(0, -14),
                    ha="center", fontsize=7, color=color)


def _mark_events(ax, H: dict, events: Sequence[Event], x: np.ndarray, y: np.ndarray, color: str) -> None:
    """The release, ramp entry and ramp exit on a curve (x, y over H["t"]), in the curve's colour."""
    for kind, _, _, _ in MARKED:
        te = _first(events, kind)
        if math.isfinite(te):
            ax.plot(np.interp(te, H["t"], x), np.interp(te, H["t"], y), SYMBOLS[kind], color=color, ms=7, mfc="none")


def trajectory_xy(H: dict[str, np.ndarray], events: Sequence[Event]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(keep, x, h) of a trajectory plot: the samples from the release on (all without a release), the
    distance along x_I from the c.m.'s position at the release (m) and the c.m. height above the sea (m)."""
    x, t0 = _distance(H, events)
    keep = H["t"] >= t0 if math.isfinite(_first(events, "release")) else np.ones_like(x, dtype=bool)
    return keep, x, H["height"]


def _trajectory(
    path: Path,
    out: Output,
    title: str,
    runs: list[tuple[str, dict, Sequence[Event]]],
    lip: np.ndarray | None = None,
    deck: np.ndarray | None = None,
) -> Path:
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for i, (label, H, events) in enumerate(runs):
        keep, x, h = trajectory_xy(H, events)
        color = f"C{i}"
        ax.plot(x[keep], h[keep], color=color, lw=1.4, label=label if len(runs) > 1 else "c.m. height")
        _mark_events(ax, H, events, x, h, color)
        _mark_trough(ax, H, events, x, color)
        if deck is not None:
            on = keep & np.isfinite(deck)
            ax.plot(x[on], deck[on], color="0.3", lw=2.5, solid_capstyle="butt",
                    label="deck and ramp surface under the c.m. (as met, the ship moving)")
        t_exit = _first(events, "ramp_exit")
        if lip is not None and math.isfinite(t_exit):
            hl = float(np.interp(t_exit, H["t"], lip))
            ax.axhline(hl, color="C3", ls=":", lw=1.0, label=f"ramp lip at the exit ({hl:.1f} m)")
    _event_key(ax, trough=True)
    ax.set_title(title)
    ax.set_xlabel("distance from the c.m.'s position at the release along x_I (m)")
    ax.set_ylabel("height above the mean sea surface (m)")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="best")
    return _save(fig, path, out)


def _overlay(
    path: Path,
    out: Output,
    title: str,
    ylabel: str,
    key: str,
    runs: list[tuple[str, dict, Sequence[Event]]],
    scale=lambda y: y,
) -> Path:
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for i, (label, H, events) in enumerate(runs):
        t0 = _t0(events)
        y = scale(H[key])
        keep = H["t"] >= t0  # from the release on, as the paper's figures
        ax.plot(H["t"][keep] - t0, y[keep], color=f"C{i}", lw=1.4, label=label)
        _mark_events(ax, H, events, H["t"] - t0, y, f"C{i}")
    _event_key(ax)
    ax.set_title(title)
    ax.set_xlabel("time after holdback release (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="best")
    return _save(fig, path, out)


def plot_comparison(runs: list[tuple[str, dict, Sequence[Event]]], out_dir: Path, out: Output = Output()) -> list[Path]:
    """Figs. 14-18: the runs (legend label, histories, events) overlaid, files in ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    deg = np.degrees
    return [
        _trajectory(out.path(out_dir, "fig14_trajectories"), out, "Fig. 14  Ski-jump takeoff trajectories", runs),
        _overlay(out.path(out_dir, "fig15_airspeeds"), out, "Fig. 15  Airspeeds", "airspeed (m/s)", "airspeed", runs),
        _overlay(out.path(out_dir, "fig16_aoa"), out, "Fig. 16  Angles of attack", "angle of attack (deg)", "alpha", runs, deg),
        _overlay(out.path(out_dir, "fig17_pitch"), out, "Fig. 17  Pitch angles", "pitch angle (deg, relative to the horizon)",
                 "pitch", runs, deg),
        _overlay(out.path(out_dir, "fig18_flight_path"), out, "Fig. 18  Flight-path angles",
                 "inertial flight-path angle (deg, climb +)", "flight_path", runs, deg),
    ]
