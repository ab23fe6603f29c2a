# A calm reference: the paper's scenario (Wang, Wang & Qu 2013, section 6.1: Varyag deck, 55 m ramp,
# carrier at 12.86 m/s) on a still sea, with no natural wind and no turbulence, so that a run shows the
# aircraft, gear and ramp alone, free of the seaway. Aircraft, pilot and thrust as in paper_sea_state_4.yaml,
# its base. With a level deck every LSO policy's window is open: launch at once.
base: paper_sea_state_4.yaml
name: calm
description: >
  Su-33-class ski-jump takeoff from the Varyag (55 m ramp, 12 deg), carrier at 12.86 m/s on a still sea,
  no natural wind, no turbulence; full afterburner, stick pull at the ramp exit.
carrier:
  model: still            # no wave motion: the deck stays level
airwake:                  # the ship's own steady wake and bow up-gust stay (deterministic, scaled with the wind over deck)
  natural_speed_mps: 0.0  # no natural wind: the wind over deck is the carrier speed alone
  scale: {free_air: 0.0, random: 0.0}   # no turbulence (the periodic wake vanishes with the still deck)
lso:
  policy: immediate       # a still deck: no window to wait for
