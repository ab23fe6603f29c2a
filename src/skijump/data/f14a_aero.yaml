title: Aerodynamic coefficients (F-14A, 22 deg wing sweep, low speed) applied to the Su-33-class aircraft
sources:
  datasheet: /work/shared/reference/physics-datasheet.md section 1.3 (and 1.1 for the Su-33 increments)
  f14: "FGMEMBERS/f-14b:f-14b.xml (R. Harrison), aero from AFWAL-TR-80-3141 Parts I & III; beta = 0 column"
  dcs: "Quaggles/dcs-lua-datamine:_G/db/Units/Planes/Plane/Su-33.lua (cx_gear, cx_flap, cy_flap)"
notes: >
  No Su-33 pitch data are public (datasheet 1.1); the F-14A wind-tunnel tables stand in for them, used as
  non-dimensional coefficients on the Su-33 wing area, span and chord. Rows at -10 and -5 deg are linear
  extrapolations (EST): CL and Cm with the 0-5 deg slopes, CD mirrored about the zero-lift angle. The
  stabilator terms are the CMDS1/ClDS1 tables (valid for stabilator >= -10 deg; used beyond with the same
  slope, EST). Lateral-directional derivatives are generic fighter placeholders (EST) so that the
  airborne roll and yaw are damped; the paper's problem is longitudinal.
alpha_deg: {value: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35], unit: deg, source: "datasheet 1.3 grid (+ -10, -5 EST)", tag: DOC}
cl: {value: [-0.85, -0.425, 0.078, 0.581, 1.013, 1.279, 1.603, 1.774, 1.927, 1.930], unit: "-", source: "datasheet 1.3 ClBAS (Fig. 36); -10/-5 EST", tag: DOC}
cd: {value: [0.150, 0.052, 0.0252, 0.0582, 0.168, 0.346, 0.577, 0.821, 1.113, 1.363], unit: "-", source: "datasheet 1.3 CdBAS; -10/-5 EST", tag: DOC}
cm: {value: [0.1365, 0.1041, 0.0717, 0.0393, 0.0048, -0.0438, -0.0565, -0.141, -0.224, -0.300], unit: "-", source: "datasheet 1.3 CMBAS; -10/-5 EST", tag: DOC}
cmq: {value: [-15.4, -15.4, -15.4, -14.1, -18.0, -22.8, -21.1, -19.6, -15.2, -1.9], unit: "-", source: "datasheet 1.3 Cmq; -10/-5 held at the 0 deg value (EST)", tag: DOC}
cm_ds_per_deg: {value: [-0.0090, -0.0090, -0.0090, -0.0115, -0.0140, -0.0155, -0.0160, -0.0160, -0.0160, -0.0145], unit: 1/deg, source: "datasheet 1.3 CMDS1; -10/-5 held (EST)", tag: DOC}
cl_ds_per_deg: {value: [0.0165, 0.0165, 0.0165, 0.0125, 0.0135, 0.0150, 0.0165, 0.0145, 0.0130, 0.0115], unit: 1/deg, source: "datasheet 1.3 ClDS1; -10/-5 held (EST)", tag: DOC}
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
