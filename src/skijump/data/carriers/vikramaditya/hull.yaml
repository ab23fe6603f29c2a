title: INS Vikramaditya hull data for the closed-form ship response (Jensen et al. 2004)
sources:
  iasnext: "iasnext.com/ins-vikramaditya-upsc: length overall about 284 m, maximum beam about 60 m, displacement 44,500 t, more than 30 kn"
  sharma: "largest-aircraft-carriers.blogspot.com/p/ins-vikramaditya.html: two restraining stands and a ski jump for STOBAR operation (ex-Admiral Gorshkov, Kiev class)"
  recalled: "14 deg ski-jump exit angle; Kiev-class hull: waterline length ~250 m, beam 32.7 m, draught 10.2 m [REC]"
  kuznetsov: "data/carriers/kuznetsov (the files this carrier's estimates follow)"
  jensen: J. J. Jensen, A. E. Mansour, A. S. Olsen, Ocean Engineering 31 (2004) 61-85
notes: >
  Cb from the displacement: 44,500 t / 1.025 t/m^3 = 43,400 m^3 = Cb x 250 x 32.7 x 10.2. GM_T, T4 and
  zeta4 as the Kuznetsov estimates, scaled to a smaller ship (EST).
length_wl_m: {value: 250.0, unit: "m", source: "Kiev-class waterline length [REC]", tag: REC}
beam_wl_m: {value: 32.7, unit: "m", source: "Kiev-class waterline beam [REC]", tag: REC}
draft_m: {value: 10.2, unit: "m", source: "draught [REC]", tag: REC}
block_coefficient: {value: 0.52, unit: "-", source: "from the displacement 44,500 t (iasnext; notes)", tag: EST}
gm_t_m: {value: 2.5, unit: "m", source: "Kuznetsov estimate 3.0 m, a smaller ship", tag: EST}
roll_period_s: {value: 14.0, unit: "s", source: "Kuznetsov estimate 16 s, narrower beam", tag: EST}
roll_damping: {value: 0.1, unit: "-", source: "as the Kuznetsov estimate", tag: EST}
