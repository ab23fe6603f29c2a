"""The paper's figures (Wang, Wang & Qu 2013, Figs. 5-18) from a run's histories and events (PNG).

``plot_run(H, events, label, out_dir)``: one run, Figs. 5-13 (carrier pitch and roll, trajectory
profile, velocity, angle of attack, pitch angle, flight-path angle, gear strokes, tyre compressions).
``plot_comparison(runs, out_dir)``: several runs overlaid, Figs. 14-18 (trajectories, airspeeds, AoA,
pitch angles, flight-path angles); the legend is each run's label.

``H`` holds the history arrays of :class:`skijump.sim.runner.RunResult` (or
:func:`skijump.tools.analysis.histories_from_bag`). Time axes are seconds after the holdback release
(the paper's 0 s; sim time when there is no release): one run's figures include the holdback
(negative times), the comparisons start at the release. The release, ramp entry and ramp exit are
marked (vertical lines on time plots, markers on the trajectory and on compared curves). Angles in degrees, relative to the Earth's
horizon unless the title says otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from skijump.models.states import GEAR_NAMES, Event

MARKED = (("release", "release", "k", ":"), ("ramp_entry", "ramp entry", "C0", "--"),
          ("ramp_exit", "ramp exit", "C3", "--"))
GEAR_LABELS = {
    "nose": "nose gear",
    "right_main": "right main gear",
    "left_main": "left main gear",
}


def _save(fig, path: Path) -> None:
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.12, top=0.91)  # fixed margins: no layout pass
    fig.savefig(path, dpi=100)
    plt.close(fig)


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
    _save(fig, path)
    return path


def plot_run(
    H: dict[str, np.ndarray],
    events: Sequence[Event],
    label: str,
    out_dir: Path,
    lip: np.ndarray | None = None,
) -> list[Path]:
    """Figs. 5-13 of one run as PNG files in ``out_dir``; ``lip`` (optional) the ramp lip's height above
    the sea at each sample, drawn on the trajectory at the exit."""
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = _t0(events)
    t = H["t"] - t0
    deg = np.degrees
    paths = [
        _time_figure(
            out_dir / "fig05_carrier_pitch.png",
            f"Fig. 5  Carrier pitch angle ({label})",
            "pitch angle (deg, bow up +)",
            t,
            [("carrier pitch", deg(H["carrier_pitch"]))],
            events,
            t0,
        ),
        _time_figure(
            out_dir / "fig06_carrier_roll.png",
            f"Fig. 6  Carrier roll angle ({label})",
            "roll angle (deg, starboard down +)",
            t,
            [("carrier roll", deg(H["carrier_roll"]))],
            events,
            t0,
        ),
        _trajectory(
            out_dir / "fig07_trajectory.png",
            f"Fig. 7  Trajectory profile ({label})",
            [(label, H, events)],
            lip=lip,
        ),
        _time_figure(
            out_dir / "fig08_velocity.png",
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
        _time_figure(
            out_dir / "fig09_aoa.png",
            f"Fig. 9  Angle of attack ({label})",
            "angle of attack (deg)",
            t,
            [("angle of attack", deg(H["alpha"]))],
            events,
            t0,
        ),
        _time_figure(
            out_dir / "fig10_pitch.png",
            f"Fig. 10  Pitch angle ({label})",
            "pitch angle (deg, relative to the horizon)",
            t,
            [
                ("pitch angle", deg(H["pitch"])),
                ("pitch relative to the deck", deg(H["pitch_deck"])),
            ],
            events,
            t0,
        ),
        _time_figure(
            out_dir / "fig11_flight_path.png",
            f"Fig. 11  Flight-path angle ({label})",
            "inertial flight-path angle (deg, climb +)",
            t,
            [("flight-path angle", deg(H["flight_path"]))],
            events,
            t0,
        ),
        _time_figure(
            out_dir / "fig12_gear_strokes.png",
            f"Fig. 12  Strut strokes of the landing gears ({label})",
            "stroke (m, compression +)",
            t,
            [(GEAR_LABELS[g], H[f"stroke_{g}"]) for g in GEAR_NAMES],
            events,
            t0,
        ),
        _time_figure(
            out_dir / "fig13_tyre_compressions.png",
            f"Fig. 13  Tyre compressions ({label})",
            "tyre compression (m)",
            t,
            [(GEAR_LABELS[g], H[f"tyre_{g}"]) for g in GEAR_NAMES],
            events,
            t0,
        ),
    ]
    return paths


def _distance(H: dict[str, np.ndarray], events: Sequence[Event]) -> tuple[np.ndarray, float]:
    """Distance along x_I from the c.m.'s position at the release, m, and the release time."""
    t0 = _t0(events)
    x0 = float(np.interp(t0, H["t"], H["x_I"]))
    return H["x_I"] - x0, t0


def _trajectory(
    path: Path,
    title: str,
    runs: list[tuple[str, dict, Sequence[Event]]],
    lip: np.ndarray | None = None,
) -> Path:
    fig, ax = plt.subplots(figsize=(9, 4.5))
    symbols = {"release": "o", "ramp_entry": "s", "ramp_exit": "^"}
    for i, (label, H, events) in enumerate(runs):
        x, t0 = _distance(H, events)
        color = f"C{i}"
        keep = H["t"] >= t0 if len(runs) > 1 else np.ones_like(x, dtype=bool)  # compared: from the release on
        ax.plot(
            x[keep],
            H["height"][keep],
            color=color,
            lw=1.4,
            label=label if len(runs) > 1 else "c.m. height",
        )
        for kind, name, _, _ in MARKED:
            te = _first(events, kind)
            if math.isfinite(te):
                ax.plot(
                    np.interp(te, H["t"], x),
                    np.interp(te, H["t"], H["height"]),
                    symbols[kind],
                    color=color,
                    ms=7,
                    mfc="none",
                    label=name if i == 0 else None,
                )
        t_exit = _first(events, "ramp_exit")
        if lip is not None and math.isfinite(t_exit):
            h = float(np.interp(t_exit, H["t"], lip))
            ax.axhline(h, color="C3", ls=":", lw=1.0, label=f"ramp lip at the exit ({h:.1f} m)")
    ax.set_title(title)
    ax.set_xlabel("distance from the release position along x_I (m)")
    ax.set_ylabel("c.m. height above the mean sea surface (m)")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="best")
    _save(fig, path)
    return path


def _overlay(
    path: Path,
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
        te = _first(events, "ramp_exit")
        if math.isfinite(te):
            ax.plot(
                te - t0,
                np.interp(te, H["t"], y),
                "^",
                color=f"C{i}",
                ms=7,
                mfc="none",
                label="ramp exit" if i == 0 else None,
            )
    ax.set_title(title)
    ax.set_xlabel("time after holdback release (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="best")
    _save(fig, path)
    return path


def plot_comparison(runs: list[tuple[str, dict, Sequence[Event]]], out_dir: Path) -> list[Path]:
    """Figs. 14-18: the runs (label, histories, events) overlaid, PNG files in ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    return [
        _trajectory(
            out_dir / "fig14_trajectories.png",
            "Fig. 14  Ski-jump takeoff trajectories",
            runs,
        ),
        _overlay(
            out_dir / "fig15_airspeeds.png",
            "Fig. 15  Airspeeds",
            "airspeed (m/s)",
            "airspeed",
            runs,
        ),
        _overlay(
            out_dir / "fig16_aoa.png",
            "Fig. 16  Angles of attack",
            "angle of attack (deg)",
            "alpha",
            runs,
            np.degrees,
        ),
        _overlay(
            out_dir / "fig17_pitch.png",
            "Fig. 17  Pitch angles",
            "pitch angle (deg, relative to the horizon)",
            "pitch",
            runs,
            np.degrees,
        ),
        _overlay(
            out_dir / "fig18_flight_path.png",
            "Fig. 18  Flight-path angles",
            "inertial flight-path angle (deg, climb +)",
            "flight_path",
            runs,
            np.degrees,
        ),
    ]
