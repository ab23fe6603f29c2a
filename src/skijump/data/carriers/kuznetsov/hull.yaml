title: Kuznetsov / Varyag (Liaoning) class hull data for the closed-form ship response (Jensen et al. 2004)
sources:
  datasheet: docs/physics-datasheet.md (sections 3 and 4)
  aviationvector: https://aviationvector.com/admiral-kuznetsov-russian-aircraft-carrier/
  jensen: J. J. Jensen, A. E. Mansour, A. S. Olsen, Ocean Engineering 31 (2004) 61-85
notes: >
  Only L, B and the standard draught are published. The draught is raised to 10 m so that
  Cb L B T rho = 0.60 x 270 x 35.4 x 10 x 1.025 t = 58 800 t matches the maximum displacement
  58 600 t (aviationvector); Cb, GM_T, T4 and zeta4 are the datasheet's section-4 estimates, which are
  typical large-warship values, not measured data.
length_wl_m: {value: 270.0, unit: m, source: "aviationvector (waterline length)", tag: DOC}
beam_wl_m: {value: 35.4, unit: m, source: "aviationvector (waterline beam)", tag: DOC}
draft_m: {value: 10.0, unit: m, source: "datasheet section 4; 9.14 m standard (aviationvector), 10 m matches the full-load displacement with Cb 0.60", tag: EST}
block_coefficient: {value: 0.60, unit: "-", source: "datasheet section 4", tag: EST}
gm_t_m: {value: 3.0, unit: m, source: "datasheet section 4", tag: EST}
roll_period_s: {value: 16.0, unit: s, source: "datasheet section 4", tag: EST}
roll_damping: {value: 0.1, unit: "-", source: "datasheet section 4", tag: EST}
