# A calm reference: the paper's scenario (Wang, Wang & Qu 2013, section 6.1: Varyag deck, 55 m ramp,
# carrier at 12.86 m/s) on a still sea, with no natural wind and no turbulence, so that a run shows the
# aircraft, gear and ramp alone, free of the seaway. Aircraft, pilot and thrust as in paper_sea_state_4.yaml.
# With a level deck every LSO policy's window is open: launch at once.
name: calm
description: >
  Su-33-class ski-jump takeoff from the Varyag (55 m ramp, 12 deg), carrier at 12.86 m/s on a still sea,
  no natural wind, no turbulence; full afterburner, stick pull at the ramp exit.
seed: 1
carrier:
  speed_mps: 12.86        # paper section 6.1
  model: still            # no wave motion: the deck stays level
deck: {}                  # Kuznetsov/Varyag defaults: 12 deg, 55 m horizontal circular ramp
airwake:                  # the ship's own steady wake and bow up-gust stay (deterministic, scaled with the wind over deck)
  natural_speed_mps: 0.0  # no natural wind: the wind over deck is the carrier speed alone
  scale: {free_air: 0.0, random: 0.0}   # no turbulence (the periodic wake vanishes with the still deck)
aircraft:
  mass_kg: {value: 33000.0, unit: kg, source: "DCS Su-33 M_max (datasheet 1.1): a fully loaded launch", tag: DOC}
  position: paper         # 165 m to the lip: the datasheet's fit of the paper's timeline (deck_kuznetsov.yaml)
  engine:
    thrust_scale: {value: 0.82, unit: "-", source: "the paper's timeline implies a mean run acceleration of ~4.9 m/s^2 (datasheet 7), T/W ~0.53 at 33 t: 0.82 x the DCS table (installation, hot deck and the paper's unknown engine rating), tuned to ramp entry 6.7 s / exit 8.2 s", tag: EST}
pilot:
  throttle: 1.0           # full afterburner (Table 1)
  pre_pull_stick: -0.6    # nose held down on the deck run and until the pull (paper 6.2: AoA near zero on deck)
  mode: stick             # the pull: stick to pull_stick and held (paper: "pilot pulling stick")
  pull_stick: 0.7         # 14 deg stabilator trailing edge up
  pull_delay_s: 0.0       # B-/C-: pull at the ramp exit; 1.0 for B+/C+
lso:
  policy: immediate       # a still deck: no window to wait for
  run_acceleration_m_s2: {value: 4.9, unit: m/s^2, source: "mean run acceleration of the paper's timeline (datasheet 7) for the predicted exit time", tag: EST}

sim:
  dt_s: 0.01              # macro step (exchange period); the aircraft sub-steps at 1 ms inside it
  end_time_s: 26.0        # release at 2 s, deck exit ~8.2 s later, lowest point ~8-9 s after the exit
clock:
  mode: asap
  timeout_s: 10.0
nodes:
  - {name: carrier, kind: carrier}
  - {name: airwake, kind: airwake}
  - {name: aircraft, kind: aircraft}
  - {name: pilot, kind: pilot}
  - {name: lso, kind: lso}
  - {name: recorder, kind: recorder}
