# Table 1 of Wang, Wang & Qu (2013), control mode C-: bow down at the ramp exit (state C), stick pulled at the ramp exit.
# A copy of paper_sea_state_4.yaml with only name, description, lso.policy and pilot.pull_delay_s changed
# (keep the physics in step with that file). Run all four and compare: ./skijump modes.
# The paper's example (Wang, Wang & Qu 2013, section 6.1): Varyag deck, 55 m ramp, carrier at 12.86 m/s,
# Sea State 4. Physics sections (aircraft engineer); the lead adds sim / clock / nodes.
#
# Tuning (in-process runner, seed 1): ramp entry 6.7 s and deck exit 8.2 s after release, as in the paper,
# come out at the DCS aft takeoff position "long" (189.9 m run to the lip, DOC), the DCS maximum mass
# 33 000 kg (DOC; J-15 MTOW 32.5 t) and the DCS full-afterburner thrust table times 0.96 (EST: installation
# and hot-deck losses). Measured figures: see tests/unit/test_runner.py and the engineer's report.
name: paper_c_minus
description: >
  Table 1 mode C-: bow down at the ramp exit (state C), stick pulled at the ramp exit;
  otherwise the paper's Sea State 4 example (Varyag, 55 m ramp, carrier at 12.86 m/s, full afterburner).
seed: 1
carrier:
  speed_mps: 12.86        # paper section 6.1
  model: sea
  sea_state: 4
deck: {}                  # Kuznetsov/Varyag defaults: 12 deg, 55 m horizontal circular ramp
airwake: {}               # SS4 natural wind 9.77 m/s from ahead + MIL-F-8785C airwake (defaults)
aircraft:
  mass_kg: {value: 33000.0, unit: kg, source: "DCS Su-33 M_max (datasheet 1.1); tuned for the 6.7/8.2 s timeline", tag: DOC}
  position: long          # DCS aft position, 189.9 m to the lip
  engine:
    thrust_scale: {value: 0.96, unit: "-", source: "installed/hot-deck losses, tuned for the paper's timeline", tag: EST}
pilot:
  throttle: 1.0           # full afterburner (Table 1)
  pull_delay_s: 0.0       # Table 1: at the ramp exit
lso:
  policy: bow_down        # Table 1 state C: bow down at the exit

sim:
  dt_s: 0.01              # macro step (exchange period); the aircraft sub-steps at 1 ms inside it
  end_time_s: 22.0        # the LSO's safest window releases at ~6.8 s; exit ~8 s later; >= 7 s of flight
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
