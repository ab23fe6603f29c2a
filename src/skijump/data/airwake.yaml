title: Carrier airwake (MIL-F-8785C 3.7.4 / MIL-HDBK-1797 form), natural wind and bow up-gust
sources:
  datasheet: docs/physics-datasheet.md section 5 (everything from the spec there is REC)
  milf8785c: >-
    MIL-F-8785C (1980) section 3.7.4 "carrier landing disturbance model"; primary text not available
    here (copies: https://tr.scribd.com/document/56445702/MIL-F-8785C-028392); rationale in AFWAL-TR-81-3109
  bales: sea_states.yaml (Bales 1983) - SS4 mean wind 19 kn at 19.5 m
  yang2024: Yang et al., JMSE 12(9):1598, 2024 (CFD, Liaoning bow separation/up-wash, qualitative)
notes: >
  ASSUMPTIONS where the spec's figure data were not available: (1) the steady-wake curves u2/WOD,
  w2/WOD versus X are replaced by a placeholder burble table (deficit and downwash just aft of the
  round-down, up-wash further aft, zero over and ahead of the deck); (2) the random-wake sigma(X)/WOD
  and time constant tau(X) are placeholders, tau taken constant, sigma held constant over the deck
  and ahead of the bow (np.interp holds the end values); (3) Phi_v1 is taken equal to Phi_w1;
  (4) the periodic-wake w3 slope 0.0018/ft is as recalled in the datasheet ("check in the spec");
  (5) the spec's model is for the approach aft of the ship; the paper applies it to the takeoff over
  the bow, and so does this model; (6) the bow up-gust is the datasheet's placeholder form with an
  added onset length. Tables use X in m (spec: ft), positive ahead of the pitch centre; u positive
  toward the bow (a wake velocity deficit is positive), w positive down (up-wash negative).
natural_speed_mps: {value: 9.77, unit: m/s, source: "bales SS4 mean wind (19 kn at 19.5 m); the carrier steams into the wind", tag: DOC}
natural_from_deg: {value: 0.0, unit: deg, source: "launch into the wind (from dead ahead)", tag: EST}
free_air_phi0_u: {value: 200.0, unit: "(ft/s)^2/(rad/ft)", source: "milf8785c Phi_u1 = 200/(1+(100 Omega)^2) via datasheet 5", tag: REC}
free_air_phi0_v: {value: 71.6, unit: "(ft/s)^2/(rad/ft)", source: "assumed equal to Phi_w1 (Phi_v1 not available)", tag: EST}
free_air_phi0_w: {value: 71.6, unit: "(ft/s)^2/(rad/ft)", source: "milf8785c Phi_w1 = 71.6/(1+(100 Omega)^2) via datasheet 5", tag: REC}
free_air_length_ft: {value: 100.0, unit: ft, source: "milf8785c via datasheet 5", tag: REC}
steady_x_m: {value: [-1000.0, -600.0, -350.0, -200.0, -150.0, -140.0], unit: m, source: "placeholder nodes aft of the stern (stern at x_S = -140 m, deck_kuznetsov.yaml)", tag: EST}
steady_u_wod: {value: [0.0, 0.01, 0.03, 0.05, 0.05, 0.0], unit: "-", source: "placeholder for the spec's u2/WOD curve (deficit aft of the ship)", tag: EST}
steady_w_wod: {value: [0.0, -0.02, 0.0, 0.04, 0.04, 0.0], unit: "-", source: "placeholder for the spec's w2/WOD curve (up-wash far aft, downwash behind the round-down)", tag: EST}
periodic_u: {value: [2.22, 0.0009], unit: "-", source: "milf8785c u3 = theta_s WOD (2.22 + 0.0009 X) cos(...) via datasheet 5 (X in ft)", tag: REC}
periodic_w: {value: [4.98, 0.0018], unit: "-", source: "milf8785c w3 = theta_s WOD (4.98 + 0.0018 X) cos(...) via datasheet 5; slope to be checked", tag: REC}
random_x_m: {value: [-1000.0, -600.0, -300.0, -140.0], unit: m, source: "placeholder nodes aft of the stern", tag: EST}
random_sigma_wod: {value: [0.01, 0.015, 0.025, 0.035], unit: "-", source: "placeholder for the spec's sigma(X) curve, rising toward the ship (about 0.8 m/s at WOD 22.6 m/s over the deck)", tag: EST}
random_tau_s: {value: 1.0, unit: s, source: "placeholder for the spec's tau(X) curve, taken constant", tag: EST}
bow_k: {value: 0.75, unit: "-", source: "datasheet 5 placeholder, k_b 0.5-1", tag: EST}
bow_length_m: {value: 15.0, unit: m, source: "datasheet 5 placeholder, L_b 10-20 m", tag: EST}
bow_onset_m: {value: 2.0, unit: m, source: "assumed: removes the step at the lip (separation at the lip edge), not in the datasheet", tag: EST}
bow_height_m: {value: 5.8, unit: m, source: "datasheet 5: decays with height over about one ramp height (5.78 m at 12 deg)", tag: EST}
duration_s: {value: 600.0, unit: s, source: "covers a holdback wait and a takeoff; tables repeat after", tag: EST}
extent_ahead_m: {value: 3000.0, unit: m, source: "the part-ballistic climb-out ahead of the bow", tag: EST}
extent_aft_m: {value: 1500.0, unit: m, source: "the spec's validity region, about 1/2 nm aft", tag: EST}
grid_per_length: {value: 20, unit: "-", source: "linear interpolation variance loss ~ 1/(3 x 20) = 1.7 %", tag: EST}
