title: One-at-a-time sensitivity of the takeoff to its main parameters (./skijump sensitivity)
notes: >
  Each case changes one parameter of the base scenario (--set KEY=VALUE, the same seed) and the
  tool reports the change of each metric beside the sign physics expects (+1 the metric rises, -1 it
  falls, 0 no systematic direction expected). Reasons below are the textbook ones (energy and
  force balance of the deck run; lift L = q S CL; the part-ballistic climb of the ski-jump, Fozard's
  Harrier ski-jump papers and the datasheet's section 7), not results of this model.
base: scenarios/paper_c_plus.yaml   # Table 1's C+ (bow down at the exit, pull 1 s after it): the run with the deepest trough
end_time_s: 40.0   # sim end of every run: the base's trough comes ~16.5 s after its release at 3 s; later ones need room
metrics:
  exit_speed_deck_mps: speed relative to the deck at the exit (m/s)
  exit_airspeed_mps: airspeed at the exit (m/s)
  max_aoa_deg: largest AoA after the exit (deg)
  trough_height_sea_m: trough, the first minimum of the c.m. height after the exit (m)
cases:
  - factor: mass
    set: {aircraft.mass_kg: 34000.0}
    change: 33 t -> 34 t
    expect: {exit_speed_deck_mps: -1, exit_airspeed_mps: -1, max_aoa_deg: 1, trough_height_sea_m: -1}
    why: the run acceleration (T - D - mu N)/m falls; a heavier aircraft needs more CL at a lower speed
  - factor: mass
    set: {aircraft.mass_kg: 32000.0}
    change: 33 t -> 32 t
    expect: {exit_speed_deck_mps: 1, exit_airspeed_mps: 1, max_aoa_deg: -1, trough_height_sea_m: 1}
    why: the converse of the heavier case
  - factor: thrust
    set: {aircraft.engine.thrust_scale: 0.86}
    change: thrust x0.82 -> x0.86
    expect: {exit_speed_deck_mps: 1, exit_airspeed_mps: 1, max_aoa_deg: -1, trough_height_sea_m: 1}
    why: more thrust accelerates the run and the climb-out
  - factor: thrust
    set: {aircraft.engine.thrust_scale: 0.78}
    change: thrust x0.82 -> x0.78
    expect: {exit_speed_deck_mps: -1, exit_airspeed_mps: -1, max_aoa_deg: 1, trough_height_sea_m: -1}
    why: the converse
  - factor: ramp angle
    set: {deck.exit_angle_deg: 14.0}
    change: 12 deg -> 14 deg
    expect: {exit_speed_deck_mps: -1, exit_airspeed_mps: -1, max_aoa_deg: 0, trough_height_sea_m: 1}
    why: a higher lip costs speed (2 g dh) but the steeper exit flight path buys ballistic time to accelerate before the trough
  - factor: ramp angle
    set: {deck.exit_angle_deg: 10.0}
    change: 12 deg -> 10 deg
    expect: {exit_speed_deck_mps: 1, exit_airspeed_mps: 1, max_aoa_deg: 0, trough_height_sea_m: -1}
    why: the converse
  - factor: wind over deck
    set: {airwake.natural_speed_mps: 5.0}
    change: natural headwind 0 -> 5 m/s (WOD 12.9 -> 17.9 m/s)
    expect: {exit_speed_deck_mps: 0, exit_airspeed_mps: 1, max_aoa_deg: -1, trough_height_sea_m: 1}
    why: the airspeed is the deck speed plus the wind over deck, so more lift at the exit; on the deck more drag and less tyre friction roughly cancel
  - factor: sea state
    set: {carrier.sea_state: 5}
    change: sea state 4 -> 5
    expect: {exit_speed_deck_mps: 0, exit_airspeed_mps: 0, max_aoa_deg: 0, trough_height_sea_m: 0}
    why: no systematic direction under the safest-window LSO (it waits for a level, rising deck); the exit state spreads more
  - factor: pilot
    set: {pilot.pull_delay_s: 0.0}
    change: stick pull 1 s after the exit -> at the exit (Table 1 C+ -> C-)
    expect: {exit_speed_deck_mps: 0, exit_airspeed_mps: 0, max_aoa_deg: 1, trough_height_sea_m: 1}
    why: the paper's section 6.2 - an earlier pull raises the trough (C- about 15 m above C+); the aircraft rotates while still fast, to a higher AoA
  - factor: pilot
    set: {pilot.aoa_command_deg: 20.0}
    change: pull to 24 deg AoA -> 20 deg
    expect: {exit_speed_deck_mps: 0, exit_airspeed_mps: 0, max_aoa_deg: -1, trough_height_sea_m: -1}
    why: a smaller pull rotates less - less AoA, less lift increment, a lower path
  - factor: pilot
    set: {pilot.k_alpha: 4.0}
    change: AoA-loop gain k_alpha 3.5 -> 4.0 per rad (the fitted gain, docs/model-notes.md)
    expect: {exit_speed_deck_mps: 0, exit_airspeed_mps: 0, max_aoa_deg: 1, trough_height_sea_m: 1}
    why: a firmer pull (more stick per degree short of the target) rotates further, to more AoA and lift, while the aircraft is still slow
