title: Flight deck and ski-jump ramp of the Kuznetsov / Varyag (Liaoning) class, in the carrier frame S
sources:
  datasheet: docs/physics-datasheet.md (section 3), which cites the primary sources below
  globalsecurity: https://www.globalsecurity.org/military/world/russia/1143_5-design.htm
  aviationvector: https://aviationvector.com/admiral-kuznetsov-russian-aircraft-carrier/
  dcs: Quaggles/dcs-lua-datamine:_G/db/Units/Ships/Ship/KUZNECOW.lua (DeckLevel, RunWays)
  paper: Wang, Wang & Qu, Chinese Journal of Aeronautics 26(1) 2013 (Varyag deck, 55 m ramp)
notes: >
  The ramp profile is not published; a circular arc tangent to the flat deck is the common simulation
  choice (datasheet section 3, EST). Takeoff runs are measured along x_S from the main-wheel axles
  (held by the deck restraint panels just ahead of the main wheels) to the lip; the DCS forward
  positions are 6-7 deg off the ship's axis, which this 2-D (x-z) deck ignores.
exit_angle_deg: {value: 12.0, unit: deg, source: "globalsecurity; aviationvector (Kuznetsov/Varyag); 14 deg is quoted for Liaoning [REC]", tag: DOC}
ramp_length_m: {value: 55.0, unit: m, source: "paper section 6.1 (Varyag ramp length 55 m)", tag: DOC}
ramp_length_measure: horizontal   # the paper does not say; horizontal projection assumed (arc: 0.4 m longer)
profile: circular
deck_height_wl_m: {value: 16.26, unit: m, source: "DCS KUZNECOW.lua DeckLevel (16.15 m in the 2017 model)", tag: DOC}
cm_height_wl_m: {value: 2.4, unit: m, source: "box-hull estimate with the hull data of carrier_kuznetsov.yaml: KB = T/2 = 5.0 m, BM = B^2/(12 T) = 10.4 m (B 35.4, T 10 m), GM_T 3 m -> KG 12.4 m -> 2.4 m above the waterline", tag: EST}
lip_x_m: {value: 160.0, unit: m, source: "datasheet section 3: 150-180 m from the ship's c.m. (pitch centre) to the lip; midships is ~152 m aft of the bow", tag: EST}
deck_length_m: {value: 300.0, unit: m, source: "DCS runways end at ship x ~ +175..184 m with the stern at ~ -125 m; length overall 302.3 m (aviationvector)", tag: EST}
positions:
  short: {value: 102.4, unit: m, source: "DCS KUZNECOW.lua RunWays, forward positions", tag: DOC}
  short_j15: {value: 105.0, unit: m, source: "cnwnews.com/html/soceity/cn_js/wqzb/20150605/724276_2.html (J-15 short point)", tag: DOC}
  long: {value: 189.9, unit: m, source: "DCS KUZNECOW.lua RunWays, aft position", tag: DOC}
  long_max: {value: 201.8, unit: m, source: "DCS KUZNECOW.lua RunWays, farthest aft position", tag: DOC}
  paper: {value: 165.0, unit: m, source: "datasheet 7 consistency fit of the paper's ramp entry 6.7 s / deck exit 8.2 s (55 m ramp) at constant acceleration: flat run ~110 m + ramp 55 m; the paper gives no run length for its Varyag deck", tag: EST}
