title: Independent published ski-jump figures the model is compared with (tests/unit/test_validation.py)
sources:
  liquisearch: >-
    "Russian aircraft carrier Admiral Kuznetsov - Role", https://www.liquisearch.com/russian_aircraft_carrier_admiral_kuznetsov/role
    (from the Wikipedia article): its aircraft leave the ski-jump at "only 120-140 km/h" (physics datasheet section 7)
  hawker51: >-
    R. Poole, "Harrier Ski-Jump Trials" (RAE Bedford 1977-78), Hawker Association newsletter 51,
    http://www.cmlx.co.uk/hawkerassociation/hanewsletters/hanewsletter051nvu/harrierskijumptrials.html:
    the trials measured the oleo closure on the ramp "to verify load predictions" (qualitative here)
  wikipedia_ski_jump: >-
    "Ski-jump (aviation)", Wikipedia, section "Land operations", text as mirrored in the public repository
    chinapedia/wikipedia.abstract.en, Page/Ski-jump_(aviation).md (commit 4e46a3117939); row "F/A-18, land
    ski-jump" of docs/physics-datasheet.md section 7: "When a ski-jump with a 9 degree exit angle is used, the
    takeoff roll of an F/A-18 Hornet can be cut in half" (its note, a U.S. Air Force study of land ski-jumps,
    is not reproduced in the mirror and was not read)
notes: >
  None of the figures was used to calibrate the model: the installed thrust is fitted to the paper's
  timeline (ramp entry 6.7 s, exit 8.2 s after the release, scenarios/paper_sea_state_4.yaml), the
  gear and the deck come from their own data files. The exit speed follows from that timeline, so the
  first comparison checks that the paper's timeline and the Kuznetsov's published exit speed are
  consistent through the model's run; the second checks the gear and deck model against the
  kinematics behind the ramp-load predictions the Harrier trials verified; the third checks the
  ski-jump's benefit in run length against a published trial figure for another aircraft (a loose
  band, see run_shortening). The pilot's gains (fitted to the paper's C-/C+ trough difference) act
  only after the exit: they do not touch the first two and enter the third only through the pull.
kuznetsov_exit_speed:
  scenario: scenarios/paper_sea_state_4.yaml
  metric: exit_speed_deck_mps
  low: {value: 33.33, unit: m/s, source: "liquisearch: 120 km/h, taken relative to the deck (a Su-33 cannot fly at 120-140 km/h airspeed; the deck speed plus 25 kn of wind over deck is 166-186 km/h)", tag: DOC}
  high: {value: 38.89, unit: m/s, source: "liquisearch: 140 km/h, likewise", tag: DOC}
  resolution: {value: 1.39, unit: m/s, source: "the source's figures are round to 10 km/h: half of that, 5 km/h, either side of the range", tag: EST}
ramp_load:
  scenario: scenarios/paper_sea_state_4.yaml
  relation: >-
    on the circular ramp of radius R the tyres must add the normal acceleration V^2/R of a path
    following the arc (Newton), so the summed tyre normal force rises by about m V^2 / R over its value
    on the flat deck just before the ramp, less the lift gained on the ramp; the ramp-load predictions
    the Harrier trials verified (hawker51) rest on this
  ratio_low: {value: 0.75, unit: "-", source: "lift gain on the ramp: the airspeed rises ~10 % (q ~ 20 %) and the AoA with the ramp's rotation; with the lift ~0.15 W before the ramp and m V^2/R ~0.5 W the gain takes at most ~25 % of the increment", tag: EST}
  ratio_high: {value: 1.05, unit: "-", source: "the lift and the thrust's normal component only grow on the ramp (ratio <= 1); 5 % for the gear's oscillation, averaged over the ramp", tag: EST}
# the third comparison (run_shortening): source wikipedia_ski_jump above
run_shortening:
  scenario: scenarios/calm.yaml
  source: >-
    wikipedia_ski_jump: a 9 deg ski-jump cuts the F/A-18's takeoff roll in half
  exit_angle_deg: {value: 9.0, unit: deg, source: "the source's ramp", tag: DOC}
  flat_angle_deg: {value: 0.5, unit: deg, source: "the flattest ramp the deck model takes (deck.exit_angle_deg >= 0.5): its lip 0.24 m above the flat deck, i.e. a flat deck", tag: EST}
  mass_kg: {value: 28000.0, unit: kg, source: "datasheet 1.1 recommended ski-jump mass; the source gives the F/A-18's none (the model's ratio is 0.43 / 0.40 / 0.40 at 25 / 28 / 30 t, measured)", tag: EST}
  criterion: >-
    the shortest run (main axles at the holdback to the lip, bisected to 2 m between 60 m, just over the
    55 m ramp, and 300 m) from which the run ends "after exit" (no wheel at the sea within the scenario's
    15 s after the exit) with the scenario's pilot (pull at the exit); the ratio is that run on the 9 deg
    ramp over that on the flat deck. Measured: 82.5 m / 206.3 m = 0.40
  ratio: {value: 0.5, unit: "-", source: "the source: 'cut in half'", tag: DOC}
  ratio_low: {value: 0.3, unit: "-", source: "'in half' is a round figure for another aircraft on land (no drop past the end): read as 0.4-0.6; lowered to 0.3 because the model's flat-deck case pulls only past the bow (no rotation on the deck, which lengthens the flat run and lowers the ratio)", tag: EST}
  ratio_high: {value: 0.6, unit: "-", source: "the round figure read as 0.4-0.6; the flat-deck case may sink toward the sea (16 m below the deck), which shortens the flat run and raises the ratio: not widened further, since a ratio above 0.6 would no longer be 'half'", tag: EST}
