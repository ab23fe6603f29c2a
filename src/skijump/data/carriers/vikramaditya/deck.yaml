title: Flight deck and ski-jump ramp of INS Vikramaditya (ex-Admiral Gorshkov), in the carrier frame S
sources:
  iasnext: "iasnext.com/ins-vikramaditya-upsc: length overall about 284 m, maximum beam about 60 m, displacement 44,500 t, more than 30 kn"
  sharma: "largest-aircraft-carriers.blogspot.com/p/ins-vikramaditya.html: two restraining stands and a ski jump for STOBAR operation (ex-Admiral Gorshkov, Kiev class)"
  recalled: "14 deg ski-jump exit angle; Kiev-class hull: waterline length ~250 m, beam 32.7 m, draught 10.2 m [REC]"
  kuznetsov: "data/carriers/kuznetsov (the files this carrier's estimates follow)"
  airhistory: "1000aircraftphotos.com/Contributions/Billig/9555.htm: MiG-29K takeoff in 100 m over the ski jump (Tbilisi trials)"
notes: >
  Proof that a carrier is data. The ramp's profile and length, the deck height and the takeoff runs are
  not published: estimates (EST) sized from the ship's 284 m length and the Kuznetsov files. The ramp
  is a circular arc like the Kuznetsov's.
exit_angle_deg: {value: 14.0, unit: "deg", source: "14 deg ski jump [REC]", tag: REC}
ramp_length_m: {value: 45.0, unit: m, source: "shorter than the Kuznetsov's 55 m at a steeper exit (EST)", tag: EST}
ramp_length_measure: horizontal
profile: circular
deck_height_wl_m: {value: 14.0, unit: "m", source: "Kiev-class flight deck about 14 m above the waterline", tag: EST}
cm_height_wl_m: {value: 2.0, unit: "m", source: "centre of motion ~2 m above the waterline (as the Kuznetsov's 2.4 m estimate)", tag: EST}
lip_x_m: {value: 135.0, unit: "m", source: "bow ~142 m ahead of midships (284 m overall), lip a few metres aft of the stem", tag: EST}
deck_length_m: {value: 270.0, unit: "m", source: "flight deck from the round-down to the lip, 284 m overall", tag: EST}
positions:
  short: {value: 100.0, unit: m, source: "MiG-29K takeoff in 100 m over the ski jump (airhistory)", tag: DOC}
  long: {value: 180.0, unit: m, source: "aft restraining stand (sharma: two stands), run estimated", tag: EST}
