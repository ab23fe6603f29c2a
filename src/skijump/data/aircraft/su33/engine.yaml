title: Su-33 engines (two AL-31F3 class), total thrust against Mach, sea level
sources:
  datasheet: docs/physics-datasheet.md section 1.1
  dcs: "Quaggles/dcs-lua-datamine:_G/db/Units/Planes/Plane/Su-33.lua (engine table, nozzle position)"
notes: >
  Thrust line parallel to x_B through the nozzle point, 0.257 m below the DCS reference point (taken as
  the c.m.): nose-up moment about 0.26 T.
mach: {value: [0.0, 0.2, 0.4, 0.6, 0.8], unit: "-", source: "DCS Su-33 engine table", tag: DOC}
thrust_max_n: {value: [126000.0, 126000.0, 126000.0, 126000.0, 124000.0], unit: N, source: "DCS Su-33 engine table (MAX, both engines)", tag: DOC}
thrust_ab_n: {value: [208000.0, 211000.0, 223000.0, 242000.0, 262000.0], unit: N, source: "DCS Su-33 engine table (full AB, both engines)", tag: DOC}
throttle_mil: {value: 0.8, unit: "-", source: "throttle position of military power (convention of this model)", tag: EST}
thrust_scale: {value: 1.0, unit: "-", source: "installed thrust = table", tag: EST}
nozzle_x_m: {value: -6.889, unit: m, source: "DCS Su-33 nozzle x", tag: DOC}
nozzle_z_m: {value: 0.257, unit: m, source: "DCS Su-33 nozzle -y", tag: DOC}
thrust_angle_deg: {value: 0.0, unit: deg, source: "DCS Su-33 nozzle elevation 0 deg", tag: DOC}
speed_of_sound_m_s: {value: 340.29, unit: m/s, source: "ISA sea level", tag: REC}
