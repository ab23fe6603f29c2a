title: Sea states 3-6, Bales (1983) North Atlantic table
sources:
  bales: >-
    S. L. Bales, "Designing ships to the natural environment", Naval Engineers Journal 95(2), 1983;
    table reproduced at https://club.imarine.cn/shiptec/37723.html (physics datasheet section 4).
    WMO sea-state code ranges are identical (http://www.citizendia.org/Sea_state).
notes: >
  Hs mean and range, modal period range and most probable value, mean sustained wind at 19.5 m
  height (converted from knots, 1 kn = 0.514444 m/s).
ss3:
  hs_m: {value: 0.88, unit: m, source: bales, tag: DOC}
  hs_min_m: {value: 0.5, unit: m, source: bales, tag: DOC}
  hs_max_m: {value: 1.25, unit: m, source: bales, tag: DOC}
  tp_s: {value: 7.5, unit: s, source: bales, tag: DOC}
  tp_min_s: {value: 5.0, unit: s, source: bales, tag: DOC}
  tp_max_s: {value: 14.8, unit: s, source: bales, tag: DOC}
  wind_mps: {value: 6.94, unit: m/s, source: "bales, 13.5 kn", tag: DOC}
ss4:
  hs_m: {value: 1.88, unit: m, source: bales, tag: DOC}
  hs_min_m: {value: 1.25, unit: m, source: bales, tag: DOC}
  hs_max_m: {value: 2.5, unit: m, source: bales, tag: DOC}
  tp_s: {value: 8.8, unit: s, source: bales, tag: DOC}
  tp_min_s: {value: 6.1, unit: s, source: bales, tag: DOC}
  tp_max_s: {value: 15.2, unit: s, source: bales, tag: DOC}
  wind_mps: {value: 9.77, unit: m/s, source: "bales, 19 kn", tag: DOC}
ss5:
  hs_m: {value: 3.25, unit: m, source: bales, tag: DOC}
  hs_min_m: {value: 2.5, unit: m, source: bales, tag: DOC}
  hs_max_m: {value: 4.0, unit: m, source: bales, tag: DOC}
  tp_s: {value: 9.7, unit: s, source: bales, tag: DOC}
  tp_min_s: {value: 8.3, unit: s, source: bales, tag: DOC}
  tp_max_s: {value: 15.5, unit: s, source: bales, tag: DOC}
  wind_mps: {value: 12.60, unit: m/s, source: "bales, 24.5 kn", tag: DOC}
ss6:
  hs_m: {value: 5.0, unit: m, source: bales, tag: DOC}
  hs_min_m: {value: 4.0, unit: m, source: bales, tag: DOC}
  hs_max_m: {value: 6.0, unit: m, source: bales, tag: DOC}
  tp_s: {value: 12.4, unit: s, source: bales, tag: DOC}
  tp_min_s: {value: 9.8, unit: s, source: bales, tag: DOC}
  tp_max_s: {value: 16.2, unit: s, source: bales, tag: DOC}
  wind_mps: {value: 19.29, unit: m/s, source: "bales, 37.5 kn", tag: DOC}
