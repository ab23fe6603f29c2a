title: Default motion of INS Vikramaditya - the sea of the paper's example (Sea State 4), 12.86 m/s
sources:
  paper: Wang, Wang & Qu, Chinese Journal of Aeronautics 26(1) 2013, section 6.1
  datasheet: docs/physics-datasheet.md section 4 (Bales table, ITTC spectrum, closed-form RAOs)
notes: >
  The Kuznetsov file's sea and ship speed (25 kn, within the ship's 30 kn); the response is this hull's
  (hull.yaml). The Kuznetsov notes:
  A 270 m hull barely responds to the Bales SS4 modal wave (Tp 8.8 s, lambda ~120 m): heave 0.03 m,
  pitch 0.05 deg significant. Realistic SS4 deck motion comes from the long-period part of the SS4
  range, so the default keeps the SS4 mean Hs (1.88 m) with Tp 13 s (Bales SS4 range 6.1-15.2 s;
  datasheet advice 11-15 s) and waves 45 deg off the bow: heave 0.38 m, pitch 0.46 deg, roll 0.17 deg
  significant, mean pitch encounter frequency 0.68 rad/s. Literature "moderate sea" deck motion
  (pitch 0.5-1 deg, heave ~1 m, roll 2-3 deg) [REC] is larger: use model "spectrum"
  (deck_motion_spectrum.yaml) or the swell to reach it.
speed_mps: {value: 12.86, unit: m/s, source: "paper section 6.1", tag: DOC}
model: sea
sea_state: {value: 4, unit: "-", source: "paper section 6.1", tag: DOC}
spectrum: ittc
hs_m: {value: 0.0, unit: m, source: "0 = Bales SS4 mean 1.88 m (sea_states.yaml)", tag: DOC}
tp_s: {value: 13.0, unit: s, source: "datasheet section 4: realistic SS4 deck motion needs Tp 11-15 s; inside the Bales SS4 range", tag: EST}
gamma: {value: 3.3, unit: "-", source: "standard JONSWAP peakedness (datasheet section 4, Fossen MSS)", tag: DOC}
heading_deg: {value: 135.0, unit: deg, source: "datasheet section 4 roll case (beta 135-150 deg)", tag: EST}
n_components: {value: 256, unit: "-", source: "enough for a non-repeating record over a takeoff; spectrum resolution 0.009 rad/s", tag: EST}
omega_min_rps: {value: 0.2, unit: rad/s, source: "ITTC spectrum below 0.2 rad/s holds < 0.1 % of m0 for Tp <= 16 s", tag: EST}
omega_max_rps: {value: 2.5, unit: rad/s, source: "RAOs of a 270 m hull are negligible above 1.5 rad/s", tag: EST}
