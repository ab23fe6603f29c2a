title: Directly configured deck-motion spectrum (carrier.model = spectrum), second-order shape per dof
sources:
  datasheet: docs/physics-datasheet.md section 4
notes: >
  Values describe the "moderate sea" deck motion of the carrier-landing literature (pitch 0.5-1 deg,
  heave ~1 m, roll 2-3 deg) [REC, datasheet section 4], with the pitch/heave frequency of the
  closed-form model for this hull (mean pitch encounter frequency 0.7-0.85 rad/s) and the roll
  frequency of the 16 s natural roll period. Significant single amplitudes (2 sqrt(m0)).
heave_sig_m: {value: 1.0, unit: m, source: "datasheet section 4, literature moderate sea", tag: REC}
pitch_sig_deg: {value: 0.75, unit: deg, source: "datasheet section 4, literature 0.5-1 deg", tag: REC}
roll_sig_deg: {value: 2.5, unit: deg, source: "datasheet section 4, literature 2-3 deg", tag: REC}
heave_omega_rps: {value: 0.75, unit: rad/s, source: "datasheet section 4: mean pitch encounter frequency 0.7-0.85 rad/s", tag: EST}
pitch_omega_rps: {value: 0.75, unit: rad/s, source: "datasheet section 4: mean pitch encounter frequency 0.7-0.85 rad/s", tag: EST}
roll_omega_rps: {value: 0.39, unit: rad/s, source: "2 pi / T4 with T4 16 s (carrier_kuznetsov.yaml)", tag: EST}
damping: {value: 0.15, unit: "-", source: "bandwidth of a ship-motion response peak, illustrative", tag: EST}
