title: MiG-29K engines (two RD-33MK), total thrust against Mach, sea level
sources:
  rac_mig: "RAC MiG public MiG-29K/KUB data (wing area, span, masses, RD-33MK thrust), as recalled [REC]"
  techinsider: "techinsider.ru via baomoi.net.vn (2019): MiG-29K maximum takeoff weight 24,400 kg"
  airhistory: "1000aircraftphotos.com/Contributions/Billig/9555.htm: MiG-29K carrier trials on the Tbilisi, full afterburner against the restrainers, takeoff in 100 m over the ski jump"
  su33: "data/aircraft/su33 (the Su-33 files this aircraft's estimates are scaled from)"
notes: >
  RD-33MK: 88.3 kN (9,000 kgf) each with full afterburner, about 53 kN (5,400 kgf) each at military power
  [REC]. The variation with Mach is the Su-33 (DCS) table's shape scaled to these static values (EST).
  The nozzles lie close to the c.m. height (EST 0.1 m below).
mach: {value: [0.0, 0.2, 0.4, 0.6, 0.8], unit: "-", source: "grid of the Su-33 table", tag: EST}
thrust_max_n: {value: [106000.0, 106000.0, 106000.0, 106000.0, 104300.0], unit: "N", source: "2 x 53 kN static [REC], Su-33 table shape", tag: EST}
thrust_ab_n: {value: [176600.0, 179100.0, 189400.0, 205500.0, 222400.0], unit: "N", source: "2 x 88.3 kN static [REC], Su-33 table shape", tag: EST}
throttle_mil: {value: 0.8, unit: "-", source: "throttle position of military power (convention of this model)", tag: EST}
thrust_scale: {value: 1.0, unit: "-", source: "installed thrust = table", tag: EST}
nozzle_x_m: {value: -5.5, unit: "m", source: "nozzles ~5.5 m aft of the c.m. (17.3 m aircraft, c.m. near mid length)", tag: EST}
nozzle_z_m: {value: 0.1, unit: "m", source: "thrust line ~0.1 m below the c.m.", tag: EST}
thrust_angle_deg: {value: 0.0, unit: "deg", source: "thrust line parallel to x_B", tag: EST}
speed_of_sound_m_s: {value: 340.29, unit: "m/s", source: "ISA sea level", tag: REC}
