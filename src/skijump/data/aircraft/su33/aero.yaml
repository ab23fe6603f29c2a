title: Aerodynamic coefficients of the Su-33-class aircraft - pitching moment, damping and stabilator from the F-14A (22 deg sweep, low speed), lift and drag from the Su-33 (DCS)
sources:
  datasheet: docs/physics-datasheet.md section 1.3 (and 1.1 for the Su-33 increments)
  f14: "FGMEMBERS/f-14b:f-14b.xml (R. Harrison), aero from AFWAL-TR-80-3141 Parts I & III; beta = 0 column"
  dcs: "Quaggles/dcs-lua-datamine:_G/db/Units/Planes/Plane/Su-33.lua (cx_gear, cx_flap, cy_flap)"
notes: >
  No Su-33 pitch data are public (datasheet 1.1); the F-14A wind-tunnel tables stand in for them, used as
  non-dimensional coefficients on the Su-33 wing area, span and chord. LIFT AND DRAG: the F-14A's ClBAS
  (0.078, 0.581, 1.013, 1.279, 1.603, 1.774, 1.927, 1.930 at 0..35 deg) belongs to its 22 deg-swept wing of
  aspect ratio 7.3 (CL_alpha ~5.8/rad); the Su-33's wing has aspect ratio 3.5 (14.7 m, 62 m^2) and a 42 deg
  leading-edge sweep (CL_alpha ~4/rad, DCS Cya 0.070/deg; DATCOM-Helmbold 3.3/rad for the bare wing), so the
  F-14A lift curve overstated the Su-33's lift by ~40 % at takeoff angles and is replaced by the DCS Su-33
  SFM lift (zero lift at 0 deg, as in the SFM) with a drag built the same way as the F-14A's (CD0 + suction-
  corrected CL tan alpha). MOMENT REFERENCE: the F-14A Cm tables are about the JSBSim model's AERORP, 16 in
  aft of its c.g. (moment_ref_aft_chords); the force acts there (aero.py). Rows at -10 and -5 deg are linear
  extrapolations (EST): CL and Cm with the 0-5 deg slopes, CD mirrored about the zero-lift angle. The
  stabilator terms are the CMDS1/ClDS1 tables (valid for stabilator >= -10 deg; used beyond with the same
  slope, EST). Lateral-directional derivatives are generic fighter placeholders (EST) so that the
  airborne roll and yaw are damped; the paper's problem is longitudinal.
alpha_deg: {value: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35], unit: deg, source: "datasheet 1.3 grid (+ -10, -5 EST)", tag: DOC}
cl: {value: [-0.70, -0.35, 0.0, 0.35, 0.70, 1.05, 1.36, 1.56, 1.60, 1.55], unit: "-", source: "dcs SFM table M0: Cya 0.070/deg (linear to 15 deg), rounded to Cymax 1.6 at the SFM alpha limit Aldop 30 deg; 20/25/35 deg rows EST shape (F-14 ClBAS replaced: see notes)", tag: EST}
cd: {value: [0.1152, 0.0364, 0.0165, 0.0364, 0.1152, 0.2799, 0.4847, 0.7163, 0.9197, 1.0909], unit: "-", source: "CD0 0.0165 (dcs SFM Cx0) + r(alpha) CL tan(alpha), r = (CdBAS - CdBAS(0))/(ClBAS tan alpha) of the F-14A table (0.65/0.80/0.94/0.95/0.96/0.98/0.99 at 5..35 deg: the leading-edge suction left), applied to the Su-33 CL above; negative alpha mirrored", tag: EST}
cm: {value: [0.1365, 0.1041, 0.0717, 0.0393, 0.0048, -0.0438, -0.0565, -0.141, -0.224, -0.300], unit: "-", source: "datasheet 1.3 CMBAS; -10/-5 EST", tag: DOC}
cmq: {value: [-15.4, -15.4, -15.4, -14.1, -18.0, -22.8, -21.1, -19.6, -15.2, -1.9], unit: "-", source: "datasheet 1.3 Cmq; -10/-5 held at the 0 deg value (EST)", tag: DOC}
cm_ds_per_deg: {value: [-0.0090, -0.0090, -0.0090, -0.0115, -0.0140, -0.0155, -0.0160, -0.0160, -0.0160, -0.0145], unit: 1/deg, source: "datasheet 1.3 CMDS1; -10/-5 held (EST)", tag: DOC}
cl_ds_per_deg: {value: [0.0165, 0.0165, 0.0165, 0.0125, 0.0135, 0.0150, 0.0165, 0.0145, 0.0130, 0.0115], unit: 1/deg, source: "datasheet 1.3 ClDS1; -10/-5 held (EST)", tag: DOC}
moment_ref_aft_chords: {value: 0.136, unit: "-", source: "f14: moments about AERORP x 419 in, CG x 403 in (structural frame, x aft): reference 16 in aft of the c.g., / c 9.82 ft = 0.136 c; the Su-33 c.m. is assumed at the same chord fraction ahead of the reference", tag: DOC}
oswald_e: {value: 0.8, unit: "-", source: "typical swept-wing fighter span efficiency, used only to split CD into CD0 + K CL^2 for ground effect", tag: REC}
cd_gear: {value: 0.0268, unit: "-", source: "DCS Su-33 cx_gear (datasheet 1.1)", tag: DOC}
flaps_down: true
cl_flap: {value: 0.5, unit: "-", source: "DCS Su-33 cy_flap (datasheet 1.1)", tag: DOC}
cd_flap: {value: 0.05, unit: "-", source: "DCS Su-33 cx_flap (datasheet 1.1)", tag: DOC}
cy_beta: {value: -0.7, unit: 1/rad, source: "generic fighter placeholder", tag: EST}
cl_beta: {value: -0.08, unit: 1/rad, source: "generic fighter placeholder", tag: EST}
cl_p: {value: -0.25, unit: "-", source: "generic fighter placeholder", tag: EST}
cl_da: {value: 0.06, unit: 1/rad, source: "generic fighter placeholder", tag: EST}
cn_beta: {value: 0.12, unit: 1/rad, source: "generic fighter placeholder", tag: EST}
cn_r: {value: -0.25, unit: "-", source: "generic fighter placeholder", tag: EST}
