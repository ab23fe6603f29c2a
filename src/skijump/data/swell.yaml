title: Optional swell added to the wind sea (carrier.swell), off by default
sources:
  datasheet: docs/physics-datasheet.md section 4 (long-period tail/swell drives the deck motion)
  jonswap_swell: "Goda, Random Seas and Design of Maritime Structures (2000): swell gamma about 3-7 [REC]"
enabled: false
hs_m: {value: 1.0, unit: m, source: "illustrative moderate swell", tag: EST}
tp_s: {value: 14.0, unit: s, source: "long swell, inside the 11-15 s band the datasheet recommends", tag: EST}
heading_deg: {value: 150.0, unit: deg, source: "30 deg off the bow, illustrative", tag: EST}
gamma: {value: 6.0, unit: "-", source: "jonswap_swell (narrow-band swell)", tag: REC}
