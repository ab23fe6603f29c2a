# The paper's example (Wang, Wang & Qu 2013, section 6.1): Varyag deck, 55 m ramp, carrier at 12.86 m/s,
# Sea State 4. Physics sections first, then the run's sim, clock and nodes. Variants (Table 1's modes,
# the human-in-the-loop runs) name this file as their `base:` and give only their differences.
#
# Calibration (in-process runner, seed 1), all on the paper's timeline (ramp entry 6.7 s, deck exit 8.2 s
# after release, both timed at the main axles): the takeoff run is the datasheet's constant-acceleration fit
# of that timeline (deck position "paper", 165 m, EST); the mean run acceleration it implies (~4.9 m/s^2) sets
# the installed thrust at the DCS maximum mass 33 000 kg (DOC): 0.82 x the DCS full-afterburner table (EST).
# Exit speed ~38.5 m/s relative to the deck (DOC: Kuznetsov clearance speed 120-140 km/h). Air: calm (the
# paper states only the carrier speed, 12.86 m/s = 25 kn, which is then the wind over deck; its Sea State 4
# deck motion is the long-period swell of carrier_motion, which needs no local wind): exit airspeed ~51 m/s.
# Refit after the physics-fidelity revision (stall-break lift, flap increment against AoA, near-neutral pitch,
# ground effect on the whole lift and past the lip, nonlinear tyres, trim-stick pilot with AoA limiter): the
# only parameter the timeline determines is the installed thrust; with 0.82 the timeline is entry 6.69 s /
# exit 8.21 s (was 6.70 / 8.23), inside +-0.02 s, so it was not changed. The only other values fitted to the
# paper are the pilot's AoA-loop gains (k_alpha, k_q: the paper gives no pilot model), to its C-/C+ trough
# difference (section 6.2, ~15 m), 11.6-13.1 m on seeds 1-4 (see their sources below); 15 m is not reached
# without the C+ path coming within 10 m of the sea (docs/model-notes.md, 'Pilot gains'). They act after the
# exit only: the timeline is untouched (entry 6.63-6.68 s, exit 8.15-8.20 s on seeds 1-4).
# Measured figures: tests/unit/test_runner.py; the revision's effects: docs/model-notes.md.
name: paper_sea_state_4
description: >
  Su-33-class ski-jump takeoff from the Varyag (55 m ramp, 12 deg), carrier at 12.86 m/s in Sea State 4,
  full afterburner, stick pull at the ramp exit, launch by the LSO's safest-window policy.
seed: 1
carrier:
  speed_mps: 12.86        # paper section 6.1
  model: sea
  sea_state: 4
deck: {}                  # Kuznetsov/Varyag defaults: 12 deg, 55 m horizontal circular ramp
airwake:                  # MIL-F-8785C airwake and bow up-gust (defaults), scaled with the wind over deck
  natural_speed_mps: {value: 0.0, unit: m/s, source: "calm air: the paper gives only the carrier speed (12.86 m/s) as the wind over deck; the data file's 9.77 m/s is the Bales SS4 mean wind, which a swell sea does not need", tag: EST}
aircraft:
  mass_kg: {value: 33000.0, unit: kg, source: "DCS Su-33 M_max (datasheet 1.1): a fully loaded launch", tag: DOC}
  position: paper         # 165 m to the lip: the datasheet's fit of the paper's timeline (deck_kuznetsov.yaml)
  engine:
    thrust_scale: {value: 0.82, unit: "-", source: "the paper's timeline implies a mean run acceleration of ~4.9 m/s^2 (datasheet 7), T/W ~0.53 at 33 t: 0.82 x the DCS table (installation, hot deck and the paper's unknown engine rating), fitted to ramp entry 6.7 s / exit 8.2 s (and checked again after the physics-fidelity revision: 6.69 / 8.21 s, no change needed)", tag: EST}
pilot:
  throttle: 1.0           # full afterburner (Table 1)
  pre_pull_stick: {value: -0.584, unit: "-", source: "trim stick: zero pitching moment about the c.m. at the deck run's AoA 0 deg (paper 6.2) and the exit airspeed 50 m/s, full afterburner, flaps down, out of ground effect (skijump.models.trim.pitch_trim_stick; tests/unit/test_trim.py checks it)", tag: EST}
  mode: aoa               # the pull: rotate to an angle of attack below the AoA limit (paper: "pilot pulling stick")
  aoa_command_deg: {value: 24.0, unit: deg, source: "a pull close to the AoA limit (2 deg margin): the exit airspeed (~51 m/s) is below the 1-g speed at CLmax, so the pilot asks for most of the lift there is", tag: EST}
  aoa_limit_deg: {value: 26.0, unit: deg, source: "Su-27 family fly-by-wire (SDU-10) AoA limiter, about 26 deg in normal mode (REC: e.g. the Pugachev Cobra accounts, flown with the limiter switched off)", tag: REC}
  k_alpha: {value: 3.5, unit: 1/rad, source: "pilot's stick per rad of AoA error (pull and limiter); the paper gives no pilot model: fitted with k_q to the paper's C-/C+ trough difference (~15 m, section 6.2) on seeds 1-4, grid k_alpha 3-4 x k_q 0.5-2 (lag_s 0.3 kept), the largest mean difference whose C+ trough stays >= 10 m above the sea: 11.6-13.1 m (docs/model-notes.md, 'Pilot gains')", tag: EST}
  k_q: {value: 0.5, unit: s/rad, source: "pilot's stick per rad/s of pitch rate: fitted with k_alpha (see k_alpha); was 2.0 with k_alpha 4.0 (difference 8.9-10.3 m)", tag: EST}
  pull_delay_s: 0.0       # B-/C-: pull at the ramp exit; 1.0 for B+/C+
lso:
  policy: safest          # bow_up (state B) / bow_down (state C) for Table 1
  run_acceleration_m_s2: {value: 4.9, unit: m/s^2, source: "mean run acceleration of the paper's timeline (datasheet 7) for the predicted exit time", tag: EST}

sim:
  dt_s: 0.01              # macro step (exchange period); the aircraft sub-steps at 1 ms inside it
  end_time_s: 90.0        # at the latest: the LSO waits for its window (a Table 1 policy may wait ~25 s)
  after_exit_s: 15.0      # the run ends 15 s after the ramp exit (~8.2 s after the release): the trough included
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
