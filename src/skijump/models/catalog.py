"""The aircraft types and carrier types the simulator knows: one data folder each.

``data/aircraft/<type>/`` holds an aircraft (``airframe.yaml``, ``engine.yaml``, ``aero.yaml``,
``ground_effect.yaml``, ``gear_nose.yaml``, ``gear_main.yaml``) and ``data/carriers/<type>/`` a
carrier (``deck.yaml``: deck and ski-jump geometry, takeoff positions; ``hull.yaml``: the hull data of
the ship-motion response; ``motion.yaml``: its speed and the sea it sails in by default). A scenario
picks them with ``aircraft: {type: ...}`` and ``carrier: {type: ...}``; a new folder is a new type,
no code changes (README: "Adding an aircraft or a carrier").
"""

from __future__ import annotations

from skijump.params import DATA_CONTEXT_DEFAULTS, DATA_DIR, Choice


def _types(kind: str) -> tuple[str, ...]:
    return tuple(sorted(p.name for p in (DATA_DIR / kind).iterdir() if p.is_dir()))


AIRCRAFT_TYPES = _types("aircraft")
CARRIER_TYPES = _types("carriers")

AIRCRAFT_TYPE = Choice(AIRCRAFT_TYPES, default=DATA_CONTEXT_DEFAULTS["aircraft"], doc="aircraft type: a folder of data/aircraft")
CARRIER_TYPE = Choice(CARRIER_TYPES, default=DATA_CONTEXT_DEFAULTS["carrier"], doc="carrier type: a folder of data/carriers")
