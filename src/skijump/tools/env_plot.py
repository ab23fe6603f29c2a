"""Pictures of a scenario's environment before a run: deck profile, deck motion, airwake (PNG).

``plot_environment(scenario, out_dir)`` builds the deck, carrier motion and airwake exactly as a run
would (same sections, same seed) and writes three PNG files:

- ``env_deck_profile.png``: side view of the flight deck and ramp (height above the waterline),
  takeoff positions, a close-up of the ramp with its local angle;
- ``env_deck_motion.png``: heave, pitch and roll over ``duration_s``, with +-2 sqrt(m0) bands;
- ``env_airwake.png``: each wind component along the takeoff line (2 m above the deck, and the
  climb-out ahead of the bow) at t = 0, and at a point 10 m ahead of the lip over ``duration_s``.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from skijump.models.airwake import COMPONENTS, Airwake
from skijump.models.carrier_motion import CarrierMotion
from skijump.models.deck import Deck


def build_environment(scenario) -> tuple[Deck, CarrierMotion, Airwake]:
    """The scenario's deck, carrier motion and airwake, wired as a run wires them (the steppers' builders)."""
    from skijump.sim.steppers import World

    world = World(scenario)
    return world.deck, world.motion, world.airwake


def deck_heights(scenario, xs) -> np.ndarray:
    """Height of the scenario's deck surface above the waterline at rest, m, at each x_S (m): S lies
    h_cm = ``deck.cm_height_wl_m`` above the waterline and z_S points down, so the waterline is at
    z_S = +h_cm and the deck at z_S(x) is h_cm - z_S(x) above it (nan off the deck)."""
    from skijump.sim.steppers import build_deck

    deck, h_cm = build_deck(scenario), float(scenario.deck.cm_height_wl_m)
    return np.array([h_cm - deck.surface_z(float(x)) for x in np.atleast_1d(xs)])


def _deck_profile(scenario, deck: Deck, path: Path) -> Path:
    fig, (ax, az) = plt.subplots(2, 1, figsize=(10, 7))
    h_cm = float(scenario.deck.cm_height_wl_m)
    xs = np.linspace(deck.stern_x, deck.lip_x, 2001)
    h = deck_heights(scenario, xs)
    for a in (ax, az):
        a.plot(xs, h, "k-", lw=2, label="deck surface")
        a.axvline(deck.ramp_entry_x, color="C0", ls=":", label="ramp entry")
        a.axvline(deck.lip_x, color="C3", ls=":", label="lip")
        a.grid(True, alpha=0.4)
    for i, (name, run) in enumerate(sorted(deck.positions.items(), key=lambda kv: kv[1])):
        x0 = deck.start_x(name)
        ax.plot([x0], deck_heights(scenario, x0), "v", color=f"C{i + 4}", ms=9, label=f"{name}: {run:.1f} m run")
    ax.plot([0.0], [h_cm], "k+", ms=12, label="centre of motion S")
    ax.set_title(f"Flight deck, ramp {deck.profile.length:.1f} m (horizontal), exit {math.degrees(deck.exit_angle):.1f} deg, "
                 f"lip {h_cm - deck.lip_z:.2f} m above the waterline")
    ax.set_xlabel("x_S (m, bow positive)")
    ax.set_ylabel("height above waterline (m)")
    ax.set_ylim(min(h_cm - 2.0, -2.0), h_cm - deck.lip_z + 6.0)
    ax.legend(fontsize=8, loc="upper left")
    zx = np.linspace(deck.ramp_entry_x - 10.0, deck.lip_x, 400)
    az.set_xlim(zx[0], deck.lip_x + 5.0)
    ang = az.twinx()
    ang.plot(zx, [math.degrees(deck.slope(x)) for x in zx], "C2--", label="local deck angle")
    ang.set_ylabel("theta_d (deg)", color="C2")
    az.set_xlabel("x_S (m)")
    az.set_ylabel("height above waterline (m)")
    az.set_title("Ramp close-up")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _deck_motion(carrier: CarrierMotion, duration: float, path: Path) -> Path:
    t = np.linspace(0.0, duration, int(duration * 10) + 1)
    x = np.array([carrier.dof(tk)[0] for tk in t]).T
    fig, axs = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
    units = [("heave (m, up)", 1.0, "heave"), ("pitch (deg, bow up)", 180 / math.pi, "pitch"),
             ("roll (deg, stbd down)", 180 / math.pi, "roll")]
    for a, (label, k, dof), series in zip(axs, units, x):
        sig = carrier.significant_amplitude(dof) * k
        a.plot(t, series * k, "C0-")
        a.axhline(sig, color="C3", ls=":", lw=1)
        a.axhline(-sig, color="C3", ls=":", lw=1, label=f"+-2 sqrt(m0) = {sig:.3g}")
        a.set_ylabel(label)
        a.grid(True, alpha=0.4)
        a.legend(fontsize=8, loc="upper right")
    _amp, w = carrier.pitch_amplitude_frequency()
    axs[0].set_title(f"Deck motion at S, ship speed {carrier.speed:.2f} m/s; pitch mean frequency {w:.2f} rad/s")
    axs[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _airwake(deck: Deck, carrier: CarrierMotion, airwake: Airwake, duration: float, path: Path) -> Path:
    fig, (ax, at) = plt.subplots(2, 1, figsize=(10, 7))
    cs = carrier.state(0.0)
    xs = np.linspace(deck.stern_x, deck.lip_x + 400.0, 700)
    rows = []
    for x in xs:
        z = (deck.surface_z(x) if x <= deck.lip_x else deck.lip_z) - 2.0
        p = cs.position_I + cs.R_IS @ np.array([x, 0.0, z])
        rows.append(airwake.wind(0.0, p, cs))
    for i, name in enumerate(COMPONENTS):
        ax.plot(xs, [-r.components_I[name][2] for r in rows], color=f"C{i}", label=f"{name} (up)")
    ax.plot(xs, [-r.total_I[2] for r in rows], "k-", lw=2, label="total up")
    ax.plot(xs, [r.total_I[0] for r in rows], "k--", lw=1, label="total along x_I")
    ax.axvline(deck.lip_x, color="C3", ls=":")
    ax.set_xlabel("x_S (m) of points 2 m above the deck / lip level, t = 0")
    ax.set_ylabel("wind (m/s)")
    ax.set_title(f"Wind along the takeoff line; wind over deck {airwake.wind_over_deck():.1f} m/s")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=7, ncol=4)
    t = np.linspace(0.0, duration, int(duration * 10) + 1)
    samples = []
    for tk in t:
        c = carrier.state(tk)
        p = c.position_I + c.R_IS @ np.array([deck.lip_x + 10.0, 0.0, deck.lip_z - 2.0])
        samples.append(airwake.wind(tk, p, c).total_I)
    series = np.array(samples)
    for j, lab in enumerate(("x_I", "y_I", "up")):
        at.plot(t, -series[:, 2] if lab == "up" else series[:, j], label=lab)
    at.set_xlabel("t (s)")
    at.set_ylabel("wind (m/s)")
    at.set_title("Total wind 10 m ahead of the lip, 2 m above lip level")
    at.grid(True, alpha=0.4)
    at.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_environment(scenario, out_dir: Path, duration_s: float = 120.0) -> list[Path]:
    """Draw the scenario's deck profile, a deck-motion sample and the airwake; returns the PNG paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    deck, carrier, airwake = build_environment(scenario)
    return [
        _deck_profile(scenario, deck, out_dir / "env_deck_profile.png"),
        _deck_motion(carrier, duration_s, out_dir / "env_deck_motion.png"),
        _airwake(deck, carrier, airwake, duration_s, out_dir / "env_airwake.png"),
    ]
